#!/usr/bin/python3
"""A sample's README.md as the web build's HTML page, rendered by Python-Markdown (Debian's
python3-markdown) with GitHub's tables and fenced code, its images beside it.

  readme_html.py SAMPLE_DIR TEMPLATE OUT_HTML

Writes OUT_HTML from TEMPLATE (web/readme.html.in: @SAMPLE@ and @README@ replaced) and copies the
images the README shows or links to into OUT_HTML's folder, at their paths in the repository
(SAMPLE/images/x.png, report/dvr.svg), where the page's <img> finds them. A link to another sample's README goes to that sample's rendered page; one to a file of the
repository (REPORT.md, a source file) is not on the page's server: its text stays, marked with
where it is. Headings get GitHub's anchors, so the README's own #links work. The output is written under a temporary name and renamed: a failed run leaves no page."""
import os
import re
import shutil
import sys

try:
    import markdown
except ImportError:
    sys.exit("readme_html.py: no Python-Markdown: install the Debian package python3-markdown "
             "(scripts/quickstart.sh web does)")


def fail(message):
    sys.exit(f"readme_html.py: {message}")


def main(sample_dir, template, out):
    sample = os.path.basename(os.path.abspath(sample_dir))
    try:
        text = open(os.path.join(sample_dir, "README.md"), encoding="utf-8").read()
        page = open(template, encoding="utf-8").read()
    except OSError as e:
        fail(f"{e.filename}: {e.strerror}")
    html = markdown.markdown(text, extensions=["tables", "fenced_code", "md_in_html", "toc"], output_format="html")
    out_dir = os.path.dirname(os.path.abspath(out))
    root = os.path.dirname(os.path.abspath(sample_dir))
    # The images (and images linked to): copied beside the page at their path in the repository
    # (images/x.png as SAMPLE/images/x.png, ../report/dvr.svg as report/dvr.svg).
    def beside(m):
        attribute, path = m.group(1), m.group(2)
        if re.match(r"[a-z]+:|#|/", path) or not re.search(r"\.(png|svg|gif|jpg|webp)$", path, re.I):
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
    # A file of the repository (REPORT.md, a source file) is not on the page's server: its name stays,
    # as text that says where it is.
    html = re.sub(r'<a href="(?!https?:|#|\d\d_\w+\.html|[\w/.-]+\.(?:png|svg|gif|jpg|webp)")([^"]+)">(.*?)</a>',
                  lambda m: f'<span class="repo" title="in the repository: {os.path.normpath(os.path.join(sample, m.group(1)))}">'
                  f'{m.group(2)}</span>', html, flags=re.S)
    page = page.replace("@SAMPLE@", sample).replace("@README@", html)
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
    if len(sys.argv) != 4:
        sys.exit("usage: readme_html.py SAMPLE_DIR TEMPLATE OUT_HTML")
    main(*sys.argv[1:])
