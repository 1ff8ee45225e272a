#!/usr/bin/env python3
"""Nothing lost, nothing lied about: what a run writes, and what it reads, under faults.

  file_faults.py SAMPLE_BIN_DIR

- a full disk (a 64 KiB tmpfs): every writer (each --out format, the GIF animation, --step,
  --bench-json) exits 1 with one line, keeps an existing file of that name as it was, and leaves no
  temporary file; every sample's --out too;
- a target that is a symbolic link is replaced by a plain file; the file it pointed at is untouched;
- SIGINT and SIGTERM during a GIF and during --step: the process ends with the signal, and no
  temporary file, step file or step directory is left;
- a failed run takes back the step directory it made, every level of it;
- a failed write to standard output fails the run (exit 1, one line);
- an animation's frames are streamed: 300 frames take about the memory of 50;
- EXR and TIFF outputs are byte-identical between runs (no time of writing in them);
- a single-channel reference compares as grey; one whose channels are no colour is refused;
- formats without alpha (ppm, pnm, hdr) take the frame's RGB;
- images read: a progressive JPEG of hundreds of scans is refused, one of ten reads; a reference of
  the wrong size is refused from its header (a PNG whose header says 8192x8192 and whose data is
  garbage gets the size message, not a decoder's); a valid EXR with a header over 1 MiB reads;
  slices wider than the 3D texture limit get one line naming GL_MAX_3D_TEXTURE_SIZE.
Exits 77 (skipped) only when no tmpfs can be mounted here, after running everything else."""
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, report  # noqa: E402

bin_dir = sys.argv[1]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAMPLES = ["01_reflection", "02_fresnel_water", "03_lightmap", "04_lightmap_add", "05_bumpmap", "06_texture3d",
           "07_dvr", "08_flybox", "99_full_scene"]
tmp = tempfile.mkdtemp(prefix="bl-files-")


def exe(name):
    return os.path.join(bin_dir, name)


def run(sample, *args, **kw):
    return subprocess.run([exe(sample), "--headless", *args], capture_output=True, text=True, timeout=120, **kw)


def one_line(r):
    return [x for x in r.stderr.splitlines() if x.strip()]


def temporaries(d):
    return [f for f in os.listdir(d) if f.startswith(".bl-tmp") or f.startswith(".tmp")]


