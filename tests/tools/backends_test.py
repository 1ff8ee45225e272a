#!/usr/bin/env python3
"""Every backend renders the same pixels: egl and glfw (a real window, under Xvfb) against osmesa
within 1/255 with idiff; the same frame twice, and with LP_NUM_THREADS=1, is byte-identical.

Where OSMesa cannot be loaded (Mesa 25.1 and later have none; BL_NO_OSMESA=1 acts the same), the
headless default is egl: the checks run against egl instead, and the osmesa part says it is skipped
and why. Where no headless backend opens at all, the test is skipped (exit 77)."""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import window_env, xvfb_command  # noqa: E402

ONE_LSB = "0.00396"  # 1.01 / 255: at most one 8-bit step anywhere


SKIP = 77
# What a backend that cannot be had on this machine says (common/backend_osmesa.c, backend_egl.c).
UNAVAILABLE = ("libOSMesa not found", "BL_NO_OSMESA is set", "lacks OSMesaCreateContextAttribs",
               "no EGL display with surfaceless contexts", "desktop OpenGL is not available through EGL")


def render(exe, out, backend, args, env=None, wrapper=(), may_be_missing=False):
    """Renders one frame; with may_be_missing, a backend this machine lacks returns its reason."""
    cmd = [*wrapper, exe, "--backend", backend, "--frames", "1", "-v", *args, "--out", out]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    if may_be_missing and r.returncode == 1 and any(u in r.stderr for u in UNAVAILABLE):
        return r.stderr.strip().splitlines()[-1]
    if r.returncode != 0 or not os.path.exists(out):
        raise SystemExit(f"FAIL: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
    print(r.stderr.strip())
    return None


def same_within_1lsb(a, b, what):
    r = subprocess.run(["idiff", "-fail", ONE_LSB, "-failpercent", "0", "-abs", a, b],
                       capture_output=True, text=True)
    print(f"{what}: idiff exit {r.returncode}\n{r.stdout.strip()}")
    return r.returncode < 2


def main():
    exe, args = sys.argv[1], sys.argv[2:]
    tmp = tempfile.mkdtemp(prefix="bl-backends-")
    ok = True
    base, base_png = "osmesa", os.path.join(tmp, "osmesa.png")
    missing = render(exe, base_png, "osmesa", args, may_be_missing=True)
    if missing:
        print(f"osmesa: skipped, it cannot be loaded here ({missing}); egl is the headless default")
        base, base_png = "egl", os.path.join(tmp, "egl.png")
        if render(exe, base_png, "egl", args, may_be_missing=True):
            print("SKIP: neither osmesa nor egl opens here")
            return SKIP

    again = os.path.join(tmp, f"{base}2.png")
    render(exe, again, base, args)
    if open(base_png, "rb").read() != open(again, "rb").read():
        print(f"FAIL: two {base} renders of the same frame differ")
        ok = False
    one_thread = os.path.join(tmp, f"{base}1.png")
    render(exe, one_thread, base, args, env={**os.environ, "LP_NUM_THREADS": "1"})
    if open(base_png, "rb").read() != open(one_thread, "rb").read():
        print("FAIL: the frame with LP_NUM_THREADS=1 differs")
        ok = False

    if base == "osmesa":
        egl = os.path.join(tmp, "egl.png")
        render(exe, egl, "egl", args)
        ok &= same_within_1lsb(base_png, egl, "egl against osmesa")

    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        print("FAIL: xvfb-run is missing (the quick start installs xvfb): the window path is untested")
        return 1
    glfw = os.path.join(tmp, "glfw.png")
    env = window_env()
    render(exe, glfw, "glfw", args, env=env, wrapper=xvfb_command())
    ok &= same_within_1lsb(base_png, glfw, f"glfw (Xvfb window) against {base}")
    if ok:
        shutil.rmtree(tmp)
    print("backends:", "ok" if ok else f"FAILED (images kept in {tmp})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
