#!/usr/bin/env python3
"""Every shader the samples build, through Khronos' reference compiler: each sample run headless
with BL_SHADER_DUMP (common/kit/shader.c writes every shader it compiles as the loader assembles
it, in GLSL 3.30 and in GLSL ES 3.00, WebGL 2's), and each file given to glslangValidator
(Debian's glslang-tools): no error, no warning. The runs take every method, and with the default one
a step-through with a pixel, multisampling and supersampling: the harness's own programs too. Skipped (77)
without glslangValidator.

  glslang_test.py BIN_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
validator = shutil.which("glslangValidator")
if not validator:
    print("skipped: no glslangValidator (the Debian package glslang-tools)")
    sys.exit(77)
tmp = tempfile.mkdtemp(prefix="bl-glslang-")
dump = os.path.join(tmp, "shaders")
os.mkdir(dump)
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
env["BL_SHADER_DUMP"] = dump
samples = ["01_reflection", "02_fresnel_water", "03_lightmap", "04_lightmap_add", "05_bumpmap", "06_texture3d",
           "07_dvr", "08_flybox", "99_full_scene"]
seen = {}
for sample in samples:
    exe = os.path.join(bin_dir, sample)
    methods = subprocess.run([exe, "--list-methods"], capture_output=True, text=True).stdout.split("\n")
    for k, method in enumerate([m.split()[0] for m in methods if m.strip()]):
        extras = [[]] if k else [[], ["--samples", "4", "--step", os.path.join(tmp, "step"), "--pixel", "8,8"],
                                 ["--supersample", "2"]]
        for extra in extras:
            shutil.rmtree(os.path.join(tmp, "step"), ignore_errors=True)
            before = set(os.listdir(dump))
            r = subprocess.run([exe, "--headless", "--size", "32x18", "--method", method, *extra, "--out",
                                os.path.join(tmp, "frame.png")], capture_output=True, text=True, env=env, timeout=300)
            if r.returncode != 0:
                report(False, f"{sample} {method} {' '.join(extra)}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
            for name in sorted(set(os.listdir(dump)) - before):
                text = open(os.path.join(dump, name)).read()
                stage = name.rsplit(".", 1)[1]
                seen.setdefault((stage, name.endswith((".es.vert", ".es.frag")), text), name)
# Built by the native program alone, and why the page never builds it.
NATIVE_ONLY = {"common_harness_shaders_samples_differ_glsl":
               "a multisampled texture (sampler2DMS), which WebGL 2 has not: a page's samples are told apart "
               "by coverage alone (step.c)"}
dialects = {False: 0, True: 0}
for (stage, es, text), name in sorted(seen.items(), key=lambda kv: kv[1]):
    if es and any(n in name for n in NATIVE_ONLY):
        continue
    path = os.path.join(tmp, "unique." + ("es." if es else "") + stage)
    with open(path, "w") as f:
        f.write(text)
    r = subprocess.run([validator, path], capture_output=True, text=True)
    said = (r.stdout + r.stderr).strip()
    ok = r.returncode == 0 and "WARNING" not in said.upper()
    dialects[es] += 1
    if not ok:
        report(False, f"{name}: glslangValidator says: {said[:600]}")
report(dialects[False] >= 20 and dialects[True] >= dialects[False] - 2 * len(NATIVE_ONLY),
       f"{dialects[False]} distinct GLSL 3.30 and {dialects[True]} GLSL ES 3.00 shaders checked")
shutil.rmtree(tmp, ignore_errors=True)
finish()
