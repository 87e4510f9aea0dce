# The shell tests' shared prologue, sourced by every *_test.sh:
#     source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
# It gives $M (the marionette binary), $C (the course data folder), $tmp (a scratch folder
# removed at exit), the counters and the checks below, and `finish NAME` to end the test.
set -u
M=${MARIONETTE:?MARIONETTE must name the marionette binary}
C=${COURSE:-}
tmp=$(mktemp -d)
# Tests that start processes add them to `cleanup_pids`; they are killed at exit.
cleanup_pids=()
cleanup() {
  for p in "${cleanup_pids[@]}"; do kill "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fails=0
pass=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect_fail NAME REGEX CMD... : a non-zero exit and stderr matching REGEX
expect_fail() {
  local name=$1 re=$2; shift 2
  if "$@" >"$tmp/out" 2>"$tmp/err"; then bad "$name: exit 0"; return; fi
  grep -Eq -- "$re" "$tmp/err" && ok || { bad "$name: stderr did not match '$re':"; cat "$tmp/err"; }
}

# expect_status NAME STATUS REGEX CMD... : exit status STATUS and stdout+stderr matching REGEX
expect_status() {
  local name=$1 want=$2 re=$3; shift 3
  "$@" >"$tmp/out" 2>&1
  local got=$?
  [ "$got" = "$want" ] || { bad "$name: exit $got, expected $want"; cat "$tmp/out"; return; }
  grep -Eq -- "$re" "$tmp/out" && ok || { bad "$name: output did not match '$re':"; cat "$tmp/out"; }
}

# png_size FILE: WIDTHxHEIGHT of a PNG, from its IHDR chunk.
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $3*256+$4 "x" $7*256+$8}'; }

# no_leftovers NAME DIR: no temporary file of an atomic write is left in DIR.
no_leftovers() { ls "$2" | grep -q '\.tmp\.' && bad "$1: temporary files left behind" || ok; }

# have_course_data: true when the course models are in $C (for a test that checks a part
# of its work on them and the rest on other files).
have_course_data() { [ -n "$C" ] && [ -r "$C/Model1.skel" ] && [ -r "$C/Model4.attach" ]; }

# needs_course_data: skips the whole test (exit 77, which CTest reports as skipped) when the
# course models are not in $C; the course_data test says where they should be.
needs_course_data() {
  have_course_data && return 0
  echo "skipped: the course models are not in '${C}' (see data/README.md and the course_data test)"
  exit 77
}

# finish NAME: the summary line, and the exit status.
finish() {
  echo "$1: $pass passed, $fails failed"
  [ "$fails" -eq 0 ]
}
