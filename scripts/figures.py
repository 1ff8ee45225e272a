#!/usr/bin/env python3
"""Every measured figure in the READMEs, written from the committed bench JSON (report/*.json, made
by scripts/report.sh), so that a figure cannot drift from the run it quotes.

  figures.py update [REPOSITORY]   rewrite every generated table and figure in README.md, docs/*.md and NN_*/README.md
  figures.py check     the test (docs.figures): each generated table and figure is what the JSON
                       gives, REPORT.md is what scripts/report.py writes from the same JSON, and no
                       README types a time (a figure in ms) outside them

In a README, a table between
    <!-- bench-table FILE COLUMN... [rows=METHOD,...] -->  and  <!-- /bench-table -->
(or <!-- bench-passes FILE METHOD --> for one method's passes, <!-- bench-budget FILE --> for the
full scene's error budget, each row measured from its own baseline, each closed the same way)
and a figure in prose or in a cell,
    <!--fig FILE METHOD FIELD-->23.3<!--/fig-->
FILE names report/FILE.json ("05_bumpmap", "cases/05_bumpmap-k1.0-e80"). METHOD is a method's
name, or "name@label" for a sweep's row ("vertex_fresnel@8", "dvr@0.5_bilinear": _ for a space),
or "name+samples4" / "name+supersample2" for a row that samples a pixel more than once, or "truth"
for the run's truth (fields grid, frames, ms; convergence: its PSNR against twice the grid; scale: against
itself at twice the size reduced 2x2; pixel_footprint: its samples read at the pixel's footprint, against it). The columns and fields are FIELDS'
keys (psnr, rmse, max_abs, pct against the truth; edges_psnr against the truth's samples read at the
pixel's footprint; triangles:PASS a pass's triangles; own_psnr, own_rmse, own_max_abs, own_pct against the
reference rendered alike: the technique's own error), and for a figure also fragments:PASS (the fragments a pass draws, in thousands),
slower:METHOD ("12 % slower" or "3 % faster" than METHOD), times:METHOD (the ratio of the medians),
ideal:METHOD (07's model of times:METHOD: the resized passes' time at METHOD times F squared, plus the
passes drawn at the output's size), pass:NAME:METHOD (that pass's wall time as a share of its time at METHOD), fastest:METHOD (slower:METHOD of the fastest frames), spread (half the row's
frames' p5 to p95 range over its median: the noise a time difference must pass to be read),
gain:METHOD (how many dB nearer the truth than METHOD, signed)
and removed (the error budget's share of the baseline's RMSE that the method's swap removes).
A line that quotes a time that is not a measurement (a wire's byte time, an option's value) says so
with <!--not measured--> at its end."""
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def error(m):
    """The method's error: against the truth (the reference supersampled: the reference's own row has
    an error too, its aliasing), or in a JSON from before the truth against the reference, whose own
    row then has none (None)."""
    e = m.get("error")
    return None if not e or (e.get("against") == m["method"] and "truth_grid" not in e) else e


def label(m):
    """"emboss", "vertex_fresnel --grid 16", "depth --samples 4", "reference --supersample 2"."""
    text = m["method"] + (f" {m['sweep']['name']} {m['sweep']['label']}" if "sweep" in m else "")
    samples, supersample = quality(m)
    return text + (f" --samples {samples}" if samples > 1 else "") + (f" --supersample {supersample}" if supersample > 1
                                                                        else "")


def psnr_text(m):
    e = error(m)
    if not e:
        return "—"
    against = "" if e["against"] == m["_usual_against"] else f"against `{e['against']}`: "
    return against + ("inf (identical)" if e.get("psnr") is None else f"{e['psnr']:.1f}")


def error_field(key, fmt):
    return lambda m: "—" if not error(m) else fmt(error(m)[key])


def own(m):
    """The method's own error: against its reference rendered alike (the same samples a pixel), the
    aliasing both share left out; None for the reference itself or a JSON from before it."""
    e = m.get("own_error")
    return None if not e or e.get("against") == m["method"] else e


def own_field(key, fmt):
    return lambda m: "—" if not own(m) else fmt(own(m)[key])


def rmse(v):
    return "0" if v == 0 else f"{v:.3g}"


