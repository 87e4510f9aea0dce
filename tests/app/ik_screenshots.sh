#!/usr/bin/env bash
# Makes the Pose tool's pictures in docs/images/ (ik-*.png) from the real window under Xvfb,
# driven as ik_window_test.sh drives it. Not a test: run it by hand after the tool changes,
# and look at every picture before committing it.
#   MARIONETTE=build/bin/marionette TEST_LIB=tests/lib.sh tests/app/ik_screenshots.sh docs/images
OUT=$(realpath "${1:?usage: ik_screenshots.sh OUT_DIR}")
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
under_xvfb "$@"
at() { state "screen:$1"; }
keep() { convert "$tmp/$1.png" -crop ${W}x${H}+0+0 +repage "$OUT/$2"; echo "wrote $OUT/$2"; }  # the window only

# An IK drag with both feet pinned: the chain runs to the root, the body leans, the feet stay.
start_viewer humanoid
wait_for '^state screen:r_wrist ' || exit 1
press x   # the skeleton over the mesh: the pins' markers show, a press on a joint's sphere drags that joint
wait_for '^state view both'
press i
wait_for '^state pose-mode ik$'
# The chain slider's left end: 0, up to the root.
wait_for '^item pose:chain '
xdotool mousemove $(awk '$1 == "item" && $2 == "pose:chain" { print $3 + 1, int(($4 + $6) / 2); exit }' "$probe")
sleep 0.1; xdotool click 1; sleep 0.3
for foot in l_ankle r_ankle; do
  read -r x y <<<"$(at $foot)"
  xdotool mousemove "$x" "$y"
  wait_for "^state hover $foot\$"
  press p
done
wait_for '^state pins l_ankle,r_ankle$' || { echo "pins: $(state pins)"; exit 1; }
read -r x y <<<"$(at r_wrist)"
xdotool mousemove "$x" "$y"
wait_for '^state hover r_wrist$' || { echo "hover: $(state hover)"; exit 1; }
xdotool mousedown 1
for i in $(seq 1 12); do sleep 0.05; xdotool mousemove $((x + 4 * i)) $((y + 10 * i)); done
wait_for '^state drag ik' >/dev/null; sleep 0.5
echo "drag: $(state drag); pins: $(state pins)"
shot pinned
keep pinned ik-drag-pinned-feet.png
xdotool mouseup 1
quit_viewer

# The rotate gizmo on the left elbow, mid-drag: the press grabs the y ring (y again would
# switch it to the other frame: the same axes at the rest pose), -60 degrees typed.
start_viewer humanoid
read -r ex ey <<<"$(at l_elbow)"; read -r wx wy <<<"$(at l_wrist)"
xdotool mousemove $(((ex + wx) / 2)) $(((ey + wy) / 2)); sleep 0.2; xdotool click 1
wait_for '^state selected l_elbow$'
xdotool mousemove $((ex + 15)) $((ey + 15)); sleep 0.2
xdotool mousedown 1
xdotool mousemove $((ex + 25)) $((ey + 20)); sleep 0.2
press y minus 6 0
sleep 0.5
shot gizmo
keep gizmo ik-rotate-gizmo.png
press Return
xdotool mouseup 1
quit_viewer

# A swing cone and a twist range: the lamp's wrist (cone 120, twist -90 to 90), selected by a
# click on its bone in the skeleton view, the camera tilted down a little so that the rim is
# seen from above; the rim about the bone's rest direction, the twist arc about the bone, a dot
# on each where the wrist is now (at rest: the cone's axis, no twist). Cropped to the gizmo.
start_viewer lamp
drag 1 1050 650 0 -40   # empty space: orbits
press x
wait_for '^state view both'
read -r ex ey <<<"$(at wrist)"; read -r tx ty <<<"$(at shade_end)"
xdotool mousemove $(((ex + tx) / 2)) $(((ey + ty) / 2)); sleep 0.2; xdotool click 1
wait_for '^state selected wrist$' || { echo "selected: $(state selected)"; exit 1; }
xdotool mousemove 1080 680; sleep 0.5
shot cone
convert "$tmp/cone.png" -crop 360x300+$((ex - 180))+$((ey - 150)) +repage "$OUT/ik-cone-twist-limits.png"
echo "wrote $OUT/ik-cone-twist-limits.png"
quit_viewer

