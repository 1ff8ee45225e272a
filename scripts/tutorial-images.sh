#!/bin/sh
# Regenerates the images the tutorials show (not part of the test run):
#   scripts/tutorial-images.sh [build-dir] [sample...]     (default: every sample below)
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
[ $# -gt 0 ] && shift
size=480x270

# fresh SAMPLE: empties SAMPLE/images and sets $out to it
fresh() { out=$1/images; rm -rf "$out" && mkdir -p "$out"; }
# steps SAMPLE ARGS...: the step-through dump, keeping the totals and the contact sheet
steps() {
  s=$1; shift
  "$bin/$s" --headless --size $size --time 1 --step "$out/steps" "$@" >/dev/null
  rm -f "$out"/steps/*_mask.png "$out"/steps/*_term.png "$out"/steps/*_term.exr
}

images_01_reflection() {
  fresh 01_reflection
  steps 01_reflection --method depth --out "$out/depth.png"
  for c in open crossing; do
    for m in depth stencil reference; do
      "$bin/01_reflection" --headless --size $size --time 1 --hard-case $c --method $m --out "$out/${c}_$m.png" >/dev/null
    done
  done
}

images_02_fresnel_water() {
  fresh 02_fresnel_water
  steps 02_fresnel_water --method vertex_fresnel --out "$out/vertex_fresnel.png"
  python3 scripts/fresnel_plot.py "$out/fresnel.svg" >/dev/null
  grazing="--eye 2.6,0.95,2.6 --look 0.6,0.8,0.6"
  for m in vertex_fresnel pixel_schlick reference; do
    "$bin/02_fresnel_water" --headless --size $size --time 1 --method $m --out "$out/$m.png" >/dev/null
  done
  for g in 2 8; do
    "$bin/02_fresnel_water" --headless --size $size --time 1 $grazing --grid $g --out "$out/grazing_grid$g.png" >/dev/null
  done
  "$bin/02_fresnel_water" --headless --size $size --time 1 $grazing --method reference --out "$out/grazing_reference.png" >/dev/null
  "$bin/02_fresnel_water" --headless --size $size --time 1 --eye 2.4,0.5,2.4 --look 1.25,0.6,1.25 --out "$out/eye_below.png" >/dev/null
}

for s in ${@:-01_reflection 02_fresnel_water}; do
  "images_$s"
  echo "$s/images"
done
