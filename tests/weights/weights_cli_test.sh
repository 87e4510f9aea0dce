#!/usr/bin/env bash
# `marionette weights` and `marionette check` end to end: the real binary on the course
# models, on built-in characters and on crafted bad rigs.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data

"$M" --help | grep -q "weights" && ok || bad "top-level --help lists weights"
"$M" --help | grep -q "check" && ok || bad "top-level --help lists check"
"$M" weights --help | grep -q -- "--compare" && ok || bad "weights --help"
"$M" check --help | grep -q -- "--max-influences" && ok || bad "check --help"

# weights on a course model: one row a vertex, 17 columns, rows summing to 1
"$M" weights "$C/Model1" -o "$tmp/auto.attach" --compare "$C/Model1.attach" >"$tmp/log" || bad "weights Model1 failed"
[ "$(wc -l <"$tmp/auto.attach")" = 13336 ] && ok || bad "weights row count"
awk 'NF != 17 { bad++ } { s = 0; for (i = 1; i <= NF; i++) { if ($i < 0) neg++; s += $i } if (s < 0.99999 || s > 1.00001) bad++ }
     END { exit (bad + neg) > 0 }' "$tmp/auto.attach" && ok || bad "weights rows are not a partition of unity"
grep -Eq "^wrote .*auto.attach: 13336 vertices, 18 joints" "$tmp/log" && ok || bad "weights summary"
# the course files agree with bone heat on the dominant joint of most vertices
agree=$(sed -n 's/.*dominant joint agrees at \([0-9.]*\)%.*/\1/p' "$tmp/log")
awk -v a="${agree:-0}" 'BEGIN { exit !(a >= 85) }' && ok || bad "dominant joint agreement ${agree:-none} < 85%"
# the result loads, poses and passes the linter
"$M" info --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/auto.attach" | grep -q "^vertices: 13336" && ok || bad "auto weights load"
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.0 0 0\n' >"$tmp/knee.pose"
"$M" pose --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/auto.attach" --pose "$tmp/knee.pose" -o "$tmp/knee.obj" && ok || bad "pose with auto weights"
# one influence policy: `check` does not complain about what `weights` writes, by default or
# with the same --max-influences given to both
expect_status "check auto weights" 0 "^0 serious, 0 warnings" "$M" check --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/auto.attach"
"$M" weights "$C/Model1" -k 6 -o "$tmp/k6.attach" | grep -q "up to 6 influences" && ok || bad "weights -k 6"
expect_status "check -k 6 on weights -k 6" 0 "^0 serious, 0 warnings" "$M" check --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/k6.attach" -k 6
expect_status "check -k 4 on weights -k 6" 0 "more than 4 influences" "$M" check --skel "$C/Model1.skel" --mesh "$C/Model1.obj" --weights "$tmp/k6.attach"
# explicit files, and the progress bar when forced
"$M" weights --skel "$C/Model2.skel" --mesh "$C/Model2.obj" -o "$tmp/m2.attach" --progress >/dev/null 2>"$tmp/err" || bad "weights explicit files"
grep -q "bone heat \[#" "$tmp/err" && ok || bad "no progress bar with --progress"
"$M" weights --skel "$C/Model2.skel" --mesh "$C/Model2.obj" -o "$tmp/m2.attach" >/dev/null 2>"$tmp/err"
grep -q "bone heat" "$tmp/err" && bad "progress bar drawn into a file" || ok
# a prefix with one file overridden
"$M" weights "$C/Model1" --mesh "$C/Model1.obj" -o "$tmp/o.attach" >/dev/null && cmp -s "$tmp/o.attach" "$tmp/auto.attach" && ok || bad "prefix with --mesh"
expect_status "no such model" 1 "no model '.*nothing'" "$M" weights "$tmp/nothing" -o "$tmp/never.attach"
# fewer influences when asked
"$M" weights "$C/Model1" -o "$tmp/k2.attach" --max-influences 2 >/dev/null || bad "weights -k 2"
awk '{ n = 0; for (i = 1; i <= NF; i++) if ($i != 0) n++; if (n > 2) bad++ } END { exit bad > 0 }' "$tmp/k2.attach" && ok || bad "--max-influences 2 not honored"
# a built-in character: its root, file joint 0, owns bones, which .attach cannot hold: said so
expect_status "weights built-in" 0 "note: file joint 0 \('pelvis', the root\) has no column in .attach" "$M" weights dog -o "$tmp/dog.attach"

