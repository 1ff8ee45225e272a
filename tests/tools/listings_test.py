#!/usr/bin/env python3
"""scripts/listings.py check fails where it must: in a copy of the samples' sources and READMEs, a
changed line of a listed function, and a listing that names a function its file lacks.
  listings_test.py REPOSITORY"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

root = os.path.abspath(sys.argv[1])
script = os.path.join(root, "scripts", "listings.py")
failed = 0


def check(name, change, expect):
    global failed
    with tempfile.TemporaryDirectory() as scratch:
        for d in os.listdir(root):
            if re.match(r"\d\d_", d):
                shutil.copytree(os.path.join(root, d), os.path.join(scratch, d), ignore=shutil.ignore_patterns("images"))
        change(scratch)
        r = subprocess.run([sys.executable, script, "check", scratch], capture_output=True, text=True)
        ok = r.returncode == 0 if expect is None else r.returncode != 0 and expect in r.stdout
        print(f"{'ok' if ok else 'FAIL'}: {name}: exit {r.returncode}" + ("" if ok else f"\n{r.stdout[-2000:]}"))
        failed += not ok


def edit(path, old, new):
    def change(scratch):
        p = os.path.join(scratch, path)
        text = open(p).read()
        assert old in text, f"{path} no longer has {old!r}: update this test"
        open(p, "w").write(text.replace(old, new, 1))
    return change


check("the copy as it is", lambda scratch: None, None)
check("the light map's blend changed in the source",
      edit("03_lightmap/lightmap.c", "glBlendFunc(GL_DST_COLOR, GL_ZERO);", "glBlendFunc(GL_ZERO, GL_DST_COLOR);"),
      "03_lightmap/README.md: a listing is not the source's today")
check("a listing of a function the file lacks",
      edit("03_lightmap/README.md", "<!-- listing lightmap.c ", "<!-- listing lightmap.c no_such_"),
      "has no function no_such_")
print("listings_test:", "every case as expected" if not failed else f"{failed} failed")
sys.exit(1 if failed else 0)
