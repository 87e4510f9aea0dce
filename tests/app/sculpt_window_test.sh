#!/usr/bin/env bash
# The Sculpt tool and `view --psd` in the real window under Xvfb, driven by real input
# (window_lib.sh): b turns the tool on, a grab stroke moves the posed mesh (one edit), "Add
# as corrective" makes it an example of the instance's correctives (the pane says "+ PSD"),
# which changes the mesh in that pose and not at rest; ctrl+z takes back the add and then
# the stroke. "Save" writes a .psd file that `pose --psd` reads back to the sculpted mesh,
# and `view --psd` opens with it, over another method too.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
needs_course_data

# The bent knee and elbow of the deformers' tests (course joint 6 is a knee, 13 an elbow).
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.3 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.4 0 0\n' >"$tmp/bend.pose"

# view --psd's errors come before any window, as pose's and render's.
if [ -z "${VIEWER_TEST_UNDER_XVFB:-}" ]; then
  expect_fail "view --psd: a missing file" "nothere.psd" "$M" view "$C/Model1" --psd "$tmp/nothere.psd"
  printf 'pose bend.pose\n' >"$tmp/bad.psd"
  expect_fail "view --psd: a bad line" "bad.psd:1: " "$M" view "$C/Model1" --psd "$tmp/bad.psd"
  expect_fail "view --psd: one MODEL" "--psd is for one MODEL" "$M" view "$C/Model1" "$C/Model2" --psd "$tmp/bad.psd"
fi
under_xvfb "$@"

# Before a shot: over the background first (no joint under the cursor: no hover highlight),
# then off the 3D view (no brush circle).
away() { xdotool mousemove 1060 90; sleep 0.3; xdotool mousemove 150 690; sleep 0.2; }

start_viewer "$C/Model1" --pose "$tmp/bend.pose" || exit 1
wait_for '^state pane0 LBS$' && ok || bad "without --psd the pane says no PSD"
away; shot bent
press r
wait_for '^state modified yes' && ok || bad "r did not reset the pose"
shot rest
press ctrl+z
wait_for '^state modified no' && ok || bad "ctrl+z did not bring the pose back"

# A grab stroke on the chest, 60 pixels to the right.
press b
wait_for '^state sculpt on$' && ok || bad "b did not turn the sculpt tool on"
wait_for '^state sculpt:bounds ' || bad "no mesh bounds"
read -r x0 y0 x1 y1 <<<"$(state sculpt:bounds)"
[ $((x1 - x0)) -gt 50 ] && [ $((y1 - y0)) -gt 100 ] && ok || bad "the mesh is not on screen: $x0 $y0 $x1 $y1"
drag 1 $(((x0 + x1) / 2)) $((y0 + (y1 - y0) * 3 / 10)) 60 0
wait_for '^state undo Sculpt: grab$' && ok || { bad "the stroke is not an undoable edit"; cat "$tmp/viewer.err"; }
wait_for '^state sculpt:pending here$' && ok || bad "no sculpt shown after the stroke"
[ "$(state sculpt:moved)" -gt 10 ] && ok || bad "the stroke moved $(state sculpt:moved) vertices"
away; shot stroked
expect_changed "the stroke moves the mesh" bent stroked "$VIEW" 200

# Add as corrective: the instance's correctives now give the sculpted mesh in this pose.
click sculpt:add
wait_for '^state undo Add corrective$' && ok || bad "the add is not an undoable edit"
wait_for '^state sculpt:examples 1$' && ok || bad "the add made no example"
wait_for '^state pane0 LBS \+ PSD$' && ok || bad "the pane does not say PSD: $(state pane0)"
away; shot added
expect_same "the corrective gives the sculpted mesh" stroked added "$VIEW"
press r
wait_for '^state modified yes' && ok || bad "r did not reset the pose"
shot rest2
expect_same "the corrective changes nothing at rest" rest rest2 "$VIEW"
press ctrl+z
wait_for '^state modified no' && ok || bad "ctrl+z did not bring the pose back"

# Save: the .psd file and its example's pose and mesh beside it.
mkdir -p "$tmp/out"
click sculpt:save-path && sleep 0.2 && xdotool type --delay 20 "$tmp/out/arm.psd" && sleep 0.2
click sculpt:save
wait_for '^state status saved 1 correctives' && ok || bad "save: $(state status)"
grep -qx 'pose arm-1.pose mesh arm-1.obj' "$tmp/out/arm.psd" && ok || { bad "the .psd file:"; cat "$tmp/out/arm.psd"; }
[ -s "$tmp/out/arm-1.pose" ] && [ -s "$tmp/out/arm-1.obj" ] && ok || bad "the example's files are missing"

# ctrl+z: the add, then the stroke.
press ctrl+z
wait_for '^state sculpt:examples 0$' && ok || bad "ctrl+z did not take back the add"
wait_for '^state sculpt:pending here$' && ok || bad "undoing the add lost the sculpt"
press ctrl+z
wait_for '^state sculpt:pending none$' && ok || bad "ctrl+z did not take back the stroke"
wait_for '^state pane0 LBS$' && ok || bad "the pane still says PSD: $(state pane0)"
away; shot undone
expect_same "undo gives the mesh back" bent undone "$VIEW"
quit_viewer

# The saved file, read by the CLI: the sculpt in its pose, nothing at rest.
maxdiff() {  # OBJ OBJ: the largest coordinate difference of their vertices
  paste -d' ' <(grep '^v ' "$1") <(grep '^v ' "$2") |
    awk '{for (i = 2; i <= 4; ++i) {d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d}} END {print m + 0}'
}
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" -o "$tmp/plain.obj" && ok || bad "pose"
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" --psd "$tmp/out/arm.psd" -o "$tmp/psd.obj" && ok || bad "pose --psd"
awk -v d="$(maxdiff "$tmp/psd.obj" "$tmp/plain.obj")" 'BEGIN {exit !(d > 1e-3)}' && ok || bad "the saved corrective changes nothing in its pose"
awk -v d="$(maxdiff "$tmp/psd.obj" "$tmp/out/arm-1.obj")" 'BEGIN {exit !(d < 2e-4)}' && ok || bad "the saved corrective does not give the sculpt"
"$M" pose "$C/Model1" -o "$tmp/rest.obj" && "$M" pose "$C/Model1" --psd "$tmp/out/arm.psd" -o "$tmp/rest-psd.obj" && ok || bad "pose at rest"
awk -v d="$(maxdiff "$tmp/rest.obj" "$tmp/rest-psd.obj")" 'BEGIN {exit !(d < 1e-6)}' && ok || bad "the saved corrective changes the rest pose"

# view --psd, over DQS: the pane says so and the tool counts the file's example; the mesh
# differs from the plain one in the pose.
start_viewer "$C/Model1" --pose "$tmp/bend.pose" --psd "$tmp/out/arm.psd" --method dqs || exit 1
wait_for '^state pane0 DQS \+ PSD$' && ok || bad "view --psd --method dqs: the pane says $(state pane0)"
wait_for '^state sculpt:examples 1$' && ok || bad "view --psd: the instance has no correctives"
away; shot psd
quit_viewer
start_viewer "$C/Model1" --pose "$tmp/bend.pose" --method dqs || exit 1
wait_for '^state pane0 DQS$' && ok || bad "view --method dqs: the pane says $(state pane0)"
away; shot nopsd
expect_changed "view --psd shows the correction" psd nopsd "$VIEW" 200
quit_viewer
finish sculpt_window
