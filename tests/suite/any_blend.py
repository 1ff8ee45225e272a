#!/usr/bin/env python3
"""The step-through's arithmetic holds under any blend a pass can be given (docs/DESIGN.md section 4).

  any_blend.py BIN_DIR

For every sample's default method, and 01's stencil method (whose passes test the stencil
themselves), every pass is given an additive blend (add:one:one), and then a subtracting one
(reverse_subtract:one:one): there the scene's overlapping triangles each blend, so a pixel can
take several fragments from one pass. stepcheck.py must pass on every pixel, and somewhere a pass
must have drawn several fragments (else the case tests nothing). And the issue's own pixel:
01_reflection's pixel 16,5 at 32x18, with the scene added, shows each fragment's blend in order,
and its pixel.json's computed total is the total after the pass. Every method's history keeps
within 100 columns."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tools"))
from caselib import finish  # noqa: E402
from caselib import report as said  # noqa: E402


def report(text, ok, detail=""):
    said(ok, text if ok or not detail else f"{text}\n{detail}")


bin_dir = os.path.abspath(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="bl-any-blend-")
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
CASES = [("01_reflection", "depth"), ("01_reflection", "stencil"), ("02_fresnel_water", None),
         ("03_lightmap", None), ("04_lightmap_add", None), ("05_bumpmap", None), ("06_texture3d", None),
         ("07_dvr", None), ("99_full_scene", None)]


def sample_run(sample, *args):
    return subprocess.run([os.path.join(bin_dir, sample), "--headless", *args], capture_output=True, text=True,
                          env=env)


def passes(sample, method):
    listed = sample_run(sample, *(["--method", method] if method else []), "--list-passes").stdout
    return [line.split()[1] for line in listed.splitlines() if line.split() and line.split()[0].isdigit()]


for sample, method in CASES:
    chosen = ["--method", method] if method else []
    names = passes(sample, method)
    for blend in ("add:one:one", "reverse_subtract:one:one"):
        label = f"{sample} {method or 'default'} every pass {blend}"
        out = os.path.join(tmp, f"{sample}-{method}-{blend.replace(':', '_')}")
        given = ",".join(f"{n}={blend}" for n in names)
        run = sample_run(sample, "--size", "48x27", *chosen, "--blend", given, "--step", out)
        if run.returncode != 0:
            report(label, False, f"exit {run.returncode}: {run.stderr.strip()}")
            continue
        check = subprocess.run([sys.executable, os.path.join(here, "..", "tools", "stepcheck.py"), out],
                               capture_output=True, text=True)
        several = "with several fragments" in check.stdout
        if sample == "01_reflection":  # the scene's triangles overlap: the case has several fragments
            report(label + ": some pixel took several fragments", several, check.stdout.strip()[-300:])
        report(label + ": stepcheck passes on every pixel", check.returncode == 0,
               "\n".join(line for line in check.stdout.splitlines() if "FAIL" in line)[:600])

out = os.path.join(tmp, "pixel")
run = sample_run("01_reflection", "--size", "32x18", "--blend", "scene=add:one:one", "--pixel", "16,5",
                 "--step", out)
text = run.stdout
report("01's pixel 16,5 with the scene added: each fragment's blend in order",
       run.returncode == 0 and "fragment 1 of the 2 that drew here" in text and "fragment 2 of the 2" in text, text)
if run.returncode == 0:
    with open(os.path.join(out, "pixel.json")) as f:
        scene = [p for p in json.load(f)["passes"] if p["name"] == "scene"][0]
    worst = max(abs(min(1, max(0, c)) - a) for c, a in zip(scene["computed"], scene["after"]))
    report("pixel.json: the fragments counted, each one's term, the chain's total is the total",
           scene.get("fragments") == 2 and len(scene.get("fragment_terms", [])) == 2 and worst <= 2 / 255,
           json.dumps(scene))
# Every history's lines within 100 columns, for every method of every sample.
for sample, _ in CASES:
    methods = sample_run(sample, "--list-methods").stdout.split("\n")
    for method in [m.split()[0] for m in methods if m.strip()]:
        text = sample_run(sample, "--size", "48x27", "--method", method, "--pixel", "20,12").stdout
        wide = [line for line in text.splitlines() if len(line) > 100]
        report(f"{sample} {method}: --pixel's lines within 100 columns", not wide, "\n".join(wide[:2]))
shutil.rmtree(tmp, ignore_errors=True)
finish()
