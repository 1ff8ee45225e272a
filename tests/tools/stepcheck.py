#!/usr/bin/env python3
"""The generic step-through check (docs/DESIGN.md section 4), for any sample's --step directory.

For every pass k: where its mask is set, total_k must equal blend(term_k, total_{k-1}) with the
equation and factors steps.json lists, clamped as the framebuffer clamps, within --tolerance
(default 2/255); where the mask is clear, total_k must equal total_{k-1}. total_0 is the clear
colour. With --final IMAGE, the last total must also equal the frame the sample writes with --out.
Multisampled (steps.json's "samples" over 1), the check holds where a pixel's samples agree after
the pass (NN_name_samples.png): elsewhere (an edge) the resolved total averages each sample's blend,
which no blend of the resolved images gives.

Where a blending pass drew several fragments at a pixel (steps.json's "fragments": a count image
and the first fragments apart, the last being the term), each blends in the order drawn: the check
chains the blends, each result stored as the target stores it, with the tolerance once a
fragment. A pixel where more drew than the step-through tells apart is counted, not judged."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pngio import read_image  # noqa: E402


def factor(name, src, dst, const, channel):
    """One blend factor for channel 0..3 (3 is alpha)."""
    alpha = channel == 3
    table = {
        "zero": 0.0, "one": 1.0,
        "src_color": src[channel], "one_minus_src_color": 1 - src[channel],
        "dst_color": dst[channel], "one_minus_dst_color": 1 - dst[channel],
        "src_alpha": src[3], "one_minus_src_alpha": 1 - src[3],
        "dst_alpha": dst[3], "one_minus_dst_alpha": 1 - dst[3],
        "constant_color": const[channel], "one_minus_constant_color": 1 - const[channel],
        "constant_alpha": const[3], "one_minus_constant_alpha": 1 - const[3],
        "src_alpha_saturate": 1.0 if alpha else min(src[3], 1 - dst[3]),
    }
    if name not in table:
        raise ValueError(f"unknown blend factor '{name}'")
    return table[name]


def blend(b, src, dst, clamp):
    if not b["enabled"]:
        out = list(src)
    else:
        out = []
        const = b.get("constant", [0, 0, 0, 0])
        for c in range(4):
            eq = b["equation_alpha" if c == 3 and "equation_alpha" in b else "equation"]
            fs = factor(b["src_alpha" if c == 3 and "src_alpha" in b else "src"], src, dst, const, c)
            fd = factor(b["dst_alpha" if c == 3 and "dst_alpha" in b else "dst"], src, dst, const, c)
            s, d = src[c] * fs, dst[c] * fd
            out.append({"add": s + d, "subtract": s - d, "reverse_subtract": d - s,
                        "min": min(src[c], dst[c]), "max": max(src[c], dst[c])}[eq])
    return [min(1.0, max(0.0, v)) for v in out] if clamp else out


def stored(values, clamp):
    """What the target keeps of a blend's result: an 8-bit one, n/255."""
    return [round(min(1.0, max(0.0, v)) * 255) / 255 for v in values] if clamp else values