# --- a full disk ---
full = os.path.join(tmp, "full")
os.mkdir(full)
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", full], capture_output=True).returncode == 0
if mounted:
    try:
        def fill_disk():
            try:
                with open(os.path.join(full, "filler"), "wb") as f:
                    while True:
                        f.write(b"\0" * 1024)
                        f.flush()
            except OSError:  # full, as wanted
                pass

        def full_disk_case(label, sample, target, *args, fill=False):
            with open(target, "wb") as f:
                f.write(b"precious")
            if fill:  # leave too little for anything
                fill_disk()
            r = run(sample, *args)
            if fill and os.path.exists(os.path.join(full, "filler")):
                os.remove(os.path.join(full, "filler"))
            lines = one_line(r)
            kept = open(target, "rb").read() == b"precious"
            left = temporaries(os.path.dirname(target))
            if fill:
                left = [f for f in left if f != "filler"]
            report(r.returncode == 1 and len(lines) == 1 and kept and not left and "No space left" in r.stderr,
                   f"full disk, {label}: exit {r.returncode}, kept {kept}, left {left}: {lines[:1]}")
            os.remove(target)

        for ext in ["png", "exr", "tif", "jpg", "bmp", "tga", "jp2", "webp", "ppm", "hdr", "dpx"]:
            target = os.path.join(full, f"x.{ext}")
            # A lossy WebP of the frame fits in the 64 KiB: the disk is filled first.
            full_disk_case(f"01 --out .{ext}", "01_reflection", target, "--size", "640x480", "--out", target,
                           fill=ext == "webp")
        # SGI: OpenImageIO 2.4 writes it through a file of its own (no failed write reported: refused
        # up front), 2.5 through ours (each write checked): either answer, never a silent hole.
        probe = os.path.join(tmp, "probe.sgi")
        r = run("01_reflection", "--size", "32x24", "--out", probe)
        if r.returncode == 2:
            report("cannot report a failed write" in r.stderr and not os.path.exists(probe),
                   f"--out .sgi refused by this OpenImageIO: {one_line(r)[:1]}")
        else:
            report(r.returncode == 0 and os.path.getsize(probe) > 0, f"--out .sgi written: exit {r.returncode}")
            target = os.path.join(full, "x.sgi")
            full_disk_case("01 --out .sgi", "01_reflection", target, "--size", "640x480", "--out", target)
        # A full disk for --out fails the run at its end: the step directory beside it, elsewhere,
        # keeps the previous run's files byte for byte.
        steps = os.path.join(tmp, "steps-kept")
        run("01_reflection", "--size", "64x36", "--step", steps)
        steps_before = {f: open(os.path.join(steps, f), "rb").read() for f in os.listdir(steps)}
        target = os.path.join(full, "x.png")
        r = run("01_reflection", "--size", "640x480", "--time", "3", "--step", steps, "--out", target)
        steps_after = {f: open(os.path.join(steps, f), "rb").read() for f in os.listdir(steps)}
        report(r.returncode == 1 and steps_after == steps_before and not os.path.exists(target),
               f"full disk for --out: exit {r.returncode}, the step directory kept whole ({len(steps_after)} files)")
        gif = os.path.join(full, "x.gif")
        full_disk_case("99 --tour --out .gif", "99_full_scene", gif, "--size", "160x120", "--frames", "30", "--tour",
                       "--out", gif)
        json_path = os.path.join(full, "b.json")
        full_disk_case("01 --bench-json", "01_reflection", json_path, "--size", "32x24", "--bench", "--method",
                       "all", "--bench-warmup", "0", "--bench-frames", "1", "--bench-json", json_path, fill=True)
        for sample in SAMPLES:
            target = os.path.join(full, "frame.png")
            full_disk_case(f"{sample} --out .png", sample, target, "--size", "160x120", "--out", target, fill=True)
        step = os.path.join(full, "step", "deep")
        r = run("01_reflection", "--size", "320x240", "--step", step)
        report(r.returncode == 1 and len(one_line(r)) == 1 and not os.listdir(full),
               f"full disk, --step: exit {r.returncode}, left {os.listdir(full)}: {one_line(r)[:1]}")
    finally:
        subprocess.run(["umount", full])
else:
    print("not run: the full-disk cases (no tmpfs can be mounted here)")

# --- a target that is a symbolic link ---
victim, link = os.path.join(tmp, "victim.png"), os.path.join(tmp, "link.png")
with open(victim, "wb") as f:
    f.write(b"victim")
os.symlink(victim, link)
r = run("01_reflection", "--size", "32x24", "--out", link)
report(r.returncode == 0 and not os.path.islink(link) and os.path.isfile(link) and open(victim, "rb").read() == b"victim",
       f"--out over a symbolic link: a plain file now ({not os.path.islink(link)}), the file it named untouched")

