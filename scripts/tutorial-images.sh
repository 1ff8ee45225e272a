#!/bin/sh
# Regenerates the images the tutorials show (not part of the test run):
#   scripts/tutorial-images.sh [build-dir]
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
out=01_reflection/images
rm -rf "$out" && mkdir -p "$out"
size=480x270
"$bin/01_reflection" --headless --size $size --time 1 --method depth --step "$out/steps" --out "$out/depth.png" >/dev/null
# keep the totals the README shows; terms and masks are in the contact sheet
rm -f "$out"/steps/*_mask.png "$out"/steps/*_term.png
for c in open crossing; do
  for m in depth stencil reference; do
    "$bin/01_reflection" --headless --size $size --time 1 --hard-case $c --method $m --out "$out/${c}_$m.png" >/dev/null
  done
done
echo "$out"