def levels(m):
    """What the passes said they drew (the bench's pass_detail: 99's logo level), one entry per run of
    consecutive passes of one kind (the same first word) that said the same, named by their common
    prefix: "water_reflection 0, reflect_floor 1, reflect_wall 2, logo 0"."""
    runs = []
    for p in m["passes"]:
        if "detail" not in p:
            continue
        level = p["detail"].split(":")[0].split()[-1]  # "logo level 2: 96x12" -> "2", "logo ref: ..." -> "ref"
        same_kind = runs and runs[-1][0][0].split("_")[0] == p["name"].split("_")[0]
        if same_kind and runs[-1][1] == level and runs[-1][2] == m["passes"].index(p) - 1:
            runs[-1][0].append(p["name"])
        else:
            runs.append([[p["name"]], level, 0])
        runs[-1][2] = m["passes"].index(p)
    return ", ".join(f"{os.path.commonprefix(names).rstrip('_')} {level}" for names, level, _ in runs) or "—"


# key: (column header, the text of one method's value)
FIELDS = {
    "method": ("method", lambda m: label(m)),
    "passes": ("passes", lambda m: str(len(m["passes"]))),
    "median": ("median ms", lambda m: f"{m['frame_ms']['median']:.1f}"),
    "p95": ("p95 ms", lambda m: f"{m['frame_ms']['p95']:.1f}"),
    "fsp": ("full-screen passes", lambda m: f"{m.get('fullscreen_passes', 0):.2f}"),
    "fill": ("fill bound ms", lambda m: f"{m.get('fill_bound_ms', 0):.1f}"),
    "geometry": ("geometry bound ms", lambda m: f"{m.get('geometry_bound_ms', 0):.1f}"),
    "lit": ("lit bound ms", lambda m: f"{m.get('lit_bound_ms', 0):.1f}"),
    "update": ("update ms", lambda m: f"{m.get('update_ms', 0):.2f}"),
    "fill_ratio": ("against its fill bound", lambda m: f"{m['frame_ms']['median'] / m['fill_bound_ms']:.2f}x"),
    "psnr": ("PSNR dB", psnr_text),
    "rmse": ("RMSE", error_field("rmse", rmse)),
    "max_abs": ("max abs", error_field("max_abs", lambda v: "0" if v == 0 else f"{v:#.2g}" if v < 0.1 else f"{v:.3f}")),
    "pct": ("pixels > 1/255", error_field("pct_over_1lsb", lambda v: "0 %" if v == 0 else f"{v:.2g} %" if v < 0.1
                                          else f"{v:.1f} %")),
    "triangles": ("triangles a frame", lambda m: f"{sum(p.get('triangles', 0) for p in m['passes']):,}"),
    "psnr2": ("PSNR dB", lambda m: psnr_text(m) if not error(m) or error(m).get("psnr") is None
              else f"{error(m)['psnr']:.2f}"),
    "levels": ("levels drawn", levels),
    # The same four against the reference sampled alike: the technique's approximation alone.
    "own_psnr": ("PSNR dB against the reference", lambda m: "—" if not own(m) else
                 "inf (identical)" if own(m).get("psnr") is None else f"{own(m)['psnr']:.1f}"),
    "own_rmse": ("RMSE against the reference", own_field("rmse", rmse)),
    # Against the truth's samples reading textures at the pixel's footprint: the texture filter left out.
    "edges_psnr": ("PSNR dB, the filter left out", lambda m: "—" if not m.get("edges_error") else
                   "inf (identical)" if m["edges_error"].get("psnr") is None else f"{m['edges_error']['psnr']:.1f}"),
    "own_max_abs": ("max abs against the reference", own_field("max_abs", lambda v: "0" if v == 0 else f"{v:#.2g}"
                                                                if v < 0.1 else f"{v:.3f}")),
    "own_pct": ("pixels > 1/255 against the reference", own_field("pct_over_1lsb", lambda v: "0 %" if v == 0 else
                                                                   f"{v:.2g} %" if v < 0.1 else f"{v:.1f} %")),
}

_runs = {}


def run(name):
    if name not in _runs:
        _runs[name] = json.load(open(os.path.join(ROOT, "report", name + ".json")))
        # What the run's errors are usually against (its reference): a row against another says so.
        against = [m["error"]["against"] for m in _runs[name]["methods"] if m.get("error")]
        for m in _runs[name]["methods"]:
            m["_usual_against"] = max(set(against), key=against.count) if against else None
    return _runs[name]


def quality(m):
    """A row's samples a pixel: (multisampled, supersampled), (1, 1) for a plain row."""
    return m.get("samples", 1), m.get("supersample", 1)


def method(name, wanted):
    base, _, label = wanted.partition("@")
    base, _, more = base.partition("+")
    want = (int(more[7:]), 1) if more.startswith("samples") else (1, int(more[11:])) if more else (1, 1)
    for m in run(name)["methods"]:
        if m["method"] == base and quality(m) == want and (m.get("sweep", {}).get("label") == label.replace("_", " ")
                                                           if label else "sweep" not in m):
            return m
    raise KeyError(f"report/{name}.json has no method {wanted}")


