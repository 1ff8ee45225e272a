#!/usr/bin/python3
"""A sample's page: its README.md rendered by Python-Markdown (Debian's python3-markdown, GitHub's
tables and fenced code) into the web build's page template, beside the live canvas.

  readme_html.py SAMPLE_DIR TEMPLATE OUT_HTML SUMMARY
  readme_html.py docs/glossary.md web/doc.html.in OUT_HTML SUMMARY   (a page of docs/, no live frame)

Writes OUT_HTML from TEMPLATE (web/sample.html.in: @SAMPLE@, @SUMMARY@ and @README@ replaced) and
copies the images the README shows or links to into OUT_HTML's folder, at their paths in the
repository (SAMPLE/images/x.png, report/dvr.svg), where the page's <img> finds them.

- A command of the sample in a code span (`05_bumpmap --method emboss --pass 2`, or options alone,
  `--bump-scale 2`) becomes a live link: clicked, the page's script sets the canvas to what the
  command shows (its method, pass, time, camera, options and blends) without a reload; its href, the
  same command as the page's query, works without the script. What a running page cannot change
  (--size, --out, --step, --headless) is left out of it; a --pixel keeps its --size, the size its
  pixel is counted in. A caption's command ("Made with ...") makes
  its image live the same way. A command with a value to fill in (`--light-elevation E`) is no
  link: there is nothing it could set.
- A list right after a paragraph line gets the blank line Markdown needs (on GitHub it renders
  either way), so no page shows a literal "- ".
- A link to another sample's README goes to that sample's page; one to a file of the repository
  (REPORT.md, a source file) is not on the page's server: its text stays, marked with where it is.
  Headings get GitHub's anchors, so the README's own #links work.
The output is written under a temporary name and renamed: a failed run leaves no page."""
import html as html_lib
import os
import re
import shutil
import sys
import urllib.parse

try:
    import markdown
except ImportError:
    sys.exit("readme_html.py: no Python-Markdown: install the Debian package python3-markdown "
             "(scripts/quickstart.sh web does)")

# What a running page cannot change: the output's size, the files a run writes, how it runs.
NOT_LIVE_VALUE = {"--size", "--out", "--step", "--frames", "--bench-json", "--bench-csv", "--bench-frames",
                  "--bench-seconds", "--bench-warmup", "--compare", "--backend", "--supersample",
                  "--flybox", "--flybox-rate", "--deadzone"}
NOT_LIVE_FLAG = {"--headless", "--hud", "-v", "--verbose", "--bench", "--gamepad", "--list-methods", "--list-passes",
                 "--help", "--version"}


def fail(message):
    sys.exit(f"readme_html.py: {message}")


def blank_line_before_lists(text):
    """A list item straight after a paragraph's line, outside code: a blank line between them."""
    out, fenced, in_list = [], False, False
    for line in text.split("\n"):
        if line.startswith("```"):
            fenced = not fenced
        item = not fenced and re.match(r"^([-*]|\d+\.) ", line)
        if item and out and out[-1].strip() and not in_list and not out[-1].startswith(("|", "#", "<", "    ")):
            out.append("")
        if item:
            in_list = True
        elif not line.strip():
            in_list = False
        elif not line.startswith(" "):
            in_list = False
        out.append(line)
    return "\n".join(out)


# A value that names what to fill in, as --help writes it: E, K, N, X,Y, PASS=EQ:SRC:DST.
PLACEHOLDER = re.compile(r"^[A-Z][A-Z_]*(?:[,:=][A-Z][A-Z_]*)*$")

# What a running page can set, of every sample's options: each takes a value.
LIVE_COMMON = {"--method", "--pass", "--time", "--eye", "--look", "--light", "--samples", "--blend", "--pixel"}


def own_options(sample_dir):
    """The sample's own options from its main.c's table: {name: takes a value}."""
    try:
        source = open(os.path.join(sample_dir, "main.c"), encoding="utf-8").read()
    except OSError as e:
        fail(f"{e.filename}: {e.strerror}")
    return {name: kind != "FLAG" for kind, name in re.findall(r"\bBL_(INT|FLOAT|CHOICE|FLAG|FLOATS|PATHS|CUSTOM)\(\s*\"(--[\w-]+)\"",
                                                                  source)}


def live_arguments(sample, command, own):
    """The arguments of a sample command a running page can apply, or None if it is not one: every
    word an option of the sample's (or one the page leaves out), each value where one is due."""
    words = html_lib.unescape(command).split()
    if not words:
        return None
    if words[0] in (sample, f"build/bin/{sample}", f"./{sample}"):
        words = words[1:]
    elif not words[0].startswith("--"):
        return None
    if any(re.search(r"[;|&$<>`]", w) for w in words) or not words:
        return None
    # A bench, a list or the help shows no frame: nothing for the canvas to show.
    if any(w.split("=", 1)[0] in ("--bench", "--list-methods", "--list-passes", "--help", "--version") for w in words):
        return None
    kept, size, i = [], None, 0
    while i < len(words):
        w = words[i]
        name = w.split("=", 1)[0]
        next_is_value = "=" not in w and i + 1 < len(words) and not words[i + 1].startswith("--")
        if name == "--size":
            size = w.split("=", 1)[1] if "=" in w else words[i + 1] if next_is_value else None
        if name in NOT_LIVE_FLAG:
            i += 1
            continue
        if name in NOT_LIVE_VALUE:
            i += 1 + (1 if next_is_value else 0)
            continue
        takes = True if name in LIVE_COMMON else own.get(name)
        if takes is None or (takes and "=" not in w and not next_is_value):
            return None  # not an option of the sample's, or its value missing: prose in code, not a command
        value = w.split("=", 1)[1] if "=" in w else words[i + 1] if takes else ""
        if PLACEHOLDER.match(value):
            return None  # a form to fill in (--light-elevation E), no command one can click
        kept.append(w)
        if takes and "=" not in w:
            kept.append(words[i + 1])
            i += 1
        i += 1
    if size and "--pixel" in [w.split("=", 1)[0] for w in kept]:
        kept += ["--size", size]  # the size its pixel is counted in: the page scales it to its own
    return kept or None


