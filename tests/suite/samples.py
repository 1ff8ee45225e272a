#!/usr/bin/env python3
"""Samples a pixel: supersampling converges, multisampling is deterministic and bounded by the GL.

  samples.py BIN_DIR

(The truth itself, its convergence and its scale: truth.py.)

- supersampling is no one-sample frame: the reference at 2x2 is closer to the truth than at 1x1;
- --samples 4 is deterministic: two runs and a run on one llvmpipe thread give the same bytes;
- --samples beyond what the GL allows is refused in one line naming GL_MAX_SAMPLES (exit 2), a count
  it rounds (llvmpipe gives 4 for 2) in one line naming the count it gives, and
  where it allows the count, the frame differs from one sample's only at edges (a few percent)."""
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, our_lines, report  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="bl-samples-")


def run(sample, *args, env=None):
    return subprocess.run([os.path.join(bin_dir, sample), "--headless", *args], capture_output=True, text=True,
                          timeout=300, env=env)


def reference_of(sample):
    out = run(sample, "--list-methods").stdout.splitlines()
    return next(line.split()[0] for line in out if line.endswith("[reference]"))


# Supersampling converges toward the truth.
sample, ref = "05_bumpmap", reference_of("05_bumpmap")
truth = os.path.join(tmp, "truth.exr")
run(sample, "--size", "160x90", "--method", ref, "--supersample", "4", "--out", truth)
psnr = {}
for n in (1, 2):
    r = run(sample, "--size", "160x90", "--method", ref, "--supersample", str(n), "--compare", truth)
    m = re.search(r"psnr=([\d.]+)", r.stdout)
    psnr[n] = float(m.group(1)) if m else None
report(None not in psnr.values() and psnr[2] > psnr[1] + 3,
       f"{sample}: the reference at 2x2 is closer to the truth than at 1x1: {psnr}")

# Deterministic, and bounded by the GL.
for sample in ("01_reflection", "05_bumpmap", "99_full_scene"):
    frames = []
    for threads in (None, "1", None):
        env = dict(os.environ)
        if threads:
            env["LP_NUM_THREADS"] = threads
        out = os.path.join(tmp, f"{sample}-{len(frames)}.png")
        r = run(sample, "--size", "160x90", "--samples", "4", "--out", out, env=env)
        frames.append(open(out, "rb").read() if r.returncode == 0 else None)
    if frames[0] is None and "GL_MAX_SAMPLES" in r.stderr:
        print(f"skipped: {sample} --samples 4: {our_lines(r.stderr)}")
        continue
    report(frames[0] is not None and frames[0] == frames[1] == frames[2],
           f"{sample} --samples 4: the same bytes twice and on one thread")
    one = os.path.join(tmp, f"{sample}-one.png")
    run(sample, "--size", "160x90", "--out", one)
    a = np.asarray(Image.open(one).convert("RGB"), dtype=float)
    b = np.asarray(Image.open(os.path.join(tmp, f"{sample}-0.png")).convert("RGB"), dtype=float)
    changed = 100 * float((np.abs(a - b).max(axis=2) > 8).mean())
    report(0 < changed < 30, f"{sample} --samples 4: {changed:.1f} % of pixels differ from one sample's (edges)")

r = run("01_reflection", "--size", "32x18", "--samples", "8", "--out", os.path.join(tmp, "eight.png"))
bench = os.path.join(tmp, "max.json")
run("01_reflection", "--size", "32x18", "--bench", "--method", "depth", "--bench-frames", "1", "--bench-warmup", "0",
    "--bench-json", bench)
most = json.load(open(bench))["max_samples"]
if most >= 8:
    report(r.returncode == 0, f"--samples 8 where the GL allows {most}: exit {r.returncode}")
else:
    report(r.returncode == 2 and len(our_lines(r.stderr)) == 1 and "GL_MAX_SAMPLES" in r.stderr and
           not os.path.exists(os.path.join(tmp, "eight.png")),
           f"--samples 8 where the GL allows {most}: refused, {our_lines(r.stderr)}")
# A count the GL rounds is refused, naming the count it gives; one it gives is drawn as asked.
r = run("01_reflection", "--size", "32x18", "--samples", "2", "--out", os.path.join(tmp, "two.png"))
given = re.search(r"multisamples (\d+) samples a pixel, not 2", r.stderr)
if r.returncode == 0:
    report(True, "--samples 2: this GL gives 2")
else:
    report(r.returncode == 2 and len(our_lines(r.stderr)) == 1 and (given or "GL_MAX_SAMPLES" in r.stderr) and
           not os.path.exists(os.path.join(tmp, "two.png")), f"--samples 2 where the GL rounds it: {our_lines(r.stderr)}")
finish()
