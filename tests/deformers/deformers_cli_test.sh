#!/usr/bin/env bash
# The deformers end to end: `metrics`, `sweep`, `render --compare` and `--colors strain`,
# `--psd` in `pose` and `render`, CoR's fallback count in `info`; real binary, course model.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
unset DISPLAY WAYLAND_DISPLAY

# A bent knee and a twisted forearm (course joint 6 is a knee, 13 an elbow).
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.3 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.4 0 0\n' >"$tmp/bend.pose"

# Every method of the table, by id.
for m in lbs dqs cor mush; do
  "$M" pose "$C/Model1" --pose "$tmp/bend.pose" --method $m -o "$tmp/$m.obj" && ok || bad "pose --method $m"
done
cmp -s "$tmp/lbs.obj" "$tmp/cor.obj" && bad "cor gives lbs's mesh" || ok
cmp -s "$tmp/lbs.obj" "$tmp/mush.obj" && bad "mush gives lbs's mesh" || ok

# info: CoR's fallback count.
"$M" info "$C/Model1" >"$tmp/info" && ok || bad "info"
grep -Eq '^cor: [0-9]+ of 13336 vertices fall back to LBS' "$tmp/info" && ok || { bad "info has no cor line"; cat "$tmp/info"; }

# metrics: a table per method, the regions, JSON.
"$M" metrics "$C/Model1" --pose "$tmp/bend.pose" >"$tmp/metrics" && ok || bad "metrics"
grep -q "mesh: closed (1 part)" "$tmp/metrics" && ok || { bad "metrics: closedness"; cat "$tmp/metrics"; }
for m in lbs dqs cor mush; do grep -Eq "^$m +[-+][0-9.]+%" "$tmp/metrics" && ok || bad "metrics: no row for $m"; done
grep -q "volume change of each joint's region" "$tmp/metrics" && ok || bad "metrics: no regions"
grep -Eq '^13 joint13 +[-+]' "$tmp/metrics" && ok || bad "metrics: no row for joint 13's region"
"$M" metrics "$C/Model1" --pose "$tmp/bend.pose" --method cor --method lbs --json >"$tmp/metrics.json" && ok || bad "metrics --json"
grep -q '"id": "cor"' "$tmp/metrics.json" && grep -q '"id": "lbs"' "$tmp/metrics.json" && ok || bad "metrics --json methods"
grep -q '"id": "dqs"' "$tmp/metrics.json" && bad "metrics --json: a method not asked for" || ok
grep -q '"closed": true' "$tmp/metrics.json" && grep -q '"volumeChange"' "$tmp/metrics.json" && ok || bad "metrics --json fields"
grep -q '"flippedFaces": [0-9]' "$tmp/metrics.json" && grep -q '"worstNormalFace"' "$tmp/metrics.json" && ok || bad "metrics --json: flipped faces"
grep -Eq '^cor: the worst face is [0-9]+ \(vertices [0-9]+ [0-9]+ [0-9]+, from 0\)' "$tmp/metrics" && ok || bad "metrics: the worst face not named"
# At rest nothing changes: every volume change is +0.00%.
"$M" metrics "$C/Model1" >"$tmp/rest" && ok || bad "metrics at rest"
grep -E '^(lbs|dqs|cor|mush) ' "$tmp/rest" | grep -Evq '^[a-z]+ +[-+]0\.00%' && bad "metrics at rest: a volume changed" || ok
# A mesh with a hole: says so, and measures the closed parts only (none here).
head -n 40000 "$C/Model1.obj" >"$tmp/open.obj"
"$M" metrics "$C/Model1" --mesh "$tmp/open.obj" >"$tmp/open" && ok || bad "metrics on an open mesh"
grep -q "mesh: not closed" "$tmp/open" && ok || { bad "metrics: an open mesh not reported"; cat "$tmp/open"; }
expect_fail "metrics: bad method" "xyz not in" "$M" metrics "$C/Model1" --method xyz
expect_fail "metrics: bad reference" "xyz not in" "$M" metrics "$C/Model1" --reference xyz

# sweep: a plot of the expected size that is not blank, and a CSV row per angle and method.
"$M" sweep "$C/Model1" --joint 13 --axis x --from 0 --to 90 --steps 7 -o "$tmp/sweep.png" --csv "$tmp/sweep.csv" \
  >"$tmp/sweep.out" && ok || bad "sweep"
