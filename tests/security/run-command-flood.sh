#!/usr/bin/env bash
# run-command-flood.sh: the memory of health and of a console before and
# after a flood of junk ModeCommands from a valid console identity (issue 14
# item 5: a 100,000-command flood must leave both RSS within 5 MB of before).
# A benchmark, not a test: it reports RSS (a measurement under whatever load
# the machine has) and what health counted; the functional outcomes are
# asserted by the test Systems/Flood (tests/security/outsider_test.cpp).
#
#   tests/security/run-command-flood.sh [--build DIR] [--count N] [--domain D] [--dds fast|cyclone] [--out DIR]
#
# Starts deployment/sim-single-host.yaml with mvip-launch (secured), brings
# the platform to ISOLATE, starts a console (`mvip-ground watch`) and lets it
# settle, samples VmRSS of health and the console, runs mvip-command-flood,
# waits for health to drain it, samples again, prints `mvip-ground status`
# and LOCKs. Run it in your own network namespace (/work/wt/nsrun NAME ...).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="$ROOT/build"
COUNT=100000
DOMAIN="${MVIP_DDS_DOMAIN:-91}"
DDS=fast
OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --count) COUNT="$2"; shift 2 ;;
    --domain) DOMAIN="$2"; shift 2 ;;
    --dds) DDS="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    *) echo "run-command-flood: unknown option '$1'" >&2; exit 2 ;;
  esac
done
FLOOD="$BUILD/tests/security/mvip-command-flood"
for tool in jq "$BUILD/deployment/launcher/mvip-launch" "$BUILD/ground/console/mvip-ground" "$FLOOD"; do
  command -v "$tool" >/dev/null || { echo "run-command-flood: $tool not found (build it)" >&2; exit 2; }
done
OUT="${OUT:-$(mktemp -d /tmp/mvip-flood.XXXXXX)}"
mkdir -p "$OUT"
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

export MVIP_SECURITY=on MVIP_SECURITY_DIR="$OUT/run/security"
ground() { "$BUILD/ground/console/mvip-ground" "$@" --dds "$DDS" --domain "$DOMAIN"; }
rss_kb() { awk '/^VmRSS/ { print $2 }' "/proc/$1/status"; }
health_pid() { jq -r '.processes[] | select(.name == "health") | .pid' "$OUT/run/status.json"; }

"$BUILD/deployment/launcher/mvip-launch" "$ROOT/deployment/sim-single-host.yaml" --domain "$DOMAIN" --run-for 400 \
  --run-dir "$OUT/run" --build-dir "$BUILD" >"$OUT/launcher.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 60); do
  [ -s "$OUT/run/status.json" ] && [ -n "$(health_pid 2>/dev/null)" ] && break
  sleep 1
done
sleep 5
ground mode levitate >>"$OUT/commands.log" 2>&1
ground mode isolate >>"$OUT/commands.log" 2>&1
# Not through ground(): a backgrounded shell function is a subshell, and its
# pid would be the subshell's.
"$BUILD/ground/console/mvip-ground" watch --duration 300 --dds "$DDS" --domain "$DOMAIN" >/dev/null 2>"$OUT/watch.log" &
WATCH=$!
PIDS+=($WATCH)
sleep 20  # the console's discovery, history and allocator settle
HEALTH=$(health_pid)
health_before=$(rss_kb "$HEALTH")
console_before=$(rss_kb "$WATCH")
"$FLOOD" --dds "$DDS" --domain "$DOMAIN" --count "$COUNT" --log-level warn | tee "$OUT/flood.log"
sleep 30  # health drains the rest (up to 256 commands per 10 ms step), the console its acks
health_after=$(rss_kb "$HEALTH")
console_after=$(rss_kb "$WATCH")
ground status >"$OUT/status.txt" 2>&1 || true
ground mode lock >>"$OUT/commands.log" 2>&1 && lock=COMPLETED || lock="FAILED (see $OUT/commands.log)"

{
  echo "| process | RSS before | RSS after | change |"
  echo "|---|---|---|---|"
  printf '| health (pid %s) | %.1f MB | %.1f MB | %+.1f MB |\n' "$HEALTH" "$(bc -l <<<"$health_before/1024")" \
    "$(bc -l <<<"$health_after/1024")" "$(bc -l <<<"($health_after-$health_before)/1024")"
  printf '| console `mvip-ground watch` (pid %s) | %.1f MB | %.1f MB | %+.1f MB |\n' "$WATCH" \
    "$(bc -l <<<"$console_before/1024")" "$(bc -l <<<"$console_after/1024")" \
    "$(bc -l <<<"($console_after-$console_before)/1024")"
  echo
  grep -E '^(mode|commands) ' "$OUT/status.txt" || true
  echo "LOCK after the flood: $lock"
  echo "health log: $(wc -c <"$OUT/run/health.log" 2>/dev/null || echo '?') bytes"
} | tee "$OUT/summary.md"
