#!/usr/bin/env bash
# check-test-properties.sh BUILD: the suite's own scheduling rules hold for
# every registered test. A test without a timeout can hang CI; a whole-system
# test (label integration) that runs beside another one on 2 cores measures
# the other system's load, not its own behaviour. The labels also reach the
# tests intact (a list value once shifted every later property away).
set -euo pipefail
build=${1:?usage: check-test-properties.sh BUILD}
json=$(ctest --test-dir "$build" --show-only=json-v1)
# One line per test: name, timeout or "none", serial or "parallel", labels joined by ','.
rows=$(jq -r '.tests[] | ( [.properties[]? | {(.name): .value}] | add // {} ) as $p
  | [.name, ($p.TIMEOUT // "none" | tostring), (if $p.RUN_SERIAL then "serial" else "parallel" end),
     (($p.LABELS // []) | join(","))] | @tsv' <<<"$json")
count=$(wc -l <<<"$rows")
[[ $count -gt 100 ]] || { echo "only $count tests registered in $build: is it configured?" >&2; exit 2; }
bad=0
while IFS=$'\t' read -r name timeout serial labels; do
  [[ $timeout == none ]] && { echo "no TIMEOUT: $name"; bad=1; }
  [[ ,$labels, == *,integration,* && $serial != serial ]] && { echo "integration test not RUN_SERIAL: $name"; bad=1; }
  [[ -z $labels ]] && { echo "no LABELS: $name"; bad=1; }
done <<<"$rows"
multi=$(awk -F'\t' '$4 ~ /,/' <<<"$rows" | wc -l)
[[ $multi -gt 0 ]] || { echo "no test carries two labels: the list of labels did not arrive"; bad=1; }
[[ $bad -eq 0 ]] && echo "$count tests: each has a timeout and labels; $multi carry several labels; integration tests run alone"
exit $bad
