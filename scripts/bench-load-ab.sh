#!/bin/bash
# Old against new for loading: `bench load MODEL --repeat 200` with two marionette binaries
# in alternating runs, so both share whatever the machine is doing. Per run it prints the
# load average, the process's CPU time per load (perf's task-clock over the 201 loads,
# the warm-up included: the machine's load disturbs it far less than the wall time) and
# bench load's own wall-clock median and best.
#   scripts/bench-load-ab.sh OLD_BINARY NEW_BINARY [MODEL] [ROUNDS]
# Needs perf (Debian: linux-perf); it is a measuring tool, not part of make test.
set -euo pipefail
old=$1 new=$2 model=${3:-data/course/Model1} rounds=${4:-6}
stat=$(mktemp)
trap 'rm -f "$stat"' EXIT
for _ in $(seq "$rounds"); do
    for which in old new; do
        bin=$old
        [ "$which" = new ] && bin=$new
        load=$(cut -d' ' -f1 /proc/loadavg)
        wall=$(perf stat -x, -e task-clock -o "$stat" "$bin" bench load "$model" --repeat 200 | sed 's/.*triangles): //')
        cpu=$(awk -F, '/task-clock/ {printf "%.3f", $1 / 201}' "$stat")
        echo "$which load=$load cpu_ms_per_load=$cpu wall: $wall"
    done
done
