#!/usr/bin/env bash
# The viewer's real window under Xvfb, driven by real input (window_lib.sh): the assignment's
# keys, the camera, the joint list and sliders, undo and redo of slider drags (the pose
# through the probe, and the pixels), the Skinning menu read from the method table, the file
# dialogs, and quitting through the unsaved-changes question.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"

if [ -z "${VIEWER_TEST_UNDER_XVFB:-}" ]; then
  # No display: a clear message that points to `render`, exit 1, no crash.
  env -u DISPLAY -u WAYLAND_DISPLAY "$M" view humanoid >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ $rc -eq 1 ] && ok || bad "view with no display: exit $rc, want 1"
  grep -q "no display" "$tmp/err" && grep -q "marionette render" "$tmp/err" && ok ||
    { bad "view with no display: message"; cat "$tmp/err"; }
  env -u DISPLAY -u WAYLAND_DISPLAY "$M" >/dev/null 2>"$tmp/err"
  [ $? -eq 1 ] && grep -q "marionette render" "$tmp/err" && ok || bad "bare marionette with no display"
  # A bad model is reported before any window is opened.
  printf '0 0 0 -1\n0 1 0 5\n' >"$tmp/bad.skel"
  env -u DISPLAY "$M" view "$tmp/bad" >/dev/null 2>"$tmp/err"
  [ $? -eq 1 ] && grep -q "bad.skel:2:" "$tmp/err" && ok || { bad "view of a bad model"; cat "$tmp/err"; }
  # `make run` with no display: the built-in character as a PNG, and where it is.
  if [ -n "${RUN_VIEWER:-}" ] && "$M" --help | grep -q '^ *render'; then
    env -u DISPLAY -u WAYLAND_DISPLAY TMPDIR="$tmp" bash "$RUN_VIEWER" "$M" >"$tmp/out" 2>"$tmp/err"
    png=$(grep -o "$tmp/[^ ]*\.png" "$tmp/out" | head -1)
    [ -n "$png" ] && [ "$(identify -format %m "$png" 2>/dev/null)" = PNG ] && ok ||
      { bad "make run with no display did not render a PNG and print its path"; cat "$tmp/out" "$tmp/err"; }
  fi
  echo "no-display checks: $pass passed, $fails failed"
  [ $fails -eq 0 ] || exit 1
fi
under_xvfb "$@"

start_viewer humanoid || exit 1
wait_for '^state view mesh' && ok || bad "the viewer does not start on the mesh"

# s: skeleton, s again: the mesh as before
press s
wait_for '^state view skeleton' && ok || bad "s did not switch to the skeleton"
shot skeleton
expect_changed "s shows the skeleton" start skeleton $VIEW 2000
press s
wait_for '^state view mesh' && ok || bad "s did not switch back to the mesh"
shot mesh_again
expect_same "s twice gives the mesh back" start mesh_again $VIEW

# a: world axes on and off
press a
wait_for '^state axes on' && ok || bad "a did not turn the axes on"
shot axes
expect_changed "a shows the axes" start axes $VIEW 300
press a
wait_for '^state axes off' && ok || bad "a did not turn the axes off"
shot no_axes
expect_same "a twice hides the axes" start no_axes $VIEW

# Left-drag orbits, middle-drag pans, right-drag zooms, the wheel zooms.
cam0=$(state camera)
drag 1 700 400 100 20
wait_for "^state camera " && [ "$(state camera)" != "$cam0" ] && ok || bad "left-drag did not move the camera"
shot orbited
expect_changed "left-drag rotates the view" no_axes orbited $VIEW 2000
[ "$(state camera | cut -d' ' -f3)" = "$(echo "$cam0" | cut -d' ' -f3)" ] && ok || bad "orbiting changed the distance"
cam1=$(state camera)
drag 2 700 400 60 -20
sleep 0.5
shot panned
expect_changed "middle-drag pans the view" orbited panned $VIEW 2000
[ "$(state camera)" = "$cam1" ] && ok || bad "panning changed yaw, pitch or distance"
d0=$(state camera | cut -d' ' -f3)
drag 3 700 400 0 60
sleep 0.5
d1=$(state camera | cut -d' ' -f3)
awk -v a="$d0" -v b="$d1" 'BEGIN { exit !(b < a) }' && ok || bad "right-drag down did not zoom in ($d0 -> $d1)"
shot zoomed
expect_changed "right-drag zooms" panned zoomed $VIEW 2000
xdotool click 5
sleep 0.5
d2=$(state camera | cut -d' ' -f3)
awk -v a="$d1" -v b="$d2" 'BEGIN { exit !(b > a) }' && ok || bad "wheel down did not zoom out ($d1 -> $d2)"
press f  # frame the character again for what follows
sleep 0.5

