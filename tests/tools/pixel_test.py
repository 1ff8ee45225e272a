#!/usr/bin/python3
"""--pixel X,Y checked against arithmetic of its own: for several pixels of one sample's frame,
pixel.json's every touched pass is recomputed here from its term, the total before it and the pass's
blend state in steps.json (GL's blend equations and factors, written again in Python), and must give
the total after it within the target's rounding; an untouched pass leaves the total as it was; the
first pass starts from the clear colour; the printed history's table has a pass's first row for every pass. With --clamp PASS,
a pixel where PASS's unclamped blend leaves [0, 1] (found from the step images, not from --pixel)
must say so: "clamped" in pixel.json, CLAMPED on its line; so must one where PASS's term saturates
at 1 (an 8-bit target clamping what the shader wrote, as 04's GL_ADD sum).

  pixel_test.py EXE DIR [--clamp PASS] -- sample arguments (--size WxH first)..."""
import json
import os
import re
import shutil
import subprocess
import sys

from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import finish, report  # noqa: E402

argv = sys.argv[1:]
cut = argv.index("--")
exe, out_dir, opts, args = argv[0], argv[1], argv[2:cut], argv[cut + 1:]
clamp_pass = opts[opts.index("--clamp") + 1] if "--clamp" in opts else None
width, height = map(int, args[args.index("--size") + 1].split("x"))


def factor(name, c, src, dst, k):
    a = 3
    return {"zero": 0, "one": 1, "src_color": src[c], "one_minus_src_color": 1 - src[c], "dst_color": dst[c],
            "one_minus_dst_color": 1 - dst[c], "src_alpha": src[a], "one_minus_src_alpha": 1 - src[a],
            "dst_alpha": dst[a], "one_minus_dst_alpha": 1 - dst[a], "constant_color": k[c],
            "one_minus_constant_color": 1 - k[c], "constant_alpha": k[a], "one_minus_constant_alpha": 1 - k[a],
            "src_alpha_saturate": min(src[a], 1 - dst[a]) if c < 3 else 1}[name]


def blend(b, term, before, fixed):
    k = [min(max(v, 0), 1) for v in b["constant"]] if fixed else b["constant"]
    out = []
    for c in range(4):
        eq, sf, df = (b["equation"], b["src"], b["dst"]) if c < 3 else (b["equation_alpha"], b["src_alpha"], b["dst_alpha"])
        s, d = term[c] * factor(sf, c, term, before, k), before[c] * factor(df, c, term, before, k)
        out.append({"add": s + d, "subtract": s - d, "reverse_subtract": d - s, "min": min(term[c], before[c]),
                    "max": max(term[c], before[c])}[eq])
    return out


def run(pixel, step_dir):
    shutil.rmtree(step_dir, ignore_errors=True)
    r = subprocess.run([exe, "--headless", *args, "--pixel", f"{pixel[0]},{pixel[1]}", "--step", step_dir],
                       capture_output=True, text=True, timeout=120)
    return r


def check_pixel(pixel):
    step_dir = os.path.join(out_dir, f"pixel-{pixel[0]}-{pixel[1]}")
    r = run(pixel, step_dir)
    if r.returncode != 0:
        report(False, f"--pixel {pixel}: exit {r.returncode} {r.stderr.strip()}")
        return None
    steps = json.load(open(os.path.join(step_dir, "steps.json")))
    hist = json.load(open(os.path.join(step_dir, "pixel.json")))
    fixed = steps["format"] == "rgba8"
    tolerance = 1.5 / 255 if fixed else 2e-3  # the 8-bit target's rounding; half floats' in a float one
    lines = [l for l in r.stdout.splitlines() if re.match(r" *\d+  \S", l)]  # a pass's first row
    # Characters, not bytes: × and → are one. The paths the run announces are the learner's (a deep
    # "~/My Projects/..." folder), not the transcript's: left out.
    wide = [l for l in r.stdout.splitlines() if len(l) > 100 and not l.startswith(step_dir)]
    report(not wide, f"pixel {pixel}: every printed line at most 100 columns"
           + (f": {len(wide)} wider, as {wide[0]!r} ({len(wide[0])})" if wide else ""))
    report(hist["pixel"] == list(pixel) and len(hist["passes"]) == len(steps["passes"]) == len(lines),
           f"pixel {pixel}: {len(hist['passes'])} passes in pixel.json, {len(lines)} lines printed")
    previous = [min(max(v, 0), 1) for v in steps["clear"]] if fixed else steps["clear"]
    previous_at, previous_total = list(pixel), None
    bad = []
    for p, s in zip(hist["passes"], steps["passes"]):
        if p["at"] != previous_at and previous_total:
            # A pass read elsewhere (07's resized passes: where the output pixel's value is drawn; the
            # upscale at the pixel itself): the pass before's total there, from its step image.
            if fixed:
                rgba = Image.open(os.path.join(step_dir, previous_total)).convert("RGBA").getpixel(tuple(p["at"]))
                previous = [v / 255 for v in rgba]
            else:
                previous = p["before"]  # a float frame's EXR: PIL reads no EXR
        close = all(abs(a - b) <= tolerance for a, b in zip(p["before"], previous))
        if not close:
            bad.append(f"{p['name']}: before {p['before']} is not the total after the pass before, {previous}")
        previous_at, previous_total = p["at"], s["total"]
        if not p["touched"]:
            if any(abs(a - b) > 1e-6 for a, b in zip(p["after"], p["before"])):
                bad.append(f"{p['name']}: untouched, yet the total moved")
        elif s["blend"].get("mixed"):
            pass  # more than one blend state: the arithmetic of one cannot be checked
        else:
            want = blend(s["blend"], p["term"], p["before"], fixed) if s["blend"]["enabled"] else p["term"]
            shown = [min(max(v, 0), 1) for v in want] if fixed else want
            if any(abs(a - b) > tolerance for a, b in zip(shown, p["after"])):
                bad.append(f"{p['name']}: {s['blend']['equation'] if s['blend']['enabled'] else 'replace'} of "
                           f"{p['term']} over {p['before']} gives {shown}, the total is {p['after']}")
            outside = lambda values: any(v < -1e-6 or v > 1 + 1e-6 for v in values)
            clamps = fixed and (outside(p["term_unclamped"]) or (s["blend"]["enabled"] and outside(want)))
            if clamps != p["clamped"]:
                bad.append(f"{p['name']}: clamped {p['clamped']}, the arithmetic says {clamps}")
        previous = p["after"]
    touched = sum(p["touched"] for p in hist["passes"])
    report(not bad, f"pixel {pixel}: {touched} passes touched it, each one's arithmetic gives its total"
           + ("" if not bad else ": " + "; ".join(bad)))
    return hist, r.stdout


