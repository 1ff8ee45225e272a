#!/usr/bin/env python3
"""REPORT.md from the bench JSON files of scripts/report.sh:  report.py DIR REPORT.md
(the plots it shows are scripts/plot.py's, drawn by report.sh from the same files)"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import levels as levels_drawn  # noqa: E402  (one rule for "water_reflection 0, logo 1")

d, report = sys.argv[1], sys.argv[2]
runs = [json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")]
lines = ["# bumplogo suite report", "",
         f"Machine: {runs[0]['device']}, {runs[0]['size'][0]}x{runs[0]['size'][1]}. Written by `scripts/report.sh` "
         "(every sample's `--bench --method all`); errors are against each sample's reference method at the same "
         "frame, over RGB clamped to [0, 1]. Timings on a shared 2-core machine move by 10-20 % between runs: "
         "compare methods within one sample's table.", "", "![speed against error](report/speed_error.svg)", ""]
for r in runs:
    lines += [f"## {r['sample']}", "", "| method | median ms | p95 ms | full-screen passes | fill bound ms | geometry bound ms | "
              "PSNR dB | RMSE | max abs |", "|---|---|---|---|---|---|---|---|---|"]
    for m in r["methods"]:
        name = m["method"] + (f" {m['sweep']['name']} {m['sweep']['label']}" if "sweep" in m else "")
        e = m["error"] or {}
        psnr = e.get("psnr")
        psnr_text = "inf" if psnr is None and e else "—" if not e else f"{psnr:.1f}"
        ref = any(x.get("reference") for x in [m]) or (e and e.get("rmse") == 0)
        lines.append(f"| {name} | {m['frame_ms']['median']:.2f} | {m['frame_ms']['p95']:.2f} | {m.get('fullscreen_passes', 0):.2f} | "
                     f"{m.get('fill_bound_ms', 0):.2f} | {m.get('geometry_bound_ms', 0):.2f} | "
                     f"{psnr_text} | {e.get('rmse', 0):.5f} | {e.get('max_abs', 0):.4f} |")
    lines.append("")
    if r["sample"] == "07_dvr":
        lines += ["The DVR curve (frame ms against F, bilinear):", "", "| F | ms |", "|---|---|"]
        lines += [f"| {m['sweep']['value']:g} | {m['frame_ms']['median']:.2f} |" for m in r["methods"]
                  if "sweep" in m and "bilinear" in m["sweep"]["label"]]
        lines += ["", "![the DVR curve](report/dvr.svg)", ""]
    if r["sample"] == "02_fresnel_water":
        lines += ["![Fresnel, Schlick and the per-vertex error](report/fresnel.svg)", ""]
    if r["sample"] == "99_full_scene":
        m, c = r["methods"][0], r.get("calibration", {})
        lines += [f"The full scene's frame, pass by pass (`{m['method']}`): {m['frame_ms']['median']:.1f} ms, "
                  f"{m.get('fullscreen_passes', 0):.2f} full-screen passes of {r.get('fullscreen_pass_ms', 0):.2f} ms (goal 4.0), "
                  f"{m['frame_ms']['median'] / m['fill_bound_ms']:.2f}x its fill bound of {m['fill_bound_ms']:.1f} ms "
                  f"(goal 1.3); its geometry bound {m.get('geometry_bound_ms', 0):.1f} ms "
                  f"({c.get('ns_per_vertex', 0):.1f} ns a vertex, {c.get('ns_per_triangle', 0):.1f} ns a triangle). "
                  f"Its samples through the room's lit program ({c.get('ns_per_lit_sample', 0):.2f} ns a sample against "
                  f"{c.get('ns_per_sample', 0):.2f} for a textured pass) take {m.get('lit_bound_ms', 0):.1f} ms, already "
                  f"{m.get('lit_bound_ms', 0) / m['fill_bound_ms']:.2f}x the fill bound: on llvmpipe the 1.3x goal is out of "
                  f"reach for shading like the room's, whatever else is cut (99's README).", "",
                  "| pass | wall ms | = fill | + geometry | + the rest | samples | vertices | triangles | before: wall ms | samples |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        # report/before/: the same bench before this round's work (kept on purpose, not rewritten here).
        before_path = os.path.join(d, "before", "99_full_scene.json")
        before = {p["name"]: p for p in json.load(open(before_path))["methods"][0]["passes"]} if os.path.exists(before_path) else {}
        lines += [f"| {p['name']} | {p['wall_ms']:.2f} | {p.get('fill_ms', 0):.2f} | {p.get('geometry_ms', 0):.2f} | "
                  f"{p['wall_ms'] - p.get('fill_ms', 0) - p.get('geometry_ms', 0):+.2f} | {p['samples']} | "
                  f"{p.get('vertices', 0)} | {p.get('triangles', 0)} | "
                  f"{before[p['name']]['wall_ms'] if p['name'] in before else float('nan'):.2f} | "
                  f"{before[p['name']]['samples'] if p['name'] in before else '—'} |" for p in m["passes"]]
        if before:
            b = json.load(open(before_path))["methods"][0]
            lines += ["", f"Before (`report/before/99_full_scene.json`, the bench of the suite before the scissors, the "
                      f"culling and the nearest-first order, on this machine): {b['frame_ms']['median']:.1f} ms, "
                      f"{b['frame_ms']['median'] / b['fill_bound_ms']:.2f}x its fill bound of {b['fill_bound_ms']:.1f} ms."]
        lines += ["", "(Wall times come from frames with a glFinish after every pass; llvmpipe runs vertex work on "
                  "the calling thread while its rasteriser threads fill, so fill and geometry overlap and the rest can "
                  "be negative.)", ""]
        # Where a pass's rest goes, from the same JSON: the per-pass glFinish, the lit program's cost
        # beyond the calibration's textured pass, and what is left (blending, rejected fragments).
        walls = sum(p["wall_ms"] for p in m["passes"])
        drawn = [p for p in m["passes"] if p["samples"] or p.get("triangles")]
        flush = (walls - m["frame_ms"]["median"]) / max(1, len(drawn))
        extra_ns = c.get("ns_per_lit_sample", 0) - c.get("ns_per_sample", 0)
        lines += ["### 99_full_scene: where the rest goes", "",
                  f"The passes' wall times add up to {walls:.1f} ms, the median frame is {m['frame_ms']['median']:.1f} ms: "
                  f"stopping after every pass to time it costs {walls - m['frame_ms']['median']:.1f} ms, about "
                  f"{flush:.2f} ms a pass drawn (llvmpipe bins a pass's triangles on the calling thread and its threads "
                  "rasterise them at the flush; in a frame without the stops the two overlap across passes). And the "
                  f"room's shading costs more than the calibration's textured pass: {c.get('ns_per_lit_sample', 0):.2f} "
                  f"ns a sample through the lit program against {c.get('ns_per_sample', 0):.2f}. So of each pass's "
                  "rest beyond fill and geometry (the bench's own split):", "",
                  "| pass | the rest ms | = the stop to time it | + lit shading beyond the textured pass | + what is left |",
                  "|---|---|---|---|---|"]
        for p in m["passes"]:
            if p["name"] not in ("mirrors", "room", "water_reflection", "reflect_floor", "reflect_wall"):
                continue
            rest = p["wall_ms"] - p.get("fill_ms", 0) - p.get("geometry_ms", 0)
            lit = p["samples"] * extra_ns * 1e-6
            lines.append(f"| {p['name']} | {rest:+.2f} | {flush:.2f} | {lit:.2f} | {rest - flush - lit:+.2f} |")
        lines += ["", "The log below splits what is left in `mirrors` by experiment: its blend (the one pass here that "
                  "reads the frame under every sample it writes) and the fragments its depth test rejects, which the "
                  "samples query does not count. The other passes' remainders are not split further.", ""]
        sweep = sorted((x for x in r["methods"] if x.get("sweep", {}).get("name") == "--lod-error"),
                       key=lambda x: x["sweep"]["value"])
        if sweep:
            levels = r.get("logo_levels", {})
            lines += ["### 99_full_scene: the logo's level of detail", "",
                      f"`full` at each setting of `--lod-error` (the default {levels.get('max_pixels', 1):g}); the "
                      f"levels' triangles {levels.get('triangles')}, their errors {levels.get('errors')} (room units); "
                      f"the reference's knot {levels.get('reference_triangles')} triangles. PSNR against the reference:", "",
                      "| --lod-error | triangles a frame | geometry bound ms | median ms | PSNR dB | levels drawn |",
                      "|---|---|---|---|---|---|"]
            for x in sweep:
                drew = levels_drawn(x)
                e = x["error"] or {}
                lines.append(f"| {x['sweep']['label']} | {sum(p.get('triangles', 0) for p in x['passes'])} | "
                             f"{x['geometry_bound_ms']:.2f} | {x['frame_ms']['median']:.2f} | "
                             f"{e.get('psnr') if e.get('psnr') is None else round(e['psnr'], 2)} | {drew} |")
            lines += ["", "![triangles, time and error against --lod-error](report/lod.svg)", ""]
    history = os.path.join(d, "history-99.md")  # a log kept as measured then, not rewritten here
    if r["sample"] == "99_full_scene" and os.path.exists(history):
        lines += ["### 99_full_scene: how the frame came down", "", open(history).read().strip(), ""]
    if r.get("error_budget"):  # the bench's own: each row one module swapped for its reference
        b = r["error_budget"]
        lines += ["The error budget (each row the full scene with one part swapped for its reference, errors "
                  "against the reference, time and error removed against the row's own baseline):", "",
                  "| method | baseline | median ms | vs baseline | PSNR dB | RMSE | of the baseline's RMSE removed |",
                  "|---|---|---|---|---|---|---|"]
        lines += [f"| {x['method']} | {x.get('baseline', b['baseline'])} | {x['median_ms']:.2f} | "
                  f"{100 * x['vs_baseline']:+.1f} % | {x['psnr'] if x['psnr'] is None else round(x['psnr'], 2)} | "
                  f"{x['rmse']:.5f} | {100 * x['rmse_removed']:.0f} % |" for x in b["rows"]]
        lines += ["", "![the error budget](report/budget.svg)", ""]
# The benches beside the samples' own: start-up and the Flybox's poll (scripts/report.sh).
startup, poll = os.path.join(d, "startup.md"), os.path.join(d, "flybox_poll.txt")
if os.path.exists(startup):
    lines += ["## Start-up", "", "Process start to the first 320x240 headless frame written (`tests/bench/startup.py`):",
              "", open(startup).read().strip(), ""]
if os.path.exists(poll):
    lines += ["## The Flybox's poll", "", "`bench_flybox_poll` over the emulator's pseudo-terminal, paced at the wire's "
              "speed: " + open(poll).read().strip().replace("flybox paced poll: ", ""), ""]
open(report, "w").write("\n".join(lines) + "\n")

print(report)
