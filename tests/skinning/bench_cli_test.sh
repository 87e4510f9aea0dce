#!/usr/bin/env bash
# `marionette bench`, end to end: the JSON line and its fields, --model, bad arguments.
# Needs MARIONETTE (the binary) and COURSE (the course data folder).
set -uo pipefail
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

out=$("$MARIONETTE" bench skin --vertices 1000 --influences 3 --joints 40 --threads 2 --method dqs --min-time 0 --json) \
  || fail "bench skin exited $?"
last=$(printf '%s\n' "$out" | tail -n 1)
for key in ns_per_vertex baseline_ns_per_vertex method vertices influences joints threads; do
  printf '%s' "$last" | grep -q "\"$key\":" || fail "JSON lacks $key: $last"
done
printf '%s' "$last" | grep -q '"method":"dqs"' || fail "method not dqs: $last"
printf '%s' "$last" | grep -q '"vertices":1000,' || fail "vertices not 1000: $last"
printf '%s' "$last" | grep -q '"joints":40,' || fail "joints not 40: $last"
printf '%s' "$last" | grep -q '"threads":2,' || fail "threads not 2: $last"
printf '%s' "$last" | python3 -c 'import json,sys; json.loads(sys.stdin.read())' 2>/dev/null || fail "not JSON: $last"

out=$("$MARIONETTE" bench skin --model "$COURSE/Model1" --positions-only --min-time 0 --json) || fail "bench --model exited $?"
last=$(printf '%s\n' "$out" | tail -n 1)
printf '%s' "$last" | grep -q '"vertices":13336,' || fail "Model1 vertices: $last"
printf '%s' "$last" | grep -q '"influences":13,' || fail "Model1 max influences: $last"
printf '%s' "$last" | grep -q '"normals":false' || fail "positions only: $last"

out=$("$MARIONETTE" bench load "$COURSE/Model1" --repeat 2 --json) || fail "bench load exited $?"
printf '%s\n' "$out" | tail -n 1 | grep -q '"ms":' || fail "bench load JSON: $out"

for bad in "--vertices 0" "--influences -1" "--method xyz" "--threads 0" "--simd mmx"; do
  # shellcheck disable=SC2086
  if "$MARIONETTE" bench skin $bad --min-time 0 >/dev/null 2>&1; then fail "accepted $bad"; fi
done
tmp=$(mktemp -d)
printf '0 0 0 -1\n0 1 0 7\n' > "$tmp/bad.skel"
: > "$tmp/bad.obj"
: > "$tmp/bad.attach"
err=$("$MARIONETTE" bench skin --model "$tmp/bad" --min-time 0 2>&1 >/dev/null) && fail "accepted a broken model"
printf '%s' "$err" | grep -q "bad.skel:2:" || fail "broken model: stderr '$err' does not name bad.skel:2:"
rm -rf "$tmp"

[ "$fails" -eq 0 ] && echo "bench cli: all passed"
exit $((fails > 0))
