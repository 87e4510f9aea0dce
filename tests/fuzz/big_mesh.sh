#!/usr/bin/env bash
# The 10-million-vertex limit, measured by hand (too big for every `make test`):
# generates a grid character (a two-joint skeleton, a W x W grid mesh of triangles, one
# weight column), then runs `marionette info` and `marionette pose` on it under
# /usr/bin/time -v and reports the peak memory per vertex. Files go to a temporary
# directory that is removed at the end. Results: docs/robustness.md.
# Usage: tests/fuzz/big_mesh.sh MARIONETTE_BINARY [VERTICES]   (default 10,000,000)
set -euo pipefail
bin=${1:?usage: tests/fuzz/big_mesh.sh MARIONETTE_BINARY [VERTICES]}
want=${2:-10000000}
side=$(awk -v n="$want" 'BEGIN { s = int(sqrt(n)); while (s * s < n) s++; print s }')
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

printf '0 0 0 -1 root\n0 1 0 0 tip\n' >"$tmp/grid.skel"
awk -v s="$side" 'BEGIN {
  for (y = 0; y < s; y++) for (x = 0; x < s; x++) printf "v %.6f %.6f 0\n", x / s, y / s
  for (y = 0; y + 1 < s; y++) for (x = 0; x + 1 < s; x++) {
    a = y * s + x + 1; b = a + 1; c = a + s; d = c + 1
    printf "f %d %d %d\nf %d %d %d\n", a, b, d, a, d, c
  } }' >"$tmp/grid.obj"
awk -v s="$side" 'BEGIN { for (y = 0; y < s; y++) for (x = 0; x < s; x++) print (y < s / 2 ? "0" : "1") }' >"$tmp/grid.attach"
printf '0 0 0\n0.5 0 0\n' >"$tmp/bend.pose"
vertices=$((side * side))
bytes=$(($(stat -c %s "$tmp/grid.obj") + $(stat -c %s "$tmp/grid.attach")))
echo "grid: $vertices vertices, $((2 * (side - 1) * (side - 1))) triangles, $((bytes / 1000000)) MB of text"

measure() {
  local name=$1; shift
  /usr/bin/time -v "$@" >"$tmp/out" 2>"$tmp/time" || { cat "$tmp/time"; exit 1; }
  local kb secs
  kb=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$tmp/time")
  secs=$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$tmp/time")
  echo "$name: peak RSS $((kb / 1024)) MiB = $((kb * 1024 / vertices)) bytes a vertex, wall $secs"
}
measure "info" "$bin" info "$tmp/grid"
measure "pose" "$bin" pose "$tmp/grid" --pose "$tmp/bend.pose" -o "$tmp/posed.obj"
[ "$(grep -c '^v ' "$tmp/posed.obj")" -eq "$vertices" ] && echo "pose wrote all $vertices vertices"
