#!/usr/bin/env bash
# `marionette render` end to end: real binary, real course model, no display (EGL surfaceless).
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
unset DISPLAY WAYLAND_DISPLAY  # prove that no display is needed

"$M" render --help | grep -q -- "--skeleton" && ok || bad "render --help"

"$M" render "$C/Model1" -o "$tmp/mesh.png" --size 320x240 && ok || bad "render Model1"
[ "$(png_size "$tmp/mesh.png")" = "320x240" ] && ok || bad "size: got $(png_size "$tmp/mesh.png")"

"$M" render "$C/Model1" --skeleton --axes --no-floor -o "$tmp/skel.png" --size 64x64 && ok || bad "render --skeleton"
cmp -s "$tmp/mesh.png" "$tmp/skel.png" && bad "skeleton view equals mesh view" || ok

# A pose changes the picture.
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.2 0 0\n' >"$tmp/bend.pose"
"$M" render "$C/Model1" --size 64x64 -o "$tmp/rest.png" && ok || bad "render rest"
"$M" render "$C/Model1" --size 64x64 --pose "$tmp/bend.pose" -o "$tmp/bent.png" && ok || bad "render --pose"
cmp -s "$tmp/rest.png" "$tmp/bent.png" && bad "the pose did not change the picture" || ok

# JPEG by extension; the split view. A legend goes beside the picture, inside the size asked
# for (--size is the size of the image, legend or not).
"$M" render "$C/Model1" --size 64x64 -o "$tmp/m.jpg" && ok || bad "render jpg"
[ "$(od -An -tx1 -N2 "$tmp/m.jpg" | tr -d ' ')" = "ffd8" ] && ok || bad "jpg is not a JPEG"
"$M" render "$C/Model1" --size 640x640 --colors joints -o "$tmp/joints.png" 2>"$tmp/err" && ok || bad "render joints"
[ "$(png_size "$tmp/joints.png")" = "640x640" ] && ok || bad "--size 640x640 with a legend: got $(png_size "$tmp/joints.png")"
[ -s "$tmp/err" ] && { bad "a legend that fits said something:"; cat "$tmp/err"; } || ok
"$M" render "$C/Model1" --size 640x640 --colors joints --no-legend -o "$tmp/nolegend.png" && ok || bad "--no-legend"
[ "$(png_size "$tmp/nolegend.png")" = "640x640" ] && ok || bad "--no-legend size"
cmp -s "$tmp/joints.png" "$tmp/nolegend.png" && bad "the legend is missing" || ok
"$M" render "$C/Model1" --size 480x300 --colors heat --joint 5 -o "$tmp/heat.png" && ok || bad "render heat"
[ "$(png_size "$tmp/heat.png")" = "480x300" ] && ok || bad "heat legend size: got $(png_size "$tmp/heat.png")"
# too narrow for any legend: the picture alone, at the size asked, and a warning
expect_status "legend does not fit" 0 "^marionette: warning: --size 120x400 leaves no room for the legend" \
  "$M" render "$C/Model1" --size 120x400 --colors joints -o "$tmp/narrow.png"
[ "$(png_size "$tmp/narrow.png")" = "120x400" ] && ok || bad "narrow size: got $(png_size "$tmp/narrow.png")"
"$M" render "$C/Model1" --size 480x300 --colors heat --joint 5 --skeleton -o "$tmp/skelheat.png" && ok || bad "skeleton heat"
"$M" render "$C/Model1" --size 480x300 --colors heat --joint 5 --skeleton --no-legend -o "$tmp/skelheat0.png" && ok || bad "skeleton heat, no legend"
cmp -s "$tmp/skelheat.png" "$tmp/skelheat0.png" && ok || bad "a skeleton view has no weight legend"
"$M" render "$C/Model1" --size 480x300 --colors joints --skeleton -o "$tmp/skelhues.png" && ok || bad "skeleton hues"
"$M" render "$C/Model1" --size 480x300 --colors joints --skeleton --no-legend -o "$tmp/skelhues0.png" && ok || bad "skeleton hues, no legend"
cmp -s "$tmp/skelhues.png" "$tmp/skelhues0.png" && bad "skeleton hues have no legend" || ok
"$M" render "$C/Model1" --size 128x64 --compare --gpu --smooth -o "$tmp/split.png" && ok || bad "--compare --gpu --smooth"
"$M" render "$C/Model1" --size 64x64 --camera 90,30,3 --method dqs -o "$tmp/cam.png" && ok || bad "--camera --method"

# Usage errors: refused as the command line is read (before the model is even looked for),
# `marionette: --option: what`, exit status 64.
for bad_option in "--size 12x" "--size 640x480x2" "--size x480" "--size 0x10" "--size 640x+480" \
                  "--camera 1,,2" "--camera 1,2," "--camera 1" "--camera 1,2,3,4" "--camera 1,2,-3" \
                  "--target 1,2" "--target 1,2,nan" "--output $tmp/x.bmp"; do
  set -- $bad_option
  expect_status "usage: $bad_option" 64 "^marionette: $1: " "$M" render "$tmp/nothere" -o "$tmp/x.png" "$@"
done
expect_status "usage: camera message" 64 "'1,,2' is not YAW,PITCH\[,DISTANCE\]" "$M" render "$tmp/nothere" --camera 1,,2 -o "$tmp/x.png"

# Bad input: a message and exit 1, no output file.
expect_fail "bad size" "WIDTHxHEIGHT" "$M" render "$C/Model1" --size 12 -o "$tmp/x.png"
expect_fail "zero size" "WIDTHxHEIGHT" "$M" render "$C/Model1" --size 0x10 -o "$tmp/x.png"
expect_fail "bad extension" "\.png, \.jpg or \.jpeg" "$M" render "$C/Model1" -o "$tmp/x.bmp"
expect_fail "bad colors" "rainbow not in \{plain,joints,heat" "$M" render "$C/Model1" --colors rainbow -o "$tmp/x.png"
expect_fail "bad method" "xyz not in \{lbs,dqs" "$M" render "$C/Model1" --method xyz -o "$tmp/x.png"
expect_fail "bad joint" "no joint 'elbow'" "$M" render "$C/Model1" --colors heat --joint elbow -o "$tmp/x.png"
expect_fail "bad camera" "YAW,PITCH" "$M" render "$C/Model1" --camera 10,abc -o "$tmp/x.png"
printf '0 0 0\n0 zero 0\n' >"$tmp/broken.pose"
expect_fail "bad target" "X,Y,Z" "$M" render "$C/Model1" --target 1,2 -o "$tmp/x.png"
"$M" render "$C/Model1" --size 64x64 --target 0.2,0.3,0.5 -o "$tmp/target.png" && ok || bad "--target"
cmp -s "$tmp/rest.png" "$tmp/target.png" && bad "--target did not move the camera" || ok
expect_fail "bad pose" "broken.pose:2:" "$M" render "$C/Model1" --pose "$tmp/broken.pose" -o "$tmp/x.png"
expect_fail "missing model" "nothere" "$M" render "$tmp/nothere" -o "$tmp/x.png"
expect_fail "unwritable" "x.png" "$M" render "$C/Model1" --size 8x8 -o "$tmp/no/such/dir/x.png"
[ -e "$tmp/x.png" ] && bad "a failed render left x.png" || ok
ls "$tmp" | grep -q '\.tmp\.' && bad "temporary files left behind" || ok

finish "render cli"
