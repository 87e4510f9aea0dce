#!/usr/bin/env bash
# The mesh IK tool in the real window under Xvfb, driven by real input (window_lib.sh): e
# turns it on, ctrl+drag boxes make handles (shift adds one), a drag of a handle moves the
# mesh and is one edit that ctrl+z undoes (the pixels come back), a box in freeze mode
# freezes a region that the next drag leaves where it is, and an example added from a pose
# file gets a weight in the panel; frames of a loaded clip (at its keys, evenly spaced) become
# examples that the next drag blends.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
needs_course_data
under_xvfb "$@"

# Model1: one closed surface (the built-in characters are separate tubes, which mesh IK
# moves piece by piece).
start_viewer "$C/Model1" || exit 1
press e
wait_for '^state meshik on' && ok || bad "e did not turn mesh IK on"
wait_for '^state meshik:bounds ' || bad "no mesh bounds"
read -r x0 y0 x1 y1 <<<"$(state meshik:bounds)"
w=$((x1 - x0)) h=$((y1 - y0))
[ "$w" -gt 50 ] && [ "$h" -gt 100 ] && ok || bad "the mesh is not on screen: $x0 $y0 $x1 $y1"

# ctrl+drag around the feet: one handle; shift+ctrl+drag around the head: a second one
box() {  # MODIFIERS X0 Y0 X1 Y1
  xdotool mousemove "$2" "$3"; sleep 0.1
  xdotool keydown $1; sleep 0.1
  xdotool mousedown 1
  for i in 1 2 3 4; do sleep 0.05; xdotool mousemove $(($2 + ($4 - $2) * i / 4)) $(($3 + ($5 - $3) * i / 4)); done
  sleep 0.1; xdotool mouseup 1; sleep 0.1
  xdotool keyup $1; sleep 0.2
}
box ctrl $((x0 - 10)) $((y1 - h / 12)) $((x1 + 10)) $((y1 + 10))
wait_for '^state meshik:handles 1$' && ok || bad "a ctrl+drag box did not make a handle"
box "shift ctrl" $((x0 + w / 3)) $((y0 - 10)) $((x1 - w / 3)) $((y0 + h / 10))
wait_for '^state meshik:handles 2$' && ok || bad "a shift+ctrl+drag box did not add a handle"
shot before

# drag the head handle to the right: the mesh follows, one edit
read -r hx hy <<<"$(state meshik:handle)"
drag 1 "$hx" "$hy" 90 20
wait_for '^state meshik:drags 1$' && ok || { bad "the drag did not run"; cat "$tmp/viewer.err"; }
wait_for '^state undo Mesh IK drag$' && ok || bad "the drag is not an undoable edit"
wait_for '^state modified yes' && ok || bad "the drag did not mark the document modified"
shot dragged
expect_changed "the drag moves the mesh" before dragged "$VIEW" 1500
[ "$(state meshik:weights)" = "1.0000" ] && ok || bad "weights: $(state meshik:weights), want the rest alone"

# ctrl+z: the mesh as before the drag
press ctrl+z
wait_for '^state undo -$' && ok || bad "ctrl+z did not undo the drag"
shot undone
expect_same "undo gives the mesh back" before undone "$VIEW"

# an example from a pose file: it is listed and gets a weight after the next drag
printf '0 0 0\n0 0 0\n0 0 0.6\n' >"$tmp/lean.pose"
click meshik:example-path && sleep 0.2 && xdotool type --delay 20 "$tmp/lean.pose" && sleep 0.2
click meshik:add-file
wait_for '^state meshik:examples 1$' && ok || bad "the pose file was not added as an example"

# freeze mode: a box over the left half of the body freezes it; the next drag leaves it
click meshik:mode:freeze
wait_for '^state meshik:mode freeze$' && ok || bad "the freeze mode button"
box ctrl $((x0 - 10)) $((y0 + h / 5)) $((x0 + w / 3)) $((y1 - h / 5))
wait_for '^state meshik:frozen [1-9]' && ok || bad "a box in freeze mode froze nothing"
read -r hx hy <<<"$(state meshik:handle)"
drag 1 "$hx" "$hy" -60 30
wait_for '^state meshik:drags 2$' && ok || { bad "the second drag did not run"; cat "$tmp/viewer.err"; }
wait_for '^state meshik:frozen-moved 0$' && ok || bad "the frozen region moved: $(state meshik:frozen-moved)"
wait_for '^state meshik:weights 1\.0000$' && ok || bad "one example: its weight is 1, got $(state meshik:weights)"
click meshik:unfreeze-all
wait_for '^state meshik:frozen 0$' && ok || bad "unfreeze all"
shot after
expect_changed "the second drag moves the mesh" before after "$VIEW" 1000

quit_viewer

# Frames of the loaded clip as examples: its 3 keys, then 5 evenly spaced frames; the next
# drag blends all 8.
printf '# wave\nkey 0\n0 0 0\n0 0 0.2\nkey 0.5 linear\n0 0 0\n0 0 0\n0 0 0.6\nkey 1.25\n0 0 0\n0 0 0\n0 0 -0.4\n' >"$tmp/wave.keys"
start_viewer "$C/Model1" --anim "$tmp/wave.keys" --time 0 || exit 1
press e
wait_for '^state meshik on' && ok || bad "e did not turn mesh IK on (with a clip)"
wait_for '^state meshik:bounds ' || bad "no mesh bounds (with a clip)"
read -r x0 y0 x1 y1 <<<"$(state meshik:bounds)"
w=$((x1 - x0)) h=$((y1 - y0))
click meshik:clip-keys
wait_for '^state meshik:examples 3$' && ok || bad "the clip's 3 keys were not added as examples: $(state meshik:examples)"
click meshik:clip-frames
wait_for '^state meshik:examples 8$' && ok || bad "5 evenly spaced frames were not added: $(state meshik:examples)"
box ctrl $((x0 - 10)) $((y1 - h / 12)) $((x1 + 10)) $((y1 + 10))
box "shift ctrl" $((x0 + w / 3)) $((y0 - 10)) $((x1 - w / 3)) $((y0 + h / 10))
wait_for '^state meshik:handles 2$' && ok || bad "handles (with a clip)"
read -r hx hy <<<"$(state meshik:handle)"
drag 1 "$hx" "$hy" 60 20
wait_for '^state meshik:drags 1$' && ok || { bad "the drag with clip frames did not run"; cat "$tmp/viewer.err"; }
[ "$(state meshik:weights | tr ',' '\n' | wc -l)" = 8 ] && ok || bad "weights for 8 examples: $(state meshik:weights)"
quit_viewer
finish meshik_window
