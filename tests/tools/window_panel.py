#!/usr/bin/env python3
"""The window's Dear ImGui panel, driven by clicks under Xvfb (BL_PANEL_CLICK="N:X,Y" presses the left
button at window pixel X,Y at the panel's frame N, the cursor there from N - 1, and lets go at N + 1
(a click from frame 2 on: the panel's first frames lay it out); BL_PANEL_ITEMS=1 prints
where each widget lies): each pick must give the frame the equivalent command line gives, within
the backends' 1/255. Space (BL_KEYS) first pauses time at --time, as in window_keys.py.
- a click on a pass in the list stops where --pass stops;
- a click on the method combo, then on a method in it, draws what --method draws;
- a click on an option's + steps it by a round number, as + does: 05's --bump-scale 0.4 to 0.42;
- a click on the stopped pass's blend equation, then on another, draws what --blend draws (05's
  bump_shifted with max instead of reverse_subtract);
- O marks the option it picked; a window under 900 pixels wide opens the panel folded to its title
  bar, the frame in view;
- the panel's own text is never in --out (the frame), and the run says nothing on stderr.

  window_panel.py BIN_DIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report, window_env, xvfb_command  # noqa: E402

bin_dir = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="bl-panel-")
SIZE = ["--size", "960x540"]  # the panel opens folded in a window under 900 wide: this one shows it open
ITEM = re.compile(r"^panel item: (.+) (-?\d+) (-?\d+) (-?\d+) (-?\d+)$")


def window(sample, out, frames, clicks="", items=False, *args):
    env = window_env(BL_KEYS="0: ", BL_PANEL_CLICK=clicks, BL_PANEL_ITEMS="1" if items else "0")
    size = [] if "--size" in args else SIZE
    cmd = xvfb_command(os.path.join(bin_dir, sample), "--backend", "glfw", "--frames", str(frames), *size, *args,
                       "--out", out)
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)


def items(stderr):
    """Each widget's centre, as the last frame printed it (a frame's list begins with the panel's own)."""
    found = {}
    for line in stderr.splitlines():
        m = ITEM.match(line)
        if m and m.group(1) == "panel":
            found = {}
        if m:
            x0, y0, x1, y1 = (int(m.group(k)) for k in range(2, 6))
            found[m.group(1)] = ((x0 + x1) // 2, (y0 + y1) // 2)
    return found


def same(a, b):
    # A few pixels may differ: the window's GLX llvmpipe and headless OSMesa can round a texel lookup
    # on a hard band edge the other way (one pixel of 03's knot, by 51/255, in about half the runs
    # on a loaded machine). A wrong pass or method differs in thousands: -failpercent catches that.
    r = subprocess.run(["idiff", "-fail", "0.0040", "-failpercent", "0.1", "-hardfail", "0.5", a, b],
                       capture_output=True, text=True)
    return r.returncode in (0, 1), (r.stdout.strip().splitlines() or ["?"])[-1]


def headless(sample, out, *args):
    return subprocess.run([os.path.join(bin_dir, sample), "--headless", *SIZE, *args, "--out", out],
                          capture_output=True, text=True, timeout=120)


def check(label, sample, clicks, frames, equivalent):
    win, cli = os.path.join(tmp, f"{label}-w.png"), os.path.join(tmp, f"{label}-h.png")
    r = window(sample, win, frames, clicks)
    headless(sample, cli, *equivalent)
    ok, how = same(win, cli) if r.returncode == 0 else (False, r.stderr.strip()[-300:])
    quiet = r.stderr.strip() == ""
    report(ok and quiet, f"{sample} {label}: as {' '.join(equivalent)}: {how}" +
           ("" if quiet else f"; stderr: {r.stderr.strip()[:200]}"))


if not shutil.which("xvfb-run"):
    report(False, "xvfb-run is missing (the quick start installs xvfb)")
    finish()

# Where the widgets are: a run that prints them, then the same run clicking there (the same window
# size and font, so the same places).
r = window("01_reflection", os.path.join(tmp, "look.png"), 3, "", True)
at = items(r.stderr)
report(r.returncode == 0 and "pass 3" in at and "method" in at,
       f"the panel lists its widgets: {sorted(at)[:8]} {r.stderr.strip()[-200:] if r.returncode else ''}")
if "pass 3" in at:
    x, y = at["pass 3"]
    check("pass_3", "01_reflection", f"3:{x},{y}", 7, ["--pass", "3"])
if "pass all" in at and "pass 2" in at:
    (x, y), (ax, ay) = at["pass 2"], at["pass all"]
    check("pass_2_then_all", "01_reflection", f"3:{x},{y},6:{ax},{ay}", 10, [])

# The method: the combo opens, then its list shows where each method lies.
r = window("03_lightmap", os.path.join(tmp, "look-m.png"), 1, "", True)
combo = items(r.stderr).get("method")
if combo:
    r = window("03_lightmap", os.path.join(tmp, "open.png"), 7, f"3:{combo[0]},{combo[1]}", True)
    listed = items(r.stderr)
    choice = listed.get("method multipass_2x")
    report(choice is not None, f"the method combo opens its list: {[k for k in listed if k.startswith('method ')]}")
    if choice:
        check("method_multipass_2x", "03_lightmap", f"3:{combo[0]},{combo[1]},6:{choice[0]},{choice[1]}", 10,
              ["--method", "multipass_2x"])
else:
    report(False, f"03_lightmap: no method combo listed: {r.stderr.strip()[-200:]}")

# An option's + (the InputFloat's step button, at its right end).
r = window("05_bumpmap", os.path.join(tmp, "look-o.png"), 1, "", True)
field = None
for line in r.stderr.splitlines():
    m = ITEM.match(line)
    if m and m.group(1) == "--bump-scale":
        field = tuple(int(m.group(k)) for k in range(2, 6))
if field:
    # The widget's rectangle ends with its two step buttons, each a square of the frame's height.
    x0, y0, x1, y1 = field
    plus = (x1 - (y1 - y0) // 2 - 1, (y0 + y1) // 2)
    check("bump_scale_plus", "05_bumpmap", f"3:{plus[0]},{plus[1]}", 7, ["--bump-scale", "0.42"])
else:
    report(False, f"05_bumpmap: no --bump-scale field listed: {r.stderr.strip()[-200:]}")
# The stopped pass's blend: its equation's combo opens, another equation in it draws as --blend does.
r = window("05_bumpmap", os.path.join(tmp, "look-b.png"), 1, "", True, "--pass", "3")
combo = items(r.stderr).get("equation")
if combo:
    r = window("05_bumpmap", os.path.join(tmp, "open-b.png"), 5, f"2:{combo[0]},{combo[1]}", True, "--pass", "3")
    choice = items(r.stderr).get("equation max")
    report(choice is not None, f"the blend's equation combo lists GL's equations: "
           f"{[k for k in items(r.stderr) if k.startswith('equation ')]}")
    if choice:
        win, cli = os.path.join(tmp, "blend-w.png"), os.path.join(tmp, "blend-h.png")
        r = window("05_bumpmap", win, 9, f"2:{combo[0]},{combo[1]},5:{choice[0]},{choice[1]}", False, "--pass", "3")
        headless("05_bumpmap", cli, "--pass", "3", "--blend", "bump_shifted=max:one:one")
        ok, how = same(win, cli) if r.returncode == 0 else (False, r.stderr.strip()[-300:])
        report(ok, f"05_bumpmap: bump_shifted's equation max in the panel, as --blend bump_shifted=max:one:one: {how}")
else:
    report(False, f"05_bumpmap --pass 3: no blend equation combo listed: {r.stderr.strip()[-200:]}")

# The frame is shown beside the panel and above a clicked pixel's history: none covers another,
# at 1280x720 and at 1600x1000.
def rects(stderr):
    found = {}
    for line in stderr.splitlines():
        m = ITEM.match(line)
        if m and m.group(1).startswith("window "):
            found[m.group(1)[7:]] = tuple(int(m.group(k)) for k in range(2, 6))
    return found


def overlap(a, b):
    return min(a[2], b[2]) - max(a[0], b[0]) > 1 and min(a[3], b[3]) - max(a[1], b[1]) > 1


for w, h in ((1280, 720), (1600, 1000)):
    env = window_env(BL_KEYS="0: ", BL_PANEL_ITEMS="1", BL_CLICK=f"4:{w * 2 // 3},{h // 3}")
    cmd = xvfb_command(os.path.join(bin_dir, "05_bumpmap"), "--backend", "glfw", "--frames", "8", "--size", f"{w}x{h}",
                       "--out", os.path.join(tmp, f"aside-{w}.png"))
    cmd[1:1 + 3] = ["-a", "-s", f"-screen 0 {w}x{h}x24"]  # a screen the window fits
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    got = rects(r.stderr)
    fine = r.returncode == 0 and {"panel", "frame", "history"} <= set(got)
    covered = [(a, b) for a in ("panel", "history") for b in ("frame",) if fine and overlap(got[a], got[b])]
    report(fine and not covered and overlap(got["panel"], got["history"]) is False,
           f"{w}x{h}: the frame beside the panel and above the history, none covering another: {got} {covered}")
# The panel lists a method's passes as --list-passes does (07's dvr: 8, not "its only pass").
r = window("07_dvr", os.path.join(tmp, "07.png"), 4, "", True)
listed = subprocess.run([os.path.join(bin_dir, "07_dvr"), "--list-passes"], capture_output=True, text=True).stdout
count = sum(1 for line in listed.splitlines() if line.split() and line.split()[0].isdigit())
got = items(r.stderr)
report(r.returncode == 0 and f"pass {count}" in got and f"pass {count + 1}" not in got,
       f"07_dvr: the panel lists its {count} passes: {sorted(k for k in got if k.startswith('pass'))}")
# O marks its option; a small window opens the panel folded.
env = window_env(BL_KEYS="0: ,1:O", BL_PANEL_ITEMS="1")
r = subprocess.run(xvfb_command(os.path.join(bin_dir, "05_bumpmap"), "--backend", "glfw", "--frames", "4", *SIZE),
                   capture_output=True, text=True, env=env, timeout=120)
report("option picked" in items(r.stderr), f"O marks the option it picked in the panel: {sorted(items(r.stderr))[:6]}")
r = window("05_bumpmap", os.path.join(tmp, "small.png"), 2, "", True, "--size", "640x360")
small = items(r.stderr)
report("panel" in small and "pass 1" not in small and "method" not in small,
       f"a 640x360 window opens the panel folded, the frame in view: {sorted(small)[:6]}")
finish()
