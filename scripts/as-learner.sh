#!/bin/sh
# The README's commands as a learner runs them: as a user who is not root, from a folder whose path
# has a space (a learner's "~/My Projects"), in a clone of this repo's committed HEAD:
#   scripts/as-learner.sh [--web]
# runs scripts/quickstart.sh demo and scripts/quickstart.sh test there, and with --web also
# scripts/quickstart.sh web. The packages must be installed already (a run as root installs them:
# the user has no sudo). Needs root, to make the user (bumplogo-learner, kept for the next run).
# Exit status: that of the first command that failed, 2 for bad usage.
set -eu
web=no
case ${1:-} in "") ;; --web) web=yes ;; *) echo "usage: scripts/as-learner.sh [--web]" >&2; exit 2 ;; esac
[ "$(id -u)" -eq 0 ] || { echo "as-learner: needs root (to make the learner's user)" >&2; exit 1; }
repo=$(cd "$(dirname "$0")/.." && pwd)
user=bumplogo-learner
id "$user" >/dev/null 2>&1 || useradd --create-home --shell /bin/sh "$user"
home=$(getent passwd "$user" | cut -d: -f6)
where="$home/My Projects/bumplogo"
rm -rf "$home/My Projects"
# Cloned by root (the repo's folder may be one the learner cannot read), then given to the learner.
mkdir -p "$home/My Projects"
git clone -q "$repo" "$where"
chown -R "$user:" "$home/My Projects"
echo "as-learner: $user in '$where'"
run() { su -s /bin/sh "$user" -c "cd '$where' && env -u DISPLAY $*"; }
run scripts/quickstart.sh demo
run scripts/quickstart.sh test
[ "$web" = no ] || run scripts/quickstart.sh web
