#!/usr/bin/env python3
"""A redirected bench says how far it has come: off a terminal, a line of its own at most every 5 s
("05_bumpmap: the bench's rows: 3 of 10, 6.1 s so far, about 14 s left"), no carriage return.

  bench_progress.py BIN_DIR"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, report  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
with tempfile.TemporaryDirectory() as tmp:
    r = subprocess.run([os.path.join(bin_dir, "05_bumpmap"), "--headless", "--size", "160x90", "--bench", "--method",
                        "all", "--bench-seconds", "0.6", "--bench-warmup", "0.2"], capture_output=True, text=True,
                       timeout=300, cwd=tmp)
lines = [line for line in r.stderr.splitlines() if line.strip()]
rows = [line for line in lines if re.match(r"05_bumpmap: the bench's rows: \d+ of \d+, [\d.]+ s so far", line)]
report(r.returncode == 0 and len(rows) >= 1 and "\r" not in r.stderr,
       f"a redirected bench of some seconds: {len(rows)} progress lines, e.g. {rows[:1]}")
report(all(line in rows or "truth" in line for line in lines), f"and nothing else on stderr: {lines[:3]}")
finish()
