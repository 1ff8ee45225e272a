#!/usr/bin/env python3
"""The truth is the scene's box-filtered image, the same at any size (docs/DESIGN.md, section 6).

  truth.py BIN_DIR SAMPLE WxH

At the tests' size, for SAMPLE's reference:
- its convergence, N x N against 2N x 2N samples a pixel (the bench's "truth.convergence"), is at
  least 45 dB;
- its scale, the truth at WxH against the truth at 2Wx2H reduced 2x2 by a box (the bench's
  "truth.scale"), is at least 50 dB;
- an image made another way, the reference rendered once at 8W x 8H (64 samples a pixel on a
  regular grid, each texture read at that size's own level of detail) and reduced 8x8 by a box,
  is at least 45 dB from the truth (--supersample N): an independent check of the bench's own;
- and the truth is no one-sample frame: the reference at one sample a pixel is further from that
  image than the truth is, by at least 3 dB.
07's cursor is drawn in output pixels by design; the independent check moves it out of the frame."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, our_lines, report  # noqa: E402

bin_dir, sample, size = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
width, height = (int(v) for v in size.split("x"))
tmp = tempfile.mkdtemp(prefix="bl-truth-")
K = 8  # the independent image: K x K regular samples a pixel
extra = ["--cursor", "100000,100000"] if sample == "07_dvr" else []


def run(*args, size=size):
    r = subprocess.run([os.path.join(bin_dir, sample), "--headless", "--size", size, *extra, *args],
                       capture_output=True, text=True, timeout=600)
    if r.returncode:
        print(f"{sample} {' '.join(args)}: exit {r.returncode}: {our_lines(r.stderr)}")
    return r


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64) / 255


def psnr(a, b):
    rmse = float(np.sqrt(np.mean((a - b) ** 2)))
    return 20 * np.log10(1 / rmse) if rmse > 0 else float("inf")


methods = run("--list-methods").stdout.splitlines()
reference = next(line.split()[0] for line in methods if line.endswith("[reference]"))
bench = os.path.join(tmp, "bench.json")
r = run("--bench", "--method", reference, "--bench-warmup", "0", "--bench-frames", "1", "--bench-json", bench)
truth = json.load(open(bench)).get("truth", {}) if r.returncode == 0 else {}
grid = truth.get("grid")
convergence = truth.get("convergence", {}).get("psnr")
scale = truth.get("scale", {}).get("psnr")
report(convergence is not None and convergence >= 45,
       f"{sample} at {size}: the truth at {grid}x{grid} samples a pixel is {convergence} dB from {2 * (grid or 0)}x"
       f"{2 * (grid or 0)} (at least 45)")
report(scale is not None and scale >= 50 and truth["scale"].get("size") == [2 * width, 2 * height],
       f"{sample} at {size}: the truth is {scale} dB from itself at {truth.get('scale', {}).get('size')} reduced 2x2 "
       "(at least 50)")

paths = {k: os.path.join(tmp, k + ".png") for k in ("truth", "one", "large")}
run("--method", reference, "--supersample", str(grid or 4), "--out", paths["truth"])
run("--method", reference, "--out", paths["one"])
run("--method", reference, "--out", paths["large"], size=f"{K * width}x{K * height}")
if all(os.path.exists(p) for p in paths.values()):
    box = rgb(paths["large"]).reshape(height, K, width, K, 3).mean(axis=(1, 3))
    t, one = psnr(rgb(paths["truth"]), box), psnr(rgb(paths["one"]), box)
    report(t >= 45, f"{sample} at {size}: the truth is {t:.1f} dB from the reference at {K}x the size reduced "
           f"{K}x{K} (at least 45)")
    report(t >= one + 3, f"{sample} at {size}: one sample a pixel is {one:.1f} dB from that image, the truth {t:.1f}")
else:
    report(False, f"{sample}: the images were not all written")
finish()