[ "$(png_size "$tmp/sweep.png")" = "1000x800" ] && ok || bad "sweep: plot size $(png_size "$tmp/sweep.png")"
colors=$(convert "$tmp/sweep.png" -format %k info:)
[ "$colors" -gt 50 ] && ok || bad "sweep: the plot looks blank ($colors colors)"
[ "$(wc -l <"$tmp/sweep.csv")" = 29 ] && ok || bad "sweep: $(wc -l <"$tmp/sweep.csv") CSV lines, expected 1 + 7 x 4"
head -1 "$tmp/sweep.csv" | grep -q '^angle_degrees,method,volume_change,near_volume_change' && ok || bad "sweep: CSV header"
grep -q '^90,cor,' "$tmp/sweep.csv" && grep -q '^0,mush,' "$tmp/sweep.csv" && ok || bad "sweep: CSV rows"
# The candy wrapper, in the CSV: at 90 degrees LBS loses more volume near the elbow than CoR.
lbs=$(awk -F, '$1 == 90 && $2 == "lbs" {print $4}' "$tmp/sweep.csv")
cor=$(awk -F, '$1 == 90 && $2 == "cor" {print $4}' "$tmp/sweep.csv")
awk -v l="$lbs" -v c="$cor" 'BEGIN {exit !(l < 0 && (c < 0 ? -c : c) < -l)}' && ok || bad "sweep: lbs $lbs vs cor $cor near the elbow"
"$M" sweep "$C/Model1" --joint joint6 --axis z --from -30 --to 30 --methods lbs,dqs --size 640x480 -o "$tmp/knee.png" \
  >/dev/null && ok || bad "sweep by joint name, two methods, --size"
[ "$(png_size "$tmp/knee.png")" = "640x480" ] && ok || bad "sweep --size"
expect_fail "sweep: bad axis" "w not in" "$M" sweep "$C/Model1" --joint 13 --axis w --from 0 --to 9 -o "$tmp/x.png"
expect_fail "sweep: bad joint" "no joint 'elbow'" "$M" sweep "$C/Model1" --joint elbow --axis x --from 0 --to 9 -o "$tmp/x.png"
expect_fail "sweep: one step" "steps" "$M" sweep "$C/Model1" --joint 13 --axis x --from 0 --to 9 --steps 1 -o "$tmp/x.png"
expect_fail "sweep: not a png" "\.png" "$M" sweep "$C/Model1" --joint 13 --axis x --from 0 --to 9 -o "$tmp/x.jpg"
expect_fail "sweep: no output" "output" "$M" sweep "$C/Model1" --joint 13 --axis x --from 0 --to 9
expect_fail "sweep: unwritable" "x.png" "$M" sweep "$C/Model1" --joint 13 --axis x --from 0 --to 9 -o "$tmp/no/dir/x.png"
[ -e "$tmp/x.png" ] && bad "a failed sweep left x.png" || ok

# render --compare: 2 to 4 labeled panes, the same size as one picture.
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --compare lbs,dqs,cor,mush --size 400x200 -o "$tmp/four.png" && ok \
  || bad "render --compare 4"
[ "$(png_size "$tmp/four.png")" = "400x200" ] && ok || bad "render --compare size"
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --compare cor,mush,lbs --size 300x200 -o "$tmp/three.png" && ok \
  || bad "render --compare 3"
"$M" render "$C/Model1" --size 128x64 --compare --gpu -o "$tmp/two.png" && ok || bad "render --compare alone: lbs,dqs"
expect_status "compare one" 64 "^marionette: --compare: .*2 to 4" "$M" render "$C/Model1" --compare lbs -o "$tmp/x.png"
expect_status "compare five" 64 "^marionette: --compare: .*2 to 4" "$M" render "$C/Model1" --compare lbs,dqs,cor,mush,lbs -o "$tmp/x.png"
expect_status "compare unknown" 64 "^marionette: --compare: 'xyz' is not a skinning method" "$M" render "$C/Model1" --compare lbs,xyz -o "$tmp/x.png"
# --colors strain: a heat map with a legend beside it; at rest all of it the cold end.
# The legend is inside --size (the image is the size asked for, and wide enough for it), so
# it shows as a difference from the picture without one, and nothing is said.
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --colors strain --size 400x200 -o "$tmp/strain.png" 2>"$tmp/err" && ok || bad "strain"
[ -s "$tmp/err" ] && { bad "strain: a legend that fits said something:"; cat "$tmp/err"; } || ok
w=$(png_size "$tmp/strain.png"); [ "$w" = "400x200" ] && ok || bad "strain legend: got $w, expected 400x200"
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --colors strain --size 400x200 --no-legend -o "$tmp/strain-bare.png" \
  && ok || bad "strain without a legend"
