#!/usr/bin/env python3
"""Each tutorial's listing of its passes' GL, copied from the source so that it cannot drift.

  listings.py update [REPOSITORY]   rewrite every listing in NN_*/README.md from the source
  listings.py check [REPOSITORY]    the test (docs.listings): every listing is the source's today

A README names a function of a file beside it (or of another sample's, by its path from the
repository root) and the listing follows, between
    <!-- listing FILE FUNCTION -->  and  <!-- /listing -->
as a C code block: the function from its signature to its closing brace, as it stands, or a table
(`static const pass_state passes[] = {` to its `};`: 05's passes, a row each). A table's listing
may stop after one row, `<!-- listing FILE TABLE until=ROW -->`, with a marker for the rest."""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LISTING = re.compile(r"(<!-- listing (\S+) (\w+)(?: until=(\w+))? -->\n)(.*?)(<!-- /listing -->)", re.S)


def function(path, name):
    """The definition of name in path: from the line its signature starts to the '}' in column 0, or a
    table's from its first line to the '};' in column 0."""
    lines = open(path).read().split("\n")
    for i, line in enumerate(lines):
        if re.match(rf"^(static )?[\w ]+\**\b{name}\(", line) and not line.rstrip().endswith(";"):
            for j in range(i, len(lines)):
                if lines[j] == "}":
                    return "\n".join(lines[i:j + 1])
        if re.match(rf"^(static )?(const )?[\w ]+\b{name}(\[\w*\])+ = \{{$", line):
            for j in range(i, len(lines)):
                if lines[j] == "};":
                    return "\n".join(lines[i:j + 1])
    raise KeyError(f"{os.path.relpath(path, ROOT)} has no function {name}")


def rows_until(table, last):
    """A table's first rows, through the row of [last] (and its continuation lines), then a marker
    where the rest stands in the source: `until=EMBOSS_PASS_TEXTURE`, the article's four passes."""
    lines, out, at = table.split("\n"), [], None
    for i, line in enumerate(lines[:-1]):
        if at is not None and (line.lstrip().startswith(("[", "/*")) or line == "};"):
            break
        out.append(line)
        if line.lstrip().startswith(f"[{last}]"):
            at = i
    if at is None:
        raise KeyError(f"the table has no row [{last}]")
    return "\n".join(out + ["    /* ... the rows after these: the code tour, below */", "};"])


def render(readme_dir, text):
    def block(m):
        file = m.group(2)
        path = os.path.join(ROOT, file) if "/" in file else os.path.join(readme_dir, file)
        text = function(path, m.group(3))
        if m.group(4):
            text = rows_until(text, m.group(4))
        return f"{m.group(1)}```c\n{text}\n```\n{m.group(6)}"
    return LISTING.sub(block, text)


def main(mode):
    failed = listed = 0
    for d in sorted(os.listdir(ROOT)):
        path = os.path.join(ROOT, d, "README.md")
        if not (re.match(r"\d\d_", d) and os.path.exists(path)):
            continue
        text = open(path).read()
        listed += len(LISTING.findall(text))
        try:
            new = render(os.path.join(ROOT, d), text)
        except (KeyError, OSError) as e:
            print(f"FAIL: {d}/README.md: {e}")
            failed += 1
            continue
        if new != text:
            if mode == "update":
                open(path, "w").write(new)
                print(f"{d}/README.md: rewritten")
            else:
                print(f"FAIL: {d}/README.md: a listing is not the source's today (scripts/listings.py update)")
                failed += 1
    if mode == "check":
        print(f"listings: {listed} listed, " + ("each one the source's" if not failed else f"{failed} failed"))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or sys.argv[1] not in ("update", "check"):
        sys.exit("usage: listings.py update|check [REPOSITORY]")
    if len(sys.argv) == 3:
        ROOT = os.path.abspath(sys.argv[2])
    sys.exit(main(sys.argv[1]))
