#!/usr/bin/env bash
# `marionette ik` end to end: targets made by `joints` of a known pose are reached (exit 0,
# checked again with `joints` on the written pose); an unreachable one exits 3 and still
# writes the pose, stretched towards it; pins stay; the default solver follows the chain;
# limits files are used and their errors name file:line; bad arguments are clear errors.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"

# pos MODEL POSE JOINT: "x,y,z" of a joint under a pose, as `joints` prints it.
pos() { "$M" joints "$1" ${2:+--pose "$2"} | awk -v j="$3" '$1 == j || $2 == j { printf "%s,%s,%s", $3, $4, $5 }'; }
# dist "x,y,z" "x,y,z"
dist() { awk -v a="$1" -v b="$2" 'BEGIN { split(a, p, ","); split(b, q, ",");
  print sqrt((p[1]-q[1])^2 + (p[2]-q[2])^2 + (p[3]-q[3])^2) }'; }
# within D LIMIT: D <= LIMIT
within() { awk -v d="$1" -v l="$2" 'BEGIN { exit !(d <= l) }'; }

# A bent left arm on the humanoid (22 joints): the wrist's place is the target.
{
  for j in $(seq 0 6); do echo "0 0 0"; done
  echo "0 -1.1 0"          # 7 l_elbow: bends forward (about y), within its limits
  for j in $(seq 8 21); do echo "0 0 0"; done
} >"$tmp/bent.pose"
target=$(pos humanoid "$tmp/bent.pose" l_wrist)
[ -n "$target" ] && ok || bad "joints gave no l_wrist"
tol=0.000183  # 1e-4 of the humanoid's 1.83 height

for solver in two-bone ccd fabrik dls; do
  chain=3; [ $solver = two-bone ] && chain=2
  expect_status "$solver reaches" 0 "l_wrist: distance .*, reached" \
    "$M" ik humanoid --effector l_wrist --target "$target" --solver $solver --chain $chain -o "$tmp/$solver.pose"
  d=$(dist "$(pos humanoid "$tmp/$solver.pose" l_wrist)" "$target")
  within "$d" $tol && ok || bad "$solver: joints on the written pose puts l_wrist $d from the target"
done
# The effector by index, the default solver for a chain of 2 (two-bone) and for none (dls).
"$M" ik humanoid -e 8 -t "$target" --chain 2 --json -o "$tmp/j.pose" >"$tmp/json" && ok || bad "ik --json"
[ "$(wc -l <"$tmp/json")" = 1 ] && ok || bad "--json is one line"
grep -q '^{"solver":"two-bone",.*"effectors":\[{"index":8,"name":"l_wrist",.*"reached":true}\],"pins":\[\],"reached":true,"output":".*j.pose"}$' "$tmp/json" \
  && ok || { bad "--json fields for a chain of 2"; cat "$tmp/json"; }
"$M" ik humanoid -e l_wrist -t "$target" --json -o "$tmp/j.pose" | grep -q '^{"solver":"dls","chain":0,' \
  && ok || bad "the default solver without --chain is dls"
grep -q '"time_us":[0-9.e+-]*,' "$tmp/json" && grep -q '"iterations":1,' "$tmp/json" && ok || bad "--json has time and iterations"

# Out of reach: exit 3, the pose still written, the arm straight towards the target.
far="3,1.45,0"
expect_status "unreachable exits 3" 3 "l_hand_end: distance .*, not reached" \
  "$M" ik humanoid -e l_hand_end -t "$far" --chain 3 --solver fabrik -o "$tmp/far.pose"
[ -s "$tmp/far.pose" ] && ok || bad "unreachable: no pose written"
grep -q "wrote the closest pose" "$tmp/out" && ok || bad "unreachable: the message says the pose was written"
d=$(dist "$(pos humanoid "$tmp/far.pose" l_hand_end)" "0.88,1.45,0")
within "$d" 0.001 && ok || bad "unreachable: the straight arm's end is $d from straight along x"

