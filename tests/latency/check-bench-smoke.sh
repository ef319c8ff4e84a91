#!/usr/bin/env bash
# check-bench-smoke.sh BUILD_DIR: the benchmark's smoke run (ctest label
# bench-smoke). Runs tests/latency/run-benchmark.sh for a few seconds per
# configuration into a scratch directory (docs/ untouched) and checks only
# the form of what it produced: one complete table row per configuration,
# the floor rows, one PNG per configuration. Never a timing.
set -euo pipefail
build=${1:?usage: check-bench-smoke.sh BUILD_DIR}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out=$(mktemp -d /tmp/mvip-bench-smoke.XXXXXX)
trap 'rm -rf "$out"' EXIT
fail() { echo "bench-smoke: $*" >&2; exit 1; }

"$here/run-benchmark.sh" --build "$build" --seconds "${MVIP_BENCH_SMOKE_SECONDS:-3}" --out "$out" --no-docs \
  --domain "${MVIP_BENCH_SMOKE_DOMAIN:-19}" >/dev/null
md="$out/loop-benchmark.md"
[ -s "$md" ] || fail "no $md"
grep -q '^<!-- bench-loop:begin' "$md" && grep -q '^<!-- bench-loop:end -->' "$md" || fail "markers missing"
grep -q '^Command: `tests/latency/run-benchmark.sh' "$md" || fail "the command line is not named"
grep -Eq 'commit `[0-9a-f]{7,}`' "$md" || fail "the commit is not named"

configs=$(ls "$out"/loop-*.json | wc -l)
# 2 stacks x 2 placements x 2 schedulings at the chosen transport + the other
# transports split and co-located: fast 3, cyclone 1
[ "$configs" -eq $((8 + 2 * 3 + 2 * 1)) ] || fail "$configs loop results, expected 16"
loop_rows=$(grep -Ec '^\| (fast|cyclone) \| (split|colocated) \| (default|fifo) \| ' "$md")
[ "$loop_rows" -eq "$configs" ] || fail "$loop_rows loop rows for $configs results"
floor_rows=$(grep -Ec '^\| (`ddsperf ping`/`pong`|mvip-latency pingpong (bare|seam)) \| ' "$md")
[ "$floor_rows" -eq 5 ] || fail "$floor_rows floor rows, expected 5 (ddsperf, bare and seam per stack)"
# every row has its table's number of cells and no empty one
awk -F'|' '/^\| stack /{n=NF} /^\| measurement /{n=NF}
  /^\|/ && !/^\|---/ { if (NF != n) { print "bad row: " $0; bad=1 } for (i = 2; i < NF; i++) if ($i ~ /^ *$/) { print "empty cell: " $0; bad=1 } }
  END { exit bad }' "$md" || fail "malformed table"
for json in "$out"/loop-*.json; do
  png="${json%.json}.png"
  [ "$(head -c 4 "$png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "$png is not a PNG"
done
echo "bench-smoke: $configs configurations, $floor_rows floor rows, $configs plots: complete"
