#!/usr/bin/env bash
# The Scene tool in the real window under Xvfb, driven by real input (window_lib.sh):
# `view S.scene` and `marionette MODEL1 MODEL2`; h and m (shadows, reflection) with undo;
# alt+drag turning the light; the outliner's select, rename, hide, duplicate and delete,
# each undone; the move gizmo; File > Save scene and Open scene.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"

if [ -z "${VIEWER_TEST_UNDER_XVFB:-}" ]; then
  # A bad scene is refused before any window opens, with its JSON pointer.
  printf '{"instances": [{"model": "humanoid", "positon": [0, 0, 0]}]}' >"$tmp/typo.scene"
  env -u DISPLAY "$M" view "$tmp/typo.scene" >/dev/null 2>"$tmp/err"
  [ $? -eq 1 ] && grep -q 'typo.scene: /instances/0/positon: unknown key' "$tmp/err" && ok ||
    { bad "view of a bad scene"; cat "$tmp/err"; }
  echo "no-display checks: $pass passed, $fails failed"
  [ $fails -eq 0 ] || exit 1
  # As under_xvfb, with the keyboard's autorepeat off (a ten-minute delay): on a loaded
  # machine a key's release can come late, and a repeat would type an "a" after ctrl+a
  # (seen: "a/tmp/.../saved.scene") or turn h back.
  rm -rf "$tmp"
  exec xvfb-run -a -s "-screen 0 1280x800x24 -ardelay 600000" env VIEWER_TEST_UNDER_XVFB=1 bash "$0" "$@"
fi

cat >"$tmp/two.scene" <<'JSON'
{ "camera": {"yaw": 10, "pitch": 20},
  "light": {"direction": [1, -1, -0.4]},
  "instances": [
    {"model": "humanoid", "name": "hugo", "position": [-0.9, 0, 0]},
    {"model": "dog", "name": "rex", "position": [0.9, 0, 0], "rotation": [0, -30, 0]} ] }
JSON

start_viewer "$tmp/two.scene" || exit 1
wait_for '^state instances 2$' && ok || bad "view S.scene did not open its two instances"
wait_for '^state outliner hugo,rex$' && ok || bad "the outliner does not list hugo and rex: $(state outliner)"
wait_for '^state shadows on$' && ok || bad "shadows are not on by default"
wait_for '^state reflection off$' && ok || bad "the reflection is not off by default"

# h: shadows off, m: reflection on; ctrl+z twice: both back, the same picture.
press h
wait_for '^state shadows off$' && ok || bad "h did not turn the shadows off"
shot no_shadows
expect_changed "h takes the shadows away" start no_shadows "$VIEW" 200
press m
wait_for '^state reflection on$' && ok || bad "m did not turn the reflection on"
shot mirrored
expect_changed "m shows the reflection" no_shadows mirrored "$VIEW" 200
press ctrl+z
wait_for '^state reflection off$' && ok || bad "ctrl+z did not undo m"
press ctrl+z
wait_for '^state shadows on$' && ok || bad "ctrl+z did not undo h"
shot undone
expect_same "undoing h and m gives the first picture back" start undone "$VIEW"

# alt+drag turns the light; the shadows follow; ctrl+z turns it back.
light0=$(state light)
xdotool mousemove 700 250
sleep 0.1
xdotool keydown alt
drag 1 700 250 -160 0
xdotool keyup alt
wait_for '^state light ' && [ "$(state light)" != "$light0" ] && ok || bad "alt+drag did not turn the light ($light0)"
shot turned
expect_changed "the shadows follow the light" start turned "$VIEW" 200
press ctrl+z
wait_for "^state light $light0\$" && ok || bad "ctrl+z did not turn the light back: $(state light)"