def truth_figure(name, field):
    t = run(name)["truth"]
    if field in ("convergence", "scale", "pixel_footprint"):
        return f"{t[field]['psnr']:.1f}"
    return f"{t[field]:.0f}" if field == "ms" else str(t[field])


def figure(name, wanted, field):
    if wanted == "truth":
        return truth_figure(name, field)
    m = method(name, wanted)
    kind, _, arg = field.partition(":")
    if kind == "triangles":  # a pass's triangles a frame
        return f"{next(p for p in m['passes'] if p['name'] == arg).get('triangles', 0):,}"
    if kind == "fragments":
        return f"{round(next(p for p in m['passes'] if p['name'] == arg)['fragments'] / 1000)}k"
    if kind == "slower":  # the word too: a noisy run can turn it round, and the sentence must still read true
        change = 100 * (m['frame_ms']['median'] / method(name, arg)['frame_ms']['median'] - 1)
        return f"{abs(change):.0f} % {'slower' if change >= 0 else 'faster'}"
    if kind == "removed":  # the error budget's: what of the baseline's RMSE this method's swap removes
        row = next(x for x in run(name)["error_budget"]["rows"] if x["method"] == wanted)
        return f"{100 * row['rmse_removed']:.0f} %"
    if kind == "times":
        return f"{m['frame_ms']['median'] / method(name, arg)['frame_ms']['median']:.2f}x"
    if kind == "ideal":  # 07's model: the resized passes' wall time at METHOD (F = 1) times F^2, plus
        # the output-space passes as measured here, over METHOD's frame (plot.py's dvr curve too)
        one = method(name, arg)
        f = m["sweep"]["value"]
        scaled = sum(p["wall_ms"] for p in one["passes"] if not p.get("output_space"))
        fixed = sum(p["wall_ms"] for p in m["passes"] if p.get("output_space"))
        return f"{(scaled * f * f + fixed) / sum(p['wall_ms'] for p in one['passes']):.2f}x"
    if kind == "pass":  # pass:NAME:METHOD, that pass's wall time here as a share of its time at METHOD
        pass_name, _, other = arg.partition(":")
        here = next(p for p in m["passes"] if p["name"] == pass_name)["wall_ms"]
        there = next(p for p in method(name, other)["passes"] if p["name"] == pass_name)["wall_ms"]
        return f"{100 * here / there:.0f} %"
    if kind == "fastest":  # slower:METHOD of the fastest frames (min): a check of the medians' reading
        change = 100 * (m['frame_ms']['min'] / method(name, arg)['frame_ms']['min'] - 1)
        return f"{abs(change):.0f} % {'slower' if change >= 0 else 'faster'}"
    if kind == "spread":  # the row's own noise: half its frames' p5 to p95 range, against its median
        t = m["frame_ms"]
        return f"{100 * (t['p95'] - t['p5']) / (2 * t['median']):.0f} %"
    if kind == "gain":  # decibels closer to the truth than METHOD
        return f"{error(m)['psnr'] - error(method(name, arg))['psnr']:+.1f}"
    return FIELDS[field][1](m)


def table(spec):
    words = spec.split()
    name, columns = words[0], [w for w in words[1:] if not w.startswith("rows=")]
    rows = next((w[5:].split(",") for w in words[1:] if w.startswith("rows=")), None)
    methods = [method(name, r) for r in rows] if rows else [m for m in run(name)["methods"] if "sweep" not in m]
    # Against what: the truth, where the run has one (a JSON from before it: the reference).
    truth = " against the truth" if run(name).get("truth") else ""
    heads = [FIELDS[c][0] + (truth if c in ("psnr", "psnr2", "rmse", "max_abs", "pct") else "") for c in columns]
    lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(FIELDS[c][1](m) for c in columns) + " |" for m in methods]
    return "\n".join(lines)


def passes_table(spec):
    """One method's passes: the bench's explanation of each as fill + geometry + the rest."""
    name, wanted = spec.split()
    lines = ["| pass | wall ms | = fill | + geometry | + the rest | fragments | vertices | triangles |", "|" + "---|" * 8]
    for p in method(name, wanted)["passes"]:
        rest = p["wall_ms"] - p.get("fill_ms", 0) - p.get("geometry_ms", 0)
        lines.append(f"| {p['name']} | {p['wall_ms']:.2f} | {p.get('fill_ms', 0):.2f} | {p.get('geometry_ms', 0):.2f} | "
                     f"{rest:+.2f} | {p['fragments']} | {p.get('vertices', 0)} | {p.get('triangles', 0)} |")
    return "\n".join(lines)


