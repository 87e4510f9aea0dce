#!/usr/bin/env bash
# The Khronos glTF Validator on every glTF Marionette writes: the course models, the
# built-ins, the hand-made test files converted, posed rigs, new weights, and everything
# the other tests exported into $MARIONETTE_GLTF_EXPORTS. 0 errors and 0 warnings each.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
W=${WRITE_TEST_GLTF:?}
EX=${MARIONETTE_GLTF_EXPORTS:?}
"${INSTALL_VALIDATOR:?}" "${VALIDATOR_DIR:?}" || { bad "cannot install the glTF validator"; finish gltf_validator; exit 1; }

out="$tmp/out"
mkdir -p "$out" "$tmp/in"
"$W" "$tmp/in" || bad "write_test_gltf"
for m in 1 2 3 4; do "$M" convert "$C/Model$m" "$out/Model$m.glb" >/dev/null || bad "convert Model$m"; done
for b in humanoid dog lamp; do
  "$M" convert "$b" "$out/$b.glb" >/dev/null || bad "convert $b"
  "$M" convert "$b" "$out/$b.gltf" >/dev/null || bad "convert $b .gltf"
done
# Non-trivial inverse binds and rest rotations, nodes above and between joints, 8 influences, an animation.
for f in "$tmp/in"/*; do
  n=$(basename "$f")
  "$M" convert "$f" "$out/${n%.*}-${n##*.}.glb" >/dev/null || bad "convert $n"
done
printf '0.3 0.2 0.1\n0 0 0.4\n0.5 0 0\n' >"$tmp/p.pose"
"$M" pose "$tmp/in/rich.gltf" --pose "$tmp/p.pose" -o "$out/rich-posed.glb" || bad "pose -o"
"$M" pose "$C/Model3" --pose "$tmp/p.pose" -o "$out/Model3-posed.gltf" || bad "pose -o gltf"
# Clips: .keys splines (CUBICSPLINE translations, resampled rotations) with a step and a
# linear segment, a BVH's own clip, and one retargeted onto another character.
A="$(dirname "$0")/../anim/data"
printf '# spline\nkey 0\n0 0 0 t 0 1 0\n0.4 0.2 0\nkey 0.3\n0.5 0.1 0 t 0.2 1 0\n-0.3 0.6 0.2\nkey 1 step\n0 0.4 0 t 0 1 0.2\n0.2 0 0\nkey 1.6 linear\n0 0 0 t 0 1 0\nkey 2\n0.1 0 0\n' >"$tmp/s.keys"
"$M" convert humanoid --anim "$tmp/s.keys" "$out/humanoid-spline.glb" >/dev/null || bad "convert humanoid --anim spline keys"
"$M" convert "$C/Model1" --anim "$tmp/s.keys" "$out/Model1-spline.gltf" >/dev/null || bad "convert Model1 --anim spline keys"
"$M" convert "$A/walk.bvh" "$out/walk-bvh.glb" >/dev/null || bad "convert walk.bvh"
"$M" retarget "$A/walk.bvh" humanoid --map "$A/walk_to_humanoid.map" -o "$out/walk-humanoid.glb" >/dev/null || bad "retarget -o glb"

files=("$out"/* "$EX"/*)
[ "${#files[@]}" -ge 30 ] && ok || bad "only ${#files[@]} files to validate (the exporting tests did not run?)"
node "${VALIDATE_SCRIPT:?}" "$VALIDATOR_DIR" "${files[@]}" >"$tmp/report" 2>&1 && ok || bad "the validator found errors or warnings"
grep -E "errors|error:|warning:" "$tmp/report" | grep -v ": 0 errors, 0 warnings" | head -40
tail -1 "$tmp/report"
finish gltf_validator
