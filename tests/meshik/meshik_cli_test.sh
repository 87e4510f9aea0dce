#!/usr/bin/env bash
# `marionette meshik` end to end: examples from OBJ files and from poses, handles met, a
# frozen region held, the JSON report, and bad input (file:line, exit 1, nothing written).
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data

"$M" --help | grep -q "meshik" && ok || bad "top-level --help lists meshik"
"$M" meshik --help | grep -q -- "--example-poses" && ok || bad "meshik --help"

# Model1 posed twice (the examples) and halfway (where the handles come from).
source "$(dirname "$0")/stride_poses.sh"
for p in rest stride half; do "$M" pose "$C/Model1" --pose "$tmp/$p.pose" -o "$tmp/$p.obj" || bad "pose $p"; done
# v lines only, 1-based line = vertex + 1
grep '^v ' "$tmp/half.obj" >"$tmp/half.v"; grep '^v ' "$tmp/rest.obj" >"$tmp/rest.v"
# handles: the head, both hands and both feet (the vertices farthest along a few directions
# in the halfway pose), at their halfway positions
for v in 3057 8425 1279 9310 379; do awk -v v="$v" 'NR == v + 1 { print v, $2, $3, $4 }' "$tmp/half.v"; done >"$tmp/h.txt"
[ "$(wc -l <"$tmp/h.txt")" = 5 ] && ok || bad "handles file"

# From OBJ files, with the JSON report
"$M" meshik --rest "$tmp/rest.obj" --examples "$tmp/rest.obj" "$tmp/stride.obj" --handles "$tmp/h.txt" --json \
  -o "$tmp/out.obj" >"$tmp/report.json" || bad "meshik from OBJ files failed"
for key in weights iterations residual time converged; do
  grep -q "\"$key\":" "$tmp/report.json" && ok || bad "JSON has no $key"
done
grep -q '"converged": true' "$tmp/report.json" && ok || bad "did not converge"
# the weights: about half and half
awk '/"weights"/ { on = 1; next } on && /\]/ { on = 0 } on { gsub(/[ ,]/, ""); w[n++] = $0 }
     END { exit !(n == 2 && w[0] > 0.35 && w[0] < 0.65 && w[1] > 0.35 && w[1] < 0.65) }' "$tmp/report.json" \
  && ok || bad "weights are not about 0.5 0.5: $(tr -d '\n ' <"$tmp/report.json")"
# the OBJ: every vertex in the input's order with 9 significant digits, then the triangles
[ "$(grep -c '^v ' "$tmp/out.obj")" = 13336 ] && [ "$(grep -c '^f ' "$tmp/out.obj")" = 26668 ] && ok || bad "output counts"
grep '^v ' "$tmp/out.obj" | head -200 | awk '{ for (i = 2; i <= 4; i++) if (sprintf("%.9g", $i) != $i) bad++ } END { exit bad > 0 }' \
  && ok || bad "coordinates are not written with 9 significant digits"
grep '^f ' "$tmp/out.obj" | head -3 | cmp -s - <(grep '^f ' "$C/Model1.obj" | head -3 | awk '{ print "f", $2, $3, $4 }' | sed 's|/[^ ]*||g') \
  && ok || bad "triangles in the input's order"
grep '^v ' "$tmp/out.obj" >"$tmp/out.v"
# handles met within 1e-4 of the diagonal (the diagonal is about 1.1), the rest near the halfway pose
paste -d' ' "$tmp/out.v" "$tmp/half.v" | awk -v list="$(cut -d' ' -f1 "$tmp/h.txt" | tr '\n' ' ')" '
  BEGIN { n = split(list, h, " "); for (i = 1; i <= n; i++) is[h[i] + 1] = 1 }
  { d = sqrt(($2 - $6) ^ 2 + ($3 - $7) ^ 2 + ($4 - $8) ^ 2); if (d > worst) worst = d; if (NR in is && d > hworst) hworst = d }
  END { exit !(hworst < 1.1e-4 && worst < 0.03) }' && ok || bad "handles missed or the result far from the halfway pose"

# From poses of the character: the same result
"$M" meshik "$C/Model1" --example-poses "$tmp/rest.pose" "$tmp/stride.pose" --handles "$tmp/h.txt" -o "$tmp/poses.obj" \
  >"$tmp/log" || bad "meshik from poses failed"
grep -Eq "^wrote .*poses.obj: 13336 vertices, 5 handles, 0 frozen; weights 0\.[0-9]+ 0\.[0-9]+; [0-9]+ iterations, residual" "$tmp/log" \
  && ok || bad "summary line: $(cat "$tmp/log")"
# (the OBJ files hold the meshes rounded to 9 digits: the same up to that)
paste -d' ' <(grep '^v ' "$tmp/poses.obj") "$tmp/out.v" | awk '{ for (i = 2; i <= 4; i++) { d = $i - $(i + 4); if (d < 0) d = -d; if (d > w) w = d } }
  END { exit !(w < 1e-5) }' && ok || bad "poses and OBJ files give different results"

