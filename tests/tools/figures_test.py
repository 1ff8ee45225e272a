#!/usr/bin/env python3
"""scripts/figures.py check fails where it must: a copy of the READMEs, report/ and REPORT.md in
which one prose figure, one generated table cell, REPORT.md and a typed time are each wrong in turn.
  figures_test.py REPOSITORY"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

root = os.path.abspath(sys.argv[1])
script = os.path.join(root, "scripts", "figures.py")
failed = 0


def copy(scratch):
    shutil.copytree(os.path.join(root, "report"), os.path.join(scratch, "report"))
    os.makedirs(os.path.join(scratch, "scripts"))
    shutil.copy(os.path.join(root, "scripts", "report.py"), os.path.join(scratch, "scripts"))
    for f in ["README.md", "REPORT.md"] + [os.path.join(d, "README.md") for d in os.listdir(root) if re.match(r"\d\d_", d)]:
        if os.path.exists(os.path.join(root, f)):
            os.makedirs(os.path.dirname(os.path.join(scratch, f)), exist_ok=True)
            shutil.copy(os.path.join(root, f), os.path.join(scratch, f))


def check(name, change, expect):
    global failed
    with tempfile.TemporaryDirectory() as scratch:
        copy(scratch)
        change(scratch)
        r = subprocess.run([sys.executable, script, "check", scratch], capture_output=True, text=True)
        ok = r.returncode == 0 if expect is None else r.returncode != 0 and expect in r.stdout
        print(f"{'ok' if ok else 'FAIL'}: {name}: exit {r.returncode}" + ("" if ok else f"\n{r.stdout[-2000:]}"))
        failed += not ok


def edit(path, old, new):
    def change(scratch):
        p = os.path.join(scratch, path)
        text = open(p).read()
        assert re.search(old, text), f"{path} has no {old}"
        open(p, "w").write(re.sub(old, new, text, count=1))
    return change


check("the committed copy", lambda s: None, None)
check("a prose figure changed", edit("05_bumpmap/README.md", r"(<!--fig 05_bumpmap emboss psnr-->)[^<]*", r"\g<1>99.9"),
      "05_bumpmap/README.md")
check("a table cell changed", edit("01_reflection/README.md", r"(\n\| depth \| )[0-9.]+", r"\g<1>1.0"),
      "01_reflection/README.md")
check("a time typed into prose", edit("03_lightmap/README.md", r"\n## Code tour", "\nIt takes 12.5 ms.\n\n## Code tour"),
      "a typed time '12.5 ms'")
check("REPORT.md edited", edit("REPORT.md", r"\| [0-9]+\.[0-9]+ \|", "| 0.01 |"), "REPORT.md is not")
sys.exit(1 if failed else 0)
