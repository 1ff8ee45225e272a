"""What every cases script shares: report(ok, text) prints ok/FAIL and counts, finish() prints the
summary and exits with the status."""
import atexit
import os
import re
import shutil
import sys
import tempfile

failed = 0


def report(ok, text):
    global failed
    failed += not ok
    print(f"{'ok' if ok else 'FAIL'}: {text}")


def finish():
    print(f"{'FAILED' if failed else 'all passed'} ({failed} failures)")
    sys.exit(1 if failed else 0)


# A window under Xvfb. xvfb-run gives GLFW a display of its own; the environment drops the caller's
# display and gives the window system a runtime directory of its own (the XDG base directory
# specification's: private to the user, mode 0700), which GLFW 3.4 and the window system's
# libraries look for and complain of on stderr when it is missing.
XVFB_ARGS = ("-a", "-s", "-screen 0 1024x768x24")


_runtime_dir = []


def window_env(**extra):
    if not _runtime_dir:
        _runtime_dir.append(tempfile.mkdtemp(prefix="bl-xdg-"))  # mkdtemp makes it 0700
        atexit.register(shutil.rmtree, _runtime_dir[0], True)
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["XDG_RUNTIME_DIR"] = _runtime_dir[0]
    env.update(extra)
    return env


def xvfb_command(*cmd):
    return [shutil.which("xvfb-run"), *XVFB_ARGS, *cmd]


# Every line the samples write on stderr begins with one of these (the sample's name, or the part
# that speaks: a backend, the input, GL's debug output); a line without one is a library's, and a
# test that reads stderr judges only ours.
OURS = re.compile(r"^(\d\d_\w+|bumplogo|glfw|egl|osmesa|gamepad|flybox|--\w[\w-]*): |^GL debug ")


def our_lines(stderr):
    """The stderr lines the program wrote, without blank lines and without a library's lines."""
    return [line for line in stderr.splitlines() if OURS.match(line)]


def library_lines(stderr):
    return [line for line in stderr.splitlines() if line.strip() and not OURS.match(line)]