# A frozen region (vertices 10000 to 11999) stays at the rest; the handles still move
seq 10000 11999 >"$tmp/f.txt"
"$M" meshik --rest "$tmp/rest.obj" --examples "$tmp/rest.obj" "$tmp/stride.obj" --handles "$tmp/h.txt" \
  --freeze "$tmp/f.txt" -o "$tmp/frozen.obj" >/dev/null || bad "meshik --freeze failed"
cmp -s <(grep '^v ' "$tmp/frozen.obj" | sed -n 10001,12000p) <(sed -n 10001,12000p "$tmp/rest.v") && ok || bad "the frozen region moved"
cmp -s <(grep '^v ' "$tmp/frozen.obj" | sed -n 8426p) <(sed -n 8426p "$tmp/rest.v") && bad "the hand handle did not move" || ok

# --iterations 0: the best single example (or the average), no Gauss-Newton step
"$M" meshik --rest "$tmp/rest.obj" --examples "$tmp/rest.obj" "$tmp/stride.obj" --handles "$tmp/h.txt" --iterations 0 \
  --json -o "$tmp/blend.obj" >"$tmp/report.json" || bad "--iterations 0"
grep -q '"iterations": 0' "$tmp/report.json" && ok || bad "--iterations 0 iterated"

# Bad input: file:line, exit 1, nothing written, an old output untouched
ex=(--rest "$tmp/rest.obj" --examples "$tmp/rest.obj" "$tmp/stride.obj")
printf '1 0 0 0\n2 0 0\n' >"$tmp/bad-h.txt"
expect_status "short handle line" 1 "bad-h.txt:2: expected 'VERTEX X Y Z'" "$M" meshik "${ex[@]}" --handles "$tmp/bad-h.txt" -o "$tmp/never.obj"
printf '# hand\n13336 0 0 0\n' >"$tmp/bad-h.txt"
expect_status "handle out of range" 1 "bad-h.txt:2: vertex '13336' is not a vertex of the mesh, which has 13336" \
  "$M" meshik "${ex[@]}" --handles "$tmp/bad-h.txt" -o "$tmp/never.obj"
printf '5 6 x\n' >"$tmp/bad-f.txt"
expect_status "bad freeze index" 1 "bad-f.txt:1: vertex 'x' is not an integer" \
  "$M" meshik "${ex[@]}" --handles "$tmp/h.txt" --freeze "$tmp/bad-f.txt" -o "$tmp/never.obj"
printf '0 1\n\n379\n' >"$tmp/bad-f.txt"
expect_status "frozen handle" 1 "bad-f.txt:3: vertex 379 is also a handle \(.*h.txt:5\)" \
  "$M" meshik "${ex[@]}" --handles "$tmp/h.txt" --freeze "$tmp/bad-f.txt" -o "$tmp/never.obj"
head -n 100 "$tmp/stride.obj" >"$tmp/short.obj"
expect_status "example of another mesh" 1 "short.obj: has 99 vertices, the rest mesh .* has 13336" \
  "$M" meshik --rest "$tmp/rest.obj" --examples "$tmp/short.obj" --handles "$tmp/h.txt" -o "$tmp/never.obj"
awk '/^f / && !done { t = $2; $2 = $3; $3 = t; done = 1 } { print }' "$tmp/stride.obj" >"$tmp/flipped.obj"
expect_status "example with other triangles" 1 "flipped.obj: triangle 0 is .* in the rest mesh .* it is" \
  "$M" meshik --rest "$tmp/rest.obj" --examples "$tmp/flipped.obj" --handles "$tmp/h.txt" -o "$tmp/never.obj"
expect_status "bad pose" 1 "nothing.pose: cannot open" \
  "$M" meshik "$C/Model1" --example-poses "$tmp/nothing.pose" --handles "$tmp/h.txt" -o "$tmp/never.obj"
expect_status "rest and MODEL" 64 "replace MODEL" "$M" meshik "$C/Model1" "${ex[@]}" --handles "$tmp/h.txt" -o "$tmp/never.obj"
expect_status "no examples" 64 "give --rest REST.obj --examples" "$M" meshik "$C/Model1" --handles "$tmp/h.txt" -o "$tmp/never.obj"
expect_status "examples without rest" 64 "give --rest" "$M" meshik --examples "$tmp/rest.obj" --handles "$tmp/h.txt" -o "$tmp/never.obj"
expect_status "no handles option" 64 "handles" "$M" meshik "${ex[@]}" -o "$tmp/never.obj"
[ -e "$tmp/never.obj" ] && bad "an output was written despite an error" || ok
cp "$tmp/out.obj" "$tmp/keep.obj"
printf '1 0 0\n' >"$tmp/bad-h.txt"
expect_status "bad handles, old output" 1 "bad-h.txt:1:" "$M" meshik "${ex[@]}" --handles "$tmp/bad-h.txt" -o "$tmp/keep.obj"
cmp -s "$tmp/keep.obj" "$tmp/out.obj" && ok || bad "a failed run changed the old output"
expect_status "no output dir" 1 "cannot create" "$M" meshik "${ex[@]}" --handles "$tmp/h.txt" -o /nonexistent-dir/x.obj
no_leftovers "meshik" "$tmp"

finish meshik_cli
