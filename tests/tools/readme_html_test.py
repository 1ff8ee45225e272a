#!/usr/bin/env python3
"""scripts/readme_html.py's live links: a sample's command is one, a form to fill in is not.

  readme_html_test.py REPO"""
import os
import re
import sys

repo = os.path.abspath(sys.argv[1])
sys.path.insert(0, os.path.join(repo, "scripts"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    import markdown  # noqa: F401  (readme_html.py renders with it)
except ImportError:
    print("skipped: no Python-Markdown (the Debian package python3-markdown, which the quick start installs)")
    sys.exit(77)
import readme_html  # noqa: E402
from caselib import finish, report  # noqa: E402

own = readme_html.own_options(os.path.join(repo, "05_bumpmap"))
live = readme_html.live_arguments
cases = [
    ("05_bumpmap --method emboss --pass 2", ["--method", "emboss", "--pass", "2"]),
    ("--light-elevation 10 --bump-scale 2", ["--light-elevation", "10", "--bump-scale", "2"]),
    ("--light-elevation E --bump-scale K", None),
    ("05_bumpmap --method emboss --blend PASS=EQ:SRC:DST", None),
    ("05_bumpmap --eye X,Y,Z", None),
    ("05_bumpmap --method emboss --pixel 68,69", ["--method", "emboss", "--pixel", "68,69"]),
    ("05_bumpmap --size 320x180 --pixel X,Y", None),
    ("05_bumpmap --headless --size 160x90 --pixel 68,69", ["--pixel", "68,69", "--size", "160x90"]),
]
for command, want in cases:
    got = live("05_bumpmap", command, own)
    report(got == want, f"`{command}` -> {got} (expected {want})")
# Every tutorial's code spans: none that is a live link carries a value to fill in.
for sample in sorted(d for d in os.listdir(repo) if d[:2].isdigit() and os.path.isdir(os.path.join(repo, d))):
    readme = os.path.join(repo, sample, "README.md")
    if not os.path.exists(readme):
        continue
    options = readme_html.own_options(os.path.join(repo, sample))
    links = [live(sample, span, options) for span in re.findall(r"`([^`\n]+)`", open(readme, encoding="utf-8").read())]
    bad = [args for args in links if args and any(readme_html.PLACEHOLDER.match(w) for w in args)]
    report(not bad, f"{sample}: no live link with a value to fill in {bad[:3]}")
finish()
