#!/usr/bin/env bash
# The Metrics panel in the real window under Xvfb (window_lib.sh): the values it shows for
# the current pose and method are those of `marionette metrics --json` (the same core
# functions), and they follow the pose (r: the rest pose, no distortion) and the method (d).
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
source "$(dirname "$0")/window_lib.sh"
needs_course_data
under_xvfb "$@"

printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.3 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n1.4 0 0\n' >"$tmp/bend.pose"

# json_value KEY: the number after "KEY": on its first line in $tmp/m.json, within the
# object SECTION when given (json_value max strain).
json_value() {
  awk -v k="\"$1\":" -v s="${2:-}" '
    s != "" && index($0, "\"" s "\": {") { inside = 1; next }
    (s == "" || inside) && $1 == k { v = $2; gsub(/,/, "", v); print v; exit }' "$tmp/m.json"
}
# The region whose volume changed most: "NAME CHANGE".
json_worst() {
  awk '$1 == "\"change\":" { c = $2; gsub(/,/, "", c); c += 0 }
       $1 == "\"name\":" { n = $2; gsub(/[",]/, "", n); a = c < 0 ? -c : c; if (a > best) { best = a; w = n " " c } }
       END { print w }' "$tmp/m.json"
}
# near A B: equal within 1e-5 relative (the panel prints 6 significant digits)
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); exit !(d <= 1e-5 * m + 1e-9) }'; }

# agree METHOD: the panel's values against the CLI's for the bent pose
agree() {
  "$M" metrics "$C/Model1" --pose "$tmp/bend.pose" --method "$1" --json >"$tmp/m.json" || { bad "metrics --json"; return; }
  wait_for "^state metrics:method $1\$" || { bad "the panel does not measure $1"; return; }
  local got want i
  near "$(state metrics:volume-change)" "$(json_value volumeChange)" && ok ||
    bad "$1 volume change: panel $(state metrics:volume-change), metrics $(json_value volumeChange)"
  read -r -a got <<<"$(state metrics:strain)"
  want=("$(json_value max strain)" "$(json_value mean strain)" "$(json_value p95 strain)")
  for i in 0 1 2; do near "${got[$i]}" "${want[$i]}" && ok || bad "$1 strain $i: panel ${got[$i]}, metrics ${want[$i]}"; done
  read -r -a got <<<"$(state metrics:area)"
  want=("$(json_value max areaChange)" "$(json_value mean areaChange)" "$(json_value p95 areaChange)")
  for i in 0 1 2; do near "${got[$i]}" "${want[$i]}" && ok || bad "$1 area $i: panel ${got[$i]}, metrics ${want[$i]}"; done
  read -r -a got <<<"$(state metrics:worst-region)"
  read -r -a want <<<"$(json_worst)"
  [ "${got[0]}" = "${want[0]}" ] && near "${got[1]}" "${want[1]}" && ok ||
    bad "$1 worst region: panel ${got[*]}, metrics ${want[*]}"
  echo "$1: measured in $(state metrics:ms) ms; the rest basis took $(state metrics:basis-ms) ms"
}

start_viewer "$C/Model1" --pose "$tmp/bend.pose" || exit 1
click menu:Tools
click menu:tool:Metrics
agree lbs
[ "$(state metrics:volume-change)" != "0" ] && ok || bad "a bent pose changes no volume"
# d: the next method; the panel follows.
press d
agree dqs
# r: the rest pose, where nothing is distorted.
press r
wait_for '^state modified yes' || bad "r did not reset the pose"
small() { awk -v v="$1" 'BEGIN { exit !(v < 1e-5 && v > -1e-5) }'; }  # rounding: each method gives rest within 1e-6
for _ in $(seq 1 50); do small "$(state metrics:volume-change)" && break; sleep 0.1; done
small "$(state metrics:volume-change)" && ok || bad "at rest the volume change is $(state metrics:volume-change)"
read -r -a got <<<"$(state metrics:strain)"
small "${got[0]}" && ok || bad "at rest the strain is ${got[*]}"
quit_viewer
finish metrics_window
