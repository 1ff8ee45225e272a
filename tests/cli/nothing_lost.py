#!/usr/bin/env python3
"""Nothing lost, round 4: each class of fault of issue 38, in the form reported and in another.

  nothing_lost.py BIN_DIR

1. an output another user owns in a sticky directory (as in /tmp) is refused before rendering, in
   one line naming it (exit 1); a publish that fails at the run's end names its path, and takes
   back every output it had put in place;
2. a step directory that is a mount point is refused up front (exit 1); one that becomes a mount
   point during the run fails the run at its end with every old output as it was; a step name too
   long for the file system is refused (exit 2);
3. a step directory holding a folder named like a step file is refused (exit 2) and kept; a file or
   a folder saved into it during a run is carried into the new directory, and said so;
4. --out inside the step directory through a bind mount of it is refused (exit 2);
5. standard output names the final paths, never the staging directory's;
6. a closed pipe (SIGPIPE), SIGQUIT, SIGUSR1 and SIGALRM clean up as SIGINT does; a file-size limit
   (SIGXFSZ) is one line naming the file (exit 1); nothing .bl-* is left;
7. the display lost under a window that records an animation (its X server killed, the window's
   client killed from outside, or the window destroyed from outside): one line of ours and no
   Xlib's, exit 1, no temporary file;
8. PNG, JPEG and EXR references cut at 50, 90 and 99 % are refused in one line (exit 1), TIFF as
   not a format read, and so is a cut slice in 06;
9. a JPEG 2000 the writer cannot make (under 32 pixels a side) is refused before rendering, and no
   file is left; at 64x64 it is written and reads back;
10. 99 headless takes --eye and --flybox sim (the tour only without them), and refuses --tour with
    --eye (exit 2);
11. --eye and --look closer than the camera resolves are refused (exit 2) in 01, 03 and 05;
12. a decimal value too small to represent, or subnormal, says so for every kind of decimal option;
14. an output name with a newline prints as one escaped line.
Parts that need root (mounts, another user) or Xvfb say they are skipped where those are missing."""
import ctypes
import ctypes.util
import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, our_lines, report, window_env  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="bl-lost-")
os.chmod(tmp, 0o755)
ROOT = os.geteuid() == 0


def exe(sample):
    return os.path.join(bin_dir, sample)


def run(sample, *args, cwd=None, user=None, **kw):
    cmd = [exe(sample), "--headless", *args]
    if user is not None:
        cmd = ["setpriv", f"--reuid={user}", f"--regid={user}", "--clear-groups", *cmd]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=cwd or tmp, **kw)


def one_line(r):
    return len(our_lines(r.stderr)) == 1 and len([x for x in r.stderr.splitlines() if x.strip()]) == 1


def junk(d):
    return [f for f in os.listdir(d) if f.startswith(".bl-")]


def snapshot(d):
    return {f: open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d))} if os.path.isdir(d) else None


