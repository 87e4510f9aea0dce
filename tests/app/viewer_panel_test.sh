#!/usr/bin/env bash
# The viewer's panel and state, as a new user meets them (issue 16): Esc closes what is open
# and nothing else; menus are opaque; the method is in the 3D view's corner; the x-ray
# skeleton; messages in a fixed place that clear, long errors wrapped; the joint list sized
# to the space; saving asks before replacing a file; "modified" means the pose differs from
# the saved one; and a 200,000-joint chain lists, filters and scrolls to its selection.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
under_xvfb "$@"

# menu_region PREFIX: the crop (WxH+X+Y) around the probe's items named PREFIX*, a menu's items
menu_region() {
  awk -v p="$1" '$1 == "item" && index($2, p) == 1 {
      if (n++ == 0 || $3 < x0) x0 = $3; if (n == 1 || $4 < y0) y0 = $4
      if ($5 > x1) x1 = $5; if ($6 > y1) y1 = $6 }
    END { printf "%dx%d+%d+%d\n", x1 - x0, y1 - y0, x0, y0 }' "$probe"
}

start_viewer humanoid || exit 1

# ---- the joint list takes the space it has: all 22 of the humanoid's joints, none cut off ----
wait_for '^item joint-list ' || true
rows=$(items joint: | wc -l)
[ "$rows" -eq 22 ] && ok || bad "the joint list shows $rows of 22 joints"
list_bottom=$(awk '$1 == "item" && $2 == "joint-list" { print $6 }' "$probe")
cut=$(awk -v b="$list_bottom" '$1 == "item" && index($2, "joint:") == 1 && $6 > b + 1 { print $2 }' "$probe")
[ -z "$cut" ] && ok || bad "rows below the list's bottom ($list_bottom): $cut"

# ---- Esc closes an open menu and does nothing else ----
click menu:File
wait_for '^state popup open' && ok || bad "clicking File did not open its menu"
press Escape
wait_for '^state popup none' && ok || bad "Esc did not close the File menu"
sleep 0.5
alive && ok || bad "Esc on an open menu quit the viewer"
grep -q '^state dialog none' "$probe" && ok || bad "Esc on an open menu opened a dialog: $(state dialog)"
xdotool mousemove 700 400
press Escape  # nothing open: nothing happens
sleep 0.5
alive && grep -q '^state dialog none' "$probe" && ok || bad "Esc with nothing open did something"
press F1
wait_for '^state help open' && ok || bad "F1 did not open the Help window"
wait_for '^item help:ctrl\+z ' && ok || bad "the Help window does not list ctrl+z"
wait_for '^item help:v ' && ok || bad "the Help window does not list the split view's key"
press Escape
wait_for '^state help closed' && ok || bad "Esc did not close the Help window"

# ---- menus are opaque: what is under a menu does not show through it ----
# Under the Skinning menu lies the panel's first line, which gains "(pose not saved)" when
# the pose changes: white text that a see-through menu (the dark theme's 94%) lets show.
click menu:Skinning
wait_for '^item method:' || true
settle
region=$(menu_region method:)
shot menu_a
press Escape
wait_for '^state popup none' || true
settle
shot plain_a
click joint:l_elbow
wait_for '^item slider:l_elbow:Z ' || true
settle  # the list makes room for the sliders over a frame or two: drag where they end up
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 40 0
wait_for '^state modified yes' || true
xdotool mousemove 700 400
settle
shot plain_b
expect_changed "the panel under the menu's place changes with the pose" plain_a plain_b "$region" 40
click menu:Skinning
wait_for '^state popup open' || true
settle
shot menu_b
expect_same "the menu over a changed panel looks the same (opaque)" menu_a menu_b "$region"
press Escape
wait_for '^state popup none' || true
xdotool mousemove 700 400
settle
press r
wait_for '^state modified no' || true

# ---- the method in the 3D view's corner ----
xdotool mousemove 700 400
CORNER=120x30+330+20
shot lbs
wait_for '^state pane0 LBS$' && ok || bad "the corner does not say LBS: $(state pane0)"
press d
wait_for '^state pane0 DQS$' && ok || bad "d: the corner does not say DQS: $(state pane0)"
shot dqs
expect_changed "the corner's label changes with the method" lbs dqs $CORNER 20
press d

# ---- x: the skeleton over the shaded mesh ----
shot mesh
press x
wait_for '^state view both$' && ok || bad "x did not put the skeleton over the mesh"
shot xray
expect_changed "x draws the bones over the mesh" mesh xray "$VIEW" 300
press s
wait_for '^state view skeleton$' || true
shot skeleton_only
expect_changed "the x-ray view shows the mesh too" skeleton_only xray "$VIEW" 2000
press s
wait_for '^state view mesh$' && ok || bad "s after the x-ray view did not give the mesh back"

