#!/usr/bin/env bash
# Every figure of issue 16's Speed section in one go, printed as docs/performance.md's table
# rows: `marionette bench skin` for each case (the kernel, the plain loop and the memory floor
# of the same run) and `bench load` for Model1, then the targets as ratios between cases.
# Meant for an idle machine (the docs ask for one); it takes about a minute there, and it
# prints the load average so that a busy run can be recognized for what it is.
#
#   scripts/bench-figures.sh [MARIONETTE] [COURSE_DIR]      (defaults: build/bin/marionette, data/course)
#   MIN_TIME=1 scripts/bench-figures.sh                      (seconds per measurement, default 0.5)
set -euo pipefail
cd "$(dirname "$0")/.."
M=${1:-build/bin/marionette}
C=${2:-data/course}
MIN_TIME=${MIN_TIME:-0.5}
[[ -x $M ]] || { echo "bench-figures: no binary at $M (build it: ninja -C build marionette)" >&2; exit 1; }
[[ -f $C/Model1.skel ]] || { echo "bench-figures: no course data at $C" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# name|bench skin arguments: the cases of the Speed section, and the ones their targets compare.
cases=(
  "13,336 x 4, 18 joints|"
  "DQS, 13,336 x 4|--method dqs"
  "Model1 (course, 5.64 influences)|--model $C/Model1"
  "DQS, Model1|--method dqs --model $C/Model1"
  "200 joints, random 4 influences|--joints 200"
  "1,000,000 x 4|--vertices 1000000"
  "1,000,000 x 4, 2 threads|--vertices 1000000 --threads 2"
  "13,336 x 5, 18 joints|--influences 5"
  "13,336 x 6, 18 joints|--influences 6"
)
start=$SECONDS
echo "bench-figures: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$("$M" bench skin --vertices 16 --min-time 0 | sed -n '1s/.*, //p') kernels, MIN_TIME=$MIN_TIME s"
for i in "${!cases[@]}"; do
  args=${cases[$i]#*|}
  # shellcheck disable=SC2086
  "$M" bench skin $args --min-time "$MIN_TIME" --json | tail -n 1 > "$tmp/skin$i.json"
done
"$M" bench load "$C/Model1" --repeat 200 --json | tail -n 1 > "$tmp/load.json"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

CASES=$(printf '%s\n' "${cases[@]%%|*}") python3 - "$tmp" <<'EOF'
import json, os, sys
tmp = sys.argv[1]
names = os.environ["CASES"].splitlines()
runs = [json.load(open(f"{tmp}/skin{i}.json")) for i in range(len(names))]
load = json.load(open(f"{tmp}/load.json"))
print()
print("| case (positions + normals, LBS, 1 thread unless said) | ns/vertex median (best) | plain loop | floor ns/vertex (bytes/vertex, GB/s) | kernel / floor |")
print("| --- | --- | --- | --- | --- |")
for name, j in zip(names, runs):
    print(f"| {name} | {j['ns_per_vertex']:.2f} ({j['best_ns_per_vertex']:.2f}) | {j['baseline_ns_per_vertex']:.1f} | "
          f"{j['floor_ns_per_vertex']:.2f} ({j['bytes_per_vertex']:.1f} B, {j['bandwidth_gbs']:.0f} GB/s) | {j['floor_ratio']:.2f}x |")
print(f"| Loading Model1 (`bench load`, 200 loads) | {load['ms']:.2f} ms median ({load['best_ms']:.2f} best) | | | |")
by = dict(zip(names, runs))
r13, m1, j200, big1, big2 = (by[n] for n in (names[0], names[2], names[4], names[5], names[6]))
print()
print("| target | ratio in this run | met |")
print("| --- | --- | --- |")
def row(what, ratio, limit):
    print(f"| {what} | {ratio:.3f}x | {'yes' if ratio <= limit else 'no'} (target {limit}x) |")
row("13k x 4: the plain loop's time", r13["ratio"], 0.10)
row("Model1: the random 4-influence rig of the same size", m1["ns_per_vertex"] / r13["ns_per_vertex"], 1.1)
row("200 joints: the 18-joint time", j200["ns_per_vertex"] / r13["ns_per_vertex"], 1.5)
row("1M, 1 thread: the measured floor", big1["floor_ratio"], 1.25)
row("1M, 2 threads: the measured floor", big2["floor_ratio"], 1.25)
# Model1's essential work: 5.64 nonzero weights a vertex. Random rigs with 5 and 6 influences
# have no padding at all; Model1's 1.1x target is within reach only if 5.64 unpadded
# influences cost at most that much more than 4 (interpolated between the two).
r5, r6 = by[names[7]], by[names[8]]
unpadded = (r5["ns_per_vertex"] + 0.64 * (r6["ns_per_vertex"] - r5["ns_per_vertex"])) / r13["ns_per_vertex"]
print(f"| (Model1's bound: 5.64 unpadded influences against 4, from the 5- and 6-influence rigs) | {unpadded:.3f}x | |")
ms = load["ms"]
print(f"| Loading Model1: median {ms:.2f} ms | | {'yes' if ms <= 5 else 'no'} (target 5 ms) |")
EOF
echo
echo "bench-figures: $((SECONDS - start)) s; load average afterwards $load_after"
