#!/usr/bin/env bash
# glTF through the real binary: convert, info, pose (the convention's vertex order, -o
# OUT.glb), weights -o OUT.glb, --skin, joints and check on glTF, the course format back,
# and the errors. Every glTF written here is left in $MARIONETTE_GLTF_EXPORTS for the
# validator test.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
W=${WRITE_TEST_GLTF:?WRITE_TEST_GLTF must name the test file writer}
EX=${MARIONETTE_GLTF_EXPORTS:-$tmp/exports}
mkdir -p "$EX" "$tmp/in"
"$W" "$tmp/in" || bad "write_test_gltf"
keep() { cp "$1" "$EX/cli-$(basename "$1")"; }

# same_obj NAME A B TOL: two OBJ files with the same vertices within TOL (absolute) and the same faces
same_obj() {
  awk -v tol="$4" 'FNR == NR { if ($1 == "v") { n++; x[n] = $2; y[n] = $3; z[n] = $4 } else if ($1 == "f") f[++nf] = $0; next }
    $1 == "v" { m++; d = ($2 - x[m])^2 + ($3 - y[m])^2 + ($4 - z[m])^2; if (d > tol * tol) far++ }
    $1 == "f" { if (f[++mf] != $0) diff++ }
    END { if (n != m || nf != mf || far || diff) { printf "vertices %d/%d, faces %d/%d, %d far, %d faces differ\n", n, m, nf, mf, far, diff; exit 1 } }' \
    "$2" "$3" && ok || bad "$1: $2 and $3 differ"
}

"$M" --help | grep -q "convert" && ok || bad "top-level --help lists convert"
"$M" convert --help | grep -q -- "--format" && ok || bad "convert --help"

# course -> glb: the summary, info's facts, and the same pose through both
"$M" convert "$C/Model1" "$tmp/m1.glb" >"$tmp/out" && ok || bad "convert Model1 m1.glb"
grep -q "^wrote $tmp/m1.glb (gltf): 1 character, 18 joints, 13336 vertices, 26668 triangles$" "$tmp/out" && ok ||
  { bad "convert summary"; cat "$tmp/out"; }
keep "$tmp/m1.glb"
"$M" info "$tmp/m1.glb" >"$tmp/info" || bad "info m1.glb"
for want in "^format: gltf$" "^source: glTF 2.0 binary \(.glb\), written by Marionette" "^units: meters; up axis: \+Y" \
            "^meshes: 1 \(1 primitive\)" "^skins: 1 \(0: m1, 18 joints\)" "^materials: 1" "^animations: 0" "^vertices: 13336$"; do
  grep -Eq "$want" "$tmp/info" && ok || bad "info m1.glb lacks '$want'"
done
printf '0 0 0\n0 0 0\n0 0.3 0\n0 0 0\n0 0 0\n0.9 0 0\n0 0 0\n0 0 0\n0 0 -0.5\n' >"$tmp/bend.pose"
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" -o "$tmp/course.obj" || bad "pose Model1"
"$M" pose "$tmp/m1.glb" --pose "$tmp/bend.pose" -o "$tmp/glb.obj" || bad "pose m1.glb"
same_obj "pose through glb" "$tmp/course.obj" "$tmp/glb.obj" 2e-6
"$M" joints "$tmp/m1.glb" --pose "$tmp/bend.pose" >"$tmp/j1" && "$M" joints "$C/Model1" --pose "$tmp/bend.pose" >"$tmp/j2"
cmp -s "$tmp/j1" "$tmp/j2" && ok || bad "joints differ between Model1 and its glb"
expect_status "check m1.glb" 0 "0 serious" "$M" check "$tmp/m1.glb"

# glb -> course files -> the same pose again
"$M" convert "$tmp/m1.glb" "$tmp/m1c" --format course >"$tmp/out" && ok || bad "convert to course"
for e in skel obj attach; do [ -s "$tmp/m1c.$e" ] && ok || bad "no m1c.$e"; done
"$M" pose "$tmp/m1c" --pose "$tmp/bend.pose" -o "$tmp/back.obj" || bad "pose m1c"
same_obj "course -> glb -> course" "$tmp/course.obj" "$tmp/back.obj" 2e-6

# .gltf, .obj (the rest mesh) and the built-ins
"$M" convert humanoid "$tmp/humanoid.gltf" >/dev/null && ok || bad "convert humanoid .gltf"
head -c 200 "$tmp/humanoid.gltf" | grep -q '"version": "2.0"' && ok || bad "humanoid.gltf is not JSON glTF"
keep "$tmp/humanoid.gltf"
"$M" convert "$C/Model2" "$tmp/rest.obj" >/dev/null && "$M" pose "$C/Model2" -o "$tmp/rest2.obj" || bad "convert to obj"
same_obj "convert to .obj is the rest mesh" "$tmp/rest2.obj" "$tmp/rest.obj" 1e-7

