#!/usr/bin/env python3
"""Every texture read of the scene is BL_TEXTURE(sampler, coordinates) (docs/DESIGN.md, section 6),
so that each of a supersampled frame's samples reads it at its own footprint: natively through the
textures' own LOD bias, on WebGL 2 through the bias BL_TEXTURE passes.

  texture_reads.py REPOSITORY

Scans every GLSL source (the *.glsl files and the GLSL held in C strings): a bare texture() call is
allowed only for the samplers named here, which read the frame itself, a pixel of the output for a
pixel (no mip chain, and no footprint of the scene's to honour), each with its reason."""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

root = os.path.abspath(sys.argv[1])
# sampler: why it reads the output's pixels, not the scene's textures
FRAME_READS = {
    "u_reflection": "01's reflection, rendered into a texture of the output's size and read a pixel a pixel",
    "u_source": "07's upscale of the resized frame: a filter of the output, drawn in output pixels",
}
HARNESS = os.path.join("common", "harness", "shaders")  # the harness's own: the bench's fill, the views


def calls(text):
    """(sampler, argument count) of each texture( call, nested parentheses counted."""
    for m in re.finditer(r"\btexture\(", text):
        depth, k, args, start = 1, m.end(), [], m.end()
        while depth:
            c = text[k]
            if c in "([":
                depth += 1
            elif c in ")]":
                depth -= 1
            elif c == "," and depth == 1:
                args.append(text[start:k])
                start = k + 1
            k += 1
        args.append(text[start:k - 1])
        yield args[0].strip(), [a.strip() for a in args]


checked = scene_reads = 0
for folder, dirs, files in os.walk(root):
    dirs[:] = [d for d in dirs if not d.startswith((".", "build"))]
    rel = os.path.relpath(folder, root)
    if rel.startswith(HARNESS) or rel.startswith("tests"):
        continue
    for name in files:
        path = os.path.join(folder, name)
        if name.endswith(".glsl"):
            text = open(path).read()
        elif name == "shader.c" and rel == os.path.join("common", "kit"):
            continue  # the loader, where BL_TEXTURE itself is defined
        elif name.endswith(".c"):  # GLSL in C strings: the literals' contents
            text = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', open(path).read()))
            if "texture(" not in text:
                continue
        else:
            continue
        text = re.sub(r"//[^\n]*", "", text)
        for sampler, args in calls(text):
            checked += 1
            ok = sampler in FRAME_READS
            report(ok, f"{os.path.relpath(path, root)}: texture({', '.join(args)})" +
                   ("" if ok else ": a scene texture read not through BL_TEXTURE"))
        scene_reads += len(re.findall(r"\bBL_TEXTURE\(", text))
report(scene_reads >= 20, f"{scene_reads} scene reads through BL_TEXTURE, {checked} bare reads checked")
finish()
