#!/usr/bin/env python3
"""Writes the plot of exact Fresnel reflectance against Schlick's approximation for water (n = 1.333)
that 02_fresnel_water's tutorial shows, as SVG:  scripts/fresnel_plot.py OUT.svg"""
import math
import sys

N = 1.333
R0 = ((N - 1) / (N + 1)) ** 2


def exact(deg):
    c = math.cos(math.radians(deg))
    st2 = (1 - c * c) / (N * N)
    ct = math.sqrt(1 - st2)
    rs = (c - N * ct) / (c + N * ct)
    rp = (N * c - ct) / (N * c + ct)
    return 0.5 * (rs * rs + rp * rp), rs * rs, rp * rp


def schlick(deg):
    return R0 + (1 - R0) * (1 - math.cos(math.radians(deg))) ** 5


W, H, L, B, T, R = 640, 400, 60, 50, 20, 20
pw, ph = W - L - R, H - T - B


def xy(deg, f):
    return L + pw * deg / 90, T + ph * (1 - f)


def path(fn, color, width=2, dash=""):
    pts = " ".join("%.1f,%.1f" % xy(d / 10, fn(d / 10)) for d in range(0, 901))
    extra = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<polyline fill="none" stroke="{color}" stroke-width="{width}"{extra} points="{pts}"/>'


out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
       f'<rect width="{W}" height="{H}" fill="white"/>']
for d in range(0, 91, 10):
    x, _ = xy(d, 0)
    out.append(f'<line x1="{x}" y1="{T}" x2="{x}" y2="{T + ph}" stroke="#ddd"/>')
    out.append(f'<text x="{x}" y="{T + ph + 16}" text-anchor="middle">{d}</text>')
for i in range(0, 11, 2):
    _, y = xy(0, i / 10)
    out.append(f'<line x1="{L}" y1="{y}" x2="{L + pw}" y2="{y}" stroke="#ddd"/>')
    out.append(f'<text x="{L - 6}" y="{y + 4}" text-anchor="end">{i / 10:.1f}</text>')
out.append(f'<text x="{L + pw / 2}" y="{H - 12}" text-anchor="middle">angle of incidence (degrees from the normal)</text>')
out.append(f'<text x="16" y="{T + ph / 2}" text-anchor="middle" transform="rotate(-90 16 {T + ph / 2})">reflectance F</text>')
out.append(path(lambda d: exact(d)[1], "#7aa6d8", 1, "4 3"))
out.append(path(lambda d: exact(d)[2], "#d89a7a", 1, "4 3"))
out.append(path(lambda d: exact(d)[0], "#1f4e8c", 2.5))
out.append(path(schlick, "#c0392b", 1.5, "7 4"))
err = max((abs(exact(d / 100)[0] - schlick(d / 100)), d / 100) for d in range(0, 9000))
bx, by = xy(math.degrees(math.atan(N)), 0)
out.append(f'<circle cx="{bx:.1f}" cy="{by:.1f}" r="4" fill="#d89a7a"/>')
out.append(f'<text x="{bx + 6:.1f}" y="{by - 8:.1f}">Brewster {math.degrees(math.atan(N)):.1f}°: Rp = 0, F = {exact(math.degrees(math.atan(N)))[0]:.3f}</text>')
ex, ey = xy(err[1], exact(err[1])[0])
out.append(f'<text x="{ex - 10:.1f}" y="{ey + 30:.1f}" text-anchor="end">Schlick worst: {err[0]:.3f} at {err[1]:.1f}°</text>')
legend = [("#1f4e8c", "exact F = (Rs + Rp) / 2", ""), ("#c0392b", "Schlick R0 + (1 - R0)(1 - cos)^5", "7 4"),
          ("#7aa6d8", "Rs", "4 3"), ("#d89a7a", "Rp", "4 3")]
for i, (color, text, dash) in enumerate(legend):
    y = T + 20 + 18 * i
    extra = f' stroke-dasharray="{dash}"' if dash else ""
    out.append(f'<line x1="{L + 20}" y1="{y}" x2="{L + 50}" y2="{y}" stroke="{color}" stroke-width="2"{extra}/>')
    out.append(f'<text x="{L + 58}" y="{y + 4}">{text}</text>')
out.append(f'<text x="{L + 20}" y="{T + 20 + 18 * 4 + 4}">water, n = {N}: R0 = {R0:.4f}</text>')
out.append("</svg>")
with open(sys.argv[1], "w") as f:
    f.write("\n".join(out) + "\n")
print(sys.argv[1])
