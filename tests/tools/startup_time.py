#!/usr/bin/env python3
"""Process start to the first frame written headless at 320x240: best of five under the limit."""
import os
import subprocess
import sys
import tempfile
import time

exe, limit = sys.argv[1], float(sys.argv[2])
out = os.path.join(tempfile.mkdtemp(prefix="bl-start-"), "first.png")
best = float("inf")
for _ in range(5):
    t0 = time.perf_counter()
    subprocess.run([exe, "--headless", "--size", "320x240", "--out", out], check=True, capture_output=True)
    best = min(best, time.perf_counter() - t0)
    os.remove(out)
print(f"start to first frame written: best {best * 1000:.0f} ms (limit {limit * 1000:.0f} ms)")
sys.exit(0 if best < limit else 1)