# The convention's vertex order for a hand-made glTF: HeadMesh's 5 vertices (first in the
# scene), then BodyMesh's 12 and its strip's 6, with the points primitive left out.
"$M" pose "$tmp/in/rich.gltf" -o "$tmp/rich.obj" && ok || bad "pose rich.gltf"
[ "$(grep -c '^v ' "$tmp/rich.obj")" = 23 ] && ok || bad "rich.gltf: not 23 vertices"
[ "$(grep -c '^f ' "$tmp/rich.obj")" = 13 ] && ok || bad "rich.gltf: not 13 triangles"
"$M" info "$tmp/in/rich.glb" | grep -q "^animations: 1 (Wave, 1.25 s, 4 joints)" && ok || bad "info rich.glb: animations"
"$M" convert "$tmp/in/rich.glb" "$tmp/rich-out.glb" | grep -q ", 1 animation$" && ok || bad "convert keeps the animation"
keep "$tmp/rich-out.glb"

# pose -o OUT.glb: the rig with the pose in its nodes; read back, its rest pose is the pose
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" -o "$tmp/posed.glb" && ok || bad "pose -o posed.glb"
keep "$tmp/posed.glb"
"$M" pose "$tmp/posed.glb" -o "$tmp/posed-rest.obj" || bad "pose posed.glb"
same_obj "pose -o glb holds the pose" "$tmp/course.obj" "$tmp/posed-rest.obj" 2e-6
"$M" pose "$tmp/in/rich.glb" --pose "$tmp/bend.pose" -o "$tmp/rich-posed.glb" && keep "$tmp/rich-posed.glb" || bad "pose rich -o glb"
expect_fail "pose -o with another extension" "\.obj \(the skinned mesh\), or \.glb or \.gltf" "$M" pose "$C/Model1" -o "$tmp/x.ply"

# weights -o OUT.glb: the character with its new weights
"$M" weights lamp -o "$tmp/lamp-weights.glb" >"$tmp/out" && ok || bad "weights -o glb"
keep "$tmp/lamp-weights.glb"
"$M" info "$tmp/lamp-weights.glb" | grep -q "^influences per vertex: min 1" && ok || bad "weights glb has no weights"
"$M" weights "$tmp/in/rich.glb" -o "$tmp/rich-weights.gltf" >/dev/null && keep "$tmp/rich-weights.gltf" || bad "weights rich -o gltf"

# --skin: every skin a character
"$M" info "$tmp/in/two-skins.gltf" --skin 1 >"$tmp/info" && ok || bad "info --skin 1"
grep -q "^character: two-skins Beta$" "$tmp/info" && grep -q "^mesh: none" "$tmp/info" && ok || bad "--skin 1 is not the second skin"
expect_fail "--skin past the skins" "--skin 2: .*two-skins.gltf has 2 skins \(0..1\)" "$M" info "$tmp/in/two-skins.gltf" --skin 2
"$M" convert "$tmp/in/two-skins.gltf" "$tmp/two.glb" | grep -q "2 characters" && ok || bad "convert keeps both skins"
"$M" convert "$tmp/in/two-skins.gltf" "$tmp/two.obj" | grep -q "note: .* has 2 skins; wrote skin 0" && ok || bad "one-skin formats say which"
keep "$tmp/two.glb"

# what the course format cannot hold is refused, and nothing is written
expect_fail "course refuses a rest scale" "'Head' has the rest scale \(1, 1.1, 0.9\)" "$M" convert "$tmp/in/rich.glb" "$tmp/refused" --format course
[ -e "$tmp/refused.skel" ] && bad "a refused conversion wrote files" || ok

# errors: the file and a JSON pointer; a broken binary; no partial output
sed '0,/"count": 4/s//"count": 900/' "$tmp/in/two-skins.gltf" >"$tmp/bad.gltf"
expect_fail "count past the view" "^marionette: $tmp/bad.gltf: /accessors/0: count 900 exceeds its buffer view \(4 elements\)$" "$M" info "$tmp/bad.gltf"
head -c 300 "$tmp/m1.glb" >"$tmp/cut.glb"
expect_fail "truncated glb" "^marionette: $tmp/cut.glb: " "$M" info "$tmp/cut.glb"
expect_fail "unknown output format" "the format comes from the extension" "$M" convert "$C/Model1" "$tmp/m1.ply"
expect_fail "unknown --format" "'ply' is not a format Marionette writes" "$M" convert "$C/Model1" "$tmp/m1" --format ply
echo "old" >"$tmp/keep.glb"
expect_fail "failed convert" "bad.gltf: /accessors/0" "$M" convert "$tmp/bad.gltf" "$tmp/keep.glb"
[ "$(cat "$tmp/keep.glb")" = old ] && ok || bad "a failed convert touched its output"
no_leftovers "convert" "$tmp"
finish interchange_cli
