#!/bin/sh
# The README's quick start: installs the Debian packages bumplogo needs (only those missing),
# configures and builds with the default preset, then
#   scripts/quickstart.sh demo   runs the full room (99_full_scene): a window when a display is
#                                there, otherwise headless, writing a still and an animated GIF of
#                                the tour and printing their paths;
#   scripts/quickstart.sh test   runs the whole test suite with ctest;
#   scripts/quickstart.sh web    builds every sample's web page with Emscripten into build-web/ (and
#                                installs what the pages' tests need: chromium, Firefox ESR, playwright-core),
#                                then prints how to serve it.
set -eu
cd "$(dirname "$0")/.."
what=${1:-demo}
case $what in demo|test|web) ;; *) echo "usage: scripts/quickstart.sh demo|test|web" >&2; exit 2 ;; esac

# What the build needs, as Debian names it. A word "a|b" is the first of those that this machine's apt
# sources offer (ImageMagick is 6 on Debian 12 and 7 on Debian 13); a word ending in "?" is installed
# where the release has it (OSMesa: Mesa 25.1 and later have none, and headless runs use EGL; the
# tests' apitrace and glslang-tools: where a release lacks one, its test says skipped). Python-Markdown
# renders the pages, and docs.live_links reads the pages' links through it.
packages="g++ pkg-config libglfw3-dev libegl-dev libgl-dev libosmesa6? libgl1-mesa-dri libegl-mesa0 \
libglx-mesa0 libopenimageio-dev openimageio-tools libcglm-dev libstb-dev libimgui-dev \
libmagickcore-7.q16-dev|libmagickcore-6.q16-dev libgif-dev libwebp-dev python3-matplotlib python3-pil xvfb xauth \
python3-markdown apitrace? glslang-tools?"
# The web build: Debian's Emscripten (with its node and prebuilt system libraries); its tests drive
# Debian's chromium through playwright-core (npm), which downloads no browser of its own.
# npm from Debian only where none is there: a Node.js from elsewhere (nodesource's) has its own, and
# Debian's npm would want to replace that Node.js with Debian's.
if [ "$what" = web ]; then
  packages="$packages emscripten chromium firefox-esr"
  command -v npm >/dev/null 2>&1 || packages="$packages npm"
fi
left_out() { echo "quickstart: $1 is not in this release (Mesa without OSMesa): headless runs use EGL"; }
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "ok installed"; }
offered() { apt-cache policy "$1" 2>/dev/null | grep -q 'Candidate: [^(]'; }
pending=""
for word in $packages; do
  satisfied=no
  for p in $(echo "${word%\?}" | tr '|' ' '); do
    if installed "$p"; then satisfied=yes; break; fi
  done
  [ $satisfied = yes ] || pending="$pending $word"
done
# An optional package this release's lists do not have is no reason to update them (or to ask for
# root) on every run.
needed=""
for word in $pending; do
  if [ "${word%\?}" != "$word" ] && apt-cache pkgnames 2>/dev/null | grep -q . && ! offered "${word%\?}"; then
    left_out "${word%\?}"
  else
    needed="$needed $word"
  fi
done
pending=$needed
if [ -n "$pending" ]; then
  if [ "$(id -u)" -eq 0 ]; then
    as_root=""
  elif command -v sudo >/dev/null 2>&1; then
    as_root="sudo"
  else
    echo "quickstart: need root or sudo to install:$pending" >&2
    exit 1
  fi
  $as_root apt-get update -qq
  missing=""
  for word in $pending; do
    chosen=""
    for p in $(echo "${word%\?}" | tr '|' ' '); do
      if offered "$p"; then chosen=$p; break; fi
    done
    if [ -n "$chosen" ]; then
      missing="$missing $chosen"
    elif [ "${word%\?}" != "$word" ]; then
      left_out "${word%\?}"
    else
      echo "quickstart: this machine's apt sources offer no package $(echo "$word" | sed 's/|/ or /g')" >&2
      exit 1
    fi
  done
  if [ -n "$missing" ]; then
    echo "installing:$missing"
    DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends $missing >/dev/null
  fi
fi

cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"

if [ "$what" = web ]; then
  cmake --preset web >/dev/null
  cmake --build --preset web -j "$(nproc)"
  # playwright-core and axe-core for the web tests (ctest --preset web), at the versions
  # web/package-lock.json pins.
  if [ ! -d web/node_modules/playwright-core ] || [ ! -d web/node_modules/axe-core ]; then
    PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --prefix web --no-audit --no-fund --loglevel=error >/dev/null ||
      echo "quickstart: npm could not install playwright-core and axe-core: the pages work, their tests (ctest --preset web) cannot run" >&2
  fi
  echo "build-web/site/index.html lists every sample's page. Serve them (a page cannot load from file://),"
  echo "on this machine alone, with"
  echo "  python3 -m http.server -b 127.0.0.1 -d build-web/site"
  echo "and open http://127.0.0.1:8000/ (or http://127.0.0.1:8000/05_bumpmap.html?method=emboss&pass=2)"
  exit 0
fi

demo=99_full_scene
if [ "$what" = test ]; then
  exec ctest --preset default
fi
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "build/bin/$demo"
fi
mkdir -p build/demo
"build/bin/$demo" --headless --tour --time 4 --out "build/demo/$demo.png"
exec "build/bin/$demo" --headless --tour --size 480x270 --frames 90 --out "build/demo/$demo-tour.gif"
