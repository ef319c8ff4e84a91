#!/usr/bin/env bash
# count-hop-instructions.sh [BUILD_DIR]: instructions one loop hop costs in
# each stack, counted by valgrind (callgrind), so the figure does not depend
# on how loaded the machine is (a before/after yardstick, not a benchmark).
# mvip-bus-probe writes and takes one StateEstimate per iteration between two
# participants of one process (the loop topics' QoS); two runs of N1 and N2
# iterations give, per hop, on every thread of the process (the writing
# thread, the middleware's delivery and timer threads):
#   all threads     (Ir(N2) - Ir(N1)) / (N2 - N1)
#   in write / take the seam's write() and take() alone (inclusive)
# Run inside your own network namespace:
#   /work/wt/nsrun NAME tests/latency/count-hop-instructions.sh build
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${1:-$ROOT/build}"
PROBE="$BUILD/components/runtime/mvip-bus-probe"
N1=500
N2=4500
for tool in valgrind callgrind_annotate "$PROBE"; do
  command -v "$tool" >/dev/null || { echo "count-hop-instructions: $tool not found" >&2; exit 2; }
done
OUT="$(mktemp -d /tmp/mvip-hop-ir.XXXXXX)"
trap 'rm -rf "$OUT"' EXIT

total_ir() {  # total_ir STACK N: instructions of the whole run, every thread
  valgrind --tool=callgrind --callgrind-out-file="$OUT/total-$1-$2" "$PROBE" "$2" "$1" >"$OUT/log-$1-$2" 2>&1 ||
    { echo "count-hop-instructions: probe failed ($1, $2):" >&2; tail -5 "$OUT/log-$1-$2" >&2; exit 1; }
  grep -q "samples taken" "$OUT/log-$1-$2" || { echo "count-hop-instructions: no hop measured ($1):" >&2; grep -v '^==' "$OUT/log-$1-$2" >&2; exit 1; }
  awk '/^summary:/ { print $2 }' "$OUT/total-$1-$2"
}

inclusive() {  # inclusive FILE PATTERN: inclusive Ir of the first function matching PATTERN
  callgrind_annotate --inclusive=yes "$1" 2>/dev/null | grep -E "$2" | head -1 | awk '{ gsub(",", "", $1); print $1 + 0 }'
}

echo "| stack | instructions per hop, all threads | in write() | in take() |"
echo "|---|---|---|---|"
for stack in fast cyclone; do
  a=$(total_ir "$stack" "$N1")
  b=$(total_ir "$stack" "$N2")
  w=$(inclusive "$OUT/total-$stack-$N2" "(FastWriter|CycloneWriter)<mvip::msg::StateEstimate.*::write\(")
  t=$(inclusive "$OUT/total-$stack-$N2" "(FastReader|CycloneReader)<mvip::msg::StateEstimate.*::take\(")
  awk -v s="$stack" -v a="$a" -v b="$b" -v w="$w" -v t="$t" -v n1="$N1" -v n2="$N2" \
    'BEGIN { printf "| %s | %.0f | %.0f | %.0f |\n", s, (b - a) / (n2 - n1), w / n2, t / n2 }'
done
