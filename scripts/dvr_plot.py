#!/usr/bin/env python3
"""The plot of 07_dvr's tutorial from a bench JSON: frame time and PSNR against F, both filters.

  07_dvr --headless --load 4 --bench --method all --bench-json b.json
  scripts/dvr_plot.py b.json OUT.svg"""
import json
import sys

rows = [m for m in json.load(open(sys.argv[1]))["methods"] if "sweep" in m]
series = {}
for m in rows:
    f, flt = m["sweep"]["label"].split()
    psnr = m["error"]["psnr"] if m["error"] and m["error"]["psnr"] is not None else None
    series.setdefault(flt, []).append((float(f), m["frame_ms"]["median"], psnr))
W, H, L, R, T, B = 720, 360, 60, 60, 20, 50
pw, ph = W - L - R, H - T - B
ms_max = max(v[1] for s in series.values() for v in s) * 1.1
psnr_lo, psnr_hi = 25, 40


def x(f):
    return L + pw * (f - 0.2) / 0.85


def y_ms(v):
    return T + ph * (1 - v / ms_max)


def y_psnr(v):
    return T + ph * (1 - (min(max(v, psnr_lo), psnr_hi) - psnr_lo) / (psnr_hi - psnr_lo))


out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
       f'<rect width="{W}" height="{H}" fill="white"/>']
for f in [0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0]:
    out.append(f'<line x1="{x(f):.1f}" y1="{T}" x2="{x(f):.1f}" y2="{T + ph}" stroke="#ddd"/>')
    out.append(f'<text x="{x(f):.1f}" y="{T + ph + 16}" text-anchor="middle">{f:g}</text>')
out.append(f'<text x="{L + pw / 2}" y="{H - 10}" text-anchor="middle">resize factor F</text>')
for v in range(0, int(ms_max) + 1, 10):
    out.append(f'<text x="{L - 6}" y="{y_ms(v) + 4:.1f}" text-anchor="end">{v}</text>')
for v in range(psnr_lo, psnr_hi + 1, 5):
    out.append(f'<text x="{L + pw + 6}" y="{y_psnr(v) + 4:.1f}">{v}</text>')
out.append(f'<text x="14" y="{T + ph / 2}" transform="rotate(-90 14 {T + ph / 2})" text-anchor="middle">frame ms (solid)</text>')
out.append(f'<text x="{W - 10}" y="{T + ph / 2}" transform="rotate(90 {W - 10} {T + ph / 2})" text-anchor="middle">PSNR dB against F = 1 (dashed)</text>')
colours = {"bilinear": "#1f4e8c", "bicubic": "#c0392b"}
for flt, pts in series.items():
    pts.sort()
    out.append(f'<polyline fill="none" stroke="{colours[flt]}" stroke-width="2" points="' +
               " ".join(f"{x(f):.1f},{y_ms(ms):.1f}" for f, ms, _ in pts) + '"/>')
    finite = [(f, p) for f, _, p in pts if p is not None]
    out.append(f'<polyline fill="none" stroke="{colours[flt]}" stroke-width="2" stroke-dasharray="6 4" points="' +
               " ".join(f"{x(f):.1f},{y_psnr(p):.1f}" for f, p in finite) + '"/>')
for i, (flt, c) in enumerate(colours.items()):
    out.append(f'<line x1="{L + 20}" y1="{T + 16 + 18 * i}" x2="{L + 50}" y2="{T + 16 + 18 * i}" stroke="{c}" stroke-width="2"/>')
    out.append(f'<text x="{L + 56}" y="{T + 20 + 18 * i}">{flt}</text>')
out.append("</svg>")
open(sys.argv[2], "w").write("\n".join(out) + "\n")
print(sys.argv[2])