# The outliner: select rex, rename it, hide it, duplicate and delete, each undone.
click instance:rex
wait_for '^state active rex$' && ok || bad "clicking rex did not select it"
click field:name
press ctrl+a
xdotool type --delay 40 "buddy"
press Return
wait_for '^state outliner hugo,buddy$' && ok || bad "renaming rex to buddy: $(state outliner)"
wait_for '^state undo Rename rex to buddy$' && ok || bad "the rename is not an edit: $(state undo)"
shot before_hide
click visible:buddy
wait_for '^state outliner hugo,buddy\(hidden\)$' && ok || bad "the checkbox did not hide buddy: $(state outliner)"
shot hidden
expect_changed "hiding buddy takes it out of the picture" before_hide hidden "$VIEW" 500
[ -z "$(state gizmo-x)" ] && ok || bad "hidden buddy still has its move gizmo"
press ctrl+z
wait_for '^state outliner hugo,buddy$' && ok || bad "ctrl+z did not show buddy again"
click check:own-color
wait_for '^state undo Color buddy$' && ok || bad "Own color is not an edit: $(state undo)"
shot colored
expect_changed "a color of its own repaints buddy" before_hide colored "$VIEW" 500
press ctrl+z
wait_for '^state undo Rename rex to buddy$' && ok || bad "ctrl+z did not undo the color: $(state undo)"
click button:duplicate
wait_for '^state instances 3$' && ok || bad "Duplicate did not add an instance"
wait_for '^state outliner hugo,buddy,buddy 2$' && ok || bad "the copy is not 'buddy 2': $(state outliner)"
click button:delete
wait_for '^state instances 2$' && ok || bad "Delete did not remove the copy"
press ctrl+z
wait_for '^state instances 3$' && ok || bad "ctrl+z did not bring the deleted copy back"
press ctrl+z
wait_for '^state instances 2$' && ok || bad "ctrl+z did not undo the duplicate"

# The move gizmo: drag buddy's X handle to the right; its position follows, as one edit.
click instance:buddy
wait_for '^state active buddy$' || true
pos0=$(state position)
settle
gx=$(state gizmo-x); gy=$(state gizmo-y)
if [ -n "$gx" ]; then
  drag 1 "$gx" "$gy" 80 0
  wait_for '^state position ' && [ "$(state position)" != "$pos0" ] && ok || bad "the gizmo did not move buddy ($pos0)"
  x0=${pos0%% *}; x1=$(state position); x1=${x1%% *}
  awk -v a="$x0" -v b="$x1" 'BEGIN { exit !(b > a + 0.05) }' && ok || bad "the gizmo moved buddy the wrong way: $x0 -> $x1"
  press ctrl+z
  wait_for "^state position $pos0\$" && ok || bad "ctrl+z did not undo the gizmo's move"
else
  bad "the probe gives no gizmo handle"
fi

# File > Save scene, then change something, then File > Open scene: the file's scene again.
click menu:File
click menu:save-scene
wait_for '^state scene-dialog open$' && ok || bad "Save scene did not open its dialog"
settle
press ctrl+a
xdotool type --delay 20 "$tmp/saved.scene"
press Return
wait_for "^state scene $tmp/saved.scene\$" && ok || bad "the scene was not saved: $(state status)"
grep -q '"name": "buddy"' "$tmp/saved.scene" && grep -q '"model": "dog"' "$tmp/saved.scene" && ok ||
  { bad "saved.scene lacks buddy"; cat "$tmp/saved.scene"; }
no_leftovers "save scene" "$tmp"
press h
wait_for '^state shadows off$' || true
click menu:File
click menu:open-scene
wait_for '^state scene-dialog open$' && ok || bad "Open scene did not open its dialog"
settle
press ctrl+a
xdotool type --delay 20 "$tmp/saved.scene"
press Return
wait_for '^state scene-dialog none$' && ok || bad "the open dialog did not close"
wait_for '^state shadows on$' && ok || bad "Open scene did not bring the saved shadows back"
wait_for '^state outliner hugo,buddy$' && ok || bad "Open scene: $(state outliner)"
press ctrl+z
wait_for '^state shadows off$' && ok || bad "opening a scene is not undoable"
quit_viewer

# The bare form, `marionette MODEL1 MODEL2 ...`: side by side.
rm -f "$probe"
MARIONETTE_VIEWER_PROBE=$probe "$M" humanoid dog lamp --size ${W}x${H} >"$tmp/viewer.out" 2>"$tmp/viewer.err" &
pid=$!
cleanup_pids+=("$pid")
wait_for '^state character ' || cat "$tmp/viewer.err"
wait_for '^state instances 3$' && ok || bad "view humanoid dog lamp did not open three instances"
wait_for '^state outliner humanoid,dog,lamp$' && ok || bad "the three models: $(state outliner)"
quit_viewer

finish "scene window"
