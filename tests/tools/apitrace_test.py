#!/usr/bin/env python3
"""A frame as apitrace records it (docs/usage.md, "Inspect a frame"): one frame of 05 and of 99
traced headless through EGL (`apitrace trace --api egl`), then `apitrace dump`: every pass of the
method is a debug group named as the pass, in the order --list-passes gives, and the programs and
targets carry their names (glObjectLabel). Skipped (77) without apitrace, without an EGL display,
or where apitrace itself cannot trace this GL (the run without it works).

  apitrace_test.py BIN_DIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
if not shutil.which("apitrace"):
    print("skipped: no apitrace (the Debian package apitrace)")
    sys.exit(77)
tmp = tempfile.mkdtemp(prefix="bl-apitrace-")
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
for sample, method in (("05_bumpmap", "emboss"), ("99_full_scene", "full")):
    exe = os.path.join(bin_dir, sample)
    listed = subprocess.run([exe, "--method", method, "--list-passes"], capture_output=True, text=True).stdout
    passes = [line.split()[1] for line in listed.splitlines() if line.split() and line.split()[0].isdigit()]
    trace = os.path.join(tmp, sample + ".trace")
    r = subprocess.run(["apitrace", "trace", "--api", "egl", "-o", trace, exe, "--headless", "--backend", "egl",
                        "--size", "64x36", "--method", method, "--out", os.path.join(tmp, sample + ".png")],
                       capture_output=True, text=True, env=env, timeout=300)
    if r.returncode != 0 or not os.path.exists(trace):
        # The same run without apitrace: if it works, what failed is apitrace on this GL (a Mesa it
        # cannot trace), no fault of the samples'; if it fails too, that is a failure of ours.
        plain = subprocess.run([exe, "--headless", "--backend", "egl", "--size", "64x36", "--method", method, "--out",
                                os.path.join(tmp, sample + "-plain.png")], capture_output=True, text=True, env=env,
                               timeout=300)
        if plain.returncode == 0 or "EGL" in plain.stderr:
            print(f"skipped: apitrace cannot trace this GL here: {r.stderr.strip()[-300:]}")
            sys.exit(77)
    dump = subprocess.run(["apitrace", "dump", trace], capture_output=True, text=True, timeout=300).stdout
    groups = re.findall(r'glPushDebugGroup\(.*message = "([^"]*)"\)', dump)
    report(r.returncode == 0 and groups == passes,
           f"{sample} {method}: a debug group a pass, in order: {groups} (--list-passes: {passes})")
    labels = re.findall(r'glObjectLabel\(identifier = (GL_\w+), .*label = "([^"]*)"\)', dump)
    kinds = {k for k, _ in labels}
    named = [l for k, l in labels if k == "GL_PROGRAM" and ".glsl" in l]
    report({"GL_PROGRAM", "GL_TEXTURE", "GL_FRAMEBUFFER"} <= kinds and named,
           f"{sample}: its programs, textures and targets labelled: {sorted(kinds)}, e.g. {named[:2]}")
shutil.rmtree(tmp, ignore_errors=True)
finish()
