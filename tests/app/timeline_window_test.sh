#!/usr/bin/env bash
# The timeline in the real window under Xvfb (window_lib.sh): keys set with k and by
# auto-key, the playhead stepped, played and scrubbed, key markers dragged, a marker's
# interpolation menu, undo and redo of key edits, onion skins, the curve editor's key drag,
# and File > Save / Load keyframes; a BVH opens playing its motion.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
D=${ANIM_DATA:?ANIM_DATA must name tests/anim/data}
under_xvfb "$@"

# x of time T on the strip, from the probe's "strip X0 X1 Y END"
strip_x() { state strip | awk -v t="$1" '{ printf "%d\n", $1 + t / $4 * ($2 - $1) }'; }
strip_y() { state strip | cut -d' ' -f3; }
steps() { local n=$1; shift; for _ in $(seq 1 "$n"); do press "$@"; done; }
# slow_drag X0 Y0 DX DY: a left drag that rests after the press, as a hand does: the viewer
# reads the pointer once a frame, and a key must be under it when the press is seen.
slow_drag() {
  xdotool mousemove "$1" "$2"
  sleep 0.2
  xdotool mousedown 1
  sleep 0.4
  for i in 1 2 3 4; do
    xdotool mousemove $(($1 + $3 * i / 4)) $(($2 + $4 * i / 4))
    sleep 0.1
  done
  sleep 0.2
  xdotool mouseup 1
}

# A BVH opens with its motion, and the timeline opens with it.
start_viewer "$D/walk.bvh" || exit 1
wait_for '^state clip walk 21 tracks 1.000 s$' && ok || bad "walk.bvh does not open with its clip: $(state clip)"
wait_for '^item timeline ' && ok || bad "the timeline did not open for a clip"
press space
wait_for '^state playing yes' && ok || bad "space did not start playing"
sleep 0.7
press space
wait_for '^state playing no' && ok || bad "space did not stop"
[ "$(state time)" != "0.000" ] && ok || bad "playing did not move the playhead"
shot walking
press Home
wait_for '^state time 0.000$' && ok || bad "home did not go to the start"
shot walk_start
expect_changed "the walk moves the figure" walk_start walking "$VIEW" 300
quit_viewer

# Keys on the humanoid.
start_viewer humanoid || exit 1
grep -q '^item timeline ' "$probe" && bad "the timeline is open with nothing to play" || ok
click joint:l_elbow
wait_for '^state selected l_elbow$' || true
xdotool mousemove 700 300
press k
wait_for '^state keys 0.000$' && ok || bad "k did not key l_elbow at 0: $(state keys)"
wait_for '^item timeline ' && ok || bad "keying did not open the timeline"
a0=$(state angles:l_elbow)
steps 15 Right
wait_for '^state time 0.500$' && ok || bad "15 frames forward is not 0.5 s: $(state time)"
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 70 0
xdotool mousemove 700 300
settle
a1=$(state angles:l_elbow)
[ "$a1" != "$a0" ] && ok || bad "the slider did not move l_elbow"
press k
wait_for '^state keys 0.000,0.500$' && ok || bad "k at 0.5: $(state keys)"
press Home
wait_for "^state angles:l_elbow $a0\$" && ok || bad "at 0 the clip gives back the first key: $(state angles:l_elbow)"
shot key0
press End
wait_for "^state angles:l_elbow $a1\$" && ok || bad "at the end the clip gives the second key: $(state angles:l_elbow)"
shot key1
expect_changed "the two keys are two poses" key0 key1 "$VIEW" 300
steps 7 Left
wait_for '^state time 0.267$' || true
ah=$(state angles:l_elbow)
[ "$ah" != "$a0" ] && [ "$ah" != "$a1" ] && ok || bad "between the keys the spline is not in between: $ah"

# Undo and redo a key.
press ctrl+z
wait_for '^state keys 0.000$' && ok || bad "ctrl+z did not take back the key at 0.5: $(state keys)"
press ctrl+y
wait_for '^state keys 0.000,0.500$' && ok || bad "ctrl+y did not put it back: $(state keys)"

