# Helpers for tests of the viewer's real window under Xvfb, driven by real input: xdotool
# sends XTEST events (the path a mouse and a keyboard take), ImageMagick's `import` takes
# screenshots, and the viewer's probe file (MARIONETTE_VIEWER_PROBE, src/app/ui_probe.hpp)
# says where its widgets are and what state it is in, so a test clicks real widgets and
# waits for the frame that shows the result instead of sleeping.
#
# A window test of your own (add it with marionette_add_shell_test in tests/app/CMakeLists.txt,
# RUN_SERIAL like viewer_window):
#
#     source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
#     source "$(dirname "$0")/window_lib.sh"
#     under_xvfb "$@"                      # re-runs this script under xvfb-run; checks before it run without a display
#     start_viewer humanoid                # the viewer (marionette view ARGS...), waits for its first frame
#     press x
#     wait_for '^state view both' && ok || bad "x did not show the skeleton over the mesh"
#     shot xray; expect_changed "x draws the bones" start xray "$VIEW" 500
#     quit_viewer
#     finish "my window test"
#
# Probe lines: `state KEY VALUE` (tools report theirs with ToolContext::probe.state) and
# `item NAME x0 y0 x1 y1` for named widgets (probe.item after the widget), window coordinates.

W=${W:-1100}
H=${H:-700}
VIEW=${VIEW:-700x600+380+60}   # a crop inside the 3D view (the panel is 330 wide, the menu bar ~20 high)
PANEL=${PANEL:-330x620+0+25}   # the side panel
probe=$tmp/probe
pid=""  # the viewer
viewers=0  # each viewer writes its own probe file, so a dying one cannot confuse the next

# under_xvfb "$@": the first time, re-runs the script under a fresh Xvfb and exits with its
# status; under Xvfb, returns at once.
under_xvfb() {
  [ -n "${VIEWER_TEST_UNDER_XVFB:-}" ] && return 0
  rm -rf "$tmp"  # exec skips the EXIT trap; the run under Xvfb makes its own
  # No autorepeat: on a loaded machine a key held for a moment could otherwise repeat
  # (a doubled 'a' from ctrl+a, an extra w) and the test would see keys nobody pressed.
  exec xvfb-run -a -s "-screen 0 ${SCREEN:-1280x800}x24 -ardelay 600000" env VIEWER_TEST_UNDER_XVFB=1 bash "$0" "$@"
}

# start_viewer ARGS...: `marionette view ARGS... --size WxH` with the probe on; waits for the
# first frame and puts the pointer over the 3D view (keyboard focus follows the pointer
# when there is no window manager). The viewer's stdout and stderr go to $tmp/viewer.out, .err.
start_viewer() {
  viewers=$((viewers + 1))
  probe=$tmp/probe$viewers
  MARIONETTE_VIEWER_PROBE=$probe "$M" view "$@" --size ${W}x${H} >"$tmp/viewer.out" 2>"$tmp/viewer.err" &
  pid=$!
  cleanup_pids+=("$pid")
  wait_for '^state character ' || { cat "$tmp/viewer.err"; return 1; }
  xdotool mousemove 700 400
  sleep 0.3
  shot start
}

