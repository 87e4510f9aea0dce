#!/usr/bin/env bash
# `marionette meshik MODEL --anim FILE [--clip C] --example-times T1 T2 ...`: examples from
# frames of a clip. Frames at a .keys clip's key times give what the same poses as pose
# files give; times clamp to the clip's ends unless --loop; and the errors (exit 64 for the
# command line, 1 for the files, nothing written).
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
BVH="$(dirname "$0")/../anim/data/walk.bvh"

"$M" meshik --help | grep -q -- "--example-times" && ok || bad "meshik --help has no --example-times"

# Model1 at the rest and in a stride (the examples) and halfway (where the handles come from)
source "$(dirname "$0")/stride_poses.sh"
{ echo "# stride"; echo "key 0"; cat "$tmp/rest.pose"; echo "key 1.5"; cat "$tmp/stride.pose"; } >"$tmp/stride.keys"
"$M" pose "$C/Model1" --pose "$tmp/half.pose" -o "$tmp/half.obj" || bad "pose half"
for v in 3057 8425 1279 9310 379; do grep '^v ' "$tmp/half.obj" | awk -v v="$v" 'NR == v + 1 { print v, $2, $3, $4 }'; done >"$tmp/h.txt"
[ "$(wc -l <"$tmp/h.txt")" = 5 ] && ok || bad "handles file"
mesh=("$C/Model1" --handles "$tmp/h.txt")

# Frames at the key times = the pose files, for two methods
for m in lbs dqs; do
  "$M" meshik "${mesh[@]}" --method $m --example-poses "$tmp/rest.pose" "$tmp/stride.pose" -o "$tmp/poses-$m.obj" >/dev/null \
    || bad "meshik --example-poses --method $m"
  "$M" meshik "${mesh[@]}" --method $m --anim "$tmp/stride.keys" --example-times 0 1.5 --json -o "$tmp/clip-$m.obj" \
    >"$tmp/clip-$m.json" || bad "meshik --anim --example-times --method $m"
  cmp -s "$tmp/poses-$m.obj" "$tmp/clip-$m.obj" && ok || bad "$m: frames at the key times differ from the pose files"
done
cmp -s "$tmp/clip-lbs.obj" "$tmp/clip-dqs.obj" && bad "--method does not reach the clip's frames" || ok
grep -q '"stride at 1.5 s"' "$tmp/clip-lbs.json" && ok || bad "examples are not named by the clip's frames: $(tr -d '\n' <"$tmp/clip-lbs.json")"
grep -q '"converged": true' "$tmp/clip-lbs.json" && ok || bad "did not converge"
# the handles are met (within 1e-4 of the diagonal, about 1.1)
paste -d' ' <(grep '^v ' "$tmp/clip-lbs.obj") <(grep '^v ' "$tmp/half.obj") | awk -v list="$(cut -d' ' -f1 "$tmp/h.txt" | tr '\n' ' ')" '
  BEGIN { n = split(list, h, " "); for (i = 1; i <= n; i++) is[h[i] + 1] = 1 }
  NR in is { d = sqrt(($2 - $6) ^ 2 + ($3 - $7) ^ 2 + ($4 - $8) ^ 2); if (d > w) w = d } END { exit !(w < 1.1e-4) }' \
  && ok || bad "handles missed"

# Past the ends: clamped to the end keys; with --loop, 2.25 plays 0.75 (the clip lasts 1.5 s)
"$M" meshik "${mesh[@]}" --anim "$tmp/stride.keys" --example-times -1 9 -o "$tmp/clamped.obj" >/dev/null || bad "clamped times"
cmp -s "$tmp/clamped.obj" "$tmp/clip-lbs.obj" && ok || bad "times past the ends do not clamp"
"$M" meshik "${mesh[@]}" --anim "$tmp/stride.keys" --clip 0 --example-times 0 2.25 --loop -o "$tmp/looped.obj" >/dev/null || bad "--loop"
"$M" meshik "${mesh[@]}" --anim "$tmp/stride.keys" --clip stride --example-times 0 0.75 -o "$tmp/mid.obj" >/dev/null || bad "--clip by name"
cmp -s "$tmp/looped.obj" "$tmp/mid.obj" && ok || bad "--loop does not wrap the time"
cmp -s "$tmp/looped.obj" "$tmp/clamped.obj" && bad "--loop changed nothing" || ok

# Errors: the command line (64), the files (1); nothing written
keys=(--anim "$tmp/stride.keys")
expect_status "no times" 64 "need --example-times" "$M" meshik "${mesh[@]}" "${keys[@]}" -o "$tmp/never.obj"
expect_status "empty times" 64 "example-times" "$M" meshik "${mesh[@]}" "${keys[@]}" --example-times -o "$tmp/never.obj"
expect_status "bad time" 64 "example-times must be numbers" "$M" meshik "${mesh[@]}" "${keys[@]}" --example-times 0 x -o "$tmp/never.obj"
expect_status "nan time" 64 "example-times must be finite" "$M" meshik "${mesh[@]}" "${keys[@]}" --example-times nan -o "$tmp/never.obj"
expect_status "clip and poses" 64 "one source of examples" \
  "$M" meshik "${mesh[@]}" "${keys[@]}" --example-times 0 --example-poses "$tmp/rest.pose" -o "$tmp/never.obj"
expect_status "clip and rest" 64 "one source of examples" \
  "$M" meshik --rest "$tmp/half.obj" --examples "$tmp/half.obj" --handles "$tmp/h.txt" "${keys[@]}" --example-times 0 -o "$tmp/never.obj"
expect_status "no such clip" 1 "stride.keys has no clip 'walk' \(its clips: 0 'stride'\)" \
  "$M" meshik "${mesh[@]}" "${keys[@]}" --clip walk --example-times 0 -o "$tmp/never.obj"
expect_status "no clip of its own" 1 "has no clips of its own: give --anim FILE" \
  "$M" meshik "${mesh[@]}" --example-times 0 -o "$tmp/never.obj"
expect_status "no such file" 1 "nothing.keys" "$M" meshik "${mesh[@]}" --anim "$tmp/nothing.keys" --example-times 0 -o "$tmp/never.obj"
# a clip of another skeleton: a .keys with a 19th joint line (Model1 has 18), a BVH none of
# whose joint names Model1 has
{ echo "key 0"; cat "$tmp/stride.pose"; echo "0 0 0"; } >"$tmp/big.keys"
expect_status "keys of a larger skeleton" 1 "big.keys:20: " "$M" meshik "${mesh[@]}" --anim "$tmp/big.keys" --example-times 0 -o "$tmp/never.obj"
expect_status "BVH of another skeleton" 1 "walk.bvh: no target joint is driven" \
  "$M" meshik "${mesh[@]}" --anim "$BVH" --example-times 0 -o "$tmp/never.obj"
[ -e "$tmp/never.obj" ] && bad "an output was written despite an error" || ok
no_leftovers "meshik clip" "$tmp"

finish meshik_clip_cli
