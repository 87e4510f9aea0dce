#!/usr/bin/env bash
# Makes the Sculpt tool's and the Metrics panel's pictures in docs/images/ (sculpt-*.png,
# metrics-panel.png) from the real window under Xvfb, driven as sculpt_window_test.sh and
# metrics_window_test.sh drive it. Not a test: run it by hand after those tools change, and
# look at every picture before committing it.
#   MARIONETTE=build/bin/marionette TEST_LIB=tests/lib.sh tests/app/deformer_screenshots.sh docs/images [COURSE_DIR]
OUT=$(realpath "${1:?usage: deformer_screenshots.sh OUT_DIR [COURSE_DIR]}")
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
C=$(realpath "${2:-$C}")
under_xvfb "$@"
keep() { convert "$tmp/$1.png" -crop ${W}x${H}+0+0 +repage "$OUT/$2"; echo "wrote $OUT/$2"; }  # the window only

printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.3 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.4 0 0\n' >"$tmp/bend.pose"
start_viewer "$C/Model1" --pose "$tmp/bend.pose" || exit 1
press b
wait_for '^state sculpt on$' || exit 1
wait_for '^state sculpt:bounds '
read -r x0 y0 x1 y1 <<<"$(state sculpt:bounds)"
# A grab that pulls the belly out, then the brush left hovering over the chest.
drag 1 $(((x0 + x1) / 2)) $((y0 + (y1 - y0) * 45 / 100)) 50 10
wait_for '^state sculpt:pending here$' || exit 1
xdotool mousemove $(((x0 + x1) / 2 + 10)) $((y0 + (y1 - y0) * 30 / 100)); sleep 0.5
shot sculpt
keep sculpt sculpt-grab.png
click sculpt:add
wait_for '^state sculpt:examples 1$' || exit 1
click menu:Tools
click menu:tool:Metrics
wait_for '^state metrics:method ' || exit 1
settle
drag 1 450 48 -15 370  # the window by its title bar, to the bottom left, off the character
xdotool mousemove 150 690; sleep 0.5
shot metrics
keep metrics metrics-panel.png
quit_viewer
