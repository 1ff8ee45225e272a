#!/usr/bin/env python3
"""REPORT.md from the bench JSON files of scripts/report.sh:  report.py DIR REPORT.md
(the plots it shows are scripts/plot.py's, drawn by report.sh from the same files)

DIR/*.json are the samples' benches; DIR/before/ (when there) the same benches of an earlier build,
run by report.sh in the same run, interleaved, with DIR/before/REVISION naming its commit;
DIR/calibration-last.json (when there) the calibration of the report this one replaced."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import error, label, levels as levels_drawn  # noqa: E402  (one rule for labels and levels)

d, report = sys.argv[1], sys.argv[2]


def load(path):
    return json.load(open(path)) if os.path.exists(path) else None


runs = [json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")
        and f != "calibration-last.json"]
before_dir = os.path.join(d, "before")
revision = open(os.path.join(before_dir, "REVISION")).read().strip() if os.path.exists(
    os.path.join(before_dir, "REVISION")) else None
last = load(os.path.join(d, "calibration-last.json"))


def psnr_cell(m):
    e = error(m)
    if not e:
        return "—"
    return "inf" if e.get("psnr") is None else f"{e['psnr']:.1f}"


def calibration_line():
    """This run's machine against the last report's: a loaded run shows here first."""
    now = {r["sample"]: r.get("fullscreen_pass_ms") for r in runs}
    if not last:
        return []
    pairs = [(now[s], last[s]) for s in now if now.get(s) and last.get(s)]
    if not pairs:
        return []
    ratio = math.exp(sum(math.log(a / b) for a, b in pairs) / len(pairs))
    return [f"The machine's calibration (a full-screen textured pass, each sample's bench) against the report "
            f"this one replaced: {ratio:.2f}x its time, the geometric mean over {len(pairs)} samples"
            + (" (this run's machine was slower: compare within a table, not with the last report)." if ratio > 1.1
               else " (faster this time)." if ratio < 0.9 else " (the same within the noise)."), ""]


lines = ["# bumplogo suite report", "",
         f"Machine: {runs[0]['device']}, {runs[0]['size'][0]}x{runs[0]['size'][1]}. Written by `scripts/report.sh` "
         "(every sample's `--bench --method all`). Each error is against the sample's "
         "[truth](docs/glossary.md#the-truth): the scene's box-filtered image. It is the reference method at N x N "
         "jittered samples a pixel, averaged, each sample reading every texture at its own "
         "[footprint](docs/glossary.md#footprint), 1/N of a pixel. So it is the same image at any size, where a "
         "one-sample reference aliases as much as what it judges. Each sample's truth line gives N and two checks: "
         "how far N x N is from 2N x 2N (its convergence), and how far it is from itself at twice the size, reduced "
         "2x2 (its scale). It also says how far the same samples are when they read textures at the pixel's "
         "footprint: the texture filter's part of an error. Errors are over RGB clamped to [0, 1]. The rows after a sample's own methods are its "
         "frontier: the default method multisampled (`--samples N`, as the GL allows) and the reference "
         "supersampled (`--supersample 2`). Timings on a shared 2-core machine move by 10-20 % between runs: "
         "compare methods within one sample's table.", "",
         "The columns: a frame's median and 95th-percentile time. Then the same time in "
         "[full-screen passes](docs/glossary.md#full-screen-pass): the time of one textured pass over every "
         "pixel, which the bench measures first. Then its [fill bound and geometry "
         "bound](docs/glossary.md#fill-bound-geometry-bound-the-rest): what its fragments, and its vertices and "
         "triangles, cost at the bench's measured prices. Last, its error against the truth: "
         "[PSNR](docs/glossary.md#psnr), [RMSE](docs/glossary.md#rmse) and the largest difference in a channel "
         "(max abs). "
         "Every word is in the [glossary](docs/glossary.md).", ""]
lines += calibration_line()
lines += ["![speed against error](report/speed_error.svg)", ""]


def truth_line(r):
    t = r.get("truth")
    if not t:
        return []
    c, s, p = t.get("convergence") or {}, t.get("scale") or {}, t.get("pixel_footprint") or {}
    conv = (f" Against {c['grid']}x{c['grid']} it is {c['psnr']:.1f} dB away (RMSE {c['rmse']:.5f}): the error any "
            "figure below carries from the truth itself.") if c else ""
    scale = (f" Against itself at {s['size'][0]}x{s['size'][1]}, reduced 2x2, it is {s['psnr']:.1f} dB away.") if s else ""
    pixel = "" if not p else (" Its samples reading textures at the pixel's footprint make the same image: no texture "
                              "it reads has a mip chain." if p.get("psnr") is None else
                              f" Its samples reading textures at the pixel's footprint are {p['psnr']:.1f} dB from it.")
    return [f"The truth: `{t['method']}` at {t['grid']}x{t['grid']} samples a pixel ({t['frames']} frames, "
            f"{t['ms'] / 1000:.1f} s).{conv}{scale}{pixel}", ""]


def method_table(r):
    out = ["| method | median ms | p95 ms | full-screen passes | fill bound ms | geometry bound ms | "
           "PSNR dB against the truth | RMSE | max abs |", "|---|---|---|---|---|---|---|---|---|"]
    for m in r["methods"]:
        e = error(m) or {}
        name = label(m) + (" (the article's)" if m.get("default") else "")
        out.append(f"| {name} | {m['frame_ms']['median']:.2f} | {m['frame_ms']['p95']:.2f} | "
                   f"{m.get('fullscreen_passes', 0):.2f} | {m.get('fill_bound_ms', 0):.2f} | "
                   f"{m.get('geometry_bound_ms', 0):.2f} | {psnr_cell(m)} | {e.get('rmse', 0):.5f} | "
                   f"{e.get('max_abs', 0):.4f} |")
    return out + [""]


def before_section(r):
    """The same sample's bench of the earlier build, run beside this one: its plain methods' times."""
    b = load(os.path.join(before_dir, r["sample"] + ".json"))
    if not b or not revision:
        return []
    now = {m["method"]: m for m in r["methods"] if "sweep" not in m and m.get("samples", 1) == 1
           and m.get("supersample", 1) == 1}
    out = [f"Before and after in the same run: the bench of commit `{revision}` (report/before/), run by "
           "`scripts/report.sh` right beside this one on the same machine:", "",
           "| method | before: median ms | after: median ms | after / before |", "|---|---|---|---|"]
    for m in b["methods"]:
        if "sweep" in m or m["method"] not in now:
            continue
        a, x = m["frame_ms"]["median"], now[m["method"]]["frame_ms"]["median"]
        out.append(f"| {m['method']} | {a:.2f} | {x:.2f} | {x / a:.2f}x |")
    return out + [""]


def dvr_section(r):
    out = ["The DVR curve (frame ms against F, bilinear):", "", "| F | ms |", "|---|---|"]
    out += [f"| {m['sweep']['value']:g} | {m['frame_ms']['median']:.2f} |" for m in r["methods"]
            if "sweep" in m and "bilinear" in m["sweep"]["label"]]
    return out + ["", "![the DVR curve](report/dvr.svg)", ""]


def full_scene_passes(r):
    m, c = r["methods"][0], r.get("calibration", {})
    out = [f"The full scene's frame, pass by pass (`{m['method']}`): {m['frame_ms']['median']:.1f} ms. That is "
           f"{m.get('fullscreen_passes', 0):.2f} [full-screen passes](docs/glossary.md#full-screen-pass) of "
           f"{r.get('fullscreen_pass_ms', 0):.2f} ms, and "
           f"{m['frame_ms']['median'] / m['fill_bound_ms']:.2f}x its [fill bound](docs/glossary.md#fill-bound-geometry-bound-the-rest) of "
           f"{m['fill_bound_ms']:.1f} ms. Its [geometry bound](docs/glossary.md#fill-bound-geometry-bound-the-rest) is "
           f"{m.get('geometry_bound_ms', 0):.1f} ms "
           f"({c.get('ns_per_vertex', 0):.1f} ns a vertex, {c.get('ns_per_triangle', 0):.1f} ns a triangle). "
           f"Its fragments through the room's lit program ({c.get('ns_per_lit_fragment', 0):.2f} ns a fragment against "
           f"{c.get('ns_per_fragment', 0):.2f} for a textured pass) take {m.get('lit_bound_ms', 0):.1f} ms, already "
           f"{m.get('lit_bound_ms', 0) / m['fill_bound_ms']:.2f}x the fill bound. On llvmpipe, shading like the "
           f"room's costs more than a textured pass, whatever else is cut (99's README).", "",
           "| pass | wall ms | = fill | + geometry | + the rest | fragments | vertices | triangles |",
           "|---|---|---|---|---|---|---|---|"]
    out += [f"| {p['name']} | {p['wall_ms']:.2f} | {p.get('fill_ms', 0):.2f} | {p.get('geometry_ms', 0):.2f} | "
            f"{p['wall_ms'] - p.get('fill_ms', 0) - p.get('geometry_ms', 0):+.2f} | {p['fragments']} | "
            f"{p.get('vertices', 0)} | {p.get('triangles', 0)} |" for p in m["passes"]]
    out += ["", "(Wall times come from frames with a glFinish after every pass; llvmpipe runs vertex work on "
            "the calling thread while its rasteriser threads fill, so fill and geometry overlap and the rest can "
            "be negative.)", ""]
    # Where a pass's rest goes, from the same JSON: the per-pass glFinish, the lit program's cost
    # beyond the calibration's textured pass, and what is left (blending, rejected fragments).
    walls = sum(p["wall_ms"] for p in m["passes"])
    drawn = [p for p in m["passes"] if p["fragments"] or p.get("triangles")]
    flush = (walls - m["frame_ms"]["median"]) / max(1, len(drawn))
    extra_ns = c.get("ns_per_lit_fragment", 0) - c.get("ns_per_fragment", 0)
    out += ["### 99_full_scene: where the rest goes", "",
            f"The passes' wall times add up to {walls:.1f} ms, and the median frame is {m['frame_ms']['median']:.1f} "
            f"ms. So stopping after every pass to time it costs {walls - m['frame_ms']['median']:.1f} ms, about "
            f"{flush:.2f} ms a pass drawn. (llvmpipe bins a pass's triangles on the calling thread, and its threads "
            "rasterise them at the flush; in a frame without the stops the two overlap across passes.) And the "
            f"room's shading costs more than the calibration's textured pass: {c.get('ns_per_lit_fragment', 0):.2f} "
            f"ns a fragment through the lit program against {c.get('ns_per_fragment', 0):.2f}. So of each pass's "
            "rest beyond fill and geometry (the bench's own split):", "",
            "| pass | the rest ms | = the stop to time it | + lit shading beyond the textured pass | + what is left |",
            "|---|---|---|---|---|"]
    for p in m["passes"]:
        if p["name"] not in ("mirrors", "room", "water_reflection", "reflect_floor", "reflect_wall"):
            continue
        rest = p["wall_ms"] - p.get("fill_ms", 0) - p.get("geometry_ms", 0)
        lit = p["fragments"] * extra_ns * 1e-6
        out.append(f"| {p['name']} | {rest:+.2f} | {flush:.2f} | {lit:.2f} | {rest - flush - lit:+.2f} |")
    return out + [""]


def lod_section(r):
    sweep = sorted((x for x in r["methods"] if x.get("sweep", {}).get("name") == "--lod-error"),
                   key=lambda x: x["sweep"]["value"])
    if not sweep:
        return []
    levels = r.get("logo_levels", {})
    out = ["### 99_full_scene: the logo's level of detail", "",
           f"`full` at each setting of `--lod-error` (the default {levels.get('max_pixels', 1):g}); the "
           f"levels' triangles {levels.get('triangles')}, their errors {levels.get('errors')} (room units); "
           f"the reference's knot {levels.get('reference_triangles')} triangles. PSNR against the truth:", "",
           "| --lod-error | triangles a frame | geometry bound ms | median ms | PSNR dB | levels drawn |",
           "|---|---|---|---|---|---|"]
    for x in sweep:
        e = error(x) or {}
        out.append(f"| {x['sweep']['label']} | {sum(p.get('triangles', 0) for p in x['passes'])} | "
                   f"{x['geometry_bound_ms']:.2f} | {x['frame_ms']['median']:.2f} | "
                   f"{'inf' if e.get('psnr') is None else round(e['psnr'], 2)} | {levels_drawn(x)} |")
    # Is the time column more than noise? Its spread across the settings against a frame's own spread.
    medians = [x["frame_ms"]["median"] for x in sweep]
    noise = sorted(x["frame_ms"]["p95"] - x["frame_ms"]["median"] for x in sweep)[len(sweep) // 2]
    spread = max(medians) - min(medians)
    out += ["", f"The median times span {spread:.2f} ms across the settings; a frame's own spread (p95 - median, "
            f"the settings' median) is {noise:.2f} ms, so "
            + ("the time column is within noise here: the triangles saved do not show in the frame time." if spread <= noise
               else "the time column is beyond that noise.")]
    return out + ["", "![triangles, time and error against --lod-error](report/lod.svg)", ""]


def budget_section(r):
    b = r["error_budget"]
    out = ["The error budget (each row the full scene with one part swapped for its reference, errors "
           "against the truth, time and error removed against the row's own baseline):", "",
           "| method | baseline | median ms | vs baseline | PSNR dB | RMSE | of the baseline's RMSE removed |",
           "|---|---|---|---|---|---|---|"]
    out += [f"| {x['method']} | {x.get('baseline', b['baseline'])} | {x['median_ms']:.2f} | "
            f"{100 * x['vs_baseline']:+.1f} % | {'inf' if x['psnr'] is None else round(x['psnr'], 2)} | "
            f"{x['rmse']:.5f} | {100 * x['rmse_removed']:.0f} % |" for x in b["rows"]]
    return out + ["", "![the error budget](report/budget.svg)", ""]


for r in runs:
    lines += [f"## {r['sample']}", ""] + truth_line(r) + method_table(r) + before_section(r)
    if r["sample"] == "07_dvr":
        lines += dvr_section(r)
    if r["sample"] == "02_fresnel_water":
        lines += ["![Fresnel, Schlick and the per-vertex error](report/fresnel.svg)", ""]
    if r["sample"] == "99_full_scene":
        lines += full_scene_passes(r) + lod_section(r)
    if r.get("error_budget"):  # the bench's own: each row one module swapped for its reference
        lines += budget_section(r)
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