# --- signals ---
for sig in (signal.SIGINT, signal.SIGTERM):
    for label, args in [("a GIF", ["--frames", "100000", "--out", os.path.join(tmp, "sig", "x.gif")]),
                        ("--step", ["--frames", "100000", "--step", os.path.join(tmp, "sig", "steps", "a")])]:
        os.makedirs(os.path.join(tmp, "sig"), exist_ok=True)
        p = subprocess.Popen([exe("01_reflection"), "--headless", "--size", "96x54", *args], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        time.sleep(0.7)
        p.send_signal(sig)
        status = p.wait(timeout=30)
        left = os.listdir(os.path.join(tmp, "sig"))
        report(status == -sig and not left, f"{sig.name} during {label}: ended by it ({status}), left {left}")

# --- a failed run takes back its step directory ---
deep = os.path.join(tmp, "made", "a", "b")
r = run("01_reflection", "--size", "32x24", "--step", deep, "--compare", os.path.join(tmp, "missing.png"))
report(r.returncode == 1 and not os.path.exists(os.path.join(tmp, "made")),
       f"--step a/b with a missing --compare: exit {r.returncode}, the directories gone: "
       f"{not os.path.exists(os.path.join(tmp, 'made'))}")
r = run("01_reflection", "--size", "32x24", "--step", deep, "--out", os.path.join(tmp, "nodir", "x.png"))
report(r.returncode == 2 and not os.path.exists(os.path.join(tmp, "made")),
       f"--step a/b with a bad --out: exit {r.returncode}, every level gone")

# --- standard output ---
with open("/dev/full", "w") as devfull:
    r = subprocess.run([exe("08_flybox"), "--headless", "--size", "32x24", "--frames", "3", "--print-state"],
                       stdout=devfull, stderr=subprocess.PIPE, text=True, timeout=60)
report(r.returncode == 1 and len(one_line(r)) == 1 and "standard output" in r.stderr,
       f"--print-state >/dev/full: exit {r.returncode}: {one_line(r)[:1]}")


# --- an animation is streamed ---
def peak_kib(frames):
    out = os.path.join(tmp, f"stream{frames}.gif")
    code = (f"import resource, subprocess, sys; r = subprocess.run([{exe('01_reflection')!r}, '--headless', '--size', "
            f"'160x120', '--frames', '{frames}', '--out', {out!r}], capture_output=True); "
            f"print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    # Under AddressSanitizer freed blocks wait in a quarantine (256 MB by default), which would look
    # like frames held: without it the measure is the program's own.
    env = dict(os.environ, ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":quarantine_size_mb=0")
    status, kib = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                                 env=env).stdout.split()
    return int(status), int(kib)


(s50, k50), (s300, k300) = peak_kib(50), peak_kib(300)
# Held whole, 250 more frames would take 250 x 160 x 120 x 16 bytes, some 77 MB.
report(s50 == 0 and s300 == 0 and k300 - k50 < 25 * 1024,
       f"a GIF of 300 frames peaks at {k300 // 1024} MB, of 50 at {k50 // 1024} MB")

# --- byte-identical outputs ---
for ext in ["exr", "tif"]:
    a, b = os.path.join(tmp, f"a.{ext}"), os.path.join(tmp, f"b.{ext}")
    run("01_reflection", "--size", "32x24", "--out", a)
    time.sleep(1.1)
    run("01_reflection", "--size", "32x24", "--out", b)
    report(open(a, "rb").read() == open(b, "rb").read(), f".{ext} twice, a second apart: the same bytes")

# --- images read ---
frame = os.path.join(tmp, "frame.png")
run("01_reflection", "--size", "64x48", "--out", frame)
progressive = os.path.join(tmp, "progressive.jpg")
subprocess.run(["oiiotool", frame, "--ch", "R,G,B", "--attrib", "jpeg:progressive", "1", "-o", progressive], check=True)
data = open(progressive, "rb").read()
at, last_scan = 2, None
while at < len(data) and data[at + 1] != 0xd9:
    length = data[at + 2] << 8 | data[at + 3]
    start, at = at, at + 2 + length
    if data[start + 1] == 0xda:
        while not (data[at] == 0xff and data[at + 1] != 0 and not 0xd0 <= data[at + 1] <= 0xd7):
            at += 1
        last_scan = data[start:at]
bomb = os.path.join(tmp, "bomb.jpg")
with open(bomb, "wb") as f:
    f.write(data[:at] + last_scan * 300 + data[at:])
r = run("01_reflection", "--size", "64x48", "--compare", progressive)
report(r.returncode == 0 and "psnr=" in r.stdout, f"a progressive JPEG of ten scans compares: {r.stdout.strip()}")
r = run("01_reflection", "--size", "64x48", "--compare", bomb)
report(r.returncode == 1 and len(one_line(r)) == 1 and "scans" in r.stderr, f"a JPEG of 310 scans: {one_line(r)[:1]}")
r = run("06_texture3d", "--size", "64x48", "--slices", bomb)
report(r.returncode == 1 and len(one_line(r)) == 1 and "scans" in r.stderr, f"--slices, the same: {one_line(r)[:1]}")

import struct, zlib  # noqa: E402,E401


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)


