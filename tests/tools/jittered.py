#!/usr/bin/env python3
"""Every vertex shader writes its position as gl_Position = BL_JITTERED(...) (common/kit/shader.c):
the jitter a supersampled frame's samples move by is written where it applies, in the shader the
learner reads, and no loader renames a shader's main to add it.

  jittered.py REPOSITORY"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

root = os.path.abspath(sys.argv[1])
found = 0
for folder, dirs, files in os.walk(root):
    dirs[:] = [d for d in dirs if not d.startswith((".", "build"))]
    for name in files:
        if not name.endswith(".glsl"):
            continue
        path = os.path.join(folder, name)
        text = open(path, encoding="utf-8").read()
        writes = re.findall(r"gl_Position\s*=\s*([^;]*);", text)
        for w in writes:
            found += 1
            report(w.startswith("BL_JITTERED("), f"{os.path.relpath(path, root)}: gl_Position = {w}")
shader_c = open(os.path.join(root, "common", "kit", "shader.c"), encoding="utf-8").read()
report("#define main" not in shader_c and "bl_sample_main" not in shader_c,
       "common/kit/shader.c renames no shader's main")
report(found >= 10, f"{found} vertex shaders write their position (at least the suite's 10)")
finish()
