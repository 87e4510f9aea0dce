#!/usr/bin/env bash
# Dropping files on the real window under Xvfb, through XDND as a file manager does
# (xdnd_drop, built next to the tests, is the drag source): a dropped model opens, a
# dropped pose file poses the character, and a dropped file that is not a model is an error
# that leaves the open character alone.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
[ -x "${XDND_DROP:-}" ] || { echo "XDND_DROP must name the xdnd_drop test helper"; exit 1; }
under_xvfb "$@"

# drop PATH...: onto the middle of the viewer's window; the helper waits for XdndFinished.
drop() {
  local window
  window=$(xdotool search --pid "$pid" 2>/dev/null | head -n 1)
  [ -n "$window" ] || { bad "no window of the viewer (pid $pid) to drop on"; return 1; }
  "$XDND_DROP" "$window" 700 400 "$@" || { bad "xdnd_drop $* was not accepted"; return 1; }
}

repo=$(cd "$(dirname "$0")/../.." && pwd)
"$M" convert humanoid "$tmp/dropped.glb" >/dev/null || bad "convert humanoid to .glb"

start_viewer humanoid || { finish drop_window; exit 1; }
[ "$(state character)" = humanoid ] && ok || bad "the viewer opened $(state character), not humanoid"

# A model: the .glb opens in place of the built-in (nothing was modified, so no question),
# as an edit that ctrl+z could take back like File > Open.
drop "$tmp/dropped.glb"
wait_for '^state character dropped$' && ok || bad "the dropped .glb did not open ($(state character))"
shot glb
expect_changed "the dropped character shows" start glb "$VIEW" 300

# A pose file poses the open character (it becomes the saved pose, as File > Load pose
# does): one edit, and ctrl+z takes it back.
drop "$repo/examples/poses/stride.pose"
wait_for '^state undo Load pose stride.pose$' && ok || bad "the dropped pose was not loaded (undo: $(state undo))"
shot posed
expect_changed "the dropped pose shows" glb posed "$VIEW" 300
press ctrl+z
wait_for '^state undo Open dropped$' && ok || bad "ctrl+z did not take the dropped pose back (undo: $(state undo))"
shot unposed
expect_same "ctrl+z shows the pose before the drop" glb unposed "$VIEW"

# Something that is not a model: an error in the status line, the character stays.
printf 'not a model\n' >"$tmp/notes.txt"
drop "$tmp/notes.txt"
settle
[ "$(state character)" = dropped ] && ok || bad "a bad drop replaced the character ($(state character))"
alive && ok || bad "the viewer died on a bad drop"

quit_viewer
finish drop_window
