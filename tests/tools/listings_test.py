#!/usr/bin/env python3
"""scripts/listings.py check fails where it must: in a copy of the samples' sources and READMEs, a
changed line of a listed function, and a listing that names a function its file lacks.
  listings_test.py REPOSITORY"""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import checker_on_copy, edit_in_copy, finish  # noqa: E402

root = os.path.abspath(sys.argv[1])
script = os.path.join(root, "scripts", "listings.py")


def copy(scratch):
    for d in os.listdir(root):
        if re.match(r"\d\d_", d):
            shutil.copytree(os.path.join(root, d), os.path.join(scratch, d), ignore=shutil.ignore_patterns("images"))


def check(name, change, expect):
    checker_on_copy(name, [sys.executable, script, "check"], copy, change, expect)


def edit(path, old, new):  # plain text, not a pattern
    return edit_in_copy(path, re.escape(old), new.replace("\\", "\\\\"))


check("the copy as it is", lambda scratch: None, None)
check("the light map's blend changed in the source",
      edit("03_lightmap/lightmap.c", "glBlendFunc(GL_DST_COLOR, GL_ZERO);", "glBlendFunc(GL_ZERO, GL_DST_COLOR);"),
      "03_lightmap/README.md: a listing is not the source's today")
check("a listing of a function the file lacks",
      edit("03_lightmap/README.md", "<!-- listing lightmap.c ", "<!-- listing lightmap.c no_such_"),
      "has no function no_such_")
finish()
