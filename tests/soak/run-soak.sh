#!/usr/bin/env bash
# run-soak.sh: holds the simulated platform in ISOLATE for a bounded time, as
# an operator would (mvip-launch + mvip-ground), optionally cycling the modes
# and loading a core with another program, and samples every process. A
# benchmark, not a test: it reports, it asserts nothing about speed.
#
#   tests/soak/run-soak.sh [--build DIR] [--descriptor FILE] [--ground-dds fast|cyclone]
#                          [--minutes M] [--cycle-every-s S] [--stress-cpus N]
#                          [--domain D] [--out DIR]
#
# --cycle-every-s S: every S seconds LOCK, LEVITATE, ISOLATE (0: hold ISOLATE).
# --stress-cpus N: N `stress-ng --cpu` workers run beside the platform.
# Writes OUT/samples.tsv (one row per process every 10 s: time, name, pid,
# CPU %, RSS kB, threads, fds), OUT/commands.tsv (every command and its exit
# code), OUT/events.json (every Event, from a ground recorder running
# throughout), OUT/summary.md (emergency locks, lost components, control's deadline
# misses, CPU of the six processes, growth of RSS), and the launcher's logs.
# Everything stops by itself: the launcher's --run-for bounds every process.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="$ROOT/build"
DESCRIPTOR="$ROOT/deployment/sim-single-host.yaml"
GROUND_DDS=fast
MINUTES=10
CYCLE_S=0
STRESS=0
DOMAIN="${MVIP_DDS_DOMAIN:-90}"
OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --descriptor) DESCRIPTOR="$2"; shift 2 ;;
    --ground-dds) GROUND_DDS="$2"; shift 2 ;;
    --minutes) MINUTES="$2"; shift 2 ;;
    --cycle-every-s) CYCLE_S="$2"; shift 2 ;;
    --stress-cpus) STRESS="$2"; shift 2 ;;
    --domain) DOMAIN="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    *) echo "run-soak: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ "$MINUTES" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "run-soak: --minutes must be a number, got '$MINUTES'" >&2; exit 2; }
[[ "$CYCLE_S" =~ ^[0-9]+$ ]] || { echo "run-soak: --cycle-every-s must be a whole number, got '$CYCLE_S'" >&2; exit 2; }
[[ "$STRESS" =~ ^[0-9]+$ ]] || { echo "run-soak: --stress-cpus must be a whole number, got '$STRESS'" >&2; exit 2; }
for tool in jq "$BUILD/deployment/launcher/mvip-launch" "$BUILD/ground/console/mvip-ground"; do
  command -v "$tool" >/dev/null || { echo "run-soak: $tool not found (./mvip build)" >&2; exit 2; }
done
[ "$STRESS" -eq 0 ] || command -v stress-ng >/dev/null || { echo "run-soak: stress-ng not installed" >&2; exit 2; }

OUT="${OUT:-$(mktemp -d /tmp/mvip-soak.XXXXXX)}"
mkdir -p "$OUT"
HOLD_S=$(awk -v m="$MINUTES" 'BEGIN { printf "%d", m * 60 }')
RUN_FOR=$((HOLD_S + 90))
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

# DDS Security: the identities of the descriptor's processes, the console's
# and the recorder's are made before anything starts (docs/security.md); the
# recorder starts beside the launcher and once found its file missing, so
# that the soak had no events.json.
export MVIP_SECURITY=on MVIP_SECURITY_DIR="$OUT/security"
"$BUILD/deployment/pki/mvip-pki" init --dir "$MVIP_SECURITY_DIR" "$DESCRIPTOR" --domain "$DOMAIN" >"$OUT/pki.log" 2>&1 ||
  { echo "run-soak: mvip-pki init failed (see $OUT/pki.log)" >&2; exit 1; }
ground() { "$BUILD/ground/console/mvip-ground" "$@" --dds "$GROUND_DDS" --domain "$DOMAIN"; }
command_mode() {  # command_mode MODE: one command, its exit code in commands.tsv
  local rc=0 t
  t=$(date +%s.%N)
  ground mode "$1" >>"$OUT/commands.log" 2>&1 || rc=$?
  printf '%s\t%s\t%s\n' "$t" "$1" "$rc" >>"$OUT/commands.tsv"
  return "$rc"
}

