#!/usr/bin/env bash
# measure-isolate-cpu.sh BUILD_DIR DESCRIPTOR DOMAIN LABEL: launch, LEVITATE, ISOLATE, hold,
# CPU per process over 20 s of ISOLATE (/proc/<pid>/stat utime+stime), then mvip-ground status.
# Run inside your own network namespace: /work/wt/nsrun <you> deployment/measure-isolate-cpu.sh ...
set -u
build="$1"; desc="$2"; domain="$3"; label="$4"
run=${MVIP_MEASURE_DIR:-/tmp/mvip-measure}/run-$label; rm -rf "$run"; mkdir -p "$run"
launch=$(find "$build" -name mvip-launch -type f | head -1)
ground=$(find "$build" -name mvip-ground -type f | head -1)
export MVIP_SECURITY=on MVIP_SECURITY_DIR="$run/security"  # the launcher's identities (docs/security.md)
"$launch" "$desc" --domain "$domain" --run-dir "$run" --build-dir "$build" > "$run/launch.out" 2>&1 &
lp=$!
sleep 10
"$ground" mode levitate --domain "$domain" --wait 3 > "$run/levitate.out" 2>&1; echo "levitate exit $?"
"$ground" mode isolate --domain "$domain" --wait 3 > "$run/isolate.out" 2>&1; echo "isolate exit $?"
sleep 3
python3 - "$run/status.json" <<'PY'
import json, os, sys, time
procs = [(p['name'], p['pid']) for p in json.load(open(sys.argv[1]))['processes']]
tck = os.sysconf('SC_CLK_TCK')
def cpu(pid):
    with open(f'/proc/{pid}/stat') as f: fields = f.read().rsplit(')', 1)[1].split()
    return int(fields[11]) + int(fields[12])
def sample(): return time.monotonic(), {n: cpu(p) for n, p in procs}
t0, c0 = sample(); time.sleep(20); t1, c1 = sample()
total = 0.0
for n, _ in procs:
    pct = 100.0 * (c1[n] - c0[n]) / tck / (t1 - t0); total += pct
    print(f'cpu {n:12s} {pct:5.1f} %')
print(f'cpu total        {total:5.1f} %   (load average {open("/proc/loadavg").read().split()[0]})')
PY
"$ground" status --domain "$domain" --listen 2 > "$run/status.out" 2>&1; cat "$run/status.out"
kill -INT $lp; wait $lp; echo "launcher exit $?"
grep -h -i "emergency\|lost\|silent\|error" "$run"/*.log | head -8
