#!/usr/bin/env bash
# Makes the viewer screenshots in docs/images/ from the real window under Xvfb, driven as
# viewer_window_test.sh drives it. Not a test: run it by hand after the viewer changes, and
# look at every picture before committing it.
#   tests/app/viewer_screenshots.sh build/bin/marionette docs/images [COURSE_DIR]
set -euo pipefail
M=$(realpath "$1")
OUT=$(realpath "$2")
COURSE=$(realpath "${3:-$(dirname "$0")/../../../shared/data/course}")
if [ -z "${UNDER_XVFB:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1100x700x24" env UNDER_XVFB=1 bash "$0" "$M" "$OUT" "$COURSE"
fi
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
probe=$tmp/probe

wait_for() { for _ in $(seq 1 300); do grep -Eq -- "$1" "$probe" 2>/dev/null && return 0; sleep 0.1; done; return 1; }
center() { awk -v n="$2" -v c="$1" '$1 == "item" && $2 == n { print (c == "X" ? int(($3 + $5) / 2) : int(($4 + $6) / 2)); exit }' "$probe"; }
press() { for k in "$@"; do xdotool keydown "$k"; sleep 0.12; xdotool keyup "$k"; done; }
shot() { sleep 1.5; import -window root "$OUT/$1"; echo "wrote $OUT/$1"; }
click() { xdotool mousemove "$(center X "$1")" "$(center Y "$1")"; sleep 0.1; xdotool ${2:+keydown $2} click 1 ${2:+keyup $2}; sleep 0.3; }

# A pose with bent knees and arms, and one forearm twisted about itself (LBS's candy wrapper).
cat >"$tmp/pose" <<'POSE'
0 0.5 0
0 0 0
0 0 0
0 0 0
0 0 0
-0.6 0 0
0.9 0 0
0 0 0
0 0 0
0.3 0 0
0.2 0 0
0 0 0
0 0 -0.9
1.8 -0.6 0
0 0 0
0 0 1.0
0 1.4 0
0 0 0
POSE

MARIONETTE_VIEWER_PROBE=$probe "$M" view "$COURSE/Model1" --pose "$tmp/pose" --size 1100x700 &
wait_for '^state view mesh'
xdotool mousemove 700 400
sleep 0.5
click joint:joint5
click joint:joint6 ctrl
wait_for '^state selected joint5,joint6'
shot viewer-mesh.png
press s
wait_for '^state view skeleton'
shot viewer-skeleton.png
press s v
wait_for '^state panes 2'
shot viewer-split.png
press v w w
shot viewer-weights.png
