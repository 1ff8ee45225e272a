#!/bin/sh
# Regenerates the images the tutorials show (not part of the test run): each sample's
# images/commands.txt, run in its images folder with the build's bin/ on PATH; what the README does
# not show is removed. The test tutorial.images.NN checks that each image still matches its command.
#   scripts/tutorial-images.sh [build-dir] [sample...]     (default: every sample below)
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
[ $# -gt 0 ] && shift
for s in ${@:-01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 08_flybox 99_full_scene}; do
  python3 tests/tools/tutorial_images.py generate "$s" "$bin"
done
