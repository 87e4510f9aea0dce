#!/usr/bin/env bash
# Makes the viewer screenshots in docs/images/ from the real window under Xvfb, driven as the
# window tests drive it (window_lib.sh). Not a test: run it by hand after the viewer changes,
# and look at every picture before committing it.
#   tests/app/viewer_screenshots.sh build/bin/marionette docs/images [COURSE_DIR]
set -uo pipefail
export MARIONETTE=$(realpath "$1")
OUT=$(realpath "$2")
COURSE=$(realpath "${3:-$(dirname "$0")/../../data/course}")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib.sh"
source "$here/window_lib.sh"
SCREEN=${W}x${H} under_xvfb "$@"
snap() { shot "$1"; convert "$tmp/$1.png" -crop "${W}x${H}+0+0" +repage "$OUT/$1.png"; echo "wrote $OUT/$1.png"; }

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

start_viewer "$COURSE/Model1" --pose "$tmp/pose" || exit 1
click joint:joint5
wait_for '^state selected joint5$'
click joint:joint6 ctrl
wait_for '^state selected joint5,joint6'
xdotool mousemove 700 400
snap viewer-mesh
press s
wait_for '^state view skeleton'
snap viewer-skeleton
press x
wait_for '^state view both'
snap viewer-xray
press x v
wait_for '^state panes 2'
snap viewer-split
press v w w
wait_for '^state colors heat'
snap viewer-weights
# Joint hues, then bone heat beside the file's weights.
press w w w w
wait_for '^state colors joints'
click menu:Weights
click menu:auto-weights
for _ in 1 2 3 4 5 6; do wait_for '^state weights compare' >/dev/null && break; done  # bone heat takes a while
settle
xdotool mousemove 700 400
snap viewer-auto-weights
# The Edit menu after a slider drag: it says what undo will undo.
for _ in 1 2 3 4 5 6; do  # w steps through the color-mode table back to plain
  grep -q '^state colors plain$' "$probe" && break
  press w
  sleep 1
done
wait_for '^item slider:joint5:Z '
drag 1 "$(center X slider:joint5:Z)" "$(center Y slider:joint5:Z)" 60 0
settle
click menu:Edit
settle
snap viewer-edit-menu
press Escape
press F1
wait_for '^state help open'
settle
snap viewer-help
press Escape
quit_viewer