def query_of(arguments):
    """The page's query for arguments: each key a long option without its dashes, a bare key a flag."""
    pairs, i = [], 0
    while i < len(arguments):
        name, _, value = arguments[i].partition("=")
        if not value and i + 1 < len(arguments) and not arguments[i + 1].startswith("--"):
            value, i = arguments[i + 1], i + 1
        pairs.append((name[2:], value))
        i += 1
    return "?" + "&".join(urllib.parse.quote(k) + ("=" + urllib.parse.quote(v, safe=",") if v else "")
                          for k, v in pairs)


def make_live(sample, html, own):
    """Each code span that is a command of the sample, as a live link (not inside a link already)."""
    def one(m):
        code = m.group(1)
        args = live_arguments(sample, code, own)
        if not args:
            return m.group(0)
        data = html_lib.escape(" ".join(args), quote=True)
        return (f'<a class="live" href="{html_lib.escape(query_of(args), quote=True)}" data-args="{data}" '
                f'title="set the live frame to this">{m.group(0)}</a>')
    parts = re.split(r"(<a\b.*?</a>|<pre>.*?</pre>)", html, flags=re.S)
    return "".join(p if p.startswith(("<a", "<pre")) else re.sub(r"<code>(.*?)</code>", one, p) for p in parts)


def main(sample_dir, template, out, summary):
    # A page of docs/ (the glossary): the file itself, no sample, no live frame.
    doc = sample_dir.endswith(".md")
    source = sample_dir if doc else os.path.join(sample_dir, "README.md")
    if doc:
        sample_dir = os.path.dirname(os.path.abspath(sample_dir))
    sample = os.path.splitext(os.path.basename(source))[0] if doc else os.path.basename(os.path.abspath(sample_dir))
    try:
        text = open(source, encoding="utf-8").read()
        page = open(template, encoding="utf-8").read()
    except OSError as e:
        fail(f"{e.filename}: {e.strerror}")
    html = markdown.markdown(blank_line_before_lists(text), extensions=["tables", "fenced_code", "md_in_html", "toc"],
                             output_format="html")
    out_dir = os.path.dirname(os.path.abspath(out))
    root = os.path.dirname(os.path.abspath(sample_dir))

    # The images (and images linked to): copied beside the page at their path in the repository
    # (images/x.png as SAMPLE/images/x.png, ../report/dvr.svg as report/dvr.svg).
    def beside(m):
        attribute, path = m.group(1), m.group(2)
        if re.match(r"[a-z]+:|#|/|\?", path) or not re.search(r"\.(png|svg|gif|jpg|webp)$", path, re.I):
            return m.group(0)
        source = os.path.normpath(os.path.join(os.path.abspath(sample_dir), path))
        where = os.path.relpath(source, root)
        if where.startswith("..") or not os.path.isfile(source):
            fail(f"{sample}/README.md shows {path}, which is not a file of the repository")
        target = os.path.join(out_dir, where)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(source, target)
        return f'{attribute}="{where}"'
    html = re.sub(r'\b(src|href)="([^"]+)"', beside, html)
    html = re.sub(r'href="\.\./(\d\d_\w+)/README\.md(#[^"]*)?"', lambda m: f'href="{m.group(1)}.html{m.group(2) or ""}"', html)
    # The glossary is served with the site: a term's link goes to its entry there.
    html = re.sub(r'href="(?:\.\./docs/|\.\./)?glossary\.md(#[^"]*)?"', lambda m: f'href="glossary.html{m.group(1) or ""}"', html)
    # A file of the repository (REPORT.md, a source file) is not on the page's server: its name stays,
    # as text that says where it is.
    html = re.sub(r'<a href="(?!https?:|#|\?|\d\d_\w+\.html|glossary\.html|[\w/.-]+\.(?:png|svg|gif|jpg|webp)")([^"]+)">(.*?)</a>',
                  lambda m: f'<span class="repo" title="in the repository: {os.path.normpath(os.path.join(sample, m.group(1)))}">'
                  f'{m.group(2)}</span>', html, flags=re.S)
    if not doc:
        html = make_live(sample, html, own_options(sample_dir))
    # A table's image (05's pass table of terms) is small in its cell: a click opens it whole.
    html = re.sub(r'(<td[^>]*>\s*)(<img [^>]*src="([^"]+)"[^>]*>)', r'\1<a href="\3" title="open it whole">\2</a>', html)
    # A listing or a table wider than its column scrolls inside its block: it takes the keyboard's
    # focus too, so one can scroll it without a mouse.
    html = re.sub(r"<(pre|table)>", r'<\1 tabindex="0">', html)
    page = page.replace("@SAMPLE@", sample).replace("@SUMMARY@", html_lib.escape(summary)).replace("@README@", html)
    tmp = f"{out}.tmp{os.getpid()}"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(page)
        os.replace(tmp, out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail(f"{out}: {e.strerror}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit("usage: readme_html.py SAMPLE_DIR|DOC.md TEMPLATE OUT_HTML SUMMARY")
    main(*sys.argv[1:])
