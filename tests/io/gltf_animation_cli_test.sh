#!/usr/bin/env bash
# Clips out to glTF through the real binary: convert MODEL --anim FILE [--clip C] OUT.glb,
# a model that carries clips keeps them, retarget -o OUT.glb. Each file read back plays what
# the source played (joints' world positions at times between keys, within the mapping's
# bounds), and is left in $MARIONETTE_GLTF_EXPORTS for the validator test.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
D=${ANIM_DATA:?ANIM_DATA must name tests/anim/data}
EX=${MARIONETTE_GLTF_EXPORTS:-$tmp/exports}
mkdir -p "$EX"
keep() { cp "$1" "$EX/anim-cli-$(basename "$1")"; }

# same_joints NAME A B TOL: two `joints` outputs with the same rows, numbers within TOL
same_joints() {
  awk -v tol="$4" 'function num(x) { return x ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/ }
    FNR == NR { line[FNR] = $0; n = FNR; next }
    { m = FNR; k = split(line[FNR], a); if (k != NF) far++
      for (i = 1; i <= NF; i++)
        if (num($i) && num(a[i])) { d = $i - a[i]; if (d > tol || -d > tol) far++ } else if ($i != a[i]) far++ }
    END { if (n != m || far) { printf "rows %d/%d, %d fields differ\n", n, m, far; exit 1 } }' "$2" "$3" &&
    ok || { bad "$1: $2 and $3 differ"; diff "$2" "$3" | head -6; }
}

# A spline clip for the humanoid (the .keys default: Catmull-Rom on uneven key times), with
# translations on the root, a step and a linear segment.
cat >"$tmp/sway.keys" <<'KEYS'
# sway
key 0
0 0 0 t 0 1 0
0.3 0 0
-0.2 0.4 0
key 0.4
0.2 0.5 0 t 0.2 1.1 0
-0.6 0.2 0.9
0.5 -0.3 0.2
key 0.7 step
-0.4 1.2 0.3 t 0.1 0.9 0.3
0.8 -0.5 0
key 1.5 linear
0.6 -0.8 1.4 t -0.2 1 0
0 0 0
key 2
0 0 0 t 0 1 0
KEYS
"$M" convert humanoid --anim "$tmp/sway.keys" "$tmp/sway.glb" >"$tmp/out" && ok || bad "convert --anim sway.keys"
grep -q "^wrote $tmp/sway.glb (gltf): 1 character, .*, 1 animation$" "$tmp/out" && ok || { bad "convert --anim summary"; cat "$tmp/out"; }
grep -q "^note: .* rotation channels\? with spline keys written as LINEAR samples (.*), at most .* rad from the spline (bound 0.0001)$" "$tmp/out" \
  && ok || { bad "convert --anim: the resampling note"; cat "$tmp/out"; }
keep "$tmp/sway.glb"
"$M" info "$tmp/sway.glb" | grep -q "^animations: 1 (sway, 2 s, 3 joints)" && ok || { bad "info sway.glb"; "$M" info "$tmp/sway.glb" | grep anim; }
# The clip read back from the file plays as the .keys did, between keys too. World positions
# of joints a few units from the root: 1e-4 rad of rotation is well under 1e-3 of position.
for t in 0 0.13 0.4 0.55 0.7 0.95 1.5 1.77 2; do
  "$M" joints humanoid --anim "$tmp/sway.keys" --time $t >"$tmp/a" || bad "joints --anim sway.keys"
  "$M" joints "$tmp/sway.glb" --clip sway --time $t >"$tmp/b" || bad "joints sway.glb --clip sway"
  same_joints "sway at $t s" "$tmp/a" "$tmp/b" 1e-3
done

# A model that carries clips keeps them, and --anim adds to them; names as in the source.
"$M" convert "$D/walk.bvh" "$tmp/walk.glb" >"$tmp/out" && ok || bad "convert walk.bvh"
grep -q ", 1 animation$" "$tmp/out" && ok || { bad "convert walk.bvh keeps its clip"; cat "$tmp/out"; }
keep "$tmp/walk.glb"
walk=walk  # a BVH's clip is named after its file
"$M" info "$tmp/walk.glb" | grep -q "^animations: 1 ($walk," && ok || bad "walk.glb: the clip's name '$walk'"
for t in 0.05 0.5 0.81; do
  "$M" joints "$D/walk.bvh" --clip 0 --time $t >"$tmp/a"
  "$M" joints "$tmp/walk.glb" --clip 0 --time $t >"$tmp/b"
  same_joints "walk at $t s" "$tmp/a" "$tmp/b" 1e-4
done
"$M" convert "$tmp/walk.glb" --anim "$tmp/walk.glb" "$tmp/walk2.glb" >"$tmp/out" && ok || bad "convert walk.glb --anim walk.glb"
grep -q ", 2 animations$" "$tmp/out" && ok || { bad "--anim adds to the model's clips"; cat "$tmp/out"; }
keep "$tmp/walk2.glb"
"$M" convert humanoid --anim "$tmp/sway.glb" --clip sway "$tmp/sway-again.gltf" >/dev/null && ok || bad "convert --anim X.glb --clip"
keep "$tmp/sway-again.gltf"

# retarget -o OUT.glb: the target character with the retargeted clip, as -o OUT.keys plays it.
"$M" retarget "$D/walk.bvh" humanoid --map "$D/walk_to_humanoid.map" -o "$tmp/rt.keys" >/dev/null || bad "retarget -o keys"
"$M" retarget "$D/walk.bvh" humanoid --map "$D/walk_to_humanoid.map" -o "$tmp/rt.glb" >"$tmp/out" && ok || bad "retarget -o glb"
grep -q "joints driven.* -> $tmp/rt.glb$" "$tmp/out" && ok || { bad "retarget -o glb report"; cat "$tmp/out"; }
keep "$tmp/rt.glb"
"$M" info "$tmp/rt.glb" | grep -q "^animations: 1 ($walk," && ok || bad "rt.glb: the clip keeps the source's name"
for t in 0.1 0.45 0.9; do
  "$M" joints humanoid --anim "$tmp/rt.keys" --time $t >"$tmp/a"
  "$M" joints "$tmp/rt.glb" --clip 0 --time $t >"$tmp/b"
  same_joints "retargeted walk at $t s" "$tmp/a" "$tmp/b" 1e-3
done

# Errors: clips only go where they fit; no such clip; nothing written.
expect_status "--anim to .obj" 64 "holds no clips: write a .glb or .gltf" "$M" convert humanoid --anim "$tmp/sway.keys" "$tmp/never.obj"
expect_fail "--clip that is not there" "has no clip 'nope'" "$M" convert humanoid --anim "$tmp/sway.keys" --clip nope "$tmp/never.glb"
[ -e "$tmp/never.glb" ] || [ -e "$tmp/never.obj" ] && bad "a refused convert wrote its output" || ok
finish gltf_animation_cli
