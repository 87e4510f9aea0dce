#!/usr/bin/env bash
# Assimp's animations through the real binary, on the hand-written Collada file
# tests/io/data/two_bone_walk.dae (Z up, centimeters; clips Walk and Kick): info lists them,
# joints/pose/render take --anim FILE.dae --clip C --time T (or --clip alone, the model's own
# clips), and the joint positions are the hand-multiplied ones (see the file's comments).
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
D=${IO_TEST_DATA:?IO_TEST_DATA must name tests/io/data}
walk=$D/two_bone_walk.dae

"$M" info "$walk" >"$tmp/info" && ok || bad "info two_bone_walk.dae"
grep -q "animations: 2 (Walk, 1.25 s; Kick, 0.4 s)" "$tmp/info" && ok || { bad "info lists the animations"; cat "$tmp/info"; }

# near NAME FILE JOINT X Y Z: joints' line for JOINT within 1e-5 of X Y Z
near() {
  awk -v j="$3" -v x="$4" -v y="$5" -v z="$6" '$2 == j { found = 1; d = ($3 - x)^2 + ($4 - y)^2 + ($5 - z)^2; if (d > 1e-10) { print "at", $3, $4, $5; exit 1 } }
    END { if (!found) { print "no joint", j; exit 1 } }' "$2" && ok || bad "$1: $3 is not at $4 $5 $6"
}

# Walk at 1.25 s, by hand: Hips at (4 0 10) cm turned 90 degrees about X; Knee 5 cm below
# it, so at (4 5 10); Foot (0 3 -4) from Knee turned 60 degrees about Y and stretched 1.5 in
# x, so at (0.535898 7 13). Z up centimeters to Y up meters: (x, z, -y) / 100.
"$M" joints "$walk" --clip Walk --time 1.25 >"$tmp/walk" && ok || bad "joints --clip Walk --time 1.25"
near "Walk 1.25" "$tmp/walk" Hips 0.04 0.1 0
near "Walk 1.25" "$tmp/walk" Knee 0.04 0.1 -0.05
near "Walk 1.25" "$tmp/walk" Foot 0.00535898 0.13 -0.07
# The same through --anim, and past the end (clamped) the same again.
"$M" joints "$walk" --anim "$walk" --clip Walk --time 9 >"$tmp/walk9" && ok || bad "joints --anim FILE.dae --time 9"
near "Walk 9 (clamped)" "$tmp/walk9" Foot 0.00535898 0.13 -0.07
# Kick (by index) at 0.4 s: Hips at rest (0 0 10); Knee turned -90 degrees about X, so Foot
# (0 3 -4) turns to (0 -4 -3), 5 cm below the Hips: (0 -4 2) cm, (0 0.02 0.04) m.
"$M" joints "$walk" --clip 1 --time 0.4 >"$tmp/kick" && ok || bad "joints --clip 1 --time 0.4"
near "Kick 0.4" "$tmp/kick" Foot 0 0.02 0.04
expect_fail "an unknown clip" "has no clip 'Run' \(its clips: 0 'Walk', 1 'Kick'\)" "$M" joints "$walk" --clip Run --time 0

# pose and render take the same options.
"$M" pose "$walk" --anim "$walk" --clip Kick --time 0.4 -o "$tmp/kick.obj" && ok || bad "pose --anim FILE.dae"
[ "$(grep -c '^v ' "$tmp/kick.obj")" = 4 ] && ok || bad "pose wrote the 4 vertices"
"$M" pose "$walk" -o "$tmp/rest.obj" && ok || bad "pose at rest"
cmp -s "$tmp/kick.obj" "$tmp/rest.obj" && bad "the Kick pose moved nothing" || ok
"$M" render "$walk" --clip Walk --time 0.5 --size 96x72 -o "$tmp/walk.png" && ok || bad "render --clip Walk --time 0.5"
[ "$(png_size "$tmp/walk.png")" = 96x72 ] && ok || bad "render's size"

# A file Assimp cannot read: its message, prefixed by the file; nothing written.
head -c 3000 "$walk" >"$tmp/half.dae"
expect_fail "half a Collada file" "half.dae: Assimp: " "$M" joints "$walk" --anim "$tmp/half.dae" --time 0
expect_fail "half a Collada file as MODEL" "half.dae: Assimp: " "$M" pose "$tmp/half.dae" -o "$tmp/half.obj"
[ ! -e "$tmp/half.obj" ] && ok || bad "no partial output"

finish assimp_animation_cli
