#!/usr/bin/env bash
# Runs libFuzzer targets built by `make fuzz`, each for SECONDS, one after the other.
# Usage: fuzz/run.sh BUILD_DIR SECONDS [READER...]     (default: every reader)
#
# Each reader's corpus grows in BUILD_DIR/fuzz-corpus/READER; it starts from the seeds in
# fuzz/corpus/READER, the regression corpus tests/fuzz/regressions/READER and the course's
# sample files (MARIONETTE_COURSE_DATA, default ../shared/data/course), which libFuzzer
# reads but never writes. Findings land in BUILD_DIR/fuzz-artifacts/READER/; the log of
# each run in BUILD_DIR/fuzz-logs/READER.log. Exit status 1 when anything was found.
#
# Limits (a finding when exceeded): 2 GiB of memory, 60 s for one input (wall clock, so
# generous: at nice 19 on a loaded machine a 40 ms input once took 12 s). Inputs are cut to
# FUZZ_MAX_LEN bytes (8 KiB) so the course files seed the search without slowing every run;
# the megabyte-line and huge-file limits are tested in tests/fuzz/limits_test.cpp instead.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS [READER...]}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS [READER...]}
shift 2
readers=("$@")
[ ${#readers[@]} -gt 0 ] || mapfile -t readers < <(awk '/^[a-z]/ {print $1}' "$here/targets.txt")
course=${MARIONETTE_COURSE_DATA:-$root/../shared/data/course}
max_len=${FUZZ_MAX_LEN:-8192}

found=0
for r in "${readers[@]}"; do
  bin=$build/bin/fuzz_$r
  [ -x "$bin" ] || { echo "fuzz: no $bin (run make fuzz)" >&2; exit 2; }
  corpus=$build/fuzz-corpus/$r artifacts=$build/fuzz-artifacts/$r/ log=$build/fuzz-logs/$r.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  seeds=("$here/corpus/$r")
  [ -d "$root/tests/fuzz/regressions/$r" ] && seeds+=("$root/tests/fuzz/regressions/$r")
  [ -d "$course" ] && [ "$r" != character ] && [ "$r" != gltf ] && seeds+=("$course")  # files of one format each
  dict=()
  [ -f "$here/$r.dict" ] && dict=(-dict="$here/$r.dict")
  echo "fuzz: $r for ${seconds}s (log $log)"
  "$bin" "$corpus" "${seeds[@]}" "${dict[@]}" -max_total_time="$seconds" -max_len="$max_len" \
    -rss_limit_mb=2048 -timeout=60 -artifact_prefix="$artifacts" -print_final_stats=1 >"$log" 2>&1
  status=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  echo "fuzz: $r: exit $status, ${execs:-?} executions, corpus $(ls "$corpus" | wc -l) inputs"
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts")" ]; then
    found=1
    echo "fuzz: $r found something:" && ls "$artifacts" && grep -m3 -E 'ERROR|SUMMARY|invariant' "$log"
  fi
done
exit $found
