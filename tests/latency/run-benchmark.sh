#!/usr/bin/env bash
# run-benchmark.sh: the loop benchmark of docs/performance.md ("./mvip bench loop").
#
#   tests/latency/run-benchmark.sh [--build DIR] [--seconds N] [--out DIR] [--no-docs]
#                                  [--transports chosen|all] [--domain D] [--security-cost]
#
# --security-cost: instead, DDS Security's cost (issue #14): each stack split
# with default scheduling on its chosen transport, with security off and on
# with the loop topics' protection none (shipped), sign and encrypt
# (descriptor `loop_protection`), plus the command round trip (console ->
# COMPLETED of a LOCK from LOCKED, five times); its tables go between the
# bench-security markers, its results to OUT/security.
#
# For {fast, cyclone} x {split processes, co-located in one mvip-host} x
# {default scheduling, SCHED_FIFO + affinity} at each stack's chosen
# same-host transport, plus (--transports all, the default) every other
# transport of the stack split and co-located with default scheduling, it
# starts the loop with mvip-launch from a descriptor it writes (partition
# dds, priority, cpus, shared_memory: the launcher applies them), measures
# sensor stamp -> CoilCurrents at the plant for N seconds with
# `mvip-latency loop` (p50/p99/p99.9/max, deadline misses, CPU per process
# from /proc), and stops it. Then, with the loop stopped, the floor:
# Cyclone's `ddsperf ping`/`pong` on the project's loopback profile and the
# bare vendor and seam ping-pong of each stack. Results (JSON) and a latency
# CDF PNG per configuration go to --out (default docs/performance; the CDF
# data stays in the scratch directory); the tables replace the text between the markers in
# docs/performance.md unless --no-docs. The header names the command, the
# commit and marks a dirty tree.
#
# Run it inside a loopback-only network namespace (the DDS confinement
# profiles keep DDS on 127.0.0.1 anyway). SCHED_FIFO needs root or
# CAP_SYS_NICE; without it the launcher reports the refusal and the rows say
# so. Environment: MVIP_BENCH_RT_PRIORITY (80), MVIP_BENCH_RT_CPUS (the last CPU).
set -euo pipefail
# The probe and ping-pong tools, like the descriptors below, run without DDS
# Security (the explicit opt-out): the loop figures stay comparable. Only
# --security-cost turns it on, per configuration.
export MVIP_SECURITY=off

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$ROOT/build"
seconds=60
out=""
docs=1
transports=all
domain=17
security_cost=0
command_line="tests/latency/run-benchmark.sh $*"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --no-docs) docs=0; shift ;;
    --transports) transports="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --security-cost) security_cost=1; shift ;;
    -h|--help) sed -n '2,26p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run-benchmark: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$seconds" =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "run-benchmark: --seconds '$seconds' is not a number" >&2; exit 2; }
[[ "$transports" == chosen || "$transports" == all ]] || { echo "run-benchmark: --transports chosen|all" >&2; exit 2; }
build="$(cd "$build" && pwd)"
out="${out:-$ROOT/docs/performance}"
[ "$security_cost" = 1 ] && out="$out/security"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

# Each stack's same-host transport, chosen from this benchmark's figures
# (docs/performance.md, "Same-host transport"). What the names mean:
#   fast:    udp (UDP only, data sharing off), ds (UDP + data sharing),
#            shm (SHM + UDP, data sharing off), shm-ds (SHM + UDP + data sharing)
#   cyclone: udp, iceoryx (shared memory through iceoryx: RouDi)
chosen_fast=ds
chosen_cyclone=udp
all_fast="udp ds shm shm-ds"
all_cyclone="udp iceoryx"

launch="$build/deployment/launcher/mvip-launch"
tool="$build/tests/latency/mvip-latency"
pki="$build/deployment/pki/mvip-pki"
for exe in "$launch" "$tool" "$pki" "$build/deployment/launcher/mvip-host"; do
  [ -x "$exe" ] || { echo "run-benchmark: $exe not built" >&2; exit 2; }
done
for exe in gnuplot ddsperf; do
  command -v "$exe" >/dev/null || { echo "run-benchmark: $exe missing (deployment/install-deps.sh)" >&2; exit 2; }
done

