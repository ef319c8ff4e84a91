#!/usr/bin/env bash
# The main job: the whole MVIP flight software in simulation on loopback,
# commanded from the ground console. Starts the six flight processes (plant
# paced in real time at 2 kHz), then, as an operator would: status, LEVITATE,
# ISOLATE, a live telemetry view while the station shakes the stator at the
# worst case of the paper (0.1 g at 3 Hz, from 20 s), status, the command
# history, LOCK. Every process stops by itself (--run-for) and is killed on
# exit whatever happens.
#
# --web [S]: instead of the scripted commands, the web console
# (`mvip-ground serve`, Open MCT) for S seconds (default 600): open the URL it
# prints and command from the browser's command panel.
#
#   deployment/demo.sh BUILD_DIR [--dds fast|cyclone|mixed] [--watch S] [--web [S]]
set -euo pipefail

BUILD="${1:?usage: demo.sh BUILD_DIR [--dds fast|cyclone|mixed] [--watch S]}"
shift
STACK=fast
WATCH_S=12
WEB_S=0
while [ $# -gt 0 ]; do
  case "$1" in
    --dds) STACK="$2"; shift 2 ;;
    --watch) WATCH_S="$2"; shift 2 ;;
    --web) if [[ "${2:-}" =~ ^[0-9]+$ ]]; then WEB_S="$2"; shift 2; else WEB_S=600; shift; fi ;;
    *) echo "demo: unknown option '$1'" >&2; exit 2 ;;
  esac
done
case "$STACK" in fast|cyclone|mixed) ;; *) echo "demo: --dds must be fast, cyclone or mixed" >&2; exit 2 ;; esac

DOMAIN="${MVIP_DDS_DOMAIN:-0}"
LOGS="$(mktemp -d /tmp/mvip-demo.XXXXXX)"
RUN_FOR=$((WATCH_S + 90))
[ "$WEB_S" -eq 0 ] || RUN_FOR=$((WEB_S + 10))
PIDS=()

cleanup() {
  # the launcher stops its processes in reverse order (bounded), then itself
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

# fast: sim-single-host.yaml; mixed: the flight processes on Cyclone DDS,
# ground on Fast DDS (mixed-stack.yaml); cyclone: the same, ground on Cyclone.
DESCRIPTOR="$(dirname "$0")/sim-single-host.yaml"
[ "$STACK" = fast ] || DESCRIPTOR="$(dirname "$0")/mixed-stack.yaml"
stack_of() { if [ "$STACK" = cyclone ]; then echo cyclone; else echo fast; fi; }

# DDS Security is on (docs/security.md): the launcher makes the CA and every
# identity in $LOGS/security before it starts anything; the console uses its
# own identity ("console", the only one that may command) from there.
export MVIP_SECURITY=on MVIP_SECURITY_DIR="$LOGS/security"

ground() {
  echo
  echo "\$ mvip-ground $*"
  "$BUILD/ground/console/mvip-ground" "$@" --dds "$(stack_of ground)" --domain "$DOMAIN"
}

echo "Starting the flight processes on loopback, domain $DOMAIN ($STACK: $DESCRIPTOR); logs in $LOGS"
"$BUILD/deployment/launcher/mvip-launch" "$DESCRIPTOR" --domain "$DOMAIN" --run-for "$RUN_FOR" --run-dir "$LOGS" \
  --build-dir "$BUILD" >"$LOGS/launcher.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -f "$LOGS/security/permissions.p7s" ] && break; sleep 0.1; done
sleep 3

if [ "$WEB_S" -gt 0 ]; then
  echo "The web console runs for $WEB_S s (Ctrl-C ends the demo); open the URL it prints:"
  ground serve --duration "$WEB_S"
  exit 0
fi

ground status
ground mode levitate
ground mode isolate
if [ -t 1 ]; then
  ground watch --duration "$WATCH_S"
else
  sleep "$WATCH_S"
  ground watch --once
fi
ground status
ground history
ground mode lock
echo
echo "Demo done: the processes stop now (logs in $LOGS)."
