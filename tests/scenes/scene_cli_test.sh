#!/usr/bin/env bash
# Scenes through the real binary: `render S.scene`, several MODELs side by side, the floor's
# shadow and reflection switches, the examples' scene, and bad scenes refused whole.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
unset DISPLAY WAYLAND_DISPLAY
root=$(cd "$(dirname "${TEST_LIB:-$0}")/.." && pwd)

mkdir -p "$tmp/s/poses"
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.2 0 0\n' >"$tmp/s/poses/bend.pose"
cat >"$tmp/s/two.scene" <<JSON
{ "camera": {"yaw": 20, "pitch": 25},
  "instances": [
    {"model": "$C/Model1", "position": [-0.6, 0, 0], "pose": "poses/bend.pose"},
    {"model": "$C/Model2", "position": [0.6, 0, 0], "rotation": [0, -30, 0], "method": "dqs", "color": [0.3, 0.5, 0.8]}
  ] }
JSON
"$M" render "$tmp/s/two.scene" --size 160x120 -o "$tmp/two.png" && ok || bad "render a scene"
[ "$(png_size "$tmp/two.png")" = "160x120" ] && ok || bad "scene size: $(png_size "$tmp/two.png")"
"$M" render "$tmp/s/two.scene" --size 160x120 --no-shadows -o "$tmp/noshadow.png" && ok || bad "--no-shadows"
cmp -s "$tmp/two.png" "$tmp/noshadow.png" && bad "--no-shadows changed nothing" || ok
"$M" render "$tmp/s/two.scene" --size 160x120 --shadows -o "$tmp/shadows.png" && ok || bad "--shadows"
cmp -s "$tmp/two.png" "$tmp/shadows.png" && ok || bad "shadows are not on by default"
"$M" render "$tmp/s/two.scene" --size 160x120 --reflection -o "$tmp/mirror.png" && ok || bad "--reflection"
cmp -s "$tmp/two.png" "$tmp/mirror.png" && bad "--reflection changed nothing" || ok
"$M" render "$tmp/s/two.scene" --size 160x120 --gpu --smooth --camera 60,10 -o "$tmp/gpu.png" && ok || bad "scene --gpu --camera"
# The scene's own switches, and the command line's over them.
sed 's/"camera"/"reflection": true, "shadows": false, "camera"/' "$tmp/s/two.scene" >"$tmp/s/mirror.scene"
"$M" render "$tmp/s/mirror.scene" --size 160x120 -o "$tmp/mirror2.png" && ok || bad "a scene with a reflection"
"$M" render "$tmp/s/mirror.scene" --size 160x120 --shadows --no-reflection -o "$tmp/over.png" && ok || bad "switches over a scene"
cmp -s "$tmp/over.png" "$tmp/two.png" && ok || bad "--shadows --no-reflection should give the default picture"
"$M" render "$tmp/s/two.scene" --size 160x120 --light 1,-1,0 -o "$tmp/light.png" && ok || bad "--light"
cmp -s "$tmp/two.png" "$tmp/light.png" && bad "--light changed nothing" || ok
expect_fail "bad light" "X,Y,Z" "$M" render "$tmp/s/two.scene" --light 1,2 -o "$tmp/x.png"
expect_fail "zero light" "zero" "$M" render "$tmp/s/two.scene" --light 0,0,0 -o "$tmp/x.png"
expect_fail "both shadow switches" "excludes" "$M" render "$tmp/s/two.scene" --shadows --no-shadows -o "$tmp/x.png"

# Several models side by side, and one alone.
"$M" render "$C/Model1" "$C/Model2" "$C/Model3" --size 200x100 -o "$tmp/row.png" && ok || bad "render MODEL1 MODEL2 MODEL3"
"$M" render "$C/Model1" --size 200x100 -o "$tmp/one.png" && ok || bad "render one model"
cmp -s "$tmp/row.png" "$tmp/one.png" && bad "the row is the one model" || ok
"$M" render humanoid dog lamp --method dqs --size 100x100 -o "$tmp/builtins.png" && ok || bad "built-ins side by side"

# The README's scene in examples/.
if [ -d "$root/data/course" ] && [ -f "$root/examples/course_models.scene" ]; then
  "$M" render "$root/examples/course_models.scene" --size 200x100 -o "$tmp/example.png" && ok || bad "examples/course_models.scene"
fi

# Bad scenes: a message with the JSON pointer, exit 1, no picture.
printf '{"instances": [{"model": "humanoid", "positon": [0, 0, 0]}]}' >"$tmp/s/typo.scene"
expect_fail "unknown key" 'typo.scene: /instances/0/positon: unknown key "positon" \(did you mean "position"\?\)' \
  "$M" render "$tmp/s/typo.scene" -o "$tmp/x.png"
printf '{"instances": [{"model": "humanoid"}, {"model": "Model9"}]}' >"$tmp/s/missing.scene"
expect_fail "missing model" 'missing.scene: /instances/1 \(model "Model9"\): no model' "$M" render "$tmp/s/missing.scene" -o "$tmp/x.png"
printf '{\n"instances": [\n' >"$tmp/s/cut.scene"
expect_fail "syntax" 'cut.scene:2: not valid JSON' "$M" render "$tmp/s/cut.scene" -o "$tmp/x.png"
expect_fail "no such scene" 'nothere.scene' "$M" render "$tmp/s/nothere.scene" -o "$tmp/x.png"
expect_fail "--pose with a scene" "--pose" "$M" render "$tmp/s/two.scene" --pose "$tmp/s/poses/bend.pose" -o "$tmp/x.png"
expect_fail "more models with a scene" "alone" "$M" render "$tmp/s/two.scene" "$C/Model1" -o "$tmp/x.png"
[ -e "$tmp/x.png" ] && bad "a failed render left x.png" || ok
no_leftovers "scene renders" "$tmp"

finish "scene cli"
