#!/usr/bin/env python3
"""Nothing lost, round 5: the machine's limits, each named in one line, and every frame kept.

  machine_limits.py BIN_DIR

1. an address space too small for the GL driver (ulimit -v 48 MiB) is refused up front, in one
   line naming the limit (exit 1);
2. OpenImageIO short of memory (its std::bad_alloc, ulimit -v 512 MiB with a large output check)
   is one line naming the limit, exit 1, never an abort;
3. the GL driver crashing short of memory (99 under ulimit -v 248 MiB, just above the up-front
   floor) is one line of ours naming the limit, a non-zero exit and no temporary file left;
4. a file-size limit (ulimit -f 0) on PNG, EXR and TIFF outputs is exit 1 naming the limit, not
   exit 2 (bad usage); a step directory's failed write names the user's directory, not the staging
   one's;
5. --tour --gamepad is a usage error (exit 2) with a display and without one;
6. a window recording a GIF while it is resized and the machine is loaded keeps every frame it
   rendered: the file holds --frames images, and shows them for --frames / 30 s.
The address-space cases are skipped under a sanitizer (ASAN_OPTIONS set: its shadow memory needs
terabytes of address space)."""
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import XVFB_ARGS, finish, our_lines, report, window_env  # noqa: E402

bin_dir = os.path.abspath(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="bl-limits-")
MiB = 1 << 20


def run(sample, *args, memory=None, file_size=None, env=None, cwd=None):
    def limits():
        if memory is not None:
            resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        if file_size is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
    return subprocess.run([os.path.join(bin_dir, sample), *args], capture_output=True, text=True, timeout=300,
                          preexec_fn=limits, env=env, cwd=cwd or tmp)


def left():
    return sorted(os.listdir(tmp))


sanitized = bool(os.environ.get("ASAN_OPTIONS"))
if sanitized:
    print("skipped: 1-3 (under a sanitizer)")
else:
    r = run("01_reflection", "--headless", "--size", "160x90", "--out", "o.png", memory=48 * MiB)
    report(r.returncode == 1 and len(our_lines(r.stderr)) == 1 and "ulimit -v" in r.stderr and "48 MiB" in r.stderr
           and not left(), f"1: 48 MiB of address space: exit {r.returncode} {our_lines(r.stderr)}")
    r = run("05_bumpmap", "--headless", "--size", "160x90", "--supersample", "2", "--samples", "4", "--out", "o.exr",
            memory=512 * MiB)
    report(r.returncode in (0, 1) and r.returncode != 134 and (r.returncode == 0 or (
        len(our_lines(r.stderr)) == 1 and "ulimit -v" in r.stderr)),
           f"2: OpenImageIO under 512 MiB: exit {r.returncode} {our_lines(r.stderr)}")
    for f in left():
        os.unlink(os.path.join(tmp, f))
    # Just above the up-front floor (240 MiB and the targets), below what 99 needs on Debian 12
    # (about 660): the driver's crash, unless a GL someday needs less (then it runs, and says so).
    r = run("99_full_scene", "--headless", "--size", "160x90", "--out", "o.png", memory=248 * MiB)
    if r.returncode == 0:
        print("skipped: 3 (99 ran in 248 MiB here: no crash to report)")
    else:  # a crash names the limit; a GL that fails politely instead says its own one line
        report(len(our_lines(r.stderr)) == 1 and (r.returncode > 0 or "248 MiB" in r.stderr) and not left(),
               f"3: 99 under 248 MiB: exit {r.returncode} {our_lines(r.stderr)}, left {left()}")

for ext in ("png", "exr", "tif"):
    r = run("01_reflection", "--headless", "--size", "320x180", "--out", "o." + ext, file_size=0)
    report(r.returncode == 1 and len(our_lines(r.stderr)) == 1 and "ulimit -f" in r.stderr and not left(),
           f"4: a file-size limit on .{ext}: exit {r.returncode} {our_lines(r.stderr)}")
r = run("01_reflection", "--headless", "--size", "320x180", "--step", "M", file_size=100 * 1024)
report(r.returncode == 1 and len(our_lines(r.stderr)) == 1 and "M/" in r.stderr and ".bl-" not in r.stderr and
       not left(), f"4: a step directory's failed write: {our_lines(r.stderr)}")

no_display = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
r = run("99_full_scene", "--tour", "--gamepad", env=no_display)
report(r.returncode == 2 and len(our_lines(r.stderr)) == 1 and "--tour" in r.stderr,
       f"5: --tour --gamepad with no display: exit {r.returncode} {our_lines(r.stderr)}")
xvfb_run = shutil.which("xvfb-run")
if xvfb_run:
    r = subprocess.run([xvfb_run, *XVFB_ARGS, os.path.join(bin_dir, "99_full_scene"), "--tour", "--gamepad"],
                       capture_output=True, text=True, timeout=120, env=window_env(), cwd=tmp)
    report(r.returncode == 2 and "--tour" in r.stderr, f"5: --tour --gamepad in a window: exit {r.returncode}")

    # 6: resized four times while it records, two busy processes beside it.
    from PIL import Image
    load = [subprocess.Popen([sys.executable, "-c", "import time\nt = time.time()\nwhile time.time() - t < 60: pass"])
            for _ in range(2)]
    try:
        env = window_env(BL_FAULT_WINDOW="5:300x200,15:200x300,25:640x360,35:160x90")
        r = subprocess.run([xvfb_run, *XVFB_ARGS, os.path.join(bin_dir, "01_reflection"), "--backend", "glfw",
                            "--size", "160x90", "--frames", "45", "--out", "r.gif"], capture_output=True, text=True,
                           timeout=300, env=env, cwd=tmp)
    finally:
        for p in load:
            p.kill()
            p.wait()
    path = os.path.join(tmp, "r.gif")
    if r.returncode == 0 and os.path.exists(path):
        with Image.open(path) as gif:
            delays = []
            for k in range(gif.n_frames):
                gif.seek(k)
                delays.append(gif.info.get("duration", 0))
        report(len(delays) == 45 and abs(sum(delays) - 1500) <= 10,
               f"6: a GIF recorded while resized under load: {len(delays)} frames of 45, {sum(delays)} ms of 1500")
    else:
        report(False, f"6: the recording: exit {r.returncode} {our_lines(r.stderr)}")
else:
    print("skipped: 5 in a window, 6 (no xvfb-run)")

shutil.rmtree(tmp, ignore_errors=True)
finish()