cpus=$(nproc)
rt_priority="${MVIP_BENCH_RT_PRIORITY:-80}"
rt_cpus="${MVIP_BENCH_RT_CPUS:-$((cpus - 1))}"
work=$(mktemp -d /tmp/mvip-bench.XXXXXX)
launcher_pid=""
cleanup() {
  if [ -n "$launcher_pid" ]; then kill -TERM "$launcher_pid" 2>/dev/null || true; wait "$launcher_pid" 2>/dev/null || true; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Whether the tree is clean is decided before this run touches docs/.
. "$ROOT/tests/lib/doc-section.sh"
doc_provenance "$ROOT"
dirty=$DOC_DIRTY commit=$DOC_COMMIT
rm -f "$out"/*.json "$out"/loop-*.png

# ---- the descriptor of one configuration

dds_env() {  # dds_env STACK TRANSPORT: the environment the probe and the launched processes use
  local stack=$1 transport=$2 dir="$ROOT/deployment/dds"
  case "$stack/$transport" in
    fast/udp) echo "MVIP_FASTDDS_PROFILE=$dir/fastdds-loopback.xml MVIP_FASTDDS_DATA_SHARING=off" ;;
    fast/ds) echo "MVIP_FASTDDS_PROFILE=$dir/fastdds-loopback.xml MVIP_FASTDDS_DATA_SHARING=auto" ;;
    fast/shm) echo "MVIP_FASTDDS_PROFILE=$dir/fastdds-loopback-shm.xml MVIP_FASTDDS_DATA_SHARING=off" ;;
    fast/shm-ds) echo "MVIP_FASTDDS_PROFILE=$dir/fastdds-loopback-shm.xml MVIP_FASTDDS_DATA_SHARING=auto" ;;
    cyclone/udp) echo "CYCLONEDDS_URI=file://$dir/cyclonedds-loopback.xml" ;;
    cyclone/iceoryx) echo "CYCLONEDDS_URI=file://$dir/cyclonedds-loopback-shm.xml" ;;
    *) echo "run-benchmark: unknown transport $stack/$transport" >&2; return 2 ;;
  esac
}

write_descriptor() {  # write_descriptor FILE STACK PLACEMENT SCHEDULING TRANSPORT SECURITY
  local file=$1 stack=$2 placement=$3 scheduling=$4 transport=$5 security=$6 rt="" shm=false
  [ "$scheduling" = fifo ] && rt=", priority: $rt_priority, cpus: [$rt_cpus]"
  [[ "$transport" == shm* || "$transport" == iceoryx ]] && shm=true
  {
    echo "name: bench-$stack-$placement-$scheduling-$transport"
    # The loop figures stay comparable with the earlier tables: the bus
    # without DDS Security, unless its cost is measured (--security-cost).
    if [ "$security" = off ]; then echo "security: off"; else echo "loop_protection: $security"; fi
    echo "computers: [{name: sim, loopback: true}]"
    echo "partitions:"
    echo "  - {name: loop, computer: sim, dds: $stack, domain: $domain, shared_memory: $shm$rt}"
    echo "  - {name: rest, computer: sim, dds: $stack, domain: $domain, shared_memory: $shm}"
    echo "processes:"
    echo "  - {name: health, partition: rest, component: health}"
    if [ "$placement" = split ]; then
      for c in allocation control sensing; do echo "  - {name: $c, partition: loop, component: $c}"; done
    else
      echo "  - {name: flight-loop, partition: loop, components: [{component: allocation}, {component: control}, {component: sensing}]}"
    fi
    echo "  - {name: plant, partition: loop, components: [{component: plant, parameters: {pacing: realtime}}]}"
  } >"$file"
}

# The pids of the launched components (not RouDi) as NAME=PID, once all run.
wait_for_pids() {  # wait_for_pids STATUS_JSON EXPECTED_COUNT
  local status=$1 expected=$2 i
  for i in $(seq 1 200); do
    if [ -f "$status" ]; then
      local pids
      pids=$(grep -o '"name": "[^"]*"\|"pid": -\{0,1\}[0-9]*' "$status" | paste - - |
             sed -E 's/"name": "([^"]*)"\t"pid": (-?[0-9]+)/\1=\2/' | grep -v '^iox-roudi=' | grep -v '=-1$' || true)
      if [ "$(echo "$pids" | grep -c '=')" -ge "$expected" ]; then echo "$pids"; return 0; fi
    fi
    sleep 0.1
  done
  echo "run-benchmark: the launcher did not start $expected processes (see $status)" >&2
  return 1
}

plot_cdf() {  # plot_cdf CDF_FILE PNG TITLE
  gnuplot <<EOF
set terminal pngcairo size 800,480
set output "$2"
set title "$3"
set xlabel "sensor stamp -> CoilCurrents at the plant (us)"
set ylabel "fraction of periods at or below"
set logscale x
set key off
set grid
set yrange [0:1.001]
set arrow from 500, graph 0 to 500, graph 1 nohead dt 2
set label "deadline 500 us" at 510, graph 0.08
plot "$1" using 1:2 with steps lw 2
EOF
}

run_loop() {  # run_loop STACK PLACEMENT SCHEDULING TRANSPORT [SECURITY]
  local stack=$1 placement=$2 scheduling=$3 transport=$4 security=${5:-off}
  local id="loop-$stack-$placement-$scheduling-$transport" run="$work/$1-$2-$3-$4-$security"
  [ "$security" = off ] || id+="-security-$security"
  mkdir -p "$run"
  write_descriptor "$run/descriptor.yaml" "$stack" "$placement" "$scheduling" "$transport" "$security"
  local secured=(MVIP_SECURITY=off) label=$transport
  if [ "$security" != off ]; then  # the launcher's identities, and one for the probe (read-only)
    secured=(MVIP_SECURITY=on "MVIP_SECURITY_DIR=$run/security")
    label="$transport, security $security"
    "$pki" init --dir "$run/security" "$run/descriptor.yaml" >/dev/null
    "$pki" add --dir "$run/security" --name latency --roles recorder --domain "$domain" >/dev/null
  fi
  local expected=5
  [ "$placement" = colocated ] && expected=3
  echo "run-benchmark: $id (${seconds} s)" >&2
  # shellcheck disable=SC2046
  env $(dds_env "$stack" "$transport") "$launch" "$run/descriptor.yaml" --run-dir "$run" --build-dir "$build" \
    --security-dir "$run/security" --run-for "$(awk "BEGIN{print $seconds + 60}")" >"$run/launcher.log" 2>&1 &
  launcher_pid=$!
  local watch=()
  for p in $(wait_for_pids "$run/status.json" "$expected"); do watch+=(--watch "$p"); done
  if [ "$transport" = iceoryx ]; then  # the probe is a RouDi client too
    for _ in $(seq 1 150); do ss -xl 2>/dev/null | grep -q ' /tmp/roudi ' && break; sleep 0.1; done
  fi
  local tags=(--tag "stack=$stack" --tag "placement=$placement" --tag "scheduling=$scheduling" --tag "transport=$label")
  # shellcheck disable=SC2046
  if ! env "${secured[@]}" $(dds_env "$stack" "$transport") "$tool" loop --dds "$stack" --domain "$domain" --duration "$seconds" --json \
      "${watch[@]}" --cdf "$work/$id.cdf" "${tags[@]}" >"$out/$id.json" 2>"$run/probe.err"; then
    # a row that says why, not a hole in the table (the logs stay in $run)
    local why
    why=$(tail -1 "$run/probe.err" | sed 's/"/'"'"'/g; s/^mvip-latency: //')
    printf '{"kind": "loop", "error": "%s (logs: %s)", "tags": {"stack": "%s", "placement": "%s", "scheduling": "%s", "transport": "%s"}}\n' \
      "$why" "$run" "$stack" "$placement" "$scheduling" "$label" >"$out/$id.json"
    printf '# latency_us fraction (no samples: the configuration failed)\n1 0\n' >"$work/$id.cdf"
    echo "run-benchmark: $id failed: $why" >&2
  fi
  [ "$security_cost" = 1 ] && command_round_trips "$stack" "$label" "$run" "${secured[@]}"
  kill -TERM "$launcher_pid" 2>/dev/null || true
  wait "$launcher_pid" 2>/dev/null || true
  launcher_pid=""
  if grep -q "cannot apply" "$run/launcher.log"; then
    echo "run-benchmark: $id: the launcher could not apply every setting:" >&2
    grep "cannot apply" "$run/launcher.log" | sort -u >&2
  fi
  local title="$stack, $placement, $scheduling scheduling, $transport"
  grep -q '"error"' "$out/$id.json" && title+=" (FAILED: no samples)"
  plot_cdf "$work/$id.cdf" "$out/$id.png" "$title"
}

run_floor() {  # run_floor STACK TRANSPORT: bare and seam ping-pong with the loop stopped
  local stack=$1 transport=$2 layer
  for layer in bare seam; do
    echo "run-benchmark: floor $stack $layer $transport (${seconds} s)" >&2
    local file="$out/floor-$stack-$layer-$transport.json"
    # shellcheck disable=SC2046
    env $(dds_env "$stack" "$transport") "$tool" pingpong --dds "$stack" --layer "$layer" --domain "$domain" \
      --duration "$seconds" --json --tag "stack=$stack" --tag "transport=$transport" >"$file" 2>"$work/floor.err" ||
      failed_result ping "$(tail -1 "$work/floor.err")" "$stack" "$transport" "\"layer\": \"$layer\", " >"$file"
  done
}

run_ddsperf() {  # Cyclone's own tool, two processes, the project's loopback profile, 2 kHz like the loop
  local uri="file://$ROOT/deployment/dds/cyclonedds-loopback.xml" d
  d=$(awk "BEGIN{d = int($seconds + 0.999); print (d < 5 ? 5 : d)}")  # ddsperf prints once a second
  echo "run-benchmark: floor ddsperf ping/pong (${d} s)" >&2
  CYCLONEDDS_URI="$uri" ddsperf -i "$domain" -D $((d + 5)) pong >"$work/ddsperf-pong.log" 2>&1 &
  local pong=$!
  CYCLONEDDS_URI="$uri" ddsperf -i "$domain" -D "$d" ping 2000Hz >"$work/ddsperf-ping.log" 2>&1 || true
  kill -TERM "$pong" 2>/dev/null || true
  wait "$pong" 2>/dev/null || true
  "$tool" ddsperf-summary "$work/ddsperf-ping.log" --tag stack=cyclone --tag transport=udp >"$out/floor-ddsperf.json" \
    2>"$work/ddsperf.err" || failed_result ddsperf "$(tail -1 "$work/ddsperf.err")" cyclone udp "" >"$out/floor-ddsperf.json"
}

# command_round_trips STACK LABEL RUN ENV...: five LOCKs from LOCKED with the
# console (its identity from the launcher's folder), the time of each
# COMPLETED as mvip-ground prints it; one table row into $work/commands.md.
command_round_trips() {
  local stack=$1 label=$2 run=$3 times=()
  shift 3
  for _ in 1 2 3 4 5; do
    local t
    t=$(env "$@" "$build/ground/console/mvip-ground" mode lock --dds "$stack" --domain "$domain" 2>&1 |
        sed -n 's/^+\([0-9.]*\) s COMPLETED.*/\1/p' | head -1)
    times+=("${t:-failed}")
  done
  echo "| $stack | $label | ${times[*]} |" >>"$work/commands.md"
}

