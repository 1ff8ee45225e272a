#!/usr/bin/python3
"""scripts/plot.py on the committed bench JSON (report/, which the tutorials' plots come from): every
kind writes a valid SVG and PNG (parsed by an XML parser and decoded by Pillow, of a plot's size),
the same bytes twice (dvr); bad input is one line on stderr, a non-zero exit and no file.

  plot_test.py REPO_ROOT"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

root = sys.argv[1]
plot = os.path.join(root, "scripts", "plot.py")
tmp = tempfile.mkdtemp(prefix="bl-plot-")


def run(*args):
    return subprocess.run([plot, *args], capture_output=True, text=True, timeout=120)


report_dir = os.path.join(root, "report")
cases = {
    "speed_error": sorted(glob.glob(os.path.join(report_dir, "0*.json"))) + [os.path.join(report_dir, "99_full_scene.json")],
    "fresnel": [os.path.join(report_dir, "02_fresnel_water.json")],
    "dvr": [os.path.join(report_dir, "07_dvr.json")],
    "budget": [os.path.join(report_dir, "99_full_scene.json")],
    "lod": [os.path.join(report_dir, "99_full_scene.json")],
    # The diagrams read nothing; an inset and the fade read the tutorials' committed images.
    "mirror_diagram": [],
    "tangent_diagram": [],
    "inset": [os.path.join(root, "01_reflection", "images", f"crossing_{m}.png") for m in ("depth", "reference")]
    + ["--box", "168,175,228,213", "--labels", "depth,reference", "--difference"],
}
for kind, inputs in cases.items():
    svg, png = os.path.join(tmp, f"{kind}.svg"), os.path.join(tmp, f"{kind}.png")
    r = run(kind, *inputs, "-o", svg, "-o", png)
    report(r.returncode == 0, f"{kind} from {len(inputs)} bench JSON: exit {r.returncode} {r.stderr.strip()[-200:]}")
    if r.returncode:
        continue
    try:
        tag = ET.parse(svg).getroot().tag
        report(tag.endswith("svg"), f"{kind}.svg parses, root <{tag.split('}')[-1]}>")
    except ET.ParseError as e:
        report(False, f"{kind}.svg: {e}")
    with Image.open(png) as image:
        image.verify()
    with Image.open(png) as image:
        image.load()
        report(image.format == "PNG" and image.width >= 400 and image.height >= 200 and len(image.getcolors(1 << 16) or range(999)) > 8,
               f"{kind}.png decodes: {image.width}x{image.height}, not blank")
    if kind == "dvr":  # no date or random id in the file (one kind: each run costs a second)
        again = os.path.join(tmp, f"{kind}-again.svg")
        run(kind, *inputs, "-o", again)
        report(open(svg, "rb").read() == open(again, "rb").read(), f"{kind}.svg: the same bytes twice")

# The fade: four frames and the HUD line each run printed (made here, as 04's images/commands.txt does).
fade_frames = []
for t in range(2):
    frame = os.path.join(tmp, f"fade_{t}.png")
    shutil.copy(os.path.join(root, "04_lightmap_add", "images", "steps", "01_base_total.png"), frame)
    open(os.path.join(tmp, f"fade_{t}.txt"), "w").write(
        f"04_lightmap_add: backend x\n04_lightmap_add: HUD: fades at {t}.00 s: floor 0.50 ceiling 0.9{t} "
        "side walls 0.79 back wall 0.21 picture 0.02\n")
    fade_frames.append(frame)
r = run("fade", *fade_frames, "-o", os.path.join(tmp, "fade.svg"))
svg_text = open(os.path.join(tmp, "fade.svg")).read() if r.returncode == 0 else ""
report(r.returncode == 0 and "t = 1 s: the ceiling at 0.91" in svg_text,  # matplotlib keeps each text as a comment
       f"fade from 2 frames: exit {r.returncode} {r.stderr.strip()[-200:]}, the peak of each named from its line")

# Bad input: one line, non-zero, nothing written.
not_json = os.path.join(tmp, "not.json")
open(not_json, "w").write("{ not json")
no_sweep = os.path.join(tmp, "99-no-sweep.json")  # 99's bench run without --method all's sweep
run99 = json.load(open(cases["lod"][0]))
run99["methods"] = [m for m in run99["methods"] if "sweep" not in m]
json.dump(run99, open(no_sweep, "w"))
out = os.path.join(tmp, "bad.svg")
for label, args in [("not JSON", ["dvr", not_json]),
                    ("another sample's bench", ["fresnel", cases["dvr"][0]]),
                    ("no budget in it", ["budget", cases["dvr"][0]]),
                    ("lod: another sample's bench", ["lod", cases["dvr"][0]]),
                    ("lod: no --lod-error sweep", ["lod", no_sweep]),
                    ("a missing file", ["dvr", os.path.join(tmp, "missing.json")]),
                    ("an unknown format", ["dvr", cases["dvr"][0], "-o", os.path.join(tmp, "x.bmp")]),
                    ("emboss_1d: no step directory", ["emboss_1d", tmp, "--row", "1"]),
                    ("emboss_1d: no --row", ["emboss_1d", tmp]),
                    ("emboss_1d: bad --columns", ["emboss_1d", tmp, "--row", "1", "--columns", "9:3"]),
                    ("a diagram given a file", ["mirror_diagram", not_json]),
                    ("inset: one image", ["inset", fade_frames[0], "--box", "0,0,4,4"]),
                    ("inset: a box outside", ["inset", *fade_frames, "--box", "0,0,4000,4"]),
                    ("inset: no box", ["inset", *fade_frames]),
                    ("inset: not an image", ["inset", not_json, fade_frames[0], "--box", "0,0,4,4"]),
                    ("fade: no HUD line", ["fade", cases["inset"][0]])]:
    if "-o" not in args:
        args = args + ["-o", out]
    r = run(*args)
    lines = r.stderr.strip().splitlines()
    report(r.returncode != 0 and len(lines) == 1 and not os.path.exists(out) and not glob.glob(os.path.join(tmp, "*.tmp*")),
           f"{label}: exit {r.returncode}, {lines[-1:] if lines else 'nothing'}")

finish()