"$BUILD/deployment/launcher/mvip-launch" "$DESCRIPTOR" --domain "$DOMAIN" --run-for "$RUN_FOR" \
  --run-dir "$OUT/run" --build-dir "$BUILD" --security-dir "$MVIP_SECURITY_DIR" >"$OUT/launcher.log" 2>&1 &
PIDS+=($!)
# The ground's record of what happened: every event, ack and mode change.
"$BUILD/ground/archive/mvip-record" --dds "$GROUND_DDS" --domain "$DOMAIN" --log-level warn \
  --topics mvip/event,mvip/command_ack,mvip/mode_state -o "$OUT/events.mvip" --duration "$RUN_FOR" \
  >"$OUT/record.log" 2>&1 &
PIDS+=($!)
if [ "$STRESS" -gt 0 ]; then
  stress-ng --cpu "$STRESS" --timeout "${RUN_FOR}s" --quiet &
  PIDS+=($!)
fi
printf 'time\tcommand\texit\n' >"$OUT/commands.tsv"
sleep 5
command_mode levitate || true
command_mode isolate || true

# One row per process: CPU % since the last sample, RSS, threads, fds.
declare -A last_ticks
TICK_HZ=$(getconf CLK_TCK)
sample() {
  local now=$1 name pid ticks rss threads fds cpu
  jq -r '.processes[] | select(.state == "running") | "\(.name) \(.pid)"' "$OUT/run/status.json" 2>/dev/null |
    while read -r name pid; do
      [ -r "/proc/$pid/stat" ] || continue
      ticks=$(awk '{ print $14 + $15 }' "/proc/$pid/stat")
      rss=$(awk '/^VmRSS/ { print $2 }' "/proc/$pid/status")
      threads=$(awk '/^Threads/ { print $2 }' "/proc/$pid/status")
      fds=$(ls "/proc/$pid/fd" | wc -l)
      printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$now" "$name" "$pid" "$ticks" "$rss" "$threads" "$fds"
    done
}
printf 'time_s\tname\tpid\tcpu_ticks\trss_kb\tthreads\tfds\n' >"$OUT/samples.tsv"
printf 'time_s\tmode\tcontrol_cycles\tcontrol_misses\tshm_entries\n' >"$OUT/platform.tsv"
start=$(date +%s)
next_cycle=$((start + CYCLE_S))
while :; do
  now=$(date +%s)
  elapsed=$((now - start))
  [ "$elapsed" -lt "$HOLD_S" ] || break
  sample "$elapsed" >>"$OUT/samples.tsv"
  if ground status --json >"$OUT/status.json" 2>/dev/null; then
    jq -r --arg t "$elapsed" --arg shm "$(ls /dev/shm | wc -l)" \
      '[$t, .mode.mode, ((.components[] | select(.name == "control") | .loop.cycles) // ""),
        ((.components[] | select(.name == "control") | .loop.deadline_misses) // ""), $shm] | @tsv' \
      "$OUT/status.json" >>"$OUT/platform.tsv" || echo "run-soak: unreadable status at ${elapsed} s" >&2
  fi
  if [ "$CYCLE_S" -gt 0 ] && [ "$now" -ge "$next_cycle" ]; then
    command_mode lock || true
    command_mode levitate || true
    command_mode isolate || true
    next_cycle=$((now + CYCLE_S))
  fi
  sleep 10
done
ground history >"$OUT/history.txt" 2>&1 || true
kill -INT "${PIDS[1]}" 2>/dev/null || true  # the recorder commits and closes its archive
wait "${PIDS[1]}" 2>/dev/null || true
"$BUILD/ground/archive/mvip-archive" export "$OUT/events.mvip" --topic mvip/event --format json \
  >"$OUT/events.json" 2>>"$OUT/record.log" || true

"$ROOT/tests/soak/summarise-soak.sh" "$OUT" "$TICK_HZ" | tee "$OUT/summary.md"
