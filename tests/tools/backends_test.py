#!/usr/bin/env python3
"""Every backend renders the same pixels: egl and glfw (a real window, under Xvfb) against osmesa
within 1/255 with idiff; the same frame twice, and with LP_NUM_THREADS=1, is byte-identical."""
import os
import shutil
import subprocess
import sys
import tempfile

ONE_LSB = "0.00396"  # 1.01 / 255: at most one 8-bit step anywhere


def render(exe, out, backend, args, env=None, wrapper=()):
    cmd = [*wrapper, exe, "--backend", backend, "--frames", "1", "-v", *args, "--out", out]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    if r.returncode != 0 or not os.path.exists(out):
        raise SystemExit(f"FAIL: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
    print(r.stderr.strip())


def same_within_1lsb(a, b, what):
    r = subprocess.run(["idiff", "-fail", ONE_LSB, "-failpercent", "0", "-abs", a, b],
                       capture_output=True, text=True)
    print(f"{what}: idiff exit {r.returncode}\n{r.stdout.strip()}")
    return r.returncode < 2


def main():
    exe, args = sys.argv[1], sys.argv[2:]
    tmp = tempfile.mkdtemp(prefix="bl-backends-")
    ok = True
    osmesa = os.path.join(tmp, "osmesa.png")
    render(exe, osmesa, "osmesa", args)

    again = os.path.join(tmp, "osmesa2.png")
    render(exe, again, "osmesa", args)
    if open(osmesa, "rb").read() != open(again, "rb").read():
        print("FAIL: two osmesa renders of the same frame differ")
        ok = False
    one_thread = os.path.join(tmp, "osmesa1.png")
    render(exe, one_thread, "osmesa", args, env={**os.environ, "LP_NUM_THREADS": "1"})
    if open(osmesa, "rb").read() != open(one_thread, "rb").read():
        print("FAIL: the frame with LP_NUM_THREADS=1 differs")
        ok = False

    egl = os.path.join(tmp, "egl.png")
    render(exe, egl, "egl", args)
    ok &= same_within_1lsb(osmesa, egl, "egl against osmesa")

    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        print("FAIL: xvfb-run is missing (the quick start installs xvfb): the window path is untested")
        return 1
    glfw = os.path.join(tmp, "glfw.png")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    render(exe, glfw, "glfw", args, env=env, wrapper=(xvfb, "-a", "-s", "-screen 0 1024x768x24"))
    ok &= same_within_1lsb(osmesa, glfw, "glfw (Xvfb window) against osmesa")
    if ok:
        shutil.rmtree(tmp)
    print("backends:", "ok" if ok else f"FAILED (images kept in {tmp})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