# The marker's menu: step from 0 holds the first key until 0.5.
xdotool mousemove "$(strip_x 0)" "$(strip_y)"
sleep 0.2
xdotool click 3
wait_for '^item interp:step ' && ok || bad "right-click on a marker did not open its menu"
settle
click interp:step
sleep 0.3
xdotool mousemove 700 300
wait_for "^state angles:l_elbow $a0\$" && ok || bad "with step the first key holds at $(state time): $(state angles:l_elbow)"

# Drag the marker at 0.5 to 0.8, then undo it in one step.
slow_drag "$(strip_x 0.5)" "$(strip_y)" $(( $(strip_x 0.8) - $(strip_x 0.5) )) 0
wait_for '^state keys 0.000,0.800$' && ok || bad "dragging the marker to 0.8: $(state keys)"
press ctrl+z
wait_for '^state keys 0.000,0.500$' && ok || bad "one ctrl+z undoes the whole marker drag: $(state keys)"

# Auto-key: a slider drag keys by itself.
steps 10 Right
wait_for '^state time ' || true
t=$(state time)
click check:autokey
wait_for '^state autokey on' && ok || bad "the auto-key box"
drag 1 "$(center X slider:l_elbow:X)" "$(center Y slider:l_elbow:X)" 50 0
xdotool mousemove 700 300
settle
wait_for "^state keys 0.000,$t,0.500\$|^state keys 0.000,0.500,$t\$" && ok || bad "auto-key did not key at $t: $(state keys)"
press ctrl+z
wait_for '^state keys 0.000,0.500$' && ok || bad "one ctrl+z undoes the drag and its key: $(state keys)"
click check:autokey

# Onion skins draw ghosts.
shot no_onion
press o
wait_for '^state onion on' && ok || bad "o did not turn onion skins on"
shot onion
expect_changed "onion skins draw ghosts" no_onion onion "$VIEW" 200
press o

# The curve editor: drag l_elbow's rz key at 0.5 down, the pose follows; undo.
click check:curves
wait_for '^state curvekey:l_elbow.rz:0.500 ' && ok || bad "no rz curve key at 0.5"
settle
press End
wait_for '^state time 0.500$' || true
before=$(state angles:l_elbow)
read -r kx ky <<<"$(state curvekey:l_elbow.rz:0.500)"
slow_drag "$kx" "$ky" 0 40
xdotool mousemove 700 300
settle
after=$(state angles:l_elbow)
[ "$after" != "$before" ] && ok || bad "dragging the curve key did not change the pose at 0.5"
press ctrl+z
wait_for "^state angles:l_elbow $before\$" && ok || bad "ctrl+z did not undo the curve drag: $(state angles:l_elbow)"
shot curves
[ -n "${VIEWER_SCREENSHOTS:-}" ] && cp "$tmp/curves.png" "$VIEWER_SCREENSHOTS/timeline-curves.png"

# File > Save keyframes, then a fresh start loads them.
click menu:File
click menu:save-keys
wait_for '^state timeline-dialog open' && ok || bad "File > Save keyframes did not open its dialog"
settle
press ctrl+a
xdotool type --delay 20 "$tmp/arm.keys"
press Return
wait_for '^state status saved ' && ok || bad "saving keyframes: $(state status)"
grep -c '^key ' "$tmp/arm.keys" 2>/dev/null | grep -qx 2 && ok || bad "arm.keys: $(cat "$tmp/arm.keys" 2>&1 | head -5)"
"$M" joints humanoid --anim "$tmp/arm.keys" --time 0.5 >/dev/null && ok || bad "the saved file does not play"
quit_viewer

start_viewer humanoid || exit 1
click menu:File
click menu:load-keys
wait_for '^state timeline-dialog open' && ok || bad "File > Load keyframes did not open its dialog"
settle
press ctrl+a
xdotool type --delay 20 "$tmp/arm.keys"
press Return
wait_for '^state keys 0.000,0.500$' && ok || bad "loading keyframes: $(state keys)"
wait_for '^state modified no' && ok || bad "a loaded clip counts as unsaved"
quit_viewer

finish "timeline window"