def check_parts(hist, pixel):
    """The parts a sample names for a term (pixel_parts) agree with the term the GPU drew."""
    step = 2.5 / 255  # 8-bit rounding of the term and of the parts' own inputs
    for p in hist["passes"]:
        parts, term = p.get("parts", {}), p["term_unclamped"]
        if not parts:
            continue
        checks = []
        if "Lz" in parts and p["name"] == "lz":
            checks.append(("the lz term is Lz", abs(term[0] - min(max(parts["Lz"], 0), 1)) <= step))
        if "h" in parts and p["name"] in ("bump", "bump_shifted"):  # magnified: GL reads the base level
            h = parts["h" if p["name"] == "bump" else "h shifted"]
            checks.append((f"the {p['name']} term is k h" + (" shifted" if p["name"] == "bump_shifted" else ""),
                           abs(term[0] - min(max(parts["k"] * h, 0), 1)) <= step))
        weights = [v for k, v in parts.items() if k.startswith("slice ")]
        if weights:
            checks.append(("the slice weights sum to 1", abs(sum(weights) - 1) <= 1e-4))
        if "1 - F exact" in parts:  # the alpha per vertex, interpolated: within what interpolation moves
            checks.append(("the water's alpha is 1 - F there", abs(term[3] - parts["1 - F exact"]) <= 0.02))
        for name, ok in checks:
            report(ok, f"pixel {pixel}: {p['name']}: {name} ({parts})")
    bump = {p["name"]: p for p in hist["passes"] if p.get("parts") and p["name"] in ("bump", "bump_shifted")}
    if len(bump) == 2 and bump["bump"]["touched"] and bump["bump_shifted"]["touched"] and "h" in bump["bump"]["parts"]:
        k_dh = bump["bump"]["parts"]["k (h - h shifted)"]
        got = bump["bump"]["term_unclamped"][0] - bump["bump_shifted"]["term_unclamped"][0]
        report(abs(got - k_dh) <= 2 * step, f"pixel {pixel}: bump minus bump_shifted {got:.4f} is k (h - h') {k_dh:.4f}")


# Pixels over the frame: its centre and the middles of its quarters.
pixels = [(width // 2, height // 2), (width // 4, height // 4), (3 * width // 4, height // 4),
          (width // 4, 3 * height // 4), (3 * width // 4, 3 * height // 4)]
for px in pixels:
    result = check_pixel(px)
    if result:
        check_parts(result[0], px)

if clamp_pass:
    # Where does clamp_pass's blend leave [0, 1]? From the step images, with this file's own arithmetic.
    step_dir = os.path.join(out_dir, "clamp-scan")
    r = run(pixels[0], step_dir)
    steps = json.load(open(os.path.join(step_dir, "steps.json")))
    names = [p["name"] for p in steps["passes"]]
    k = names.index(clamp_pass)
    term = Image.open(os.path.join(step_dir, steps["passes"][k]["term"])).convert("RGBA").load()
    before = Image.open(os.path.join(step_dir, steps["passes"][k - 1]["total"])).convert("RGBA").load()
    mask = Image.open(os.path.join(step_dir, steps["passes"][k]["mask"])).convert("L").load()
    found = None
    for y in range(0, height, 2):
        for x in range(0, width, 2):
            if mask[x, y]:
                t, b = [v / 255 for v in term[x, y]], [v / 255 for v in before[x, y]]
                if any(v > 1 + 2 / 255 or v < -2 / 255 for v in blend(steps["passes"][k]["blend"], t, b, True)[:3]) or \
                        max(term[x, y][:3]) == 255:
                    found = (x, y)
                    break
        if found:
            break
    report(found is not None, f"{clamp_pass} leaves [0, 1] somewhere in the frame ({found})")
    if found:
        result = check_pixel(found)
        if result:
            hist, text = result
            p = next(p for p in hist["passes"] if p["name"] == clamp_pass)
            line = next(l for l in text.splitlines() if f" {clamp_pass} " in l)
            report(p["clamped"] and "CLAMPED" in line, f"pixel {found}: {clamp_pass} shows the clamp: {line.strip()[:160]}")

finish()
