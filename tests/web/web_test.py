#!/usr/bin/env python3
"""A sample's web page against its native build, in Debian's headless chromium (docs/DESIGN.md
section 9): the page's dumped frame against the native osmesa frame with the same options
(PSNR at least 30 dB, by the native program's own --compare), every method's frame the same way,
a `pass` in the query stopping where --pass stops, a bad option's one line
in #error exactly as the native program prints it, and the interactive page: the stepper, the
term view, a clicked pixel's history.

  web_test.py NATIVE_BINARY WEB_DIR PLAYWRIGHT_DIR [--interactive-only] -- OPTIONS...
"""
import functools
import http.server
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import caselib  # noqa: E402
from caselib import finish, report  # noqa: E402

DRIVER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "page_driver.js")


def query_of(options):
    """--size 160x90 --time 1 --hud -> size=160x90&time=1&hud"""
    parts, i = [], 0
    while i < len(options):
        key = options[i][2:]
        if i + 1 < len(options) and not options[i + 1].startswith("--"):
            parts.append(f"{key}={options[i + 1]}")
            i += 2
        else:
            parts.append(key)
            i += 1
    return "&".join(parts)


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(directory):
    handler = functools.partial(QuietHandler, directory=directory)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def native(binary, args, out_dir, name):
    """The native run: its PNG path, or its stderr's text on failure."""
    png = os.path.join(out_dir, name + ".native.png")
    r = subprocess.run([binary, "--headless", "--backend", "osmesa", *args, "--out", png],
                       capture_output=True, text=True, timeout=120)
    return (png if r.returncode == 0 else None), r.stderr.strip(), r.returncode


def compare(binary, args, reference):
    """The native osmesa frame of args against the image reference, by the program's own --compare
    (docs/DESIGN.md section 6): the PSNR in dB (inf: the same pixels), or -1 when either is missing."""
    if not reference:
        return -1.0
    r = subprocess.run([binary, "--headless", "--backend", "osmesa", *args, "--compare", reference],
                       capture_output=True, text=True, timeout=120)
    found = re.search(r" psnr=(\S+)", r.stdout)
    return float(found.group(1)) if r.returncode == 0 and found else -1.0


