#!/usr/bin/env python3
"""07_dvr's speed claim, outside the default test run (it times, so run it on an idle machine):
at 1280x720 with --load 4 (fill-bound), the frame at F = 0.5 takes no more than 0.4 of the frame
at F = 1. Prints the measured ratio to F = 1 beside the ideal one, from the bench JSON's pass
times (scripts/plot.py's dvr_ideal: the resized passes' time at F = 1 times F^2, plus the passes
drawn at the output's size).

  tests/bench/dvr_ratio.py build/bin/07_dvr"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot import dvr_ideal  # noqa: E402

exe = sys.argv[1]
out = tempfile.mktemp(suffix=".json")
r = subprocess.run([exe, "--headless", "--size", "1280x720", "--load", "4", "--bench", "--method", "all",
                    "--bench-warmup", "0.5", "--bench-seconds", "1.5", "--bench-json", out],
                   capture_output=True, text=True, check=True)
runs = [m for m in json.load(open(out))["methods"] if "sweep" in m]
rows = {m["sweep"]["label"]: m["frame_ms"]["median"] for m in runs}
print("DVR: frame time against F = 1 (same filter), measured and ideal")
print(f"{'F':<6} {'filter':<9} {'frame ms':>10} {'measured':>9} {'ideal':>9}")
for filt in ("bilinear", "bicubic"):
    by_factor = {float(m["sweep"]["label"].split()[0]): m for m in runs if m["sweep"]["label"].endswith(filt)}
    for f, (measured, ideal) in sorted(dvr_ideal(by_factor).items(), reverse=True):
        print(f"{f:<6.3f} {filt:<9} {by_factor[f]['frame_ms']['median']:>10.3f} {measured:>9.3f} {ideal:>9.3f}")
ratio = rows["0.5 bilinear"] / rows["1 bilinear"]
print(f"F = 0.5 against F = 1 (bilinear): {ratio:.3f} (limit 0.4)")
sys.exit(0 if ratio <= 0.4 else 1)
