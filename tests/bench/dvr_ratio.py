#!/usr/bin/env python3
"""07_dvr's speed claim, outside the default test run (it times, so run it on an idle machine):
at 1280x720 with --load 4 (fill-bound), the frame at F = 0.5 takes no more than 0.4 of the frame
at F = 1. Prints the bench's own table of measured and ideal ratios.

  tests/bench/dvr_ratio.py build/bin/07_dvr"""
import json
import subprocess
import sys
import tempfile

exe = sys.argv[1]
out = tempfile.mktemp(suffix=".json")
r = subprocess.run([exe, "--headless", "--size", "1280x720", "--load", "4", "--bench", "--method", "all",
                    "--bench-warmup", "0.5", "--bench-seconds", "1.5", "--bench-json", out],
                   capture_output=True, text=True, check=True)
print(r.stdout[r.stdout.index("DVR:"):])
rows = {m["sweep"]["label"]: m["frame_ms"]["median"] for m in json.load(open(out))["methods"] if "sweep" in m}
ratio = rows["0.5 bilinear"] / rows["1 bilinear"]
print(f"F = 0.5 against F = 1 (bilinear): {ratio:.3f} (limit 0.4)")
sys.exit(0 if ratio <= 0.4 else 1)