failed_result() {  # failed_result KIND WHY STACK TRANSPORT EXTRA_JSON: a result that says why it has no figures
  printf '{"kind": "%s", %s"error": "%s", "tags": {"stack": "%s", "transport": "%s"}}\n' \
    "$1" "$5" "$(echo "$2" | sed 's/"/'"'"'/g; s/^mvip-latency: //')" "$3" "$4"
}

# ---- the run

load=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

if [ "$security_cost" = 1 ]; then
  for stack in fast cyclone; do
    chosen_var="chosen_$stack"
    for security in off none sign encrypt; do run_loop "$stack" split default "${!chosen_var}" "$security"; done
  done
  section="$work/section.md"
  {
    echo "<!-- bench-security:begin (generated by tests/latency/run-benchmark.sh --security-cost: do not edit by hand) -->"
    echo "Command: \`$command_line\`, commit \`$commit\`$dirty, $started, ${seconds} s per configuration,"
    echo "$cpus CPUs, load average at start $load (1/5/15 min)."
    echo
    "$tool" table "$out"/loop-*.json | sed '/^Vendor floor/,$d'
    echo "Command round trip, console -> COMPLETED of a LOCK from LOCKED (s, five in a row):"
    echo
    echo "| stack | transport and security | round trips |"
    echo "|---|---|---|"
    cat "$work/commands.md"
    echo "<!-- bench-security:end -->"
  } >"$section"
  cp "$section" "$out/security-benchmark.md"
  [ "$docs" = 1 ] && { doc_replace_section "$ROOT/docs/performance.md" bench-security "$section" || exit 1; }
  cat "$section"
  exit 0
