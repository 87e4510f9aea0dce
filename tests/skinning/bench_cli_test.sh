#!/usr/bin/env bash
# `marionette bench`, end to end: the JSON line and its fields, --model, bad arguments.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
set -o pipefail
fail() { bad "$@"; }

out=$("$M" bench skin --vertices 1000 --influences 3 --joints 40 --threads 2 --method dqs --min-time 0 --json) \
  || fail "bench skin exited $?"
last=$(printf '%s\n' "$out" | tail -n 1)
for key in ns_per_vertex baseline_ns_per_vertex method vertices influences joints threads \
           floor_ns_per_vertex floor_ratio bytes_per_vertex bandwidth_gbs; do
  printf '%s' "$last" | grep -q "\"$key\":" || fail "JSON lacks $key: $last"
done
printf '%s' "$last" | grep -q '"method":"dqs"' || fail "method not dqs: $last"
printf '%s' "$last" | grep -q '"vertices":1000,' || fail "vertices not 1000: $last"
printf '%s' "$last" | grep -q '"joints":40,' || fail "joints not 40: $last"
printf '%s' "$last" | grep -q '"threads":2,' || fail "threads not 2: $last"
printf '%s' "$last" | python3 -c 'import json,sys; json.loads(sys.stdin.read())' 2>/dev/null || fail "not JSON: $last"
# the floor: the bytes a call moves (at least rest positions, normals and both outputs) at the
# bandwidth the triad measured in the same run, and the kernel's ratio to it
printf '%s' "$last" | python3 -c '
import json, sys
j = json.loads(sys.stdin.read())
ok = j["floor_ns_per_vertex"] > 0 and j["bandwidth_gbs"] > 0.1 and j["bytes_per_vertex"] >= 48
ok = ok and abs(j["floor_ratio"] * j["floor_ns_per_vertex"] - j["ns_per_vertex"]) <= 0.01 * j["ns_per_vertex"] + 1e-3
sys.exit(0 if ok else 1)' || fail "floor fields inconsistent: $last"

out=$("$M" bench skin --model "$C/Model1" --positions-only --min-time 0 --json) || fail "bench --model exited $?"
last=$(printf '%s\n' "$out" | tail -n 1)
printf '%s' "$last" | grep -q '"vertices":13336,' || fail "Model1 vertices: $last"
printf '%s' "$last" | grep -q '"influences":13,' || fail "Model1 max influences: $last"
printf '%s' "$last" | grep -q '"normals":false' || fail "positions only: $last"

out=$("$M" bench load "$C/Model1" --repeat 2 --json) || fail "bench load exited $?"
printf '%s\n' "$out" | tail -n 1 | grep -q '"ms":' || fail "bench load JSON: $out"

for bad in "--vertices 0" "--influences -1" "--method xyz" "--threads 0" "--simd mmx"; do
  # shellcheck disable=SC2086
  if "$M" bench skin $bad --min-time 0 >/dev/null 2>&1; then fail "accepted $bad"; fi
done
printf '0 0 0 -1\n0 1 0 7\n' > "$tmp/bad.skel"
: > "$tmp/bad.obj"
: > "$tmp/bad.attach"
err=$("$M" bench skin --model "$tmp/bad" --min-time 0 2>&1 >/dev/null) && fail "accepted a broken model"
printf '%s' "$err" | grep -q "bad.skel:2:" || fail "broken model: stderr '$err' does not name bad.skel:2:"
finish "bench cli"
