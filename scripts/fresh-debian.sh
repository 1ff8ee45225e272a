#!/bin/sh
# The quick start on a fresh Debian, as a learner's new machine has it:
#   scripts/fresh-debian.sh bookworm|trixie|testing|unstable [--web]
# makes a minimal root of that release with debootstrap (gcc, g++, make, cmake, git and python3, as
# on a new machine), from this machine's own apt source; clones this repo's committed HEAD into it;
# and runs the README's two commands there, exactly as written (scripts/quickstart.sh demo, then
# scripts/quickstart.sh test). With --web, also the web command and the pages' tests
# (scripts/quickstart.sh web, ctest --preset web).
#
# Needs root (debootstrap, chroot, mounts) and some 4 GB of disk. The root is made anew each time in
# $BL_FRESH_DIR (default /var/tmp/bumplogo-fresh-SUITE) and removed at the end unless BL_FRESH_KEEP=1,
# which keeps it to look at (the demo's still and GIF are in its /root/bumplogo/build/demo/).
# Exit status: that of the first command that failed, 2 for bad usage.
set -eu
usage() { echo "usage: scripts/fresh-debian.sh bookworm|trixie|testing|unstable [--web]" >&2; exit 2; }
[ $# -ge 1 ] || usage
suite=$1
web=no
case $suite in bookworm|trixie|forky|testing|sid|unstable) ;; *) usage ;; esac
[ $# -le 2 ] || usage
if [ $# -eq 2 ]; then [ "$2" = --web ] || usage; web=yes; fi
[ "$(id -u)" -eq 0 ] || { echo "fresh-debian: needs root (debootstrap, chroot and mounts)" >&2; exit 1; }
repo=$(cd "$(dirname "$0")/.." && pwd)
root=${BL_FRESH_DIR:-/var/tmp/bumplogo-fresh-$suite}

# This machine's own Debian mirror: the first URIs of a deb822 source, or the first deb line.
mirror=$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\).*/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null |
         grep -v security | head -n 1 || true)
[ -n "$mirror" ] || mirror=$(sed -n 's/^deb[[:space:]]\{1,\}\(\[[^]]*\][[:space:]]*\)\{0,1\}\([^[:space:]]*\).*/\2/p' \
                                 /etc/apt/sources.list 2>/dev/null | grep -v security | head -n 1 || true)
[ -n "$mirror" ] || { echo "fresh-debian: no Debian mirror in this machine's apt sources" >&2; exit 1; }

if ! command -v debootstrap >/dev/null 2>&1; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

unmount_all() {
  for m in dev/shm dev/pts dev sys proc; do
    if mountpoint -q "$root/$m" 2>/dev/null; then umount -l "$root/$m" || true; fi
  done
}
# Removes the root only once nothing is mounted below it (a bound /dev must never be emptied), and
# never across a file system's edge.
remove_root() {
  if grep -q " $root/" /proc/mounts 2>/dev/null; then
    echo "fresh-debian: something is still mounted below $root: not removed" >&2
    return 1
  fi
  rm -rf --one-file-system "$root"
}
finish() {
  status=$?
  unmount_all
  if [ "${BL_FRESH_KEEP:-0}" = 1 ]; then
    echo "fresh-debian: kept $root"
  else
    remove_root || status=1
  fi
  exit $status
}
trap finish EXIT
trap 'exit 130' INT TERM

unmount_all
remove_root
mkdir -p "$root"
echo "fresh-debian: debootstrap $suite into $root"
debootstrap --variant=minbase --include=gcc,g++,make,cmake,git,python3,ca-certificates \
  "$suite" "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
  { echo "fresh-debian: debootstrap failed (its log: $root.debootstrap.log)" >&2; exit 1; }
rm -f "$root.debootstrap.log"
mount -t proc proc "$root/proc"
mount --bind /sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"
mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm" # chromium's shared memory, private to the root
cp /etc/resolv.conf "$root/etc/resolv.conf"
# The root goes out through this machine's network, so it trusts what this machine added to its
# certificate store (a proxy's authority, say): npm checks the registry's certificate against it.
if ls /usr/local/share/ca-certificates/*.crt >/dev/null 2>&1; then
  cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
  chroot "$root" update-ca-certificates >/dev/null
fi
# A snapshot mirror serves Release files past their Valid-Until (testing's and unstable's last a
# week); in this throwaway root apt takes them.
echo 'Acquire::Check-Valid-Until "false";' >"$root/etc/apt/apt.conf.d/99bumplogo-fresh"
git clone --quiet "$repo" "$root/root/bumplogo"
echo "fresh-debian: $(chroot "$root" sh -c '. /etc/os-release; echo "$PRETTY_NAME"'), $(git -C "$repo" rev-parse --short HEAD)"

commands="scripts/quickstart.sh demo && scripts/quickstart.sh test"
[ $web = no ] || commands="$commands && scripts/quickstart.sh web && ctest --preset web"
# A new user's shell: root's home, the default PATH, no display, nothing of this machine's environment.
chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  sh -c "cd /root/bumplogo && set -x && $commands"
echo "fresh-debian: $suite passed: $commands"
