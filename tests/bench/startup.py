#!/usr/bin/env python3
"""A bench, outside the test run (it times): process start to the first 320x240 headless frame
written, for every sample, best of five runs, against the 0.5 s goal. scripts/report.sh runs it.

  tests/bench/startup.py BIN_DIR"""
import os
import subprocess
import sys
import tempfile
import time

SAMPLES = ["01_reflection", "02_fresnel_water", "03_lightmap", "04_lightmap_add", "05_bumpmap", "06_texture3d",
           "07_dvr", "08_flybox", "99_full_scene"]
bin_dir = sys.argv[1]
out = os.path.join(tempfile.mkdtemp(prefix="bl-start-"), "first.png")
print("| sample | start to first frame, ms (best of 5) | goal 500 ms |")
print("|---|---|---|")
for sample in SAMPLES:
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        subprocess.run([os.path.join(bin_dir, sample), "--headless", "--size", "320x240", "--out", out], check=True,
                       capture_output=True)
        best = min(best, time.perf_counter() - t0)
        os.remove(out)
    print(f"| {sample} | {best * 1000:.0f} | {'met' if best < 0.5 else 'not met'} |")