cmp -s "$tmp/strain.png" "$tmp/strain-bare.png" && bad "strain: the legend is missing" || ok
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --colors strain --method cor --size 200x200 --no-legend -o "$tmp/strain-cor.png" \
  && ok || bad "strain under cor"
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --colors strain --size 200x200 --no-legend -o "$tmp/strain-lbs.png" && ok || bad "strain"
cmp -s "$tmp/strain-cor.png" "$tmp/strain-lbs.png" && bad "strain: cor and lbs look the same" || ok
"$M" render "$C/Model1" --colors strain --compare lbs,cor --size 200x100 --gpu -o "$tmp/strain-gpu.png" && ok || bad "strain --gpu"

# --psd: a sculpted example reproduced in its pose, nothing at rest.
mkdir -p "$tmp/psd/ex"
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" -o "$tmp/psd/ex/lbs.obj" && ok || bad "pose for the sculpt"
# The sculpt: push the vertices of the lower body out by 1% along x.
awk '$1 == "v" && $3 < 0.35 {printf "v %.9g %s %s\n", $2 * 1.01, $3, $4; next} {print}' "$tmp/psd/ex/lbs.obj" >"$tmp/psd/ex/sculpt.obj"
cp "$tmp/bend.pose" "$tmp/psd/ex/bend.pose"
printf '# one example\npose ex/bend.pose mesh ex/sculpt.obj\n' >"$tmp/psd/legs.psd"
"$M" pose "$C/Model1" --pose "$tmp/bend.pose" --psd "$tmp/psd/legs.psd" -o "$tmp/psd/out.obj" && ok || bad "pose --psd"
worst=$(paste -d' ' <(grep '^v ' "$tmp/psd/out.obj") <(grep '^v ' "$tmp/psd/ex/sculpt.obj") |
  awk '{for (i = 2; i <= 4; ++i) {d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d}} END {print m + 0}')
awk -v w="$worst" 'BEGIN {exit !(w < 2e-4)}' && ok || bad "pose --psd: the example is off by $worst"
"$M" pose "$C/Model1" --psd "$tmp/psd/legs.psd" -o "$tmp/psd/rest.obj" && ok || bad "pose --psd at rest"
"$M" pose "$C/Model1" -o "$tmp/psd/rest0.obj" && ok || bad "pose at rest"
worst=$(paste -d' ' <(grep '^v ' "$tmp/psd/rest.obj") <(grep '^v ' "$tmp/psd/rest0.obj") |
  awk '{for (i = 2; i <= 4; ++i) {d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d}} END {print m + 0}')
awk -v w="$worst" 'BEGIN {exit !(w < 1e-6)}' && ok || bad "pose --psd changed the rest pose by $worst"
"$M" render "$C/Model1" --pose "$tmp/bend.pose" --psd "$tmp/psd/legs.psd" --method dqs --gpu --size 64x64 -o "$tmp/psd.png" \
  && ok || bad "render --psd"
"$M" metrics "$C/Model1" --pose "$tmp/bend.pose" --psd "$tmp/psd/legs.psd" --method lbs >/dev/null && ok || bad "metrics --psd"
printf 'pose ex/bend.pose mesh ex/sculpt.obj\npose ex/bend.pose\n' >"$tmp/psd/bad.psd"
expect_fail "psd: bad line" "bad.psd:2: an example is 'pose FILE.pose mesh FILE.obj'" \
  "$M" pose "$C/Model1" --psd "$tmp/psd/bad.psd" -o "$tmp/psd/x.obj"
printf 'pose ex/bend.pose mesh ex/missing.obj\n' >"$tmp/psd/missing.psd"
expect_fail "psd: missing mesh" "missing.obj" "$M" pose "$C/Model1" --psd "$tmp/psd/missing.psd" -o "$tmp/psd/x.obj"
expect_fail "psd: missing file" "nothere.psd" "$M" render "$C/Model1" --psd "$tmp/psd/nothere.psd" -o "$tmp/psd/x.png"
printf 'pose ex/bend.pose mesh ex/sculpt.obj\npose ex/bend.pose mesh ex/lbs.obj\n' >"$tmp/psd/twice.psd"
expect_fail "psd: the same pose twice" "twice.psd:2: .*same pose" "$M" pose "$C/Model1" --psd "$tmp/psd/twice.psd" -o "$tmp/psd/x.obj"
[ -e "$tmp/psd/x.obj" ] || [ -e "$tmp/psd/x.png" ] && bad "a failed --psd command left a file" || ok
no_leftovers "atomic writes" "$tmp"

finish "deformers cli"