# ---- messages have a fixed place and do not move the sliders; long errors wrap ----
click joint:l_elbow
wait_for '^item slider:l_elbow:X ' || true
before=$(grep '^item slider:l_elbow:X ' "$probe")
long=$tmp/$(printf 'a-folder-with-a-long-name-%d/' 1 2 3 4 5 6)missing.pose
xdotool mousemove 700 400
press ctrl+l
wait_for '^state dialog file' || true
dialog_path "$long"
press Return
wait_for '^item dialog:error ' && ok || bad "the Load pose dialog shows no error for a missing file"
read -r dx0 dx1 <<<"$(state dialog-window)"
ex1=$(awk '$1 == "item" && $2 == "dialog:error" { print $5 }' "$probe")
[ -n "$ex1" ] && [ "$ex1" -le "$dx1" ] && ok || bad "the dialog's error runs past its edge ($ex1 > $dx1)"
press Escape
wait_for '^state dialog none' || true
wait_for '^state status .*missing.pose' && ok || bad "the error is not in the status line: $(state status)"
after=$(grep '^item slider:l_elbow:X ' "$probe")
[ "$before" = "$after" ] && ok || bad "the error moved the sliders: '$before' -> '$after'"
read -r _ _ sx0 sy0 sx1 sy1 <<<"$(grep '^item status ' "$probe")"
[ $((sy1 - sy0)) -gt 20 ] && [ "$sx0" -ge 330 ] && [ "$sx1" -le "$W" ] && ok || bad "a long error is not wrapped in the 3D view's width: $sx0 $sy0 $sx1 $sy1"

# ---- modified means the pose differs from the saved one: r, or the slider back at 0 ----
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 50 0
wait_for '^state modified yes' && ok || bad "the drag did not modify the pose"
settle  # the release reaches ImGui before the key (see below)
xdotool mousemove 700 400
press r
wait_for '^state modified no' && ok || bad "after r the rest pose still counts as unsaved"
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 50 0
wait_for '^state modified yes' || true
click button:zero:l_elbow  # the sliders back at 0: the saved (rest) pose again
wait_for '^state angles:l_elbow 0.0000 0.0000 0.0000$' && ok || bad "the 0 button did not zero l_elbow"
wait_for '^state modified no' && ok || bad "the sliders back at 0 still count as unsaved"

quit_viewer  # the pose is the saved one: no question

# ---- Save starts from the file the pose came from, and asks before replacing it ----
# (No typing into the dialog here: the path it is pre-filled with is the one to check.)
{ echo '# keep me'; for _ in $(seq 22); do echo '0 0 0'; done; } >"$tmp/keep.pose"
start_viewer humanoid --pose "$tmp/keep.pose" || exit 1
click joint:l_elbow
wait_for '^item slider:l_elbow:Z ' || true
settle  # the list makes room for the sliders over a frame or two: drag where they end up
drag 1 "$(center X slider:l_elbow:Z)" "$(center Y slider:l_elbow:Z)" 40 0
wait_for '^state modified yes' || true
# A key that comes in the same frame as the slider's release is still the slider's (ImGui
# lets go of it in the next frame): wait for the frames to settle before the shortcut.
settle
xdotool mousemove 700 400
press ctrl+s
wait_for '^state dialog file' || true
wait_for "^state dialog-path $tmp/keep.pose\$" && ok || bad "Save does not start from the file the pose came from: $(state dialog-path)"
settle  # the popup focuses its path field on its second frame
press Return
wait_for '^state dialog replace' && ok || bad "saving over an existing file did not ask"
grep -q '# keep me' "$tmp/keep.pose" && ok || bad "the file was replaced before the answer"
settle
click button:keep
wait_for '^state dialog file' && ok || bad "Keep it did not go back to the dialog"
grep -q '# keep me' "$tmp/keep.pose" && ok || bad "Keep it replaced the file"
settle  # the dialog is back: its OK button takes clicks from its next frames on
click button:ok
wait_for '^state dialog replace' || true
settle
click button:replace
wait_for '^state dialog none' && ok || bad "Replace did not save"
grep -q '# keep me' "$tmp/keep.pose" && bad "Replace left the old file" || ok
wait_for '^state modified no' && ok || bad "the saved pose still counts as unsaved"

# ---- messages clear themselves ----
wait_for '^state status saved pose' || true
for _ in $(seq 1 100); do grep -q '^state status -$' "$probe" && break; sleep 0.1; done
grep -q '^state status -$' "$probe" && ok || bad "the 'saved' message did not clear: $(state status)"
quit_viewer

# ---- a 200,000-joint chain: only the visible rows are laid out; filter; scroll to the selection ----
awk 'BEGIN { print "0 0 0 -1"; for (i = 1; i < 200000; i++) print "0 0.001 0 " i - 1 }' >"$tmp/chain.skel"
start_viewer --skel "$tmp/chain.skel" || exit 1
wait_for '^state joint-rows 200000$' && ok || bad "the chain's list does not hold 200000 rows: $(state joint-rows)"
n=$(items joint: | wc -l)
[ "$n" -lt 100 ] && ok || bad "the list laid out $n rows of the chain, not just the visible ones"
click filter
xdotool type --delay 30 joint150000
wait_for '^state joint-rows 1$' && ok || bad "the filter did not find joint150000: $(state joint-rows)"
click joint:joint150000
wait_for '^state selected joint150000$' && ok || bad "clicking joint150000 did not select it"
click filter
press ctrl+a BackSpace
wait_for '^state joint-rows 200000$' || true
wait_for '^item joint:joint150000 ' && ok || bad "clearing the filter did not keep the selection in view"
quit_viewer

finish "viewer panel"
