#!/usr/bin/env bash
# measure-threads.sh: where the CPU of the running system goes, thread by
# thread. Launches a descriptor as an operator would (mvip-launch), commands
# LEVITATE and ISOLATE (mvip-ground), lets it settle, then samples every
# thread of every flight process over a window: CPU % of one core
# (utime + stime from /proc/PID/task/TID/stat), context switches per second
# (voluntary = it blocked, involuntary = it was preempted), its scheduling
# policy and priority, and each loop component's deadline misses over the
# same window (mvip-ground status before and after). A benchmark, not a
# test: it reports, it asserts nothing. Bounded: --run-for stops every process.
#
#   tests/soak/measure-threads.sh [--build DIR] [--descriptor FILE] [--seconds S]
#                                 [--domain D] [--ground-dds fast|cyclone] [--out DIR]
#
# Run inside your own network namespace (/work/wt/nsrun NAME tests/soak/measure-threads.sh).
# Writes OUT/threads.tsv (one row per thread), OUT/loops.tsv (misses per loop
# component over the window) and prints both, biggest consumers first.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="$ROOT/build"
DESCRIPTOR="$ROOT/deployment/sim-single-host.yaml"
SECONDS_WINDOW=60
DOMAIN="${MVIP_DDS_DOMAIN:-91}"
GROUND_DDS=fast
OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --descriptor) DESCRIPTOR="$2"; shift 2 ;;
    --seconds) SECONDS_WINDOW="$2"; shift 2 ;;
    --domain) DOMAIN="$2"; shift 2 ;;
    --ground-dds) GROUND_DDS="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    *) echo "measure-threads: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ "$SECONDS_WINDOW" =~ ^[0-9]+$ ]] && [ "$SECONDS_WINDOW" -gt 0 ] ||
  { echo "measure-threads: --seconds must be a positive whole number, got '$SECONDS_WINDOW'" >&2; exit 2; }
for tool in jq python3 "$BUILD/deployment/launcher/mvip-launch" "$BUILD/ground/console/mvip-ground"; do
  command -v "$tool" >/dev/null || { echo "measure-threads: $tool not found (./mvip build)" >&2; exit 2; }
done
OUT="${OUT:-$(mktemp -d /tmp/mvip-threads.XXXXXX)}"
mkdir -p "$OUT"
RUN_FOR=$((SECONDS_WINDOW + 60))
LAUNCHER=""
cleanup() {
  [ -z "$LAUNCHER" ] && return
  kill -INT "$LAUNCHER" 2>/dev/null || true
  wait "$LAUNCHER" 2>/dev/null || true
}
trap cleanup EXIT

ground() { "$BUILD/ground/console/mvip-ground" "$@" --dds "$GROUND_DDS" --domain "$DOMAIN"; }
# Secured as shipped: the console uses the identity the launcher makes in the run directory.
export MVIP_SECURITY=on MVIP_SECURITY_DIR="$OUT/run/security"

"$BUILD/deployment/launcher/mvip-launch" "$DESCRIPTOR" --domain "$DOMAIN" --run-for "$RUN_FOR" \
  --run-dir "$OUT/run" --build-dir "$BUILD" >"$OUT/launcher.log" 2>&1 &
LAUNCHER=$!
sleep 8
ground mode levitate --wait 5 >"$OUT/commands.log" 2>&1 || echo "measure-threads: LEVITATE failed (see $OUT/commands.log)" >&2
ground mode isolate --wait 5 >>"$OUT/commands.log" 2>&1 || echo "measure-threads: ISOLATE failed (see $OUT/commands.log)" >&2
sleep 5

ground status --json >"$OUT/status-before.json" 2>/dev/null || echo '{}' >"$OUT/status-before.json"
python3 - "$OUT" "$SECONDS_WINDOW" <<'PY'
import json, os, sys, time
out, window = sys.argv[1], float(sys.argv[2])
procs = [(p['name'], p['pid']) for p in json.load(open(f'{out}/run/status.json'))['processes']
         if p.get('state') == 'running']
tck = os.sysconf('SC_CLK_TCK')
POLICY = {0: 'OTHER', 1: 'FIFO', 2: 'RR', 3: 'BATCH', 5: 'IDLE', 6: 'DEADLINE'}

