#!/usr/bin/env python3
"""scripts/figures.py check fails where it must: a copy of the READMEs, report/ and REPORT.md in
which one prose figure, one generated table cell, REPORT.md and a typed time are each wrong in turn.
  figures_test.py REPOSITORY"""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import checker_on_copy, edit_in_copy, finish  # noqa: E402

root = os.path.abspath(sys.argv[1])
script = os.path.join(root, "scripts", "figures.py")


def copy(scratch):
    shutil.copytree(os.path.join(root, "report"), os.path.join(scratch, "report"))
    os.makedirs(os.path.join(scratch, "scripts"))
    for script_name in ("report.py", "figures.py"):  # report.py reads figures.py's rule for the levels drawn
        shutil.copy(os.path.join(root, "scripts", script_name), os.path.join(scratch, "scripts"))
    for f in ["README.md", "REPORT.md"] + [os.path.join(d, "README.md") for d in os.listdir(root) if re.match(r"\d\d_", d)]:
        if os.path.exists(os.path.join(root, f)):
            os.makedirs(os.path.dirname(os.path.join(scratch, f)), exist_ok=True)
            shutil.copy(os.path.join(root, f), os.path.join(scratch, f))


def check(name, change, expect):
    checker_on_copy(name, [sys.executable, script, "check"], copy, change, expect)


edit = edit_in_copy


check("the committed copy", lambda s: None, None)
check("a prose figure changed", edit("05_bumpmap/README.md", r"(<!--fig 05_bumpmap emboss psnr-->)[^<]*", r"\g<1>99.9"),
      "05_bumpmap/README.md")
check("a table cell changed", edit("01_reflection/README.md", r"(\n\| depth \| )[0-9.]+", r"\g<1>1.0"),
      "01_reflection/README.md")
check("a time typed into prose", edit("03_lightmap/README.md", r"\n## Code tour", "\nIt takes 12.5 ms.\n\n## Code tour"),
      "a typed time '12.5 ms'")
check("REPORT.md edited", edit("REPORT.md", r"\| [0-9]+\.[0-9]+ \|", "| 0.01 |"), "REPORT.md is not")
finish()
