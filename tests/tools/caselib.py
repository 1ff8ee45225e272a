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


# A check that must fail where it must (docs.figures.fails, docs.listings.fails): the checker's
# command, with a scratch copy's path appended, run on a copy that fill(scratch) makes and
# change(scratch) edits; expect None: it must pass, else fail with expect in what it prints.
def checker_on_copy(name, command, fill, change, expect):
    import subprocess
    with tempfile.TemporaryDirectory() as scratch:
        fill(scratch)
        change(scratch)
        r = subprocess.run([*command, scratch], capture_output=True, text=True)
        ok = r.returncode == 0 if expect is None else r.returncode != 0 and expect in r.stdout
        report(ok, f"{name}: exit {r.returncode}" + ("" if ok else f"\n{r.stdout[-2000:]}"))


def edit_in_copy(path, old, new):
    """A change for checker_on_copy: the first match of the regular expression old in path, as new."""
    def change(scratch):
        p = os.path.join(scratch, path)
        text = open(p).read()
        assert re.search(old, text), f"{path} has no {old}: update the test"
        open(p, "w").write(re.sub(old, new, text, count=1))
    return change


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