def threads(pid):
    rows = {}
    for tid in os.listdir(f'/proc/{pid}/task'):
        try:
            with open(f'/proc/{pid}/task/{tid}/stat') as f: stat = f.read()
            with open(f'/proc/{pid}/task/{tid}/status') as f: status = f.read()
        except OSError:
            continue  # the thread ended between listdir and open
        comm = stat[stat.index('(') + 1:stat.rindex(')')]
        fields = stat.rsplit(')', 1)[1].split()
        ctx = {k: int(v) for k, v in (l.split(':') for l in status.splitlines()
                                      if l.startswith(('voluntary_ctxt_switches', 'nonvoluntary_ctxt_switches')))}
        rows[tid] = dict(comm=comm, ticks=int(fields[11]) + int(fields[12]), rtprio=int(fields[37]),
                         policy=POLICY.get(int(fields[38]), fields[38]), vol=ctx['voluntary_ctxt_switches'],
                         invol=ctx['nonvoluntary_ctxt_switches'])
    return rows

def sample():
    return time.monotonic(), {name: threads(pid) for name, pid in procs}

t0, s0 = sample(); time.sleep(window); t1, s1 = sample()
dt = t1 - t0
rows, per_proc = [], {}
for name, _ in procs:
    for tid, b in s1[name].items():
        a = s0[name].get(tid, dict(ticks=0, vol=0, invol=0))
        cpu = 100.0 * (b['ticks'] - a['ticks']) / tck / dt
        rows.append((name, tid, b['comm'], f"{b['policy']} {b['rtprio']}", cpu, (b['vol'] - a['vol']) / dt,
                     (b['invol'] - a['invol']) / dt))
        per_proc[name] = per_proc.get(name, 0.0) + cpu
rows.sort(key=lambda r: -r[4])
with open(f'{out}/threads.tsv', 'w') as f:
    f.write('process\ttid\tthread\tscheduling\tcpu_pct\tvoluntary_per_s\tinvoluntary_per_s\n')
    for r in rows: f.write('\t'.join(str(x) if not isinstance(x, float) else f'{x:.2f}' for x in r) + '\n')
print(f'window {dt:.1f} s, load average {open("/proc/loadavg").read().split()[0]} at the end')
print('| process | thread | scheduling | CPU % | voluntary cs/s | involuntary cs/s |')
print('|---|---|---|---|---|---|')
for r in rows:
    if r[4] >= 0.5 or r[5] >= 50: print(f'| {r[0]} | {r[2]} | {r[3]} | {r[4]:.1f} | {r[5]:.0f} | {r[6]:.0f} |')
print('| process | CPU % of one core |')
print('|---|---|')
for name, cpu in sorted(per_proc.items(), key=lambda kv: -kv[1]): print(f'| {name} | {cpu:.1f} |')
print(f'| all | {sum(per_proc.values()):.1f} |')
PY
ground status --json >"$OUT/status-after.json" 2>/dev/null || echo '{}' >"$OUT/status-after.json"
# Deadline misses per loop component over the window (cumulative counters, after - before).
jq -rn --slurpfile a "$OUT/status-before.json" --slurpfile b "$OUT/status-after.json" '
  def loops(s): [(s.components // [])[] | select(.loop.cycles > 0) | {key: .name, value: .loop}] | from_entries;
  (loops($a[0])) as $x | (loops($b[0])) as $y |
  "| component | state | cycles | deadline misses | miss ratio | last second p50 / p99 / max us |",
  "|---|---|---|---|---|---|",
  ($y | keys[] as $k | select($x[$k]) |
    ($y[$k].cycles - $x[$k].cycles) as $c | ($y[$k].deadline_misses - $x[$k].deadline_misses) as $m |
    "| \($k) | \([$b[0].components[] | select(.name == $k) | .state][0]) | \($c) | \($m) | \(if $c > 0 then ($m / $c * 1e6 | round / 1e6) else "n/a" end) | \($y[$k].last_second.latency_p50_us | round) / \($y[$k].last_second.latency_p99_us | round) / \($y[$k].last_second.latency_max_us | round) |")
' | tee "$OUT/loops.tsv"
echo "mode at the end: $(jq -r '.mode.mode // "unknown"' "$OUT/status-after.json")"
grep -h -i "emergency\|component lost\|silent for" "$OUT"/run/*.log 2>/dev/null | head -5 || true
echo "output: $OUT"
