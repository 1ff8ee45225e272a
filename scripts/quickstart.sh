#!/bin/sh
# The README's quick start: installs the Debian packages bumplogo needs (only those missing),
# configures and builds with the default preset, then
#   scripts/quickstart.sh demo   runs the main demo: a window when a display is there, otherwise
#                                headless, writing an image and printing its path;
#   scripts/quickstart.sh test   runs the whole test suite with ctest.
set -eu
cd "$(dirname "$0")/.."
what=${1:-demo}
case $what in demo|test) ;; *) echo "usage: scripts/quickstart.sh demo|test" >&2; exit 2 ;; esac

packages="g++ pkg-config libglfw3-dev libegl-dev libgl-dev libosmesa6 libgl1-mesa-dri libegl-mesa0 \
libglx-mesa0 libopenimageio-dev openimageio-tools libcglm-dev libstb-dev xvfb xauth"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  if [ "$(id -u)" -eq 0 ]; then
    as_root=""
  elif command -v sudo >/dev/null 2>&1; then
    as_root="sudo"
  else
    echo "quickstart: need root or sudo to install:$missing" >&2
    exit 1
  fi
  $as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi

cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"

demo=01_reflection # becomes 99_full_scene when the full room exists
if [ "$what" = test ]; then
  exec ctest --preset default
fi
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "build/bin/$demo"
fi
mkdir -p build/demo
exec "build/bin/$demo" --headless --out "build/demo/$demo.png"