# Pins: both feet stay while a hand reaches down and in front; with the built-in limits.
before=$(pos humanoid "" l_ankle)
expect_status "pinned feet" 0 "pin 16 l_ankle: moved" \
  "$M" ik humanoid -e r_hand_end -t -0.55,0.9,0.35 --pin l_ankle --pin r_ankle -o "$tmp/pinned.pose"
d=$(dist "$(pos humanoid "$tmp/pinned.pose" l_ankle)" "$before")
within "$d" 0.00001 && ok || bad "pinned l_ankle moved $d"
expect_fail "an effector cannot be pinned" "is an effector" \
  "$M" ik humanoid -e l_wrist -t "$target" --pin l_wrist -o "$tmp/x.pose"

# Limits: a file that locks the left elbow straight makes the bent target unreachable.
printf '# lock the elbow\nl_elbow 0 0 0 0 0 0\n7 0 0 0 0 0 0\n' >"$tmp/dup.limits"
expect_fail "a joint limited twice" "dup.limits:3: joint '7' is limited twice \(first on line 2\)" \
  "$M" ik humanoid -e l_wrist -t "$target" --limits "$tmp/dup.limits" -o "$tmp/x.pose"
[ -e "$tmp/x.pose" ] && bad "a bad limits file left an output" || ok
printf 'l_elbow 0 0 0 0 0 0\n' >"$tmp/locked.limits"
expect_status "a locked elbow cannot bend" 3 "not reached" \
  "$M" ik humanoid -e l_wrist -t "$target" --chain 2 --limits "$tmp/locked.limits" -o "$tmp/locked.pose"
awk '/# 7 l_elbow/ { exit !($1 == 0 && $2 == 0 && $3 == 0) }' "$tmp/locked.pose" && ok || bad "the locked elbow turned"
expect_fail "limits and no limits" "excludes" \
  "$M" ik humanoid -e l_wrist -t "$target" --limits "$tmp/locked.limits" --no-limits -o "$tmp/x.pose"

# A course model from a start pose; a target as `joints` prints it.
if have_course_data; then
  printf '0 0 0\n0 0 0\n0 0 0\n0.8 0 0\n0 0 0\n0 0.5 0\n' >"$tmp/start.pose"
  t=$(pos "$C/Model1" "$tmp/start.pose" 7)
  expect_status "course model" 0 "reached" "$M" ik "$C/Model1" -e 7 -t "$t" -o "$tmp/m.pose"
  d=$(dist "$(pos "$C/Model1" "$tmp/m.pose" 7)" "$t")
  within "$d" 0.0000665 && ok || bad "course model: $d from the target"
  expect_status "course model from a start pose" 0 "reached" \
    "$M" ik "$C/Model1" --pose "$tmp/start.pose" -e 7 -t "$(pos "$C/Model1" "" 7)" --solver ccd -o "$tmp/m2.pose"
fi

# Bad arguments.
expect_fail "no target" "target" "$M" ik humanoid -e l_wrist -o "$tmp/x.pose"
expect_fail "targets and effectors pair up" "one --target per --effector" \
  "$M" ik humanoid -e l_wrist -e r_wrist -t 0,1,0 -o "$tmp/x.pose"
expect_fail "a bad target" "expected X,Y,Z" "$M" ik humanoid -e l_wrist -t 1,2 -o "$tmp/x.pose"
expect_fail "a bad number" "'y' in '1,y,2' is not a finite number" "$M" ik humanoid -e l_wrist -t 1,y,2 -o "$tmp/x.pose"
expect_fail "an unknown joint" "no joint 'l_paw'" "$M" ik humanoid -e l_paw -t 0,1,0 -o "$tmp/x.pose"
expect_fail "an unknown solver" "solver" "$M" ik humanoid -e l_wrist -t 0,1,0 --solver newton -o "$tmp/x.pose"
expect_fail "two-bone takes 2" "two-bone solves a chain of 2 joints, not 3" \
  "$M" ik humanoid -e l_wrist -t 0,1,0 --solver two-bone --chain 3 -o "$tmp/x.pose"
[ -e "$tmp/x.pose" ] && bad "a failed ik left an output file" || ok
no_leftovers "ik" "$tmp"

finish ik_cli