def main():
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    binary, web_dir, playwright = (os.path.abspath(a) for a in argv[:3])
    flags, options = argv[3:split], argv[split + 1:]
    sample = os.path.basename(binary)
    page = os.path.join(web_dir, sample + ".html")
    if not os.path.exists(page) or not os.path.isdir(os.path.join(playwright, "playwright-core")):
        # A plain ctest in build/ without the web build: skipped, saying why (ctest's skip, 77).
        print(f"skipped: no web build ({page}) or no playwright-core in {playwright}: "
              "run scripts/quickstart.sh web, then ctest --preset web")
        sys.exit(77)
    server = serve(web_dir)
    base = f"http://127.0.0.1:{server.server_address[1]}/{sample}.html"
    # The pass tests need a method with two passes at least: the default one, or the first that has.
    listed = subprocess.run([binary, "--list-methods"], capture_output=True, text=True).stdout.splitlines()
    methods = [line.split()[0] for line in listed]
    reference = next((line.split()[0] for line in listed if line.endswith("[reference]")), None)
    passes_of = {m: [line.split()[1] for line in subprocess.run([binary, "--list-passes", "--method", m],
                                                                  capture_output=True, text=True).stdout.splitlines()[1:]]
                 for m in methods}
    method = next((m for m in methods if len(passes_of[m]) >= 2), methods[0])
    out = tempfile.mkdtemp(prefix=f"bl-web-{sample}-")
    # The last pass whose natively stopped frame differs from all passes' (an overlay pass, a cursor,
    # may leave a headless frame as it is): stopping there shows whether the page stopped.
    nat_all, _, _ = native(binary, [*options, "--method", method], out, "all")
    stop = next((k for k in range(len(passes_of[method]) - 1, 0, -1)
                 if 0 <= compare(binary, [*options, "--method", method, "--pass", str(k)], nat_all) < 60), 1)
    q = query_of(options)
    amp = "&" if q else ""
    mq = f"{q}{amp}method={method}"
    cases = {}
    if "--interactive-only" not in flags:
        if reference and reference != methods[0]:  # most references draw into a float target
            cases["reference"] = f"{q}{amp}method={reference}&dump"
        for m in methods[1:]:  # every other method renders in the page too
            if m != reference:
                cases[f"method_{m}"] = f"{q}{amp}method={m}&dump"
        cases.update({"frame": f"{q}{amp}dump", "pass": f"{mq}&pass={stop}&dump",
                      "samples": f"{q}{amp}samples=4&dump",
                      "bad_method": f"{q}{amp}method=nosuch&dump", "unknown": f"{q}{amp}bogus=1&dump",
                      # A value cut at a NUL, a flag given a value, dump given one: each refused.
                      "nul": f"{q}{amp}method={method}%00junk&dump", "flag_value": f"{q}{amp}hud=1&dump",
                      "dump_value": f"{q}{amp}dump=0"})
    cases["page"] = f"!{stop}!{mq}"
    # A bad query on the interactive page: its line once, nothing that cannot work beside it.
    unsized = query_of([o for k, o in enumerate(options) if o != "--size" and (k == 0 or options[k - 1] != "--size")])
    cases.update({"live_size": f"?{unsized}{'&' if unsized else ''}size=0x0", "live_method": f"?{q}{amp}method=nonsense",
                  "live_bogus": f"?{q}{amp}bogus=1", "live_slip": f"?{q}{amp}methd={method}",
                  "live_out": f"?{q}{amp}out=x.png", "live_step": f"?{q}{amp}step=steps",
                  "live_bench": f"?{q}{amp}bench", "pixel_query": f"@{q}{amp}pixel=10,10"})
    if "--flybox" in flags:  # 08: the emulator in the page, and a serial device refused
        cases.update({"sim": f"{q}{amp}flybox=sim&dump", "serial": f"{q}{amp}flybox=/dev/ttyS0&dump",
                      "gauges": f"!0!{q}{amp}flybox=sim"})
    r = subprocess.run(["node", DRIVER, playwright, base, out, *[f"{k}={v}" for k, v in cases.items()]],
                       capture_output=True, text=True, timeout=600)
    server.shutdown()
    for name in cases:
        failed = os.path.join(out, name + ".failed")
        if os.path.exists(failed):
            report(False, f"{sample} {name}: the page did not finish: {open(failed).read().strip()[:600]}")
    if r.returncode not in (0, 1):
        report(False, f"{sample}: the driver failed: {r.stderr.strip()[:600]}")

    def page_png(name):
        p = os.path.join(out, name + ".png")
        return p if os.path.exists(p) else None

    def page_error(name):
        p = os.path.join(out, name + ".error")
        return open(p).read().strip() if os.path.exists(p) else None

    if "frame" in cases:
        frame_text = open(os.path.join(out, "frame.frame")).read() if os.path.exists(os.path.join(out, "frame.frame")) else ""
        report(frame_text.startswith("data:image/png;base64,"), f"{sample}: #frame holds a PNG data URL ({frame_text!r})")
        value = compare(binary, options, page_png("frame"))
        report(value >= 30, f"{sample}: the page's frame against the native osmesa frame: {value:.2f} dB (>= 30)"
               + ("" if value >= 0 else f" [page: {page_error('frame')}]"))
        if "reference" in cases:
            value = compare(binary, [*options, "--method", reference], page_png("reference"))
            report(value >= 30, f"{sample}: method={reference} against the native: {value:.2f} dB (>= 30)"
                   + ("" if value >= 0 else f" [page: {page_error('reference')}]"))
        for m in methods[1:]:
            if f"method_{m}" in cases:
                value = compare(binary, [*options, "--method", m], page_png(f"method_{m}"))
                report(value >= 30, f"{sample}: method={m} against the native: {value:.2f} dB (>= 30)"
                       + ("" if value >= 0 else f" [page: {page_error(f'method_{m}')}]"))
        value = compare(binary, [*options, "--samples", "4"], page_png("samples"))
        report(value >= 30, f"{sample}: samples=4 (multisampled) against the native --samples 4: {value:.2f} dB (>= 30)"
               + ("" if value >= 0 else f" [page: {page_error('samples')}]"))
        same = compare(binary, [*options, "--method", method, "--pass", str(stop)], page_png("pass"))
        full = compare(binary, [*options, "--method", method], page_png("pass"))
        report(same >= 30 and same > full, f"{sample}: method={method}&pass={stop} stops where --pass {stop} stops: "
               f"{same:.2f} dB against --pass {stop}, {full:.2f} dB against all {len(passes_of[method])} passes"
               + ("" if same >= 0 else f" [page: {page_error('pass')}]"))
        for name, args in (("bad_method", ["--method", "nosuch"]), ("unknown", ["--bogus=1"]), ("nul", None),
                           ("flag_value", ["--hud=1"]), ("dump_value", None)):
            if args is None:  # refused by the page before the program runs, in the native style
                line, status = (f"{sample}: --method: a NUL character in the query" if name == "nul"
                                else f"{sample}: dump takes no value"), 2
            else:
                _, line, status = native(binary, [*options, *args], out, name)
            if name == "unknown":  # the page's words: a query key, and its list on the page
                line = f"{sample}: unknown query key 'bogus' (every key this page takes is listed below)"
            shown = page_error(name)
            report(status == 2 and shown == line and "\n" not in line,
                   f"{sample}: {name}: #error shows the native line {line!r} (page: {shown!r}); no frame: "
                   f"{page_png(name) is None}")
            report(page_png(name) is None, f"{sample}: {name}: nothing drawn")
    unsized_options = [o for k, o in enumerate(options) if o != "--size" and (k == 0 or options[k - 1] != "--size")]
    for name, args in (("live_size", ["--size=0x0"]), ("live_method", ["--method=nonsense"]),
                       ("live_bogus", ["--bogus=1"]), ("live_slip", [f"--methd={method}"]), ("live_out", None),
                       ("live_step", None), ("live_bench", None)):
        p = os.path.join(out, name + ".refused.json")
        seen = json.load(open(p)) if os.path.exists(p) else None
        if args is None:  # a page writes no files: refused before the program runs, in one line
            key = name[5:]
            said = "a page has no bench" if key == "bench" else "a page writes no files: "
            ok = seen is not None and seen["error"].startswith(f"{sample}: ?{key}: {said}")
        else:
            _, line, _ = native(binary, [*(unsized_options if name == "live_size" else options), *args], out, name)
            if name in ("live_bogus", "live_slip"):  # in the page's words, the keys listed below it
                hint = "did you mean method? " if name == "live_slip" else ""
                key = "bogus" if name == "live_bogus" else "methd"
                line = f"{sample}: unknown query key '{key}' ({hint}every key this page takes is listed below)"
            ok = seen is not None and seen["error"] == line and (name not in ("live_bogus", "live_slip") or
                                                                 seen["options_listed"])
        report(ok and seen["times"] == 1 and not seen["canvas"] and seen["buttons"] == 0 and seen["tutorial"],
               f"{sample}: ?{(args or [name[5:]])[0].lstrip('-')}: its line once, no canvas, no controls, the "
               f"tutorial beside it: {seen}")
    # ?pixel=X,Y: the history shown from the first frame, the pixel marked, as a click shows it.
    p = os.path.join(out, "pixel_query.pixel.json")
    seen = json.load(open(p)) if os.path.exists(p) else None
    report(seen is not None and (seen["caption"] or "").startswith(f"{sample}, ") and "pixel 10,10" in seen["caption"]
           and seen["rows"] >= 1 and seen["marker"] and seen["error"] == "",
           f"{sample}: ?pixel=10,10 shows that pixel's history unclicked: {seen}")
    index = open(os.path.join(web_dir, "index.html")).read()
    report(f'<img src="thumbs/{sample}.png"' in index and os.path.exists(os.path.join(web_dir, "thumbs", sample + ".png")),
           f"{sample}: index.html shows its picture")
    gauges_path = os.path.join(out, "gauges.json")
    if "gauges" in cases:
        g = json.load(open(gauges_path)) if os.path.exists(gauges_path) else {}
        report(g.get("gauges") is True and g.get("stick") is not None,
               f"{sample}: ?flybox=sim draws the stick's, the levers' and the buttons' gauges: {g.get('gauges')}")
    # --help's title: "NAME: SUMMARY", the summary on a line of its own where the two pass 100 columns.
    helped = subprocess.run([binary, "--help"], capture_output=True, text=True).stdout
    summary = " ".join(helped.split("\n\nusage:")[0].split())
    report(f'<a href="{sample}.html">' in index and f"<p>{summary.split(': ', 1)[1]}</p>" in index,
           f"{sample}: index.html links its page with its summary ({summary!r})")
    # The page is the tutorial: the README rendered beside the frame, its images beside it, no
    # literal Markdown anywhere (a heading's #, a list's "- ", a table's "|" in a paragraph).
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", sample, "README.md")
    text = open(source).read()
    rendered = open(page).read()
    article = rendered[rendered.find('<article class="readme">'):rendered.find("</article>")]
    title = html.escape(text.splitlines()[0].lstrip("# ").strip(), quote=False)
    tables, images = text.count("\n|---"), len(re.findall(r"!\[[^]]*\]\(images/", text))
    shown_images = re.findall(r'<img[^>]* src="([^"]+)"', article)
    report("<h1" in article and title in article and article.count("<table") >= tables and
           len(shown_images) >= images and all(os.path.exists(os.path.join(web_dir, i)) for i in shown_images),
           f"{sample}: the page is its tutorial: {article.count('<table')} tables of {tables}, "
           f"{len(shown_images)} images of {images}, each beside it")
    prose = re.sub(r"<(pre|code)\b.*?</\1>", "", article, flags=re.S)
    # A table's images open whole at a click (05's terms are small in their cells).
    cell_images = re.findall(r'<td[^>]*>\s*(<a href="[^"]+" title="open it whole">)?<img ', article)
    report(all(cell_images), f"{sample}: each of its {len(cell_images)} table images opens whole at a click")
    # The glossary is served with the site: a term links to its entry there, each entry named exists.
    glossary_path = os.path.join(web_dir, "glossary.html")
    glossary = open(glossary_path, encoding="utf-8").read() if os.path.exists(glossary_path) else ""
    terms = set(re.findall(r'href="glossary\.html#([^"]+)"', article))
    missing = sorted(t for t in terms if f'id="{t}"' not in glossary)
    report(terms and glossary and not missing and "docs/glossary.md" not in article,
           f"{sample}: its {len(terms)} terms link to the site's glossary.html, every entry there: missing {missing}")
    literal = [m for m in re.findall(r"<p>(.{0,60})", prose) if re.match(r"(- |\* |#+ |\|)", m)]
    literal += [line for line in re.sub(r"<[^>]+>", "\n", prose).split("\n")
                if re.match(r"\s*(#{1,6} |\|.*\|\s*$|!\[)", line)]
    report(not literal, f"{sample}: no literal Markdown on the page: {literal[:3]}")
    live_links = re.findall(r'<a class="live" href="\?[^"]*" data-args="([^"]+)"', article)
    report(len(live_links) > 0, f"{sample}: the tutorial's commands are live links: {len(live_links)}, "
           f"as {live_links[:2]}")
    shown_path = os.path.join(out, "page.json")
    if os.path.exists(shown_path):
        shown = json.load(open(shown_path))
        passes = subprocess.run([binary, "--list-passes", "--method", method], capture_output=True, text=True).stdout
        report(shown["pass"].startswith(f"pass {stop}/") and shown["summary"] and shown["summary"] in passes,
               f"{sample}: the stepper's next, {stop} times: {shown['pass']!r}, its summary from the pass table")
        report(shown["blend"].startswith("blend: "), f"{sample}: the pass's blend shown: {shown['blend']!r}")
        report(shown["term"] is True, f"{sample}: the term view is on after its toggle")
        report(len(shown["methods"]) == len(methods), f"{sample}: the method selector lists the {len(methods)} methods")
        t = shown["pixel"]
        report(t is not None and t["caption"].startswith(f"{sample}, {method}: pixel ") and t["rows"] >= 1 and
               t["header"][:4] == ["#", "pass", "ch", "blend: factor \u00d7 src (the term) + factor \u00d7 dst"] and
               "before \u2192 after" in t["header"],
               f"{sample}: a click shows the pixel's history as a table: {t}")
        report("\u2192" not in shown["log"] and "blend:" not in shown["log"],
               f"{sample}: the history is shown once (not again in the log): log {shown['log'][:120]!r}")
        report(shown["error"] == "", f"{sample}: the interactive page shows no error")
        report(shown["click_errors"] == [], f"{sample}: a click logs no error in the console: {shown['click_errors']}")
        for width, seen in sorted(shown.get("widths", {}).items()):
            report(seen["scroll"] <= seen["client"],
                   f"{sample}: at {width} px wide the page is {seen['scroll']} px wide (no wider: tables and listings "
                   f"scroll in their own blocks); past its edge: {seen['past']}")
        report(sorted(shown.get("widths", {})) == ["1440", "390"], f"{sample}: measured at a phone's and a desktop's width")
        b = shown.get("blend_tried")
        report(b is not None and b["other"] in b["tried"] and "(tried in its place)" in b["tried"] and
               b["own_button"] and b["back"] == b["own"],
               f"{sample}: another blend equation tried on pass {stop}, then the technique's own again: {b}")
        lv = shown.get("live") or {}
        if lv.get("method"):
            report(lv.get("shown", "").startswith(lv["method"]) and lv.get("url", "").endswith(f"{sample}.html?{mq}"),
                   f"{sample}: a live link of the tutorial's sets the frame without a reload: {lv}")
        report(re.search(r"PSNR \d+\.\d\d dB against the truth", shown["truth"] or "") is not None,
               f"{sample}: the difference from the truth, its truth whole and its PSNR shown: {shown['truth']!r}")
        report(shown["samples_offered"][:1] == [1] and 4 in shown["samples_offered"] and shown["samples_taken"] == "4",
               f"{sample}: the samples a pixel offered {shown['samples_offered']}, 4 taken: {shown['samples_taken']}")
        report(re.fullmatch(r"\d+\.\d\d", shown["frame_ms"]) is not None and float(shown["frame_ms"]) > 0,
               f"{sample}: the frame time shown, one frame's start to the next: {shown['frame_ms']} ms")
        if sample == "08_flybox":  # its state of several lines shown as lines, not run on
            report(len(shown["status_lines"].splitlines()) >= 3 and shown["status"] == "",
                   f"{sample}: its state as lines: {shown['status_lines']!r}")
        if sample == "07_dvr":  # its HUD line, beside the frame time, naming its own key for auto
            report("DVR F" in shown["status"] and "R auto" in shown["status"],
                   f"{sample}: the sample's own state shown: {shown['status']!r}")
            d = (shown.get("clock") or {}).get("dvr") or {}
            report("R auto on or off" in (shown.get("sample_keys") or ""),
                   f"{sample}: the page says its own keys as --help does: {shown.get('sample_keys')!r}")
            report("F 0.250" in d.get("status", "") and d.get("field") == "0.25",
                   f"{sample}: --dvr changed live on the page: 0.25 taken: {d}")
        c = shown.get("clock") or {}
        report(c.get("first", "").endswith("pause") and c.get("clicked", "").endswith("play") and
               c.get("again") == c.get("first") and c.get("held") == "2.50 s" and c.get("held_play", "").endswith("play"),
               f"{sample}: the clock: pause, play, and a moment on the slider held there: {c}")
        report(c.get("options_disabled") == [], f"{sample}: every option is a live field: disabled "
               f"{c.get('options_disabled')}")
        o = shown["option"]
        if o:
            taken = float(o["taken"]) == float(o["max"]) and float(o["refused"]) == float(o["max"])
            said = o["refusal"].strip()
            report(taken and said.startswith(sample + ": --") and "expected" in said and "\n" not in said and
                   "expected" not in o["log"],
                   f"{sample}: an option field: its largest value {o['max']} taken ({o['taken']}), one past it "
                   f"refused ({o['refused']}) in one line beside the options {said!r}")
            report(o["after"] == "", f"{sample}: the refusal clears on the next action that succeeds "
                   f"(after it: {o['after']!r})")
    else:
        report(False, f"{sample}: the interactive page reported nothing")
    if "sim" in cases:
        report(page_png("sim") is not None, f"{sample}: ?flybox=sim flies on the page's emulator: "
               f"{page_error('sim') or 'a frame'}")
        report((page_error("serial") or "").endswith("(the page offers --flybox sim and --gamepad)"),
               f"{sample}: a serial device on the page: {page_error('serial')!r}")
    if not caselib.failed: # a failure keeps what the page showed, to look at
        shutil.rmtree(out, ignore_errors=True)
    else:
        print(f"what the pages showed: {out}")
    finish()


if __name__ == "__main__":
    main()
