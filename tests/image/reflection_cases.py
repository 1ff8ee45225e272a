#!/usr/bin/env python3
"""01_reflection's hard cases, asserted with the sample's own --compare against the reference:
- enclosed mirrors (the default room): depth masking equals the exact reference;
- "open" (no wall around the wall mirror): depth masking leaks, the stencil does not;
- "crossing" (the logo dips through the floor): both depth and stencil show the part that pokes
  through, which only the reference's clip plane removes."""
import os
import re
import subprocess
import sys
import tempfile

exe = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="bl-cases-")
SIZE = ["--size", "256x144", "--headless"]


def pct_off(case, method):
    ref = os.path.join(tmp, f"ref-{case}.png")
    if not os.path.exists(ref):
        subprocess.run([exe, *SIZE, "--hard-case", case, "--method", "reference", "--out", ref],
                       check=True, capture_output=True)
    r = subprocess.run([exe, *SIZE, "--hard-case", case, "--method", method, "--compare", ref],
                       check=True, capture_output=True, text=True)
    m = re.search(r"pct_over_1lsb=([0-9.]+)", r.stdout)
    return float(m.group(1))


checks = [
    ("none", "depth", "<", 0.05),
    ("none", "premirrored", "<", 0.05),
    ("none", "stencil", "<", 0.05),
    ("open", "depth", ">", 5.0),
    ("open", "stencil", "<", 0.05),
    ("crossing", "depth", ">", 0.15),
    ("crossing", "stencil", ">", 0.15),
]
failed = 0
for case, method, op, limit in checks:
    pct = pct_off(case, method)
    ok = pct < limit if op == "<" else pct > limit
    failed += not ok
    print(f"{'ok' if ok else 'FAIL'}: --hard-case {case} --method {method}: {pct:.3f}% of pixels off "
          f"by more than 1/255 against reference (expected {op} {limit}%)")
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