# The root on a middle line: Model1 with joints 0 and 8 swapped (parents renumbered), so file
# joint 0 is a hip that owns the thigh. Its weight has no column in .attach: it must get none,
# not be computed and dropped (rows summed to as little as 0.09). Every row sums to 1.
awk -v a=0 -v b=8 'function s(i) { return i == a ? b : i == b ? a : i }
  { line[NR - 1] = $0 } END { for (i = 0; i < NR; i++) { split(line[s(i)], f, " "); p = f[4] < 0 ? f[4] : s(f[4]); print f[1], f[2], f[3], p } }' \
  "$C/Model1.skel" >"$tmp/moved.skel"
expect_status "weights, root on line 9" 0 "note: file joint 0 \('joint0'\) has no column in .attach, so it gets no weight: the [0-9]+ vertices" \
  "$M" weights --skel "$tmp/moved.skel" --mesh "$C/Model1.obj" -o "$tmp/moved.attach"
awk '{ s = 0; for (i = 1; i <= NF; i++) s += $i; if (s < 0.99999 || s > 1.00001) bad++ } END { exit bad > 0 }' "$tmp/moved.attach" \
  && ok || bad "root on line 9: rows written do not sum to 1"
expect_status "check, root on line 9" 0 "^0 serious" "$M" check --skel "$tmp/moved.skel" --mesh "$C/Model1.obj" --weights "$tmp/moved.attach"

# bad input: file:line, exit 1, nothing written
sed '3s/.*/0 0 0 99/' "$C/Model1.skel" >"$tmp/bad.skel"
expect_status "bad skel" 1 "bad.skel:3: parent index 99 out of range" "$M" weights --skel "$tmp/bad.skel" --mesh "$C/Model1.obj" -o "$tmp/never.attach"
[ -e "$tmp/never.attach" ] && bad "output written despite the error" || ok
expect_status "missing mesh" 1 "cannot open" "$M" weights --skel "$C/Model1.skel" --mesh "$tmp/none.obj" -o "$tmp/never.attach"
expect_status "needs a mesh" 1 "no mesh to weight" "$M" weights --skel "$C/Model1.skel" -o "$tmp/never.attach"
expect_status "needs -o" 64 "^marionette: --output is required" "$M" weights "$C/Model1"
head -n 10 "$C/Model1.attach" >"$tmp/short.attach"
expect_status "short reference" 1 "short.attach: 10 weight rows, but .*Model1.obj has 13336 vertices" "$M" weights "$C/Model1" -o "$tmp/x.attach" --compare "$tmp/short.attach"
expect_status "no output dir" 1 "cannot create" "$M" weights "$C/Model1" -o /nonexistent-dir/x.attach

# check: the course models have nothing serious; crafted defects are found and fail
expect_status "check Model1" 0 "^0 serious, 1 warning, 1 note$" "$M" check "$C/Model1"
expect_status "check -k 20" 0 "^0 serious, 0 warnings" "$M" check "$C/Model1" -k 20
for n in humanoid dog lamp; do expect_status "check $n" 0 "^0 serious" "$M" check "$n"; done
cp "$C/Model1.obj" "$C/Model1.skel" "$tmp/"
# row 5 sums to 0.5, row 7 sums to 1 with a negative weight, row 9 is empty
awk 'NR == 5 || NR == 7 || NR == 9 { for (i = 1; i <= NF; i++) $i = 0 } NR == 5 { $10 = 0.5 } NR == 7 { $10 = -0.2; $11 = 1.2 } { print }' \
  "$C/Model1.attach" >"$tmp/Model1.attach"
expect_status "check bad sums" 2 "serious: .*Model1.attach:5: 1 row does not sum to 1" "$M" check "$tmp/Model1"
grep -q "serious: .*Model1.attach:7: 1 negative or non-finite weight " "$tmp/out" && ok || bad "check negative weight"
grep -q "serious: .*Model1.attach:9: 1 vertex has no weight" "$tmp/out" && ok || bad "check empty row"
grep -q "^3 serious" "$tmp/out" && ok || bad "check serious count"
# the raw rows are checked, not the loader's normalized ones
expect_status "check reads raw weights" 0 "^0 serious" "$M" check "$C/Model2"
expect_status "check missing model" 1 "no model" "$M" check "$tmp/nothing"

finish "weights cli"