huge = os.path.join(tmp, "huge.png")
with open(huge, "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 8192, 8192, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", b"garbage, never decoded") + chunk(b"IEND", b""))
r = run("01_reflection", "--size", "160x120", "--compare", huge)
report(r.returncode == 1 and "is 8192x8192, the frame is 160x120" in r.stderr and len(one_line(r)) == 1,
       f"an 8192x8192 reference against 160x120, from its header: {one_line(r)[:1]}")

# A decompression bomb: a 64x64 header whose data inflates to 200 MiB stops at the header's size, in
# one line (before, it was taken: stb_image grew its buffer to whatever the data held); a chunk whose
# CRC is wrong is a damaged file, as a slice too.
bomb_png = os.path.join(tmp, "bomb.png")
with open(bomb_png, "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 64, 64, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(bytes(200 << 20), 9)) + chunk(b"IEND", b""))
for label, args in [("--compare", ["01_reflection", "--size", "64x64", "--compare", bomb_png]),
                    ("--slices", ["06_texture3d", "--size", "64x48", "--slices", bomb_png])]:
    r = subprocess.run([exe(args[0]), "--headless", *args[1:]], capture_output=True, text=True, timeout=120)
    report(r.returncode == 1 and len(one_line(r)) == 1 and "decompression bomb" in r.stderr,
           f"a PNG bomb (64x64 inflating to 200 MiB) as {label}: {one_line(r)[:1]}")
slice_png = os.path.join(ROOT, "06_texture3d", "slices", "slice_1.png")
damaged = os.path.join(tmp, "damaged.png")
data = bytearray(open(slice_png, "rb").read())
data[41] ^= 0x01  # a byte inside the first chunk after IHDR, its CRC left as it was
open(damaged, "wb").write(bytes(data))
r = run("06_texture3d", "--size", "64x48", "--slices", damaged, damaged, damaged, damaged)
report(r.returncode == 1 and len(one_line(r)) == 1 and "CRC" in r.stderr, f"a slice with a wrong CRC: {one_line(r)[:1]}")

# A FIFO as an input is refused, not waited on (its open would block until a writer came).
fifo = os.path.join(tmp, "fifo.png")
os.mkfifo(fifo)
for label, args in [("06 --slices", ["06_texture3d", "--size", "64x48", "--slices", fifo]),
                    ("99 --slices", ["99_full_scene", "--size", "64x48", "--slices", fifo]),
                    ("01 --compare", ["01_reflection", "--size", "64x48", "--compare", fifo])]:
    try:
        r = subprocess.run([exe(args[0]), "--headless", *args[1:]], capture_output=True, text=True, timeout=30)
        report(r.returncode == 1 and len(one_line(r)) == 1 and "not a regular file" in r.stderr,
               f"a FIFO as {label}: {one_line(r)[:1]}")
    except subprocess.TimeoutExpired:
        report(False, f"a FIFO as {label}: the run waited on it (30 s)")

# An animated GIF leaves nothing in ImageMagick's temporary folder (its pixel cache stays in memory).
magick_tmp = os.path.join(tmp, "magick-tmp")
os.mkdir(magick_tmp)
r = subprocess.run([exe("07_dvr"), "--headless", "--size", "320x180", "--frames", "2", "--out", os.path.join(tmp, "a.gif")],
                   capture_output=True, text=True, timeout=120,
                   env={**os.environ, "MAGICK_TEMPORARY_PATH": magick_tmp, "TMPDIR": magick_tmp})
report(r.returncode == 0 and not os.listdir(magick_tmp), f"a GIF: exit {r.returncode}, ImageMagick's temporary folder "
       f"holds {os.listdir(magick_tmp)}")

# The module override loads only a file of this build (its constructor would run at dlopen): one
# elsewhere is a run-time failure, in one line, and nothing of it runs.
evil = os.path.join(tmp, "libbl_oiio.so")
shutil.copyfile(os.path.join(bin_dir, "..", "lib", "libbl_oiio.so"), evil)
r = subprocess.run([exe("01_reflection"), "--headless", "--size", "64x48", "--out", os.path.join(tmp, "x.tif")],
                   capture_output=True, text=True, timeout=60, env={**os.environ, "BL_OIIO_MODULE": evil})
report(r.returncode == 1 and len(one_line(r)) == 1 and "not a file of this build" in r.stderr
       and not os.path.exists(os.path.join(tmp, "x.tif")), f"BL_OIIO_MODULE outside the build: {one_line(r)[:1]}")

exr, big_exr = os.path.join(tmp, "frame.exr"), os.path.join(tmp, "big_header.exr")
run("01_reflection", "--size", "64x48", "--out", exr)
padding = [arg for k in range(12) for arg in ("--attrib", f"bumplogo:padding{k}", "x" * 100000)]  # 128 KiB an argument
subprocess.run(["oiiotool", exr, *padding, "-o", big_exr], check=True)
r = run("01_reflection", "--size", "64x48", "--compare", big_exr)
report(r.returncode == 0 and os.path.getsize(big_exr) > (1 << 20) and "psnr=inf" in r.stdout,
       f"an EXR with a {os.path.getsize(big_exr) >> 20} MiB header reads: {r.stdout.strip() or one_line(r)[:1]}")

# One channel compares as grey (R = G = B), never against red alone; a channel that is no colour is
# refused, naming what the file has.
red_only, red_alpha, z_only, y_only = (os.path.join(tmp, n) for n in ("red.png", "red_alpha.png", "z.exr", "y.exr"))
subprocess.run(["oiiotool", frame, "--ch", "R", "-o", red_only], check=True)
subprocess.run(["oiiotool", frame, "--ch", "R,A", "-o", red_alpha], check=True)
subprocess.run(["oiiotool", exr, "--ch", "Z=R", "-o", z_only], check=True)
subprocess.run(["oiiotool", exr, "--ch", "Y=R", "-o", y_only], check=True)
for ref in (red_only, red_alpha, y_only):
    r = run("01_reflection", "--size", "64x48", "--compare", ref)
    rmse = float(r.stdout.split("rmse=")[1].split()[0]) if "rmse=" in r.stdout else 0
    report(r.returncode == 0 and rmse > 0.01, f"{os.path.basename(ref)}, the frame's red as grey: rmse {rmse} (not 0)")
r = run("01_reflection", "--size", "64x48", "--compare", z_only)
report(r.returncode == 1 and len(one_line(r)) == 1 and "(Z)" in r.stderr, f"a Z-only EXR: {one_line(r)[:1]}")

# Formats without alpha take the frame's RGB, checked before rendering like any other.
for ext in ["ppm", "pnm", "hdr"]:
    target = os.path.join(tmp, f"rgb.{ext}")
    r = run("01_reflection", "--size", "32x24", "--out", target)
    info = subprocess.run(["oiiotool", "--info", target], capture_output=True, text=True).stdout
    report(r.returncode == 0 and "32 x   24, 3 channel" in info, f"--out .{ext}: exit {r.returncode}, {info.strip()}")

wide = os.path.join(tmp, "wide.png")
subprocess.run(["oiiotool", "--create", "8192x4", "3", "-o", wide], check=True)
r = run("06_texture3d", "--size", "32x24", "--slices", wide)
report(r.returncode == 1 and len(one_line(r)) == 1 and "GL_MAX_3D_TEXTURE_SIZE" in r.stderr,
       f"a slice 8192 wide: {one_line(r)[:1]}")
import caselib  # noqa: E402
if not mounted and not caselib.failed:
    print("skipped: the full-disk cases need a tmpfs (mount -t tmpfs), which this machine does not allow")
    sys.exit(77)
finish()
