#!/bin/sh
# Valgrind memcheck on one headless frame of every sample (outside the default test run: about a
# minute a sample under valgrind): no invalid reads or writes, no definite leaks from the project's
# own code; the driver's and the loader's are suppressed in tests/valgrind.supp, each explained.
#   tests/tools/valgrind_all.sh [build-dir]
set -eu
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin
failed=0
for s in 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 08_flybox 99_full_scene; do
  log=$(mktemp)
  # A run that loads OpenImageIO (EXR or JPEG slices, say) meets its thread pool timing itself with
  # RDTSCP: valgrind (3.19, Debian 12) cannot decode that instruction and stops the program, which
  # is no finding. PNG is read without it, so every sample's default frame runs.
  if valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
       --suppressions=tests/valgrind.supp "$bin/$s" --headless --size 64x36 --out "$log.png" >"$log" 2>&1; then
    echo "ok: $s"
  elif grep -q "unhandled instruction bytes: 0xF 0x1 0xF9" "$log"; then
    echo "skipped: $s (valgrind cannot run OpenImageIO's RDTSCP; $(grep -c 'Invalid' "$log") invalid accesses before it)"
  else
    echo "FAIL: $s (log: $log)"; grep -E "Invalid|definitely lost|ERROR SUMMARY" "$log" | head -5
    failed=1
  fi
  rm -f "$log.png"
done
exit $failed
