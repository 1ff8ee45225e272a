#!/usr/bin/env python3
"""One image test: render a frame headless and compare it with its golden image using
OpenImageIO's idiff, with the thresholds the test chose (written beside the golden).

  image_test.py EXE GOLDEN OUT --fail F --failpercent P --hardfail H -- sample arguments...

Goldens are regenerated only on purpose: with BL_UPDATE_GOLDENS=1 the comparison is printed,
then the new frame replaces the golden."""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("golden")
    ap.add_argument("out")
    ap.add_argument("--fail", required=True)
    ap.add_argument("--failpercent", required=True)
    ap.add_argument("--hardfail", required=True)
    argv = sys.argv[1:]
    cut = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:cut])
    args = argv[cut + 1:]
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    if os.path.exists(a.out):
        os.remove(a.out)
    run = subprocess.run([a.exe, "--headless", *args, "--out", a.out], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: {a.exe} exited {run.returncode}: {run.stderr.strip()}")
        return 1
    update = os.environ.get("BL_UPDATE_GOLDENS") == "1"
    if not os.path.exists(a.golden):
        if update:
            shutil.copyfile(a.out, a.golden)
            print(f"new golden {a.golden}")
            return 0
        print(f"FAIL: no golden {a.golden} (regenerate on purpose with BL_UPDATE_GOLDENS=1)")
        return 1
    if not update and open(a.out, "rb").read() == open(a.golden, "rb").read():
        print(f"{a.out}: the same bytes as {a.golden}")  # the same pixels: no need for idiff's 0.4 s
        return 0
    cmd = ["idiff", "-fail", a.fail, "-failpercent", a.failpercent, "-hardfail", a.hardfail,
           "-abs", a.golden, a.out]
    diff = subprocess.run(cmd, capture_output=True, text=True)
    print(" ".join(cmd))
    print(diff.stdout.strip())
    if update:
        shutil.copyfile(a.out, a.golden)
        print(f"updated golden {a.golden}")
        return 0
    # idiff: 0 identical or within the warn threshold, 1 warning, 2 and above failure or error.
    if diff.returncode >= 2:
        print(f"FAIL: {a.out} differs from {a.golden} beyond the thresholds")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
