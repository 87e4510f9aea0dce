#!/usr/bin/env bash
# The joint list and sliders act on the instance selected in the outliner (issue 13), in the
# real window under Xvfb, driven by real input (window_lib.sh): two instances of ONE model
# (they share its character, so a pose written to the character instead of the instance
# would show on both), the second selected, a slider drag bends only the second in the
# picture and in the probe's angles, the first keeps its rest pose, and ctrl+z gives the
# first picture back.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
under_xvfb "$@"

# No shadows: each instance's pixels stay on its own half of the view.
cat >"$tmp/pair.scene" <<'JSON'
{ "shadows": false, "camera": {"yaw": 0, "pitch": 10},
  "instances": [
    {"model": "humanoid", "name": "first", "position": [-0.8, 0, 0]},
    {"model": "humanoid", "name": "second", "position": [0.8, 0, 0]} ] }
JSON
LEFT=350x600+380+60    # the left half of VIEW: the first instance
RIGHT=350x600+730+60   # the right half: the second

start_viewer "$tmp/pair.scene" || exit 1
wait_for '^state outliner first,second$' && ok || bad "the outliner does not list first and second: $(state outliner)"

click instance:second
wait_for '^state active second$' && ok || bad "clicking second in the outliner did not select it"
click joint:l_shoulder
wait_for '^state selected l_shoulder$' && ok || bad "clicking l_shoulder did not select it"
wait_for '^item slider:l_shoulder:Z ' && ok || bad "no sliders for the second instance's l_shoulder"
xdotool mousemove 700 400
shot rest
[ "$(state angles:l_shoulder)" = "0.0000 0.0000 0.0000" ] && ok || bad "second's l_shoulder starts at '$(state angles:l_shoulder)'"

drag 1 "$(center X slider:l_shoulder:Z)" "$(center Y slider:l_shoulder:Z)" 70 0
wait_for '^state undo Rotate l_shoulder' && ok || bad "the slider drag is not an edit: $(state undo)"
xdotool mousemove 700 400
settle  # the edit shows from the press on: read the angles once the drag is over
bent=$(state angles:l_shoulder)
[ -n "$bent" ] && [ "$bent" != "0.0000 0.0000 0.0000" ] && ok || bad "the drag did not change second's angles: '$bent'"
shot bent
expect_changed "the slider bends the second instance (right)" rest bent "$RIGHT" 300
expect_same "the first instance (left) does not move" rest bent "$LEFT"

# The first instance's own angles: still the rest pose; and the second's are still bent.
click instance:first
wait_for '^state active first$' && ok || bad "clicking first did not select it"
click joint:l_shoulder
wait_for '^state selected l_shoulder$' || true
wait_for '^state angles:l_shoulder ' && [ "$(state angles:l_shoulder)" = "0.0000 0.0000 0.0000" ] && ok ||
  bad "the first instance's l_shoulder moved: '$(state angles:l_shoulder)'"
click instance:second
wait_for '^state active second$' || true
click joint:l_shoulder
wait_for "^state angles:l_shoulder $bent\$" && ok || bad "second's l_shoulder is no longer '$bent': '$(state angles:l_shoulder)'"

# Ctrl+Z (selecting is not an edit): the second instance straightens, the first picture comes back.
xdotool mousemove 700 400
press ctrl+z
wait_for '^state angles:l_shoulder 0.0000 0.0000 0.0000$' && ok || bad "ctrl+z did not undo the drag: '$(state angles:l_shoulder)'"
shot undone
expect_same "ctrl+z gives the first picture back" rest undone "$VIEW"
quit_viewer

finish "scene sliders window"
