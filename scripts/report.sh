#!/bin/sh
# The suite's report (not part of the test run: it takes a few minutes and times things):
# every sample's bench with --method all at 1280x720, then REPORT.md at the repository root with
# a table per technique and a speed-against-error plot (report/speed_error.png, drawn by
# tools/report_plot.c with the HUD's font).
#   scripts/report.sh [build-dir] [seconds per method]
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
seconds=${2:-1.5}
out=report
mkdir -p "$out"
for s in 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 99_full_scene; do
  extra=""
  [ "$s" = 07_dvr ] && extra="--load 4"
  "$bin/$s" --headless --bench --method all --bench-warmup 0.5 --bench-seconds "$seconds" $extra \
    --bench-json "$out/$s.json" > "$out/$s.txt"
  echo "$out/$s.json"
done
# The benches that are not a sample's --bench: start-up times, the Flybox's poll against the wire.
python3 tests/bench/startup.py "$bin" > "$out/startup.md"
"$bin/bench_flybox_poll" > "$out/flybox_poll.txt"
python3 scripts/report.py "$out" REPORT.md "$bin/report_plot"
