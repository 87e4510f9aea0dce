#!/usr/bin/env bash
# The command line end to end: runs the real binary on real and broken files.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data

# --help everywhere
"$M" --help | grep -q "info" && ok || bad "top-level --help lists info"
for sub in info pose; do "$M" $sub --help | grep -q "MODEL" && ok || bad "$sub --help"; done

# info on a course model
"$M" info "$C/Model1" >"$tmp/info" || bad "info Model1 failed"
grep -q "^joints: 18" "$tmp/info" && ok || bad "info joint count"
grep -q "^vertices: 13336" "$tmp/info" && ok || bad "info vertex count"
grep -q "^triangles: 26668" "$tmp/info" && ok || bad "info triangle count"
grep -Eq "^influences per vertex: min [0-9]+, mean [0-9.]+, max 1[0-9]$" "$tmp/info" && ok || bad "info influences"
grep -Eq "^weight row sums \(as in the file\): min 0\.99[0-9]+, max 1\.000[0-9]+" "$tmp/info" && ok || bad "info sums"
"$M" info "$C/Model1.skel" | grep -q "^joints: 18" && ok || bad "info with .skel suffix"
"$M" info --skel "$C/Model2.skel" --mesh "$C/Model2.obj" --weights "$C/Model2.attach" | grep -q "^vertices: 13336" && ok || bad "info explicit paths"
"$M" info humanoid | grep -q "l_elbow" && ok || bad "info built-in"

# pose: zero pose gives the bind mesh; a pose moves it
"$M" pose "$C/Model1" -o "$tmp/bind.obj" || bad "pose bind failed"
[ "$(grep -c '^v ' "$tmp/bind.obj")" = 13336 ] && ok || bad "pose vertex count"
[ "$(grep -c '^f ' "$tmp/bind.obj")" = 26668 ] && ok || bad "pose face count"
# 9 significant digits, and the bind pose reproduces the input within float precision
paste <(grep '^v ' "$C/Model1.obj") <(grep '^v ' "$tmp/bind.obj") | awk '
  { for (i = 2; i <= 4; i++) { d = $i - $(i + 4); if (d < 0) d = -d; if (d > 1e-5) bad++ } }
  END { exit bad > 0 }' && ok || bad "bind pose does not reproduce the mesh"
printf '0 0 0\n0 0 0\n0 0 0\n0.8 0 0\n' >"$tmp/p.pose"
"$M" pose "$C/Model1" --pose "$tmp/p.pose" -o "$tmp/posed.obj" || bad "pose with pose file failed"
cmp -s "$tmp/bind.obj" "$tmp/posed.obj" && bad "posed mesh equals bind mesh" || ok
grep -q '^f 1 ' "$tmp/posed.obj" || grep -Eq '^f [0-9]+ [0-9]+ [0-9]+$' "$tmp/posed.obj" && ok || bad "faces 1-based"

# joints: one line a joint, index name x y z with 9 significant digits, or one JSON object
"$M" joints "$C/Model1" >"$tmp/joints" || bad "joints failed"
[ "$(wc -l <"$tmp/joints")" = 18 ] && ok || bad "joints: one line a joint"
grep -q '^2 joint2 0.493516028 0.610986948 0.478262007$' "$tmp/joints" && ok || { bad "joints: rest position of joint 2"; head -3 "$tmp/joints"; }
printf '0 0 0 t 1.500846 0.748939 0.517008
' >"$tmp/moved.pose"   # the root one unit along x
"$M" joints "$C/Model1" --pose "$tmp/moved.pose" >"$tmp/moved" || bad "joints --pose failed"
paste -d' ' "$tmp/joints" "$tmp/moved" | awk '{ d = $8 - $3; if (d < 0.9999 || d > 1.0001 || $9 != $4 || $10 != $5) bad++ } END { exit bad > 0 }' \
  && ok || bad "t on the root moves every joint by it"
"$M" joints humanoid --json >"$tmp/joints.json" || bad "joints --json failed"
python3 -c 'import json,sys; d = json.load(open(sys.argv[1])); j = d["joints"]; assert len(j) == 22 and j[0]["index"] == 0 and j[0]["name"] == "pelvis" and len(j[0]["position"]) == 3' "$tmp/joints.json" \
  && ok || { bad "joints --json"; head -c 300 "$tmp/joints.json"; }
