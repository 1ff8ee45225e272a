#!/usr/bin/env python3
"""Bad usage: every case exits with its status (2 usage, 1 run time), prints exactly one line on
stderr, creates no output file, no directory and no temporary file, and leaves an existing one
untouched.

  bad_usage.py EXE [--case "STATUS ARG ..."]...   (the sample's own cases, beside the common ones)"""
import os
import shlex
import struct
import subprocess
import sys
import tempfile
import zlib


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)


def main():
    exe, extra = sys.argv[1], []
    rest = sys.argv[2:]
    while rest:
        if rest[0] != "--case" or len(rest) < 2:
            sys.exit("usage: bad_usage.py EXE [--case 'STATUS ARG ...']...")
        status, *args = shlex.split(rest[1])
        extra.append((int(status), args))
        rest = rest[2:]
    tmp = tempfile.mkdtemp(prefix="bl-usage-")
    out = os.path.join(tmp, "out.png")
    keep = os.path.join(tmp, "keep.png")
    with open(keep, "wb") as f:
        f.write(b"precious")
    corrupt = os.path.join(tmp, "corrupt.png")
    with open(corrupt, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\nthis is not a png")
    long_name = os.path.join(tmp, "n" * 300 + ".png")
    huge = os.path.join(tmp, "huge.png")  # a header of 8192x8192 and no image: refused by its size
    with open(huge, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 8192, 8192, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", b"never decoded") + chunk(b"IEND", b""))
    report = os.path.join(tmp, "report.json")
    # The default method's passes, for the --blend cases: its first, and its last after --pass 1.
    listed = subprocess.run([exe, "--list-passes"], capture_output=True, text=True).stdout.split("\n\n")[0]
    passes = [line.split()[1] for line in listed.splitlines()[1:] if line.strip()]
    first, last = passes[0], passes[-1]
    blend_cases = [  # a --blend that would change less than it says, or nothing
        (2, ["--blend", ""]),
        (2, ["--blend", f"{first}=add:one:one:one"]),
        (2, ["--blend", f"{first}=add:one:one:"]),
        (2, ["--blend", f"{first}=add:one:one,"]),
        (2, ["--blend", f"{first}=add:one:one,{first}=add:one:zero"]),
        *([(2, ["--pass", "1", "--blend", f"{last}=add:one:one"])] if len(passes) > 1 else []),
    ]
    cases = [
        (2, ["--no-such-option"]),
        (2, ["--size", "0x0"]),
        (2, ["--size", "100000x100000"]),
        (2, ["--size", "640"]),
        (2, ["--size", "640x-1"]),
        (2, ["--frames", "-1"]),
        (2, ["--frames", "0"]),
        (2, ["--frames", "1.5"]),
        (2, ["--frames"]),
        (2, ["--time", "nan"]),
        (2, ["--time", "inf"]),
        (2, ["--time", ""]),
        (2, ["--eye", "1,2"]),
        (2, ["--eye", "1,2,nan"]),
        (2, ["--eye", "1,1,1", "--look", "1,1,1"]),
        (2, ["--method", "nosuch"]),
        (2, ["--method", "all"]),
        (2, ["--pass", "nosuch"]),
        (2, ["--pass", "0"]),
        (2, ["--pass", "99"]),
        (2, ["--backend", "vulkan"]),
        (2, ["--size", "64x64", "--size", "32x32"]),
        (2, ["--bench-frames", "3"]),
        (2, ["--headless=yes"]),
        (2, ["stray"]),
        (2, ["--out", os.path.join(tmp, "missing", "x.png")]),
        # A file option whose value is the next option: a missing value, not a file named so.
        (2, ["--compare", "--out", os.path.join(tmp, "x.png")]),
        (2, ["--out", "--step", os.path.join(tmp, "steps")]),
        # Animations whose frames could not be made: a GIF frame past ImageMagick's memory (its pixel
        # cache would go to disk, taking minutes; 8192x8192 is past both Debian 12's 256 MiB and
        # Debian 13's 1 GiB policy), a WebP held in memory past its budget.
        (2, ["--size", "8192x8192", "--out", os.path.join(tmp, "big.gif")]),
        (2, ["--size", "1280x720", "--frames", "1000000", "--out", os.path.join(tmp, "long.webp")]),
        (2, ["--out", tmp]),
        (2, ["--out", os.path.join(tmp, "x.nosuchformat")]),
        (2, ["--out", "/dev/null"]),
        (2, ["--step", os.path.join(keep, "sub")]),
        (1, ["--compare", os.path.join(tmp, "missing.png")]),
        (1, ["--compare", corrupt]),
        (1, ["--compare", tmp]),
        (1, ["--compare", huge]),
        # An output that is an input, or another output.
        (2, ["--out", keep, "--compare", keep]),
        (2, ["--out", os.path.join(tmp, ".", "keep.png"), "--compare", keep]),
        (2, ["--bench", "--bench-json", report, "--bench-csv", report]),
        # Formats that cannot take the frame, or whose writer cannot report a failed write (SGI is
        # one in OpenImageIO 2.4 but not in 2.5: file_faults.py takes either answer).
        (2, ["--out", os.path.join(tmp, "x.fits")]),
        (2, ["--size", "300x300", "--out", os.path.join(tmp, "x.ico")]),
        (2, ["--out", long_name]),
        (2, ["--out", os.path.join(tmp, "x.png.tif.exr.nosuch")]),
        # A step directory made for a run that fails: every level taken back.
        (1, ["--step", os.path.join(tmp, "a", "b", "c"), "--compare", os.path.join(tmp, "missing.png")]),
        (2, ["--step", os.path.join(tmp, "a", "b", "c"), "--out", os.path.join(tmp, "missing", "x.png")]),
        # Numbers are decimal; the bench's length is said once, by its own options.
        (2, ["--time", "0x10"]),
        (2, ["--time", "1e"]),
        (2, ["--time", "infinity"]),
        (2, ["--bench", "--bench-frames", "3", "--bench-seconds", "1"]),
        (2, ["--bench", "--frames", "3"]),
        # Multisampling: 1, 2, 4 or 8 samples a pixel, and no more than the GL allows (llvmpipe: 4;
        # softpipe: none); supersampling: N x N frames, N in 1..16, whose passes are no one frame's.
        (2, ["--samples", "0"]),
        (2, ["--samples", "3"]),
        (2, ["--samples", "16"]),
        (2, ["--samples", "4x"]),
        (2, ["--samples", "64"]),
        (2, ["--size", "64x32", "--samples", "4", "--pixel", "64,0"]),
        (2, ["--supersample", "0"]),
        (2, ["--supersample", "17"]),
        (2, ["--supersample", "2", "--step", os.path.join(tmp, "ss")]),
        (2, ["--supersample", "2", "--pixel", "1,1"]),
        # --pixel: whole pixels inside the frame, from the top left.
        (2, ["--size", "64x32", "--pixel", "64,0"]),
        (2, ["--size", "64x32", "--pixel", "0,32"]),
        (2, ["--pixel", "-1,5"]),
        (2, ["--pixel", "1.5,2"]),
        (2, ["--pixel", "3"]),
        (2, ["--pixel", "3,4,5"]),
        (2, ["--pixel", ""]),
        (2, ["--bench", "--pixel", "1,1"]),
        # Headless with nothing to write: it would render for no one.
        (2, []),
        (2, ["--hud", "--frames", "3"]),
        # A slip: one line that names what was meant.
        (2, ["--methd", "x"]),
        (2, ["--blend", "nosuch=add:one:one"]),
        (2, ["--blend", "x"]),
        *blend_cases,
        (2, ["--backend", "osmsa"]),
        (2, ["--"]),
        (2, ["--texture-footprint", "pixel"]),
        (2, ["--supersample", "2", "--texture-footprint", "texel"]),
        *extra,
    ]
    said = {  # what a line must say, where the case is about the words
        (): "nothing to write", ("--hud", "--frames", "3"): "nothing to write",
        ("--methd", "x"): "did you mean --method?", ("--no-such-option",): "unknown option",
        ("--blend", "x"): "PASS=EQUATION:SRC:DST", ("--backend", "osmsa"): "did you mean osmesa?",
        ("--blend", f"{first}=add:one:one:one"): "three fields", ("--blend", f"{first}=add:one:one,"): "empty item",
        ("--blend", f"{first}=add:one:one,{first}=add:one:zero"): "twice",
        ("--pass", "1", "--blend", f"{last}=add:one:one"): "after --pass 1",
        ("--texture-footprint", "pixel"): "--supersample"}
    failures = 0
    for want, args in cases:
        before = set(os.listdir(tmp))
        r = subprocess.run([exe, "--headless", "--size", "32x24", *args] if "--size" not in args
                           else [exe, "--headless", *args], capture_output=True, text=True, timeout=60)
        lines = [line for line in r.stderr.splitlines() if line.strip()]
        after = set(os.listdir(tmp))
        problems = []
        if r.returncode != want:
            problems.append(f"exit {r.returncode}, expected {want}")
        if len(lines) != 1:
            problems.append(f"{len(lines)} lines on stderr")
        if after - before:
            problems.append(f"left files {sorted(after - before)}")
        if open(keep, "rb").read() != b"precious":
            problems.append("damaged an existing file")
        if tuple(args) in said and (not lines or said[tuple(args)] not in lines[0]):
            problems.append(f"the line does not say {said[tuple(args)]!r}")
        if args == ["--"] and lines and "did you mean" in lines[0]:
            problems.append("a bare -- guessed at")
        status = "FAIL" if problems else "ok"
        failures += bool(problems)
        print(f"{status}: {' '.join(args) or '(none)'} -> {r.returncode}: {lines[0] if lines else ''}"
              + (f"  [{'; '.join(problems)}]" if problems else ""))
    # A good run for contrast: the same checks must be able to pass.
    r = subprocess.run([exe, "--headless", "--size", "32x24", "--out", out], capture_output=True, text=True)
    if r.returncode != 0 or not os.path.exists(out) or r.stderr.strip():
        print(f"FAIL: a good run did not write {out}: {r.stderr.strip()}")
        failures += 1
    print(f"{len(cases) + 1 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
