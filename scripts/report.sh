#!/bin/sh
# The suite's report (not part of the test run: it takes a few minutes and times things):
# every sample's bench with --method all at 1280x720, then REPORT.md at the repository root with
# a table per technique and the plots (scripts/plot.py, matplotlib, from the same bench JSON:
# report/*.svg and *.png), which the tutorials (02, 07, 99) link as they are: one copy of each.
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
python3 scripts/report.py "$out" REPORT.md
plot=scripts/plot.py # Debian's python3 (its shebang), where python3-matplotlib is
$plot speed_error "$out"/0*.json "$out"/99_full_scene.json -o "$out/speed_error.svg" -o "$out/speed_error.png"
$plot fresnel "$out/02_fresnel_water.json" -o "$out/fresnel.svg" -o "$out/fresnel.png"
$plot dvr "$out/07_dvr.json" -o "$out/dvr.svg" -o "$out/dvr.png"
$plot budget "$out/99_full_scene.json" -o "$out/budget.svg" -o "$out/budget.png"