"$M" pose "$C/Model1" --pose "$tmp/moved.pose" -o "$tmp/moved.obj" || bad "pose with t failed"
paste <(grep '^v ' "$tmp/bind.obj") <(grep '^v ' "$tmp/moved.obj") | awk '
  { d = $6 - $2; if (d < 0.9999 || d > 1.0001) bad++ } END { exit bad > 0 }' && ok || bad "t on the root moves the whole mesh"

# bad input: file:line: message, exit non-zero, no output file
cp "$C/Model1.obj" "$C/Model1.attach" "$tmp/"
sed '3s/.*/0 0 0 99/' "$C/Model1.skel" >"$tmp/Model1.skel"
expect_fail "bad parent" "Model1.skel:3: parent index 99 out of range" "$M" info "$tmp/Model1"
printf '0 0 zz\n' >"$tmp/bad.pose"
expect_fail "bad pose" "bad.pose:1: rz 'zz' is not a number" "$M" pose "$C/Model1" --pose "$tmp/bad.pose" -o "$tmp/never.obj"
[ -e "$tmp/never.obj" ] && bad "partial output left behind" || ok
no_leftovers "pose" "$tmp"
expect_fail "missing model" "no model" "$M" info "$tmp/nothing"
expect_fail "missing file" "cannot open" "$M" info --skel "$C/Model1.skel" --mesh "$tmp/none.obj" --weights "$C/Model1.attach"
: >"$tmp/empty.skel"
expect_fail "empty skel" "empty.skel: no joints" "$M" info --skel "$tmp/empty.skel" --mesh "$C/Model1.obj" --weights "$C/Model1.attach"
head -n 100 "$C/Model1.attach" >"$tmp/short.attach"
expect_fail "short attach" "short.attach: 100 weight rows, but .*Model1.obj has 13336 vertices" "$M" info --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/short.attach"
expect_fail "no output dir" "cannot create" "$M" pose "$C/Model1" -o /nonexistent-dir/x.obj
expect_fail "pose needs -o" "output" "$M" pose "$C/Model1"

# A skeleton paired with another character's weights: both files and both counts are named.
printf '0.5 0.5\n' >"$tmp/other.attach"
expect_status "weights of another skeleton" 1 \
  "^marionette: .*other.attach:1: 2 weights, but .*Model1.skel has 18 joints, so a row holds 17 \(joints 1..17; file joint 0 has no column\): are these weights for another skeleton\?" \
  "$M" info --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/other.attach"

# Exit statuses, one meaning each (README): 0 done, 1 bad input, 2 check found something
# serious, 64 a usage error; every message starts with `marionette:`.
expect_status "unknown option" 64 "^marionette: The following argument was not expected: --frobnicate" "$M" info "$C/Model1" --frobnicate
grep -q "^Run 'marionette info --help' for the options" "$tmp/out" && ok || bad "usage hint names the subcommand"
expect_status "missing value" 64 "^marionette: " "$M" pose "$C/Model1" -o
expect_status "no model given" 64 "^marionette: .*give a MODEL" "$M" info
expect_status "bad input" 1 "^marionette: .*Model1.skel:3: parent index 99 out of range" "$M" info "$tmp/Model1"
expect_status "help" 0 "Subcommands" "$M" --help
expect_status "version" 0 "^marionette [0-9]" "$M" --version
# `marionette WORD` where WORD is neither a subcommand nor a model: both lists
expect_status "no such subcommand" 64 "^marionette: no such subcommand or model 'frobnicate'" "$M" frobnicate
grep -q "^subcommands: info, pose, .*check" "$tmp/out" && ok || bad "frobnicate: the subcommands are listed"
grep -q "built-in characters: humanoid" "$tmp/out" && ok || bad "frobnicate: the models are listed"
# a path stays a model, and its error names the missing file
expect_status "no such model path" 1 "^marionette: no model '.*/frobnicate'" "$M" "$tmp/frobnicate"
# the viewer's --size is checked before anything else (no display needed to refuse it)
expect_status "view --size" 64 "^marionette: --size: '12x' is not WIDTHxHEIGHT" "$M" view --size 12x
expect_status "bare --size" 64 "^marionette: --size: '100x100' is out of range" "$M" --size 100x100

# `info --skel S` alone: a skeleton without a mesh
expect_status "info skeleton only" 0 "mesh: none \(a skeleton only\)" "$M" info --skel "$C/Model1.skel"
grep -q "^joints: 18 (root 0)" "$tmp/out" && ok || bad "info skeleton only: joints"
grep -q "^vertices:" "$tmp/out" && bad "info skeleton only: printed a mesh" || ok

finish "cli"
