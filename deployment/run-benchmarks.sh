#!/usr/bin/env bash
# Runs the Google Benchmark targets and prints the median of 5 repetitions
# of every benchmark (the figures docs/performance.md reports).
#   deployment/run-benchmarks.sh BUILD_DIR [extra google-benchmark flags]
#   deployment/run-benchmarks.sh BUILD_DIR loop [run-benchmark.sh options]
#     the loop benchmark instead (tests/latency/run-benchmark.sh): regenerates
#     the loop table and plots of docs/performance.md
#   deployment/run-benchmarks.sh BUILD_DIR host [run-host-floor.sh options]
#     the host's own wake-up latency (cyclictest, tests/latency/run-host-floor.sh):
#     regenerates its table in docs/performance.md
#   deployment/run-benchmarks.sh BUILD_DIR web [run-web-bench.sh options]
#     the web console's benchmark (ground/web/bench/run-web-bench.sh):
#     regenerates its table in docs/performance.md
set -euo pipefail
BUILD="${1:?usage: run-benchmarks.sh BUILD_DIR [flags] | BUILD_DIR loop [options]}"
shift
if [ "${1:-}" = loop ]; then
  shift
  exec bash "$(dirname "${BASH_SOURCE[0]}")/../tests/latency/run-benchmark.sh" --build "$BUILD" "$@"
fi
if [ "${1:-}" = host ]; then
  shift
  exec bash "$(dirname "${BASH_SOURCE[0]}")/../tests/latency/run-host-floor.sh" --build "$BUILD" "$@"
fi
if [ "${1:-}" = web ]; then
  shift
  exec bash "$(dirname "${BASH_SOURCE[0]}")/../ground/web/bench/run-web-bench.sh" --build "$BUILD" "$@"
fi
status=0
for bench in "$BUILD"/components/*/mvip_*_bench; do
  [ -x "$bench" ] || continue
  echo "== $(basename "$bench")"
  "$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_display_aggregates_only=true "$@" 2>&1 | grep -E "_median|^Benchmark|^-" || status=1
done
exit $status