def pixels(img):
    w, h, ch, v = img
    return [v[i * ch:(i + 1) * ch] if ch == 4 else v[i * ch:i * ch + 3] + [1.0] for i in range(w * h)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--tolerance", type=float, default=2 / 255)
    ap.add_argument("--final", help="the frame written with --out: must equal the last total")
    ap.add_argument("--expect-passes", type=int, help="the number of passes steps.json must list")
    ap.add_argument("--expect-blend", action="append", default=[],
                    help="NAME=EQUATION:SRC:DST, a pass that must use that blend (repeatable)")
    ap.add_argument("--forbid-equation", action="append", default=[],
                    help="EQUATION no pass may blend with (reverse_subtract: a method for hardware without it)")
    a = ap.parse_args()

    with open(os.path.join(a.dir, "steps.json")) as f:
        steps = json.load(f)
    w, h = steps["size"]
    clamp = steps.get("format", "rgba8") == "rgba8"
    passes = steps["passes"]
    failures = []
    if a.expect_passes is not None and len(passes) != a.expect_passes:
        failures.append(f"steps.json lists {len(passes)} passes, expected {a.expect_passes}")
    for spec in a.expect_blend:
        name, want = spec.split("=", 1)
        eq, src, dst = want.split(":")
        p = next((p for p in passes if p["name"] == name), None)
        b = p and p["blend"]
        if not b or not b["enabled"] or (b["equation"], b["src"], b["dst"]) != (eq, src, dst):
            failures.append(f"pass {name}: expected blend {want}, steps.json says {b}")
    for eq in a.forbid_equation:
        for p in passes:
            b = p["blend"]
            if b["enabled"] and eq in (b["equation"], b["equation_alpha"]):
                failures.append(f"pass {p['name']}: blends with {eq}, which this method must do without")
    if not os.path.exists(os.path.join(a.dir, "contact.png")):
        failures.append("contact.png is missing")

    prev = [list(steps.get("clear", [0, 0, 0, 0]))] * (w * h)
    prev_tolerance = 1.01 / 255  # the clear colour, quantised by the framebuffer
    for p in passes:
        imgs = {k: read_image(os.path.join(a.dir, p[k])) for k in ("term", "total", "mask")}
        for k, img in imgs.items():
            if img[0] != w or img[1] != h:
                failures.append(f"pass {p['name']}: {p[k]} is {img[0]}x{img[1]}, expected {w}x{h}")
        if failures:
            break
        term, total, mask = pixels(imgs["term"]), pixels(imgs["total"]), imgs["mask"][3][::imgs["mask"][2]]
        agree = [1.0] * (w * h)
        if steps.get("samples", 1) > 1:
            if "samples_agree" not in p:
                failures.append(f"pass {p['name']}: multisampled, and steps.json names no samples_agree image")
                break
            img = read_image(os.path.join(a.dir, p["samples_agree"]))
            agree = img[3][::img[2]]
        counts, first, scale = [1] * (w * h), [], 1
        frags = p.get("fragments")
        if p["blend"]["enabled"] and frags:
            img = read_image(os.path.join(a.dir, frags["counts"]))
            scale = frags["scale"]
            counts = [round(v * scale) for v in img[3][::img[2]]]
            first = [pixels(read_image(os.path.join(a.dir, f))) for f in frags["first"]]
        written = bad_blend = bad_keep = edges = several = untold = 0
        worst = 0.0
        for i in range(w * h):
            if agree[i] < 0.5:
                edges += 1
            elif mask[i] > 0.5:
                written += 1
                n = max(1, counts[i])
                if n > len(first) + 1:
                    untold += 1
                    continue
                several += n > 1
                want = prev[i]
                for k in range(n):
                    src = first[k][i] if k + 1 < n else term[i]
                    want = blend(p["blend"], src, want if k == 0 else stored(want, clamp), clamp)
                err = max(abs(x - y) for x, y in zip(want, total[i]))
                worst = max(worst, err / n)
                if err > a.tolerance * n:
                    bad_blend += 1
            elif max(abs(x - y) for x, y in zip(prev[i], total[i])) > prev_tolerance:
                bad_keep += 1
        label = f"pass {p['index']:02d} {p['name']}"
        if bad_blend:
            failures.append(f"{label}: {bad_blend} of {written} written pixels differ from the blend "
                            f"(worst {worst * 255:.1f}/255)")
        if bad_keep:
            failures.append(f"{label}: {bad_keep} pixels outside the mask changed")
        print(f"{label}: {written} pixels written, blend worst {worst * 255:.2f}/255 a fragment, "
              f"{bad_keep} changed outside the mask" + (f", {edges} edge pixels (samples differ) not judged"
                                                          if steps.get("samples", 1) > 1 else "")
              + (f", {several} with several fragments" if several else "")
              + (f", {untold} with more than {len(first) + 1} (not judged)" if untold else ""))
        prev, prev_tolerance = total, 1e-6
    if a.final and not failures:
        final = pixels(read_image(a.final))
        if not clamp and a.final.lower().endswith(".png"):
            # A float target written as an 8-bit PNG: clamped, then rounded to the nearest 1/255.
            prev = [tuple(min(1.0, max(0.0, v)) for v in px) for px in prev]
            limit = 0.5 / 255 + 1e-6
        else:
            limit = 1e-6
        diff = sum(1 for x, y in zip(final, prev) if max(abs(u - v) for u, v in zip(x, y)) > limit)
        if diff:
            failures.append(f"the last total differs from {a.final} in {diff} pixels")
    for f in failures:
        print("FAIL:", f)
    print("stepcheck:", "ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
