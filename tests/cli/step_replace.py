#!/usr/bin/env python3
"""Nothing lost: a step directory is replaced whole or not at all, and a failed run keeps every old
output (issue 31, items 1 to 4).

  step_replace.py BIN_DIR

- a run that fails at its very end (standard output full) leaves the previous --step directory and
  --out file byte for byte, and no staging directory behind;
- so do SIGINT and SIGKILL in the middle of writing a step directory (a kill leaves its staging
  directory, .bl-step-*, beside it: never a mixed or missing target);
- a reused directory then holds only the new run's files; one holding a file no step run writes is
  refused (exit 2, one line) and kept;
- --out inside the step directory is refused in one line, however the path is spelt;
- four runs at once into one directory: all succeed, and the directory is exactly one run's."""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, our_lines, report  # noqa: E402

bin_dir = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="bl-step-replace-")


def exe(sample):
    return os.path.join(bin_dir, sample)


def run(sample, *args, stdout=subprocess.DEVNULL):
    return subprocess.run([exe(sample), "--headless", *args], stdout=stdout, stderr=subprocess.PIPE, text=True,
                          timeout=120)


def snapshot(d):
    """{name: bytes} of a directory, None if it is missing."""
    if not os.path.isdir(d):
        return None
    return {f: open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d))}


def leftovers():
    return glob.glob(os.path.join(tmp, ".bl-*"))


keep = os.path.join(tmp, "keep")
r = run("01_reflection", "--size", "64x36", "--step", keep)
before = snapshot(keep)


def named_files(d):
    """The files steps.json names, with itself and contact.png: all a step run writes."""
    with open(os.path.join(d, "steps.json")) as f:
        steps = json.load(f)
    names = {"steps.json", "contact.png"}
    for p in steps["passes"]:
        names |= {p[k] for k in ("term", "total", "mask", "samples_agree") if k in p}
        if p.get("fragments"):
            names |= {p["fragments"]["counts"], *p["fragments"]["first"]}
    return names


named = named_files(keep) if r.returncode == 0 else set()
report(r.returncode == 0 and before and set(before) == named and len(named) >= 14,
       f"a first step run: {len(before or {})} files, those steps.json names ({len(named)})")

# A run that fails at its end: standard output full.
oldout = os.path.join(tmp, "oldout.png")
run("01_reflection", "--size", "64x36", "--out", oldout)
old_frame = open(oldout, "rb").read()
with open("/dev/full", "w") as full:
    r = run("01_reflection", "--size", "64x36", "--time", "3", "--step", keep, "--out", oldout, stdout=full)
report(r.returncode == 1 and snapshot(keep) == before and open(oldout, "rb").read() == old_frame and not leftovers(),
       f"stdout full: exit {r.returncode}, the step directory and --out as they were, nothing left: "
       f"{our_lines(r.stderr)[:1]}")

# A signal in the middle of writing the step directory (a large frame: its files take a while).
big = os.path.join(tmp, "keepS")
run("99_full_scene", "--size", "256x144", "--step", big)
big_before = snapshot(big)
for sig in (signal.SIGINT, signal.SIGKILL):
    p = subprocess.Popen([exe("99_full_scene"), "--headless", "--size", "1536x864", "--time", "2", "--step", big],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline, seen = time.time() + 100, 0
    while time.time() < deadline and p.poll() is None:
        staged = [f for d in leftovers() for f in os.listdir(d)] if leftovers() else []
        seen = len(staged)
        if seen >= 3:
            break
        time.sleep(0.02)
    p.send_signal(sig)
    p.wait(timeout=60)
    kept = snapshot(big) == big_before
    left = leftovers()
    if sig == signal.SIGINT:
        report(kept and not left and p.returncode == -sig,
               f"SIGINT after {seen} staged files: exit {p.returncode}, the old directory kept: {kept}, left {left}")
    else:
        report(kept and p.returncode == -sig and all(os.path.basename(x).startswith(".bl-step-") for x in left),
               f"SIGKILL after {seen} staged files: the old directory byte for byte: {kept} (its staging left: {len(left)})")
        for d in left:
            shutil.rmtree(d)

# The reused directory holds only the new run's files.
stale = os.path.join(tmp, "stale")
run("05_bumpmap", "--size", "64x36", "--method", "emboss", "--pixel", "1,1", "--step", stale)
n_emboss = len(snapshot(stale) or {})
run("05_bumpmap", "--size", "64x36", "--method", "normalmap", "--step", stale)
fresh = os.path.join(tmp, "fresh")
run("05_bumpmap", "--size", "64x36", "--method", "normalmap", "--step", fresh)
report(snapshot(stale) == snapshot(fresh) and n_emboss > len(snapshot(fresh)),
       f"emboss with --pixel ({n_emboss} files), then normalmap: only normalmap's {len(snapshot(fresh))} files")

# A directory with a file of someone else's is refused, and kept.
with open(os.path.join(stale, "notes.txt"), "w") as f:
    f.write("mine")
held = snapshot(stale)
r = run("05_bumpmap", "--size", "64x36", "--step", stale)
lines = our_lines(r.stderr)
report(r.returncode == 2 and len(lines) == 1 and "notes.txt" in lines[0] and snapshot(stale) == held,
       f"a foreign file in the step directory: exit {r.returncode}, {lines[:1]}")

# --out inside the step directory, however spelt.
dd = os.path.join(tmp, "dd6")
run("05_bumpmap", "--size", "64x36", "--step", dd)
dd_before = snapshot(dd)
for out in [os.path.join(dd, "02_bump_total.png"), os.path.join(tmp, ".", "dd6", "..", "dd6", "contact.png")]:
    r = run("05_bumpmap", "--size", "64x36", "--step", dd, "--out", out)
    lines = our_lines(r.stderr)
    report(r.returncode == 2 and len(lines) == 1 and "inside --step" in lines[0] and snapshot(dd) == dd_before,
           f"--out {os.path.relpath(out, tmp)} inside --step: exit {r.returncode}, {lines[:1]}")

# Four runs at once, each at its own time (so their files differ): the directory is one of them whole.
par = os.path.join(tmp, "pardir")
times = ["0.5", "1.5", "2.5", "3.5"]
refs = {}
for t in times:
    d = os.path.join(tmp, f"ref-{t}")
    run("05_bumpmap", "--size", "64x36", "--time", t, "--step", d)
    refs[t] = snapshot(d)
procs = [subprocess.Popen([exe("05_bumpmap"), "--headless", "--size", "64x36", "--time", t, "--step", par],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True) for t in times]
codes = [p.wait(timeout=120) for p in procs]
got = snapshot(par)
which = [t for t in times if refs[t] == got]
report(codes == [0] * 4 and len(which) == 1 and not leftovers(),
       f"four runs at once: exits {codes}, the directory is the run at t={which[0] if which else '(none: mixed)'}")

shutil.rmtree(tmp)
finish()
