#!/usr/bin/env python3
"""Facts once wrong in the tutorials and the report, and fixed: none may come back.

  retired_facts.py REPOSITORY

Each row is a page, a pattern that said the wrong thing, and what is true instead. A row's pattern
must not match its page (case-insensitive). Found against the article, the GL specs and the bench
JSON (issue "Tutorials true, round 3")."""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

root = os.path.abspath(sys.argv[1])
RETIRED = [
    ("REPORT.md", r"\(goal 4\.0\)|\(goal 1\.3\)|1\.3x goal", "goals retired by an earlier round"),
    ("05_bumpmap/README.md", r"article's second diagram",
     "the tangent diagram is the article's first bump diagram; the second is the computation chart"),
    ("05_bumpmap/README.md", r"the same <!--fig 05_bumpmap emboss fragments:lz-->",
     "the first pass draws more fragments than the later ones"),
    ("05_bumpmap/README.md", r"glBlendEquationEXT\(GL_FUNC_REVERSE_SUBTRACT_EXT\)\` of `EXT_blend_subtract",
     "EXT_blend_subtract adds tokens only; glBlendEquationEXT is EXT_blend_minmax's"),
    ("05_bumpmap/README.md", r"Jens Schneider's emboss", "the lesson credits the offset idea to Diego Tártara"),
    ("05_bumpmap/README.md", r"four times as long", "a typed measurement"),
    ("03_lightmap/README.md", r"half as long\s+again", "a typed measurement"),
    ("03_lightmap/README.md", r"Fixed-function hardware had one texture per pass",
     "the article says \"most implementations\""),
    ("03_lightmap/README.md", r"one big\s+polygon per wall", "the article does not say so"),
    ("04_lightmap_add/README.md", r"The article's fade works through", "a reading, not the article's words"),
    ("04_lightmap_add/README.md", r"8-bit like the original's", "the article gives no depth"),
    ("04_lightmap_add/README.md", r"under 1/255", "it measures exactly 1/255"),
    ("07_dvr/README.md", r"the goal was 0\.4", "a typed ideal, never explained: now the model's figure"),
    ("07_dvr/README.md", r"fall only to about\s+half", "the scene pass falls to about half, the reflection keeps more"),
    ("02_fresnel_water/README.md", r"0\.0204 of it", "a typed test output"),
    ("03_lightmap/README.md", r"off by up to 195/255", "a typed test output"),
]
for page, pattern, why in RETIRED:
    path = os.path.join(root, page)
    text = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
    found = re.search(pattern, text, re.I)
    report(bool(text) and not found, f"{page}: no {pattern!r} ({why})" + (f": found {found.group(0)!r}" if found else ""))
finish()