fi

for stack in fast cyclone; do
  chosen_var="chosen_$stack"; all_var="all_$stack"
  chosen=${!chosen_var}
  for placement in split colocated; do
    for scheduling in default fifo; do run_loop "$stack" "$placement" "$scheduling" "$chosen"; done
    if [ "$transports" = all ]; then
      for t in ${!all_var}; do [ "$t" = "$chosen" ] || run_loop "$stack" "$placement" default "$t"; done
    fi
  done
done
run_ddsperf
run_floor fast "$chosen_fast"
run_floor cyclone "$chosen_cyclone"

tables=$("$tool" table "$out"/loop-*.json "$out"/floor-*.json)
plots=""
for png in "$out"/loop-*.png; do
  rel=$(realpath --relative-to="$ROOT/docs" "$png" 2>/dev/null || echo "$png")
  plots+="[$(basename "$png" .png)]($rel) "
done
section="$work/section.md"
{
  echo "<!-- bench-loop:begin (generated by tests/latency/run-benchmark.sh: do not edit by hand) -->"
  echo "Command: \`$command_line\`, commit \`$commit\`$dirty, $started, ${seconds} s per configuration,"
  echo "$cpus CPUs, load average at start $load (1/5/15 min)."
  echo
  echo "$tables"
  echo
  echo "Latency CDF per configuration: $plots"
  echo "<!-- bench-loop:end -->"
} >"$section"
cp "$section" "$out/loop-benchmark.md"

if [ "$docs" = 1 ]; then
  doc_replace_section "$ROOT/docs/performance.md" bench-loop "$section" || exit 1
  echo "run-benchmark: docs/performance.md updated (tables between the bench-loop markers), plots in $out" >&2
fi
cat "$section"
