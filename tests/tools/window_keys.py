#!/usr/bin/env python3
"""The window's keys, typed into a real window under Xvfb (BL_KEYS="N:KEYS" presses KEYS before
frame N; Space first pauses time at --time, so the window's last frame can be compared with a
headless one): each must give the frame the equivalent command line gives, within the backends'
1/255.
- ] steps from "all" to pass 1, 2, ...: three presses stop where --pass 3 stops; [ from all goes
  to the last pass;
- O picks the sample's first option that keys can step, + steps it (and the sample is made again
  with it): 05's --bump-scale 0.4 becomes 0.42 (a round step, bl_option_step_size), as
  --bump-scale 0.42 renders it;
- M goes to the next method;
- Ctrl+click prints the pixel's history (and shows it in the HUD), as --pixel does;
- F12 writes the frame shown to NN_name-screenshot-K.png in the current directory, K the first
  number no file has (an earlier screenshot is never replaced), and prints its whole path.

  window_keys.py BIN_DIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report, window_env, xvfb_command  # noqa: E402

bin_dir = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="bl-keys-")
SIZE = ["--size", "160x90"]


def exe(sample):
    return os.path.join(bin_dir, sample)


def window(sample, keys, out, *args):
    env = window_env(BL_KEYS=keys)
    cmd = xvfb_command(exe(sample), "--backend", "glfw", "--frames", "5", *SIZE, *args, "--out", out)
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)


def headless(sample, out, *args):
    return subprocess.run([exe(sample), "--headless", *SIZE, *args, "--out", out], capture_output=True, text=True,
                          timeout=120)


def same(a, b):
    # 1/255, and a pixel in a thousand may land on the next step (a float stepped from 0.4 is not
    # bit for bit the one parsed from "0.44").
    r = subprocess.run(["idiff", "-fail", "0.0040", "-failpercent", "0.1", "-hardfail", "0.02", a, b], capture_output=True, text=True)
    return r.returncode in (0, 1), (r.stdout.strip().splitlines() or ["?"])[-1]  # 1: a warning, within -fail


if not shutil.which("xvfb-run"):
    report(False, "xvfb-run is missing (the quick start installs xvfb)")
    finish()

cases = [
    ("01_reflection", "0: ,1:]]]", [], ["--pass", "3"], "] ] ]: pass 3"),
    ("01_reflection", "0: ,1:[", [], ["--pass", "4"], "[: the last pass (4 of depth's)"),
    ("05_bumpmap", "0: ,1:O,2:+", [], ["--bump-scale", "0.42"], "O +: --bump-scale 0.4 to 0.42 (a round step)"),
    ("05_bumpmap", "0: ,1:O,2:-,3:-", [], ["--bump-scale", "0.36"], "O - -: --bump-scale 0.4 to 0.36"),
    ("03_lightmap", "0: ,1:M", [], ["--method", "multipass_2x"], "M: the next method"),
]
# Ctrl+click (BL_CLICK="N:X,Y" clicks at window pixel X,Y before frame N): the pixel's history, as
# --pixel prints it headless for the same frame: the same passes touch it, with the same operations.
env = window_env(BL_KEYS="0: ", BL_CLICK="2:40,60")
r = subprocess.run(xvfb_command(exe("03_lightmap"), "--backend", "glfw", "--frames", "4", *SIZE),
                   capture_output=True, text=True, env=env, timeout=120)
h = subprocess.run([exe("03_lightmap"), "--headless", *SIZE, "--pixel", "40,60"], capture_output=True, text=True, timeout=60)


def shape(text):  # each pass line's number, name and operations, without the values (backends differ by 1/255)
    return [re.sub(r"-?\d+\.\d+", "#", l).split() for l in text.splitlines() if l.startswith("  ")]


report(r.returncode == 0 and "pixel 40,60" in r.stdout and shape(r.stdout) and shape(r.stdout) == shape(h.stdout),
       f"Ctrl+click at 40,60: the history --pixel 40,60 prints ({len(shape(r.stdout))} passes) {r.stderr.strip()[:200]}")

# A click outside the window is refused in one line, not clamped onto its edge: bad usage (exit 2),
# whichever backend was asked for, never a reason for --backend auto to try the next one silently.
for backend in (["--backend", "glfw"], []):
    r = subprocess.run(xvfb_command(exe("03_lightmap"), *backend, "--frames", "3", *SIZE), capture_output=True,
                       text=True, env=window_env(BL_CLICK="2:99999999999,5"), timeout=120)
    report(r.returncode == 2 and "BL_CLICK" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
           f"BL_CLICK outside the 160x90 window, {backend or 'auto'}: exit {r.returncode}, {r.stderr.strip()[:160]}")

# An animation recorded in a window holds every frame the window showed, as headless it does.
gif = os.path.join(tmp, "window.gif")
r = subprocess.run(xvfb_command(exe("01_reflection"), "--backend", "glfw", "--frames", "12", *SIZE, "--out", gif),
                   capture_output=True, text=True, env=window_env(), timeout=120)
info = subprocess.run(["oiiotool", "--info", gif], capture_output=True, text=True).stdout if r.returncode == 0 else ""
frames = re.search(r"\((\d+) subimages\)", info)
report(r.returncode == 0 and frames and frames.group(1) == "12",
       f"--frames 12 --out x.gif in a window: exit {r.returncode}, {frames.group(1) if frames else 'no'} frames")

# --help names every key the window answers to (the panel's line included), and -v gives GLFW's
# version, not its list of compile options.
helped = subprocess.run([exe("05_bumpmap"), "--help"], capture_output=True, text=True).stdout
keys_part = helped[helped.find("window keys"):]
missing = [k for k in ("1-9", "] or Page Down next", "[ or Page Up previous", "0 (zero)", "T the pass", "M next method", "O (letter)",
                       "+ and -", "Space", "H the panel", "F12", "Ctrl+click", "Esc") if k not in keys_part]
report(not missing, f"--help lists every window key: missing {missing}")
r = subprocess.run(xvfb_command(exe("03_lightmap"), "--backend", "glfw", "--frames", "1", *SIZE, "-v"),
                   capture_output=True, text=True, env=window_env(), timeout=120)
described = [l for l in r.stderr.splitlines() if "backend glfw" in l]
report(described and re.search(r"backend glfw \d+\.\d+\.\d+ \(", described[0]) and "X11" not in described[0],
       f"-v names GLFW by its version alone: {described[:1]}")

for sample, keys, args, equivalent, label in cases:
    win, cli = os.path.join(tmp, f"{sample}-{len(keys)}-w.png"), os.path.join(tmp, f"{sample}-{len(keys)}-h.png")
    r = window(sample, keys, win, *args)
    headless(sample, cli, *args, *equivalent)
    ok, how = same(win, cli) if r.returncode == 0 else (False, r.stderr.strip())
    report(ok, f"{sample} {label}: {how}")
# 07's own keys: R turns the automatic factor on (its line says auto), A stays the harness's (the
# next count of samples a pixel), and --help, the HUD and the key agree on which is which.
for keys, want in (("1:R", "auto"), ("1:A", "fixed")):
    r = subprocess.run(xvfb_command(exe("07_dvr"), "--backend", "glfw", "--frames", "4", *SIZE, "-v"),
                       capture_output=True, text=True, env=window_env(BL_KEYS=keys), timeout=120)
    line = [l for l in r.stderr.splitlines() if "DVR F" in l]
    report(r.returncode == 0 and line and f" {want} " in line[-1] and "R auto" in line[-1],
           f"07_dvr: {keys[2:]} leaves the factor {want}, its line names R: {line[-1:]}")
helped = subprocess.run([exe("07_dvr"), "--help"], capture_output=True, text=True).stdout
report("R auto on or off" in helped and "A the next count of samples" in helped,
       "07_dvr --help: R is auto, A the samples a pixel")
# F12 ('@' in BL_KEYS): a screenshot beside an earlier one, which stays as it was.
shots = os.path.join(tmp, "shots")
os.mkdir(shots)
earlier = os.path.join(shots, "05_bumpmap-screenshot-1.png")
with open(earlier, "wb") as f:
    f.write(b"an earlier screenshot")
env = window_env(BL_KEYS="0: ,2:@")
r = subprocess.run(xvfb_command(exe("05_bumpmap"), "--backend", "glfw", "--frames", "5", *SIZE), capture_output=True,
                   text=True, env=env, timeout=120, cwd=shots)
made = os.path.join(shots, "05_bumpmap-screenshot-2.png")
report(r.returncode == 0 and os.path.exists(made) and open(earlier, "rb").read() == b"an earlier screenshot" and
       os.path.realpath(made) in [os.path.realpath(line) for line in r.stdout.split()],
       f"F12: the frame in {os.path.basename(made)}, its whole path on stdout ({r.stdout.strip()!r}), the earlier one kept")
finish()