# Keys typed into a field stay there: ctrl+f, then 's' goes into the joint filter, not the view.
shot before_typing
press ctrl+f
sleep 0.3
xdotool type --delay 50 sh
wait_for '^state filter sh' && ok || bad "typing did not reach the joint filter"
grep -q '^state view mesh' "$probe" && ok || bad "'s' typed into the filter switched the view"
shot typed
expect_same "typing into the filter leaves the 3D view alone" before_typing typed $VIEW
expect_changed "the filter narrows the joint list" before_typing typed $PANEL 200
press Escape  # leaves the field, and does not quit
sleep 0.5
alive && ok || bad "Esc in a text field quit the viewer"
press ctrl+a BackSpace
xdotool mousemove 700 400
wait_for '^state filter -$' && ok || bad "the filter did not clear"

# Joints: click selects, ctrl-click adds, shift-click selects a range; sliders appear.
shot no_selection
click joint:l_elbow
wait_for '^state selected l_elbow$' && ok || bad "clicking l_elbow did not select it"
wait_for '^item slider:l_elbow:Z ' && ok || bad "no sliders for l_elbow"
shot one_selected
expect_changed "selecting a joint shows its sliders" no_selection one_selected $PANEL 500
click joint:l_shoulder ctrl
wait_for '^state selected l_shoulder,l_elbow$' && ok || bad "ctrl-click did not add l_shoulder"
click joint:l_shoulder
wait_for '^state selected l_shoulder$' || true
click joint:l_wrist shift
wait_for '^state selected l_shoulder,l_elbow,l_wrist$' && ok || bad "shift-click did not select the range"
for j in l_shoulder l_elbow l_wrist; do
  grep -q "^item slider:$j:X " "$probe" && ok || bad "no sliders for $j"
done

# Two slider drags, then undo twice and redo twice (ctrl+shift+z, then ctrl+y): each step
# gives back the pose (the probe's angles) and the pixels of that step exactly.
click joint:l_elbow
wait_for '^state selected l_elbow$' || true
xdotool mousemove 700 400
shot pose0
a0=$(state angles:l_elbow)
[ "$a0" = "0.0000 0.0000 0.0000" ] && ok || bad "l_elbow starts at '$a0'"
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 60 0
wait_for '^state modified yes' && ok || bad "dragging the slider did not change the pose"
wait_for '^state undo Rotate l_elbow$' && ok || bad "the Edit menu does not offer to undo the drag: $(state undo)"
xdotool mousemove 700 400
shot pose1
a1=$(state angles:l_elbow)
expect_changed "the slider bends the mesh" pose0 pose1 $VIEW 500
drag 1 "$(center X slider:l_elbow:Y)" "$(center Y slider:l_elbow:Y)" -50 0
xdotool mousemove 700 400
shot pose2
a2=$(state angles:l_elbow)
[ "$a2" != "$a1" ] && ok || bad "the second drag did not change the angles"
expect_changed "the second slider bends the mesh" pose1 pose2 $VIEW 300

