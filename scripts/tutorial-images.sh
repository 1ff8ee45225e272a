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

# keep_terms SAMPLE PASS ARGS...: the term of one pass as well (what it multiplies the frame by)
keep_terms() {
  s=$1 pass=$2; shift 2
  d=$(mktemp -d)
  "$bin/$s" --headless --size $size --time 1 --step "$d" "$@" >/dev/null
  cp "$d"/*_"$pass"_term.png "$out/steps/"
  rm -rf "$d"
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

images_03_lightmap() {
  fresh 03_lightmap
  steps 03_lightmap --method multipass --out "$out/multipass.png"
  keep_terms 03_lightmap lightmap --method multipass
  for m in multipass_2x singlepass; do
    "$bin/03_lightmap" --headless --size $size --time 1 --method $m --out "$out/$m.png" >/dev/null
  done
  along="--eye 3.0,0.1,3.0 --look -3,0.05,-3"
  for fix in offset lequal less; do
    "$bin/03_lightmap" --headless --size $size --time 1 $along --depth-fix $fix --out "$out/along_floor_$fix.png" >/dev/null
  done
}

images_04_lightmap_add() {
  fresh 04_lightmap_add
  steps 04_lightmap_add --method add_multipass --out "$out/add_multipass.png"
  keep_terms 04_lightmap_add lobes --method add_multipass
  for m in modulate_first float; do
    "$bin/04_lightmap_add" --headless --size $size --time 1 --method $m --out "$out/$m.png" >/dev/null
  done
  "$bin/04_lightmap_add" --headless --size $size --time 1 --lobe-gain 4 --out "$out/saturated.png" >/dev/null
  "$bin/04_lightmap_add" --headless --size $size --time 1 --lobe-gain 4 --method float --out "$out/saturated_float.png" >/dev/null
  for t in 0 1 2 3; do # the fade over one cycle (4 s)
    "$bin/04_lightmap_add" --headless --size 240x135 --time $t --out "$out/fade_$t.png" >/dev/null
  done
}

images_05_bumpmap() {
  fresh 05_bumpmap
  steps 05_bumpmap --method emboss --out "$out/emboss.png"
  # every term too: the original's diagrams show each term beside the running total
  "$bin/05_bumpmap" --headless --size $size --time 1 --method emboss --step "$out/terms" >/dev/null
  rm -f "$out"/terms/*_mask.png "$out"/terms/*_total.png "$out"/terms/steps.json "$out"/terms/contact.png
  for m in emboss_float normalmap reference; do
    "$bin/05_bumpmap" --headless --size $size --time 1 --method $m --out "$out/$m.png" >/dev/null
  done
  for el in 80 45 15 5; do
    for m in emboss reference; do
      "$bin/05_bumpmap" --headless --size 240x135 --time 1 --light-elevation $el --method $m --out "$out/elevation_${el}_$m.png" >/dev/null
    done
  done
  for m in emboss emboss_float; do
    "$bin/05_bumpmap" --headless --size $size --time 1 --bump-scale 1.5 --method $m --out "$out/clamped_$m.png" >/dev/null
  done
  "$bin/05_bumpmap" --headless --size $size --time 1 --shift-texels 6 --out "$out/double_vision.png" >/dev/null
}

images_06_texture3d() {
  fresh 06_texture3d
  steps 06_texture3d --method multipass_2d --out "$out/multipass_2d.png"
  keep_terms 06_texture3d slice_2 --method multipass_2d
  "$bin/06_texture3d" --headless --size $size --time 1 --out "$out/texture3d.png" >/dev/null
  oiiotool 06_texture3d/slices/slice_1.png 06_texture3d/slices/slice_2.png 06_texture3d/slices/slice_3.png \
    06_texture3d/slices/slice_4.png --mosaic 4x1 -o "$out/slices.png"
  for wrap in repeat clamp; do # the blend over one cycle (10 s), eight frames a strip
    frames=""
    for t in 0 1.5 3 4.5 6 7.5 9 10.5; do
      "$bin/06_texture3d" --headless --size 160x90 --time $t --wrap $wrap --out "$out/strip_$t.png" >/dev/null
      frames="$frames $out/strip_$t.png"
    done
    oiiotool $frames --mosaic 8x1 -o "$out/strip_$wrap.png"
    rm -f $frames
  done
  for g in on off; do
    "$bin/06_texture3d" --headless --size $size --time 100000 --speed 100 --guard $g --out "$out/guard_$g.png" >/dev/null
  done
}

images_07_dvr() {
  # keeps the plot's bench data (speed_error.svg comes from images/bench.json, measured with
  # tests/bench/dvr_ratio.py's settings on an idle machine: regenerate both together)
  keep=$(mktemp -d); cp 07_dvr/images/bench.json 07_dvr/images/speed_error.svg "$keep"/ 2>/dev/null || true
  fresh 07_dvr
  cp "$keep"/* "$out"/ 2>/dev/null || true; rm -rf "$keep"
  steps 07_dvr --dvr 0.5 --cursor 300,100 --out "$out/dvr_0.5.png"
  frames=""
  for f in 1 0.75 0.5 0.375 0.25; do
    "$bin/07_dvr" --headless --size 320x180 --time 1 --dvr $f --cursor 200,66 --out "$out/strip_$f.png" >/dev/null
    frames="$frames $out/strip_$f.png"
  done
  oiiotool $frames --mosaic 5x1 -o "$out/strip.png"
  rm -f $frames
  for m in resized native; do
    "$bin/07_dvr" --headless --size $size --time 1 --dvr 0.25 --cursor 300,100 --cursor-method $m --out "$out/cursor_$m.png" >/dev/null
  done
  for f in bilinear bicubic; do
    "$bin/07_dvr" --headless --size $size --time 1 --dvr 0.25 --filter $f --out "$out/filter_$f.png" >/dev/null
  done
}

images_99_full_scene() {
  fresh 99_full_scene
  "$bin/99_full_scene" --headless --size 960x540 --time 4 --out "$out/room.png" >/dev/null
  "$bin/99_full_scene" --headless --size $size --time 10 --step "$out/steps" --out "$out/tour_10.png" >/dev/null
  rm -f "$out"/steps/*.png.tmp "$out"/steps/*_mask.png "$out"/steps/*_term.png "$out"/steps/*_total.png # the sheet has them
  for t in 0 25; do
    "$bin/99_full_scene" --headless --size $size --time $t --out "$out/tour_$t.png" >/dev/null
  done
  "$bin/99_full_scene" --headless --size 240x135 --frames 60 --tour --out "$out/tour.gif" >/dev/null
}

for s in ${@:-01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 99_full_scene}; do
  "images_$s"
  echo "$s/images"
done