def budget_table(spec):
    """The error budget: each row the full scene with one module swapped for its reference."""
    b = run(spec.strip())["error_budget"]
    lines = ["| method | measured from | median ms | time against it | PSNR dB | RMSE | of its RMSE removed |",
             "|" + "---|" * 7]
    lines += [f"| {x['method']} | {x.get('baseline', b['baseline'])} | {x['median_ms']:.1f} | "
              f"{100 * x['vs_baseline']:+.0f} % | {'inf' if x['psnr'] is None else format(x['psnr'], '.2f')} | "
              f"{x['rmse']:.5f} | {100 * x['rmse_removed']:.0f} % |" for x in b["rows"]]
    return "\n".join(lines)


TABLES = {"table": table, "passes": passes_table, "budget": budget_table}
TABLE = re.compile(r"(<!-- bench-(table|passes|budget) ([^>]*?) -->\n)(.*?)(<!-- /bench-\2 -->)", re.S)
FIG = re.compile(r"<!--fig ([^ >]+) ([^ >]+) ([^ >]+)-->(.*?)<!--/fig-->")


def render(text):
    text = TABLE.sub(lambda m: m.group(1) + TABLES[m.group(2)](m.group(3)) + "\n" + m.group(5), text)
    return FIG.sub(lambda m: f"<!--fig {m.group(1)} {m.group(2)} {m.group(3)}-->{figure(*m.groups()[:3])}<!--/fig-->", text)


TIME = re.compile(r"\b\d+(?:\.\d+)?\s?ms\b")


def typed_times(text):
    """Times in prose that no generated figure wrote (code blocks and generated parts left out)."""
    found, fenced, times_table = [], False, False
    for number, line in enumerate(TABLE.sub("", text).split("\n"), 1):
        if line.startswith("```"):
            fenced = not fenced
        if fenced or "<!--not measured-->" in line:
            continue
        bare = re.sub(r"`[^`]*`", "", FIG.sub("", line))
        found += [(number, t) for t in TIME.findall(bare)]
        if not bare.startswith("|"):
            times_table = False
        elif not times_table:  # a table's header: does it have a column of times?
            times_table = bool(re.search(r"\bms\b", bare))
        elif any(re.fullmatch(r"\s*[-+]?\d+(\.\d+)?\s*", cell) for cell in bare.strip("|").split("|")[1:]):  # after the row's label
            found.append((number, "a number typed into a table of times"))
    return found


def readmes():
    yield os.path.join(ROOT, "README.md")
    docs = os.path.join(ROOT, "docs")
    for f in sorted(os.listdir(docs)) if os.path.isdir(docs) else []:
        if f.endswith(".md"):
            yield os.path.join(docs, f)
    for d in sorted(os.listdir(ROOT)):
        path = os.path.join(ROOT, d, "README.md")
        if re.match(r"\d\d_", d) and os.path.exists(path):
            yield path


def main(mode):
    failed = 0
    for path in readmes():
        text = open(path).read()
        rel = os.path.relpath(path, ROOT)
        try:
            new = render(text)
        except (KeyError, StopIteration, OSError) as e:
            print(f"FAIL: {rel}: {e}")
            failed += 1
            continue
        if mode == "update":
            if new != text:
                open(path, "w").write(new)
                print(f"{rel}: rewritten")
            continue
        old_lines, new_lines = text.split("\n"), new.split("\n")
        for number, (a, b) in enumerate(zip(old_lines, new_lines), 1):
            if a != b:
                print(f"FAIL: {rel}:{number}: says {a.strip()[:120]!r}, the JSON gives {b.strip()[:120]!r}")
                failed += 1
        for number, t in typed_times(text):
            print(f"FAIL: {rel}: a typed time {t!r} (line ~{number}): write it as a <!--fig--> from the bench JSON")
            failed += 1
    if mode == "check":
        with tempfile.TemporaryDirectory() as scratch:
            made = os.path.join(scratch, "REPORT.md")
            written = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "report.py"),
                                      os.path.join(ROOT, "report"), made], capture_output=True, text=True)
            same = written.returncode == 0 and open(made).read() == open(os.path.join(ROOT, "REPORT.md")).read()
        if not same:
            print("FAIL: REPORT.md is not what scripts/report.py writes from report/*.json")
            failed += 1
        print("figures: " + ("every figure matches the bench JSON" if not failed else f"{failed} failed"))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or sys.argv[1] not in ("update", "check"):
        sys.exit("usage: figures.py update|check [REPOSITORY]")
    if len(sys.argv) == 3:  # another copy of the repository (tests/tools/figures_test.py)
        ROOT = os.path.abspath(sys.argv[2])
    sys.exit(main(sys.argv[1]))
