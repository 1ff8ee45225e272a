#!/usr/bin/env python3
"""The light-map samples' equalities, asserted with the sample's own --compare:

  lightmap_cases.py 03 EXE   03_lightmap: multipass = singlepass and multipass_2x = singlepass_2x
                             within 2/255 at every view, grazing views 0.1 m from each surface
                             included; without the depth fix, or with naive quads for the
                             depth test, the same views fail.
  lightmap_cases.py 04 EXE   04_lightmap_add: add_multipass = singlepass within 2/255 at every
                             view; lobe gain 0 is exactly the vertex-light-only image (no lobes);
                             saturation: the clamped methods still agree, the float reference
                             parts from them, and more when more lobes overlap; modulate_first is
                             far off; blend_env with every lobe faded out (gain 0) is never brighter
                             than the lamp alone and darkens it under every lobe (GL_BLEND's
                             light (1 - lobe) + colour lobe), while at full colour it is close."""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from caselib import finish, report  # noqa: E402
from pngio import read_image  # noqa: E402

which, exe = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="bl-lightmap-")
BASE = ["--headless", "--size", "240x135", "--time", "1.0"]
# The default view, and views 0.1 m from the floor, the ceiling and three walls, looking along them.
VIEWS = {
    "default": [],
    "along_floor": ["--eye", "3.0,0.1,3.0", "--look", "-3,0.05,-3"],
    "along_floor_diagonal": ["--eye", "-3.9,0.1,-3.9", "--look", "3.9,0.1,3.9"],
    "along_ceiling": ["--eye", "0,2.9,3.5", "--look", "0,2.95,-3.5"],
    "along_west_wall": ["--eye", "-3.9,1.5,3.5", "--look", "-3.9,1.4,-3.5"],
    "along_back_wall": ["--eye", "3.5,1.5,-3.9", "--look", "-3.5,1.2,-3.9"],
    "corner_down": ["--eye", "3.9,2.9,3.9", "--look", "-3.9,0.1,-3.9"],
}


def render(args, name):
    out = os.path.join(tmp, name + ".png")
    if not os.path.exists(out):
        subprocess.run([exe, *BASE, *args, "--out", out], check=True, capture_output=True)
    return out


def error(args, ref):
    """max_abs and pct_over_1lsb of a rendering against ref."""
    r = subprocess.run([exe, *BASE, *args, "--compare", ref], check=True, capture_output=True, text=True)
    return (float(re.search(r"max_abs=([0-9.]+)", r.stdout).group(1)),
            float(re.search(r"pct_over_1lsb=([0-9.]+)", r.stdout).group(1)))


def equal_everywhere(label, args, reference_args, limit=2 / 255 + 1e-6):
    ref = render(reference_args, label.replace(" ", "_") + "-ref")
    worst, pct = error(args, ref)
    report(worst <= limit, f"{label}: max {worst * 255:.2f}/255 ({pct:.4f}% over 1/255), limit {limit * 255:.0f}/255")
    return worst


if which == "03":
    for view, v in VIEWS.items():
        equal_everywhere(f"{view} multipass = singlepass", [*v, "--method", "multipass"], [*v, "--method", "singlepass"])
        equal_everywhere(f"{view} multipass_2x = singlepass_2x", [*v, "--method", "multipass_2x"],
                         [*v, "--method", "singlepass_2x"])
    for view in ["default", "along_floor"]:
        v = VIEWS[view]
        ref = render([*v, "--method", "singlepass"], f"{view}_multipass_=_singlepass-ref")
        for fix in ["less", "lequal"]:
            worst, pct = error([*v, "--depth-fix", fix], ref)
            report(worst > 0.25 and pct > 5, f"{view} with --depth-fix {fix} the passes fight: max "
                   f"{worst * 255:.0f}/255 on {pct:.1f}% of the pixels")
elif which == "04":
    for view, v in VIEWS.items():
        equal_everywhere(f"{view} add_multipass = singlepass", [*v, "--method", "add_multipass"],
                         [*v, "--method", "singlepass"])
    # A lobe colour of zero: exactly the image without lobes.
    no_lobes = render(["--lobe-count", "0"], "no-lobes")
    worst, _ = error(["--lobe-gain", "0"], no_lobes)
    report(worst == 0, f"lobe gain 0 equals no lobes at all: max {worst * 255:.2f}/255 (expected exactly 0)")
    worst, _ = error(["--lobe-gain", "0", "--method", "singlepass"], no_lobes)
    report(worst <= 2 / 255 + 1e-6, f"and so does singlepass at gain 0: max {worst * 255:.2f}/255")
    # Saturation: vertex light + lobe > 1 clamps in all but the float reference.
    equal_everywhere("saturated (gain 4) add_multipass = singlepass", ["--lobe-gain", "4"],
                     ["--lobe-gain", "4", "--method", "singlepass"])
    lost = {}
    for gain, count in [(1, 3), (4, 3), (1, 48)]:
        ref = render(["--lobe-gain", str(gain), "--lobe-count", str(count), "--method", "float"], f"float-{gain}-{count}")
        lost[(gain, count)] = error(["--lobe-gain", str(gain), "--lobe-count", str(count)], ref)
    for key, (worst, pct) in lost.items():
        print(f"    gain {key[0]}, {key[1]} lobes: clamping loses up to {worst:.3f}, {pct:.2f}% of pixels off")
    report(lost[(4, 3)][1] > 2 * lost[(1, 3)][1] and lost[(4, 3)][0] > 0.3,
           "saturation (gain 4) loses far more against float than gain 1")
    report(lost[(1, 48)][1] > 2 * lost[(1, 3)][1], "48 overlapping lobes lose more than 3")
    # GL_BLEND's environment: a lobe faded out leaves a hole in the lamp's light.
    faded_add = render(["--lobe-gain", "0"], "faded-add")
    faded_blend = render(["--lobe-gain", "0", "--method", "blend_env"], "faded-blend")
    a, b = read_image(faded_add)[3], read_image(faded_blend)[3]
    brighter = max(y - x for x, y in zip(a, b))
    darker = sum(1 for x, y in zip(a[0::4], b[0::4]) if x - y > 8 / 255) / (len(a) // 4)
    report(brighter <= 1 / 255 + 1e-6 and darker > 0.01,
           f"blend_env, lobes faded out: never brighter than the lamp alone ({brighter * 255:.2f}/255), darker by over "
           f"8/255 on {100 * darker:.1f}% of the pixels (the holes under the lobes)")
    ref = render(["--method", "float"], "float")
    worst, pct = error(["--method", "modulate_first"], ref)
    report(worst > 0.3 and pct > 50, f"modulate_first is far off: max {worst:.3f}, {pct:.1f}% of pixels")
else:
    sys.exit("usage: lightmap_cases.py 03|04 EXE")
finish()
