#!/usr/bin/env bash
# The Pose tool in the real window under Xvfb, driven by real mouse and key events: a click
# on the mesh selects the joint under it; in IK mode a drag of the left hand moves it and its
# chain (the pose changes, one undoable edit, the picture changes); Ctrl+Z restores the pose
# and the picture; `p` pins the joint under the cursor and a drag of the hips then keeps it.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
under_xvfb "$@"

# at NAME: the window point where the probe says joint NAME appears
at() { state "screen:$1"; }

start_viewer humanoid || { finish ik_window; exit 1; }
wait_for '^state screen:l_wrist ' || { finish ik_window; exit 1; }

# A click on the left forearm selects the elbow (the joint the forearm's skin follows most).
read -r ex ey <<<"$(at l_elbow)"
read -r wx wy <<<"$(at l_wrist)"
xdotool mousemove $(((ex + wx) / 2)) $(((ey + wy) / 2))
wait_for '^state hover l_elbow$' && ok || bad "hovering the forearm does not highlight l_elbow ($(state hover))"
xdotool click 1
wait_for '^state selected l_elbow$' && ok || bad "a click on the forearm selects $(state selected), not l_elbow"
[ "$(state modified)" = no ] && ok || bad "selecting modified the document"

# IK: drag the left hand down and in; the arm follows.
press i
wait_for '^state pose-mode ik$' && ok || bad "i does not switch to IK drags"
read -r wx wy <<<"$(at l_wrist)"
before=$(state position:l_wrist)
# The pictures compared are taken with the cursor away from the character (no highlight).
xdotool mousemove 420 100
wait_for '^state hover -$' >/dev/null
shot before_drag
drag 1 "$wx" "$wy" -70 90
wait_for '^state undo IK drag l_wrist$' && ok || bad "the drag is not an undoable edit ($(state undo))"
wait_for '^state drag none$' >/dev/null
after=$(state position:l_wrist)
[ "$after" != "$before" ] && ok || bad "the drag did not move l_wrist ($after)"
[ "$(state modified)" = yes ] && ok || bad "the drag did not modify the pose"
shot after_drag
expect_changed "the drag shows" before_drag after_drag "$VIEW" 500

# Ctrl+Z restores the pose, exactly, and the picture.
xdotool mousemove 420 100
wait_for '^state hover -$' >/dev/null
press ctrl+z
wait_for '^state modified no$' && ok || bad "ctrl+z: the pose is still modified"
[ "$(state position:l_wrist)" = "$before" ] && ok || bad "ctrl+z: l_wrist at $(state position:l_wrist), want $before"
[ "$(state undo)" = - ] && ok || bad "ctrl+z left '$(state undo)' to undo: the drag was more than one edit"
shot undone
expect_same "ctrl+z shows the pose before the drag" before_drag undone "$VIEW"

# Pin the left foot (p over it), then drag the hips down: the foot stays.
read -r ax ay <<<"$(at l_ankle)"
xdotool mousemove "$ax" "$ay"
wait_for '^state hover l_' >/dev/null
press p
wait_for '^state pins l_' && ok || bad "p did not pin the joint under the cursor ($(state pins), hover $(state hover))"
pinned=$(state pins)
foot=$(state "position:$pinned")
read -r px py <<<"$(at pelvis)"
drag 1 "$px" "$py" 0 40
wait_for '^state undo IK drag pelvis$' && ok || bad "dragging the hips is not an IK edit ($(state undo))"
awk -v a="$foot" -v b="$(state "position:$pinned")" 'BEGIN { split(a, p, " "); split(b, q, " ");
  d = sqrt((p[1]-q[1])^2 + (p[2]-q[2])^2 + (p[3]-q[3])^2); exit !(d < 1e-4) }' \
  && ok || bad "the pinned $pinned moved: $foot -> $(state "position:$pinned")"
shot pinned_drag

quit_viewer
finish ik_window
