"""Minimal readers for the images the tests look at, independent of the code under test:
8-bit PNG (pure Python: zlib and the five row filters) and, through OpenImageIO's oiiotool,
float EXR. Pixels come back as flat lists of floats in [0, 1] (EXR: as stored), rows top down."""
import struct
import subprocess
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, width = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or interlace != 0:
                raise ValueError(f"{path}: only 8-bit, non-interlaced PNG is supported")
            channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    out = bytearray(stride * height)
    prev = bytearray(stride)
    for y in range(height):
        ftype = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if ftype == 1:
                row[i] = (row[i] + a) & 255
            elif ftype == 2:
                row[i] = (row[i] + b) & 255
            elif ftype == 3:
                row[i] = (row[i] + ((a + b) >> 1)) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out[y * stride:(y + 1) * stride] = row
        prev = row
    return width, height, channels, [v / 255.0 for v in out]


def read_exr(path):
    """Float pixels through oiiotool --dumpdata (small test images only)."""
    text = subprocess.run(["oiiotool", "--dumpdata:empty=1", path], check=True,
                          capture_output=True, text=True).stdout
    width = height = channels = None
    values = []
    for line in text.splitlines():
        line = line.strip()
        if " x " in line and "channel" in line and width is None:
            dims = line.split(":", 1)[1].split(",")[0].split("x")
            width, height = int(dims[0]), int(dims[1])
            channels = int(line.split(",")[1].split()[0])
        elif line.startswith("Pixel ("):
            values.extend(float(v) for v in line.split(":", 1)[1].split())
    return width, height, channels, values


def read_image(path):
    return read_exr(path) if path.lower().endswith(".exr") else read_png(path)
