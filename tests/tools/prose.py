#!/usr/bin/env python3
"""The tutorials' prose, checked as a learner reads it.

  prose.py [REPOSITORY] [--show]

Two checks over the pages a learner reads: README.md, every NN_name/README.md, and docs/'s
glossary.md, usage.md and web.md; and the first over docs/DESIGN.md, faults.md and testing.md,
which whoever carries the project on reads (their numbers are the contracts' own: sizes, limits,
thresholds):

- **Sentences**: no sentence of a paragraph or a list item longer than 40 words, and a page's mean
  at most 24. A quotation ("...": the article's own sentences are long) counts as one word, and so
  do code spans, links' targets and generated figures; tables, headings, code blocks, captions
  (<sub>) and HTML are not prose.
- **Measured numbers**: a number with a unit (dB, ms, %, x, px, pixels, triangles, fragments) in
  prose must come from a bench or case JSON (a <!--fig--> figure or a generated table of
  scripts/figures.py), or stand in tests/tools/prose_numbers.txt with its reason (a constant, a
  limit, a quotation). Code spans, code blocks, captions and lines marked <!--not measured--> are
  left out; tables are checked too, the generated ones excepted.

--show prints every sentence over the limit and every number found, for the rewriting."""
import os
import re
import sys

ROOT = os.path.abspath(next((a for a in sys.argv[1:] if not a.startswith("--")),
                            os.path.join(os.path.dirname(__file__), "..", "..")))
SHOW = "--show" in sys.argv
LONGEST, MEAN = 40, 24

GENERATED = re.compile(r"<!-- (bench-\w+|listing) [^>]*-->.*?<!-- /(bench-\w+|listing) -->", re.S)
FIG = re.compile(r"<!--fig [^>]*-->.*?<!--/fig-->")
CODE_BLOCK = re.compile(r"^```.*?^```", re.S | re.M)
UNIT = re.compile(r"(?<![\w.#/-])(\d[\d,]*(?:\.\d+)?)(\s?)(dB|ms|%|x(?!\s?\d)|px|pixels?|triangles?|fragments?)(?![\w-])")


def pages():
    out = [os.path.join(ROOT, "README.md")]
    out += [os.path.join(ROOT, "docs", f) for f in ("glossary.md", "usage.md", "web.md")]
    out += [os.path.join(ROOT, d, "README.md") for d in sorted(os.listdir(ROOT))
            if re.match(r"\d\d_", d) and os.path.exists(os.path.join(ROOT, d, "README.md"))]
    return out


def blocks(text):
    """The page's prose: paragraphs and list items, each as one line of text."""
    text = CODE_BLOCK.sub("", GENERATED.sub("", text))
    text = re.sub(r"<details>|</details>|<summary>.*?</summary>", "\n\n", text, flags=re.S)
    text = re.sub(r"<sub>.*?</sub>", "", text, flags=re.S)
    text = re.sub(r"<!--.*?-->", "", FIG.sub(" 1 ", text), flags=re.S)
    out, current = [], []
    for line in text.split("\n") + [""]:
        stripped = line.strip()
        if line.startswith("    ") and not current:  # an indented code block
            continue
        starts_item = re.match(r"^([-*]|\d+\.)\s", stripped)
        if not stripped or stripped.startswith(("#", "|", "<", "![")) or starts_item:
            if current:
                out.append(" ".join(current))
            current = [re.sub(r"^([-*]|\d+\.)\s+", "", stripped)] if starts_item else []
            continue
        current.append(stripped)
    return [b for b in out if b.strip()]


def words_of(sentence):
    s = re.sub(r"\"[^\"]*\"|“[^”]*”", " Q ", sentence)  # a quotation: one word
    s = re.sub(r"`[^`]*`", " C ", s)
    s = re.sub(r"\]\([^)]*\)", "]", s)  # a link: its words, not its target
    return re.findall(r"[\w][\w'’.,/-]*", s)


def sentences(block):
    # Split after . ! ? (or a closing parenthesis after one) followed by a space and a capital, a
    # digit, a quote or an opening bracket; not inside quotations or code (masked first), not after
    # "e.g." or "i.e.".
    masked = re.sub(r"\"[^\"]*\"|`[^`]*`|\b(e\.g|i\.e)\.", lambda m: m.group(0).replace(".", "\0").replace("?", "\1")
                    .replace("!", "\2"), block)
    parts = re.split(r"(?:(?<=[.!?])|(?<=[.!?]\)))\s+(?=[A-Z0-9\"`*(\[])", masked)
    return [p.replace("\0", ".").replace("\1", "?").replace("\2", "!") for p in parts if p.strip()]


def allowed():
    """(page, text) pairs of the allowlist: `page | text | reason` a line, # comments."""
    path = os.path.join(ROOT, "tests", "tools", "prose_numbers.txt")
    out = set()
    for line in open(path) if os.path.exists(path) else []:
        if line.strip() and not line.startswith("#"):
            page, text, reason = (x.strip() for x in (line.rstrip("\n").split(" | ", 2) + ["", ""])[:3])
            if not reason:
                print(f"FAIL: prose_numbers.txt: {line.strip()!r} gives no reason")
                out.add(("", ""))
            out.add((page, text))
    return out


def numbers(text):
    """Numbers with units outside code, generated figures, captions and not-measured lines."""
    text = CODE_BLOCK.sub("", GENERATED.sub("", text))
    text = re.sub(r"<sub>.*?</sub>", "", text, flags=re.S)
    found = []
    for line in text.split("\n"):
        if "<!--not measured-->" in line:
            continue
        bare = re.sub(r"`[^`]*`", "", FIG.sub("", line))
        bare = re.sub(r"\]\([^)]*\)", "]", bare)
        found += [m.group(0) for m in UNIT.finditer(bare)]
    return found


# Read by whoever carries the project on: held to the same sentences, but their numbers are the
# contracts' own (sizes, limits, thresholds), not measurements.
REFERENCE = [os.path.join("docs", f) for f in ("DESIGN.md", "faults.md", "testing.md")]


def main():
    failures = 0
    allow = allowed()
    used = set()
    for path in pages() + [os.path.join(ROOT, f) for f in REFERENCE]:
        rel = os.path.relpath(path, ROOT)
        reference = rel in REFERENCE
        text = open(path).read()
        lengths = []
        for block in blocks(text):
            for s in sentences(block):
                n = len(words_of(s))
                lengths.append(n)
                if n > LONGEST:
                    failures += 1
                    print(f"FAIL: {rel}: a sentence of {n} words (at most {LONGEST}): {s[:100]!r}...")
        mean = sum(lengths) / len(lengths) if lengths else 0
        if mean > MEAN:
            failures += 1
            print(f"FAIL: {rel}: its sentences average {mean:.1f} words (at most {MEAN})")
        for number in [] if reference else numbers(text):
            if (rel, number) in allow:
                used.add((rel, number))
                continue
            failures += 1
            print(f"FAIL: {rel}: {number!r} typed into the prose: a <!--fig--> from a bench or case JSON, "
                  "or a line in tests/tools/prose_numbers.txt with its reason")
        if SHOW:
            print(f"{rel}: {len(lengths)} sentences, mean {mean:.1f}, longest {max(lengths, default=0)}")
    for page, number in sorted(allow - used - {("", "")}):
        failures += 1
        print(f"FAIL: prose_numbers.txt: {page} no longer says {number!r}: take the line out")
    print("prose: " + ("every page reads within the limits" if not failures else f"{failures} failed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