def fresh(name):
    d = os.path.join(tmp, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def mount(kind, source, target):
    args = ["mount", "--bind", source, target] if kind == "bind" else ["mount", "-t", "tmpfs", "-o", "size=1m",
                                                                        "tmpfs", target]
    return ROOT and subprocess.run(args, capture_output=True).returncode == 0


def start_and_wait_for_staging(args, where, cwd):
    """A run started, returned once its checks passed (its staging directory exists)."""
    p = subprocess.Popen([exe(args[0]), "--headless", *args[1:]], cwd=cwd, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and p.poll() is None and not glob.glob(os.path.join(where, ".bl-step-*")):
        time.sleep(0.01)
    return p


# A run long enough to act on while it renders: 99 at a size that takes a second or two here.
LONG = ["99_full_scene", "--size", "960x540", "--frames", "12"]

# --- 1. another user's file in a sticky directory ---
nobody = 65534
if ROOT and shutil.which("setpriv"):
    sticky = fresh("sticky")
    os.chmod(sticky, 0o1777)
    theirs = os.path.join(sticky, "frame.png")
    open(theirs, "wb").write(b"theirs")
    os.chown(theirs, 1234, 1234)
    r = run("01_reflection", "--size", "32x18", "--out", theirs, user=nobody)
    report(r.returncode == 1 and one_line(r) and theirs in r.stderr and "sticky" in r.stderr and not r.stdout and
           open(theirs, "rb").read() == b"theirs" and not junk(sticky),
           f"1: another user's file in a sticky directory refused before rendering: exit {r.returncode} "
           f"{our_lines(r.stderr)[:1]}")
    # The same for a step directory of another user's there.
    os.makedirs(os.path.join(sticky, "S"))
    os.chown(os.path.join(sticky, "S"), 1234, 1234)
    r = run("01_reflection", "--size", "32x18", "--step", os.path.join(sticky, "S"), user=nobody)
    report(r.returncode == 1 and one_line(r) and "S" in r.stderr and not junk(sticky),
           f"1: another user's step directory in a sticky directory refused: exit {r.returncode} "
           f"{our_lines(r.stderr)[:1]}")
else:
    print("skipped: 1 (needs root and setpriv for a second user)")

# A publish that fails at the end (the --out name taken by a folder during the run) names its path,
# and the step directory it had put in place goes back: every old output as it was.
work = fresh("publish")
r = run("01_reflection", "--size", "64x36", "--step", "S", cwd=work)
before = snapshot(os.path.join(work, "S"))
p = start_and_wait_for_staging([*LONG, "--step", "S", "--out", "o.png"], work, work)
os.makedirs(os.path.join(work, "o.png", "inside"))
out, err = p.communicate(timeout=120)
lines = our_lines(err)
report(p.returncode == 1 and len(lines) == 1 and "o.png" in lines[0] and "nothing was replaced" in lines[0] and
       snapshot(os.path.join(work, "S")) == before and not out and not junk(work),
       f"1: a failed publish names its path, every output kept: exit {p.returncode} {lines[:1]}, stdout {out!r}")
shutil.rmtree(os.path.join(work, "o.png"))

# --- 2. a step directory that is a mount point ---
work = fresh("mounts")
open(os.path.join(work, "o.png"), "wb").write(b"old frame")
mp = os.path.join(work, "mp")
os.makedirs(mp)
if mount("tmpfs", None, mp):
    r = run("01_reflection", "--size", "32x18", "--step", "mp", "--out", "o.png", cwd=work)
    report(r.returncode == 1 and one_line(r) and "mp" in r.stderr and "mount point" in r.stderr and
           open(os.path.join(work, "o.png"), "rb").read() == b"old frame" and not junk(work),
           f"2: --step on a mount point refused up front: exit {r.returncode} {our_lines(r.stderr)[:1]}")
    subprocess.run(["umount", mp])
    # Mounted while the run renders: found when the outputs are placed, and none of them replaced.
    run("01_reflection", "--size", "32x18", "--step", "mp", cwd=work)
    p = start_and_wait_for_staging([*LONG, "--step", "mp", "--out", "o.png"], work, work)
    mounted = mount("tmpfs", None, mp)
    out, err = p.communicate(timeout=120)
    lines = our_lines(err)
    report(mounted and p.returncode == 1 and len(lines) == 1 and "mp" in lines[0] and
           open(os.path.join(work, "o.png"), "rb").read() == b"old frame" and not junk(work) and not out,
           f"2: a mount point made during the run: exit {p.returncode}, --out kept {lines[:1]}")
    if mounted:
        subprocess.run(["umount", mp])
else:
    print("skipped: 2's mount points (needs root and tmpfs)")
r = run("01_reflection", "--size", "32x18", "--step", "d" * 256, cwd=work)
report(r.returncode == 2 and one_line(r) and "longer" in r.stderr and not junk(work),
       f"2: a step name of 256 characters refused: exit {r.returncode} {our_lines(r.stderr)[:1]}")

# --- 3. a step directory's own files: refused, kept or carried over ---
work = fresh("steps")
os.makedirs(os.path.join(work, "S", "steps.json"))
open(os.path.join(work, "S", "steps.json", "important.txt"), "w").write("keep")
r = run("01_reflection", "--size", "32x18", "--step", "S", cwd=work)
report(r.returncode == 2 and one_line(r) and "steps.json" in r.stderr and
       open(os.path.join(work, "S", "steps.json", "important.txt")).read() == "keep" and not junk(work),
       f"3: a folder named steps.json in the step directory refused, kept: exit {r.returncode}")
shutil.rmtree(os.path.join(work, "S"))
run("01_reflection", "--size", "32x18", "--step", "S", cwd=work)
p = start_and_wait_for_staging([*LONG, "--step", "S"], work, work)
open(os.path.join(work, "S", "notes.txt"), "w").write("notes")
os.makedirs(os.path.join(work, "S", "drafts"))
open(os.path.join(work, "S", "drafts", "a.txt"), "w").write("a")
out, err = p.communicate(timeout=120)
new = os.listdir(os.path.join(work, "S"))
report(p.returncode == 0 and open(os.path.join(work, "S", "notes.txt")).read() == "notes" and
       os.path.exists(os.path.join(work, "S", "drafts", "a.txt")) and "13_upscale_total.png" in new and
       not any(f.startswith("01_reflect") for f in new) and not junk(work) and "kept" in err and "notes.txt" in err,
       f"3: a file and a folder saved into S during the run carried into the new S: exit {p.returncode} "
       f"{our_lines(err)[:1]}")

# --- 4. --out inside the step directory through a bind mount of it ---
work = fresh("bind")
os.makedirs(os.path.join(work, "S"))
os.makedirs(os.path.join(work, "alias"))
if mount("bind", os.path.join(work, "S"), os.path.join(work, "alias")):
    r = run("01_reflection", "--size", "32x18", "--step", "S", "--out", "alias/x.png", cwd=work)
    report(r.returncode == 2 and one_line(r) and "inside --step" in r.stderr and not os.listdir(
        os.path.join(work, "S")) and not junk(work),
        f"4: --out through a bind mount of the step directory refused: exit {r.returncode} {our_lines(r.stderr)[:1]}")
    subprocess.run(["umount", os.path.join(work, "alias")])
else:
    print("skipped: 4 (needs root for a bind mount)")

# --- 5. standard output: the final paths ---
work = fresh("stdout")
r = run("01_reflection", "--size", "32x18", "--step", "S", "--out", "o.png", cwd=work)
report(r.returncode == 0 and r.stdout.splitlines() == ["S/steps.json", "S/contact.png", "o.png"],
       f"5: standard output names the final paths: {r.stdout.splitlines()}")

# --- 6. signals and limits ---
work = fresh("signals")
r = subprocess.run(f"'{exe('08_flybox')}' --headless --size 64x36 --print-state --step S | grep -q x=", shell=True,
                   cwd=work, capture_output=True, text=True, timeout=60)
report(not junk(work) and not os.path.exists(os.path.join(work, "S")),
       f"6: a closed pipe under --print-state --step: nothing left ({junk(work)})")
r = subprocess.run(f"'{exe('01_reflection')}' --headless --size 64x36 --step S --pixel 3,3 --out o.png | :; "
                   "echo ${PIPESTATUS[0]}", shell=True, executable="/bin/bash", cwd=work, capture_output=True,
                   text=True, timeout=60)
report(r.stdout.strip() == "141" and not junk(work) and not os.listdir(work),
       f"6: --pixel into a closed pipe: exit {r.stdout.strip()}, nothing left ({os.listdir(work)})")
r = subprocess.run(f"ulimit -f 20; '{exe('01_reflection')}' --headless --size 320x180 --out o.png", shell=True,
                   executable="/bin/bash", cwd=work, capture_output=True, text=True, timeout=60)
report(r.returncode == 1 and one_line(r) and "o.png" in r.stderr and "too large" in r.stderr.lower() and
       not os.listdir(work), f"6: a file-size limit: exit {r.returncode} {our_lines(r.stderr)[:1]}")
for sig in (signal.SIGQUIT, signal.SIGUSR1, signal.SIGALRM):
    p = subprocess.Popen([exe("01_reflection"), "--headless", "--size", "320x180", "--frames", "100000", "--out",
                          "a.gif"], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 30
    while time.time() < deadline and not junk(work):
        time.sleep(0.01)
    time.sleep(0.2)
    p.send_signal(sig)
    p.communicate(timeout=60)
    report(p.returncode == -sig and not os.listdir(work),
           f"6: {signal.Signals(sig).name} during a GIF: ends with it ({p.returncode}), nothing left")

# --- 7. the display lost ---
Xvfb = shutil.which("Xvfb")
x11 = ctypes.util.find_library("X11")


def start_xvfb():
    """An X server on a display no one has (-displayfd: the server picks a free one and says which,
    as xvfb-run -a does), or (None, None)."""
    read, write = os.pipe()
    server = subprocess.Popen([Xvfb, "-displayfd", str(write), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, pass_fds=(write,))
    os.close(write)
    number = b""
    with os.fdopen(read, "rb") as said:
        while not number.endswith(b"\n"):
            byte = said.read(1)
            if not byte:
                break
            number += byte
    if not number.strip().isdigit():
        server.kill()
        server.wait()
        return None, None
    return server, ":" + number.decode().strip()


def stop_xvfb(server, display, killed):
    """A server this test made, gone with what it leaves: one it killed leaves its lock and socket."""
    if not killed:
        server.terminate()  # the server's own exit removes its lock
    server.wait()
    n = display[1:]
    for left in (f"/tmp/.X{n}-lock", f"/tmp/.X11-unix/X{n}"):
        if killed and os.path.exists(left):
            os.unlink(left)


if Xvfb:
    work = fresh("display")
    for how in ("killed", "client killed", "window destroyed"):
        server, display = start_xvfb()
        if not server:
            report(False, f"7: no X server could start for the display {how}")
            continue
        env = window_env(DISPLAY=display)
        p = subprocess.Popen([exe("01_reflection"), "--backend", "glfw", "--size", "160x90", "--out", "a.gif"],
                             cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 30
        while time.time() < deadline and not junk(work):
            time.sleep(0.05)
        time.sleep(0.5)
        if how == "killed":
            server.kill()
        elif x11:  # xkill's way: the server closes the window's client; or xdotool windowclose's
            X = ctypes.cdll.LoadLibrary(x11)
            ignore = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)(lambda d, e: 0)
            X.XSetErrorHandler(ignore)  # windows of no client's (the server's own) are refused: no matter
            X.XOpenDisplay.restype = ctypes.c_void_p
            X.XDefaultRootWindow.restype = ctypes.c_ulong
            dpy = X.XOpenDisplay(display.encode())
            root, parent, children, count = ctypes.c_ulong(), ctypes.c_ulong(), ctypes.POINTER(ctypes.c_ulong)(), \
                ctypes.c_uint()
            if not dpy:  # each foreign call's answer checked: a NULL display would crash the next call
                report(False, f"7: XOpenDisplay({display}) answered NULL")
            elif X.XQueryTree(ctypes.c_void_p(dpy), ctypes.c_ulong(X.XDefaultRootWindow(ctypes.c_void_p(dpy))),
                              ctypes.byref(root), ctypes.byref(parent), ctypes.byref(children), ctypes.byref(count)):
                for k in range(count.value):
                    (X.XKillClient if how == "client killed" else X.XDestroyWindow)(ctypes.c_void_p(dpy),
                                                                                   ctypes.c_ulong(children[k]))
                if children:
                    X.XFree(children)
            if dpy:
                X.XSync(ctypes.c_void_p(dpy), 0)
                X.XCloseDisplay(ctypes.c_void_p(dpy))
        out, err = p.communicate(timeout=60)
        lines, said = our_lines(err), [line for line in err.splitlines() if line.strip()]
        words = "closed from outside" if how == "window destroyed" else "display was lost"
        report(p.returncode == 1 and len(lines) == 1 and words in lines[0] and not os.listdir(work) and
               (how != "window destroyed" or len(said) == 1),
               f"7: the display {how} under a window recording a GIF: exit {p.returncode} {lines[:1]}, "
               f"{len(said)} lines in all, left {os.listdir(work)}")
        stop_xvfb(server, display, how == "killed")
else:
    print("skipped: 7 (no Xvfb)")

# --- 8. truncated references ---
work = fresh("truncated")
for ext in ("png", "jpg", "exr", "tif"):
    whole = os.path.join(work, f"t.{ext}")
    run("03_lightmap", "--size", "64x36", "--out", whole)
    data = open(whole, "rb").read()
    for pct in (50, 90, 99):
        cut = os.path.join(work, f"cut{pct}.{ext}")
        open(cut, "wb").write(data[:len(data) * pct // 100])
        r = run("03_lightmap", "--size", "64x36", "--compare", cut)
        report(r.returncode == 1 and one_line(r) and not r.stdout,
               f"8: a {ext} cut at {pct} % refused: exit {r.returncode} {our_lines(r.stderr)[:1]}")
slice_dir = os.path.join(work, "slices")
subprocess.run([exe("06_make_slices"), slice_dir], capture_output=True) if os.path.exists(exe("06_make_slices")) else None
slices = sorted(glob.glob(os.path.join(slice_dir, "*.png")))
if len(slices) == 4:
    data = open(slices[1], "rb").read()
    cut = os.path.join(work, "cut_slice.png")
    open(cut, "wb").write(data[:len(data) // 2])
    r = run("06_texture3d", "--size", "32x18", "--slices", slices[0], cut, slices[2], slices[3], "--out",
            os.path.join(work, "x.png"))
    report(r.returncode == 1 and one_line(r) and not os.path.exists(os.path.join(work, "x.png")),
           f"8: a cut slice in 06 refused: exit {r.returncode} {our_lines(r.stderr)[:1]}")

# --- 9. JPEG 2000 ---
work = fresh("jp2")
for ext in ("jp2", "j2k"):
    r = run("01_reflection", "--size", "32x18", "--out", f"f.{ext}", cwd=work)
    report(r.returncode == 2 and one_line(r) and "32x18" in r.stderr and not os.listdir(work),
           f"9: .{ext} at 32x18 refused before rendering: exit {r.returncode} {our_lines(r.stderr)[:1]}")
r = run("01_reflection", "--size", "64x64", "--out", "f.jp2", cwd=work)
report(r.returncode == 0 and os.path.getsize(os.path.join(work, "f.jp2")) > 100,
       f"9: .jp2 at 64x64 written: exit {r.returncode}")

# --- 10. 99 headless takes the view asked for ---
work = fresh("view")
frames = {}
for name, args in {"tour": [], "eye a": ["--eye", "2,1.6,2.5"], "eye b": ["--eye", "-2,1.2,2.8"],
                   "flybox": ["--flybox", "sim"]}.items():
    out = os.path.join(work, name.replace(" ", "_") + ".png")
    r = run("99_full_scene", "--size", "64x36", "--time", "5", *args, "--out", out)
    frames[name] = open(out, "rb").read() if r.returncode == 0 else None
report(None not in frames.values() and len(set(frames.values())) == 4,
       "10: 99 headless draws --eye's view (two eyes, two frames) and --flybox's, not the tour's")
r = run("99_full_scene", "--size", "64x36", "--tour", "--eye", "2,1.6,2.5", "--out", os.path.join(work, "t.png"))
report(r.returncode == 2 and one_line(r) and "--tour" in r.stderr, f"10: --tour with --eye refused: exit {r.returncode}")

# --- 11. eye and look too close ---
for sample in ("01_reflection", "03_lightmap", "05_bumpmap"):
    r = run(sample, "--size", "32x18", "--eye", "0,1,0", "--look", "1e-30,1,0", "--out", os.path.join(tmp, "e.png"))
    report(r.returncode == 2 and one_line(r) and "apart" in r.stderr and not os.path.exists(os.path.join(tmp, "e.png")),
           f"11: {sample} --eye and --look 1e-30 apart refused: {our_lines(r.stderr)[:1]}")

# --- 12. numbers too small to hold ---
for sample, args in (("99_full_scene", ["--lod-error", "1e-320"]), ("01_reflection", ["--time", "1e-400"]),
                     ("07_dvr", ["--dvr", "4.9e-324"]), ("05_bumpmap", ["--bump-scale", "1e-40"]),
                     ("06_texture3d", ["--plane", "1,0,0,1e-45"]), ("01_reflection", ["--eye", "1e-300,1,2"]),
                     ("08_flybox", ["--deadzone", "1e-39"])):
    r = run(sample, "--size", "32x18", *args)
    report(r.returncode == 2 and one_line(r) and ("too small" in r.stderr or "subnormal" in r.stderr) and
           "expected" not in r.stderr, f"12: {sample} {' '.join(args)}: {our_lines(r.stderr)[:1]}")

# --- 14. a newline in an output's name ---
work = fresh("newline")
r = run("01_reflection", "--size", "32x18", "--out", "a\nb.png", "--step", "s\nt", cwd=work)
report(r.returncode == 0 and r.stdout.splitlines() == ["s\\nt/steps.json", "s\\nt/contact.png", "a\\nb.png"] and
       os.path.exists(os.path.join(work, "a\nb.png")), f"14: names with a newline print escaped: {r.stdout!r}")
r = run("01_reflection", "--size", "32x18", "--out", "no\nsuch/dir.png", cwd=work)
report(r.returncode == 2 and one_line(r) and "no\\nsuch" in r.stderr, f"14: and so do messages: {r.stderr!r}")

shutil.rmtree(tmp, ignore_errors=True)
finish()