# wait_for REGEX: until a probe line matches (30 s at most); the viewer redraws after every event.
wait_for() {
  for _ in $(seq 1 300); do
    grep -Eq -- "$1" "$probe" 2>/dev/null && return 0
    sleep 0.1
  done
  echo "timed out waiting for '$1'; the probe says:"
  cat "$probe"
  return 1
}
# settle: until the probe has not changed for half a second (a popup places itself only
# on its second frame, so its first rectangles are not where it ends up)
settle() {
  local before
  for _ in $(seq 1 60); do
    before=$(cat "$probe")
    sleep 0.5
    [ "$(cat "$probe")" = "$before" ] && return 0
  done
}
# state KEY: the value of a state line
state() { sed -n "s/^state $1 //p" "$probe"; }
# center X|Y NAME: the middle of a widget the probe names
center() {
  awk -v n="$2" -v c="$1" '$1 == "item" && $2 == n { print (c == "X" ? int(($3 + $5) / 2) : int(($4 + $6) / 2)); exit }' "$probe"
}
# items PREFIX: the names of the probe's items that start with PREFIX, in the order drawn
items() { awk -v p="$1" '$1 == "item" && index($2, p) == 1 { print substr($2, length(p) + 1) }' "$probe"; }
# click NAME [MODIFIER]: a left click on the widget the probe names (after waiting for it)
click() {
  wait_for "^item $1 " >/dev/null || return 1
  xdotool mousemove "$(center X "$1")" "$(center Y "$1")"
  sleep 0.1
  if [ -n "${2:-}" ]; then xdotool keydown "$2" click 1 keyup "$2"; else xdotool click 1; fi
}
# dialog_path PATH: replaces the open file dialog's path with PATH (checked through the probe,
# and tried again if a key went astray).
dialog_path() {
  # Never type with no dialog open: the keys would reach the 3D view as commands.
  if ! grep -q '^state dialog file' "$probe"; then
    echo "no file dialog is open to type '$1' into"
    return 1
  fi
  for _ in 1 2 3; do
    settle
    press ctrl+a BackSpace
    xdotool type --delay 10 "$1"
    for _ in $(seq 1 30); do
      grep -qxF "state dialog-path $1" "$probe" && return 0
      sleep 0.1
    done
  done
  echo "could not type '$1' into the dialog; it holds '$(state dialog-path)'"
  return 1
}
# shot NAME: the screen, once two screenshots in a row agree (the viewer has finished drawing)
shot() {
  import -window root "$tmp/a.png"
  for _ in $(seq 1 50); do
    sleep 0.15
    import -window root "$tmp/b.png"
    if [ "$(compare -metric AE "$tmp/a.png" "$tmp/b.png" null: 2>&1)" = "0" ]; then break; fi
    mv "$tmp/b.png" "$tmp/a.png"
  done
  mv "$tmp/b.png" "$tmp/$1.png"
  [ -n "${VIEWER_SCREENSHOTS:-}" ] && cp "$tmp/$1.png" "$VIEWER_SCREENSHOTS/"
  return 0
}
# changed A B REGION: how many pixels of REGION differ (beyond a small tolerance)
changed() {
  convert "$tmp/$1.png" -crop "$3" +repage "$tmp/crop_a.png"
  convert "$tmp/$2.png" -crop "$3" +repage "$tmp/crop_b.png"
  compare -metric AE -fuzz 3% "$tmp/crop_a.png" "$tmp/crop_b.png" null: 2>&1 | awk '{ printf "%d\n", $1 }'
}
# drag BUTTON X0 Y0 DX DY: press, move there in steps, release, as a hand would
drag() {
  xdotool mousemove "$2" "$3"
  sleep 0.1
  xdotool mousedown "$1"
  for i in 1 2 3 4; do
    sleep 0.05
    xdotool mousemove $(($2 + $4 * i / 4)) $(($3 + $5 * i / 4))
  done
  sleep 0.1
  xdotool mouseup "$1"
}
# press KEY...: each key held for a moment, as a hand would (Dear ImGui 1.86 reads key
# state once a frame, so a press and release within one frame would pass it by)
press() {
  for k in "$@"; do
    xdotool keydown "$k" sleep 0.12 keyup "$k"  # one xdotool: no process start between down and up
  done
}
expect_changed() {  # NAME A B REGION MIN
  local n
  n=$(changed "$2" "$3" "$4")
  [ "$n" -ge "$5" ] && ok || bad "$1: only $n pixels changed, want at least $5"
}
expect_same() {  # NAME A B REGION
  local n
  n=$(changed "$2" "$3" "$4")
  [ "$n" -le 20 ] && ok || bad "$1: $n pixels changed, want none"
}
alive() { [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; }
# quit_viewer: q, answering "Quit without saving" if asked; checks that it exits with 0.
# (Esc first: it leaves a text field that has the keyboard, which would take the q.)
quit_viewer() {
  xdotool mousemove 700 400
  press Escape
  sleep 0.3
  press q
  for _ in $(seq 1 50); do
    alive || break
    if grep -q '^state dialog unsaved' "$probe"; then
      settle
      click button:discard
      break
    fi
    sleep 0.1
  done
  for _ in $(seq 1 300); do alive || break; sleep 0.1; done  # 30 s: a 200,000-joint chain under load
  if alive; then bad "the viewer did not quit"; kill "$pid"; wait "$pid" 2>/dev/null; else
    wait "$pid"
    local rc=$?
    [ $rc -eq 0 ] && ok || bad "the viewer exited with $rc"
  fi
  pid=""
}