press ctrl+z
wait_for "^state angles:l_elbow $a1\$" && ok || bad "ctrl+z: angles $(state angles:l_elbow), want $a1"
shot undo1
expect_same "ctrl+z shows the first drag's pose" pose1 undo1 $VIEW
press ctrl+z
wait_for "^state angles:l_elbow $a0\$" && ok || bad "ctrl+z twice: angles $(state angles:l_elbow), want $a0"
wait_for '^state modified no' && ok || bad "undoing both drags leaves the pose unsaved"
grep -q '^state undo -$' "$probe" && ok || bad "something is left to undo: $(state undo)"
shot undo2
expect_same "ctrl+z twice shows the rest pose" pose0 undo2 $VIEW
press ctrl+shift+z
wait_for "^state angles:l_elbow $a1\$" && ok || bad "ctrl+shift+z: angles $(state angles:l_elbow), want $a1"
shot redo1
expect_same "ctrl+shift+z redoes the first drag" pose1 redo1 $VIEW
press ctrl+y
wait_for "^state angles:l_elbow $a2\$" && ok || bad "ctrl+y: angles $(state angles:l_elbow), want $a2"
shot redo2
expect_same "ctrl+y redoes the second drag" pose2 redo2 $VIEW
grep -q '^state redo -$' "$probe" && ok || bad "something is left to redo: $(state redo)"

# The Skinning menu lists the method table, as `marionette` does: same ids, same order.
want=$("$M" pose --help | sed -n 's/.*--method TEXT:{\([^}]*\)}.*/\1/p' | head -1)
click menu:Skinning
wait_for '^item method:' || true
got=$(items method: | paste -sd, -)
[ -n "$want" ] && [ "$got" = "$want" ] && ok || bad "the Skinning menu lists '$got', the method table '$want'"
last=${want##*,}
click "method:$last"
wait_for "^state skinning $last\$" && ok || bad "choosing $last in the Skinning menu did not switch to it"
wait_for "^state pane0 $("$M" pose --help >/dev/null; echo "$last" | tr a-z A-Z)" && ok ||
  bad "the 3D view's corner does not say the method: $(state pane0)"
press d
wait_for "^state skinning ${want%%,*}\$" && ok || bad "d did not come round to the first method"

# Save bitmap file: ctrl+p, a path, Enter.
xdotool mousemove 700 400
press ctrl+p
wait_for '^state dialog file' && ok || bad "ctrl+p did not open the save dialog"
dialog_path "$tmp/shot.png"
press Return
wait_for '^state dialog none' && ok || bad "the save dialog did not close"
wait_for '^state status saved ' && ok || bad "no 'saved' status"
[ "$(identify -format '%m %w' "$tmp/shot.png" 2>/dev/null)" = "PNG $((W - 330))" ] && ok ||
  bad "shot.png is not a PNG of the 3D view: $(identify "$tmp/shot.png" 2>&1)"

# Opening a bad model keeps the character and the pose, and says why in the window.
printf '0 0 0 -1\n0 1 0 5\n' >"$tmp/bad.skel"
press ctrl+o
wait_for '^state dialog file' || true
dialog_path "$tmp/bad.skel"
press Return
# The pose is not saved: first the question, then the attempt, which fails.
wait_for '^state dialog unsaved' && ok || bad "opening a model over an unsaved pose did not ask"
settle
click button:discard
wait_for "^state status .*bad.skel:2:" && ok || bad "the bad model's error is not shown"
wait_for '^state dialog file' && ok || bad "the open dialog did not come back to correct the path"
grep -q '^state character humanoid' "$probe" && grep -q '^state modified yes' "$probe" && ok ||
  bad "a bad model replaced the character or the pose"
press Escape
wait_for '^state dialog none' && ok || bad "Esc did not close the open dialog"

# Quitting with an unsaved pose asks first; Cancel keeps the viewer, Discard quits.
xdotool mousemove 700 400
press q
wait_for '^state dialog unsaved' && ok || bad "q with an unsaved pose did not ask"
alive && ok || bad "the viewer quit with an unsaved pose"
settle
click button:cancel
wait_for '^state dialog none' && ok || bad "Cancel did not close the question"
quit_viewer

finish "viewer window"
