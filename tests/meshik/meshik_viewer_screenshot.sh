#!/usr/bin/env bash
# Makes docs/images/meshik-viewer.png: the viewer's mesh IK tool on Model1 after a drag, with
# four examples from pose files and their weights in the panel (and meshik-viewer-clip.png,
# below, with examples from frames of a clip). Driven like the window test
# (tests/app/window_lib.sh). Not a test: run it by hand after the tool changes, and look at
# the picture before committing it.
#   tests/meshik/meshik_viewer_screenshot.sh build/bin/marionette docs/images [COURSE_DIR]
set -uo pipefail
export MARIONETTE=$(realpath "$1") OUT=$(realpath "$2")
export COURSE=$(realpath "${3:-$(dirname "$0")/../../data/course}")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib.sh"
source "$here/../app/window_lib.sh"
if [ -z "${VIEWER_TEST_UNDER_XVFB:-}" ]; then
  rm -rf "$tmp"
  exec xvfb-run -a -s "-screen 0 1280x800x24" env VIEWER_TEST_UNDER_XVFB=1 bash "$0" "$@"
fi

pose() {  # FILE [JOINT RX RY RZ]...
  local f=$1; shift
  awk -v spec="$*" 'BEGIN { n = split(spec, a, " "); for (i = 1; i <= n; i += 4) j[a[i]] = a[i+1] " " a[i+2] " " a[i+3]
                            for (k = 0; k < 18; k++) print (k in j ? j[k] : "0 0 0") }' >"$f"
}
pose "$tmp/rest.pose"
pose "$tmp/arms-up.pose" 13 0 0 -1.2 16 0 0 1.2
pose "$tmp/legs.pose" 5 -0.8 0 0 6 0.9 0 0 9 0.5 0 0
pose "$tmp/elbows.pose" 13 0 0 -0.3 14 0 -1.2 0 16 0 -0.9 0.3 17 0 1.2 0
box() {  # MODIFIERS X0 Y0 X1 Y1
  xdotool mousemove "$2" "$3"; sleep 0.1; xdotool keydown $1; sleep 0.1; xdotool mousedown 1
  for i in 1 2 3 4; do sleep 0.05; xdotool mousemove $(($2 + ($4 - $2) * i / 4)) $(($3 + ($5 - $3) * i / 4)); done
  sleep 0.1; xdotool mouseup 1; sleep 0.1; xdotool keyup $1; sleep 0.3
}

start_viewer "$C/Model1" || exit 1
press e
wait_for '^state meshik on' || exit 1
settle
# Collapse the Joints section (its header is the panel's first, at the top left) so the
# whole Mesh IK panel, all four weights included, shows.
xdotool mousemove 60 70 click 1
sleep 0.5
n=0
for p in rest arms-up legs elbows; do
  click meshik:example-path && sleep 0.3 && xdotool type --delay 25 "$tmp/$p.pose" && sleep 0.3
  click meshik:add-file
  n=$((n + 1))
  wait_for "^state meshik:examples $n\$" || exit 1
done
read -r x0 y0 x1 y1 <<<"$(state meshik:bounds)"
w=$((x1 - x0)) h=$((y1 - y0))
box ctrl $((x0 - 10)) $((y1 - h / 12)) $((x1 + 10)) $((y1 + 10))                          # the feet
box "shift ctrl" $((x0 + w / 3)) $((y0 - 10)) $((x1 - w / 3)) $((y0 + h / 12))            # the top of the head
box "shift ctrl" $((x1 - w / 14)) $((y0 + h * 4 / 10)) $((x1 + 10)) $((y0 + h * 6 / 10))  # the right hand
wait_for '^state meshik:handles 3$' || exit 1
read -r hx hy <<<"$(state meshik:handle)"
drag 1 "$hx" "$hy" -50 -150
wait_for '^state meshik:drags 1$' || exit 1
sleep 1
shot meshik-viewer
cp "$tmp/meshik-viewer.png" "$OUT/meshik-viewer.png"
convert "$OUT/meshik-viewer.png" -crop 1100x700+0+0 +repage "$OUT/meshik-viewer.png"
echo "wrote $OUT/meshik-viewer.png (weights $(state meshik:weights))"
quit_viewer

# Makes docs/images/meshik-viewer-clip.png too: the examples from frames of a loaded clip (its
# 3 keys and 5 evenly spaced frames), then the same drag.
printf '# reach\nkey 0\n' >"$tmp/reach.keys"; cat "$tmp/rest.pose" >>"$tmp/reach.keys"
printf 'key 1 linear\n' >>"$tmp/reach.keys"; cat "$tmp/arms-up.pose" >>"$tmp/reach.keys"
printf 'key 2\n' >>"$tmp/reach.keys"; cat "$tmp/elbows.pose" >>"$tmp/reach.keys"
start_viewer "$C/Model1" --anim "$tmp/reach.keys" --time 0 || exit 1
press e
wait_for '^state meshik on' || exit 1
settle
click meshik:clip-keys
wait_for '^state meshik:examples 3$' || exit 1
click meshik:clip-frames  # 5, the default count
wait_for '^state meshik:examples 8$' || exit 1
read -r x0 y0 x1 y1 <<<"$(state meshik:bounds)"
w=$((x1 - x0)) h=$((y1 - y0))
box ctrl $((x0 - 10)) $((y1 - h / 12)) $((x1 + 10)) $((y1 + 10))
box "shift ctrl" $((x0 + w / 3)) $((y0 - 10)) $((x1 - w / 3)) $((y0 + h / 12))
box "shift ctrl" $((x1 - w / 14)) $((y0 + h * 4 / 10)) $((x1 + 10)) $((y0 + h * 6 / 10))
wait_for '^state meshik:handles 3$' || exit 1
read -r hx hy <<<"$(state meshik:handle)"
drag 1 "$hx" "$hy" -50 -150
wait_for '^state meshik:drags 1$' || exit 1
sleep 1
shot meshik-viewer-clip
cp "$tmp/meshik-viewer-clip.png" "$OUT/meshik-viewer-clip.png"
convert "$OUT/meshik-viewer-clip.png" -crop 1100x700+0+0 +repage "$OUT/meshik-viewer-clip.png"
echo "wrote $OUT/meshik-viewer-clip.png (weights $(state meshik:weights))"
quit_viewer
