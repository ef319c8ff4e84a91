#!/usr/bin/env bash
# run-loop-latency.sh [BUILD_DIR] [SECONDS] [STACK]
# Starts plant (realtime 2 kHz), sensing, control, allocation and health as
# separate processes on loopback, then `mvip-latency all`: the loop latency,
# the seam and bare ping-pong of the same payload on the same stack, and the
# ratios. The loop runs in LOCKED mode too (allocation answers every frame
# with zero currents), so no command is needed. Every process stops by
# itself (--run-for) and is killed on exit whatever happens.
# Environment: MVIP_LATENCY_DOMAIN (default 16), MVIP_LATENCY_JSON=1 for JSON.
set -euo pipefail
# The bare and seam figures are of the bus without DDS Security, as before
# (its cost: docs/security.md): the explicit opt-out for every process here.
export MVIP_SECURITY=off

build=${1:-build}
seconds=${2:-60}
stack=${3:-fast}
domain=${MVIP_LATENCY_DOMAIN:-16}
json=()
[[ "${MVIP_LATENCY_JSON:-0}" == 1 ]] && json=(--json)

bin() { echo "$build/$1"; }
tool=$(bin tests/latency/mvip-latency)
for exe in "$tool" $(bin components/plant/mvip-plant) $(bin components/sensing/mvip-sensing) \
           $(bin components/control/mvip-control) $(bin components/allocation/mvip-allocation) \
           $(bin components/health/mvip-health); do
  [[ -x "$exe" ]] || { echo "run-loop-latency: $exe not built" >&2; exit 2; }
done

# The chain must outlive the three phases of `all` plus start-up and discovery.
run_for=$(( 3 * seconds + 60 ))
logs=$(mktemp -d /tmp/mvip-loop-latency.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM

common=(--dds "$stack" --domain "$domain" --run-for "$run_for" --log-level warn)
# MVIP_LATENCY_RT_PRIORITY=N runs every component (and the tool) under
# SCHED_FIFO priority N, as a flight computer runs its loop; needs the
# privilege to (root or CAP_SYS_NICE).
prio=()
if [[ -n "${MVIP_LATENCY_RT_PRIORITY:-}" ]]; then
  chrt -f "$MVIP_LATENCY_RT_PRIORITY" true 2>/dev/null || { echo "run-loop-latency: cannot use SCHED_FIFO here" >&2; exit 2; }
  prio=(chrt -f "$MVIP_LATENCY_RT_PRIORITY")
fi
start() {  # start NAME ARGS...: one component in its own process, log in $logs/NAME.log
  local name=$1; shift
  "${prio[@]}" "$(bin "components/$name/mvip-$name")" "${common[@]}" "$@" >"$logs/$name.log" 2>&1 &
  pids+=($!)
}
start health
start allocation
start control
start sensing
start plant --pacing realtime

echo "run-loop-latency: $stack, domain $domain, ${seconds} s per phase, logs in $logs" >&2
"${prio[@]}" "$tool" all --dds "$stack" --domain "$domain" --duration "$seconds" "${json[@]}"
