#!/usr/bin/env bash
# run-web-bench.sh: the web console's benchmark of docs/performance.md
# (issue #16, item 5; "./mvip bench web").
#
#   ground/web/bench/run-web-bench.sh [--build DIR] [--seconds N] [--pages P] [--domain D] [--no-docs]
#
# 1. Live feed: the simulated system from deployment/sim-single-host.yaml
#    (secured, as shipped), levitated and isolating, `mvip-ground serve` on
#    its domain, and P pages of the console in headless Chromium
#    (web-pages-bench.mjs) for N seconds: the age of every point on each page
#    (p50/p99/p99.9/max), points per second per page, and the server's CPU.
# 2. History: a synthetic archive of 1 h of PlatformTelemetry at 50 Hz,
#    served by `mvip-ground serve --archive`; the time of five 1 h queries of
#    one point thinned to a plot's width (1,400 points), as a page asks them.
# 3. Export: a synthetic archive of about 1 GB of every topic, exported by
#    `mvip-archive export --mcap`; archive bytes / wall time.
# The section between the bench-web markers of docs/performance.md is
# replaced (unless --no-docs), with the command, the commit and a dirty-tree
# mark. Run it in a loopback-only network namespace on an idle machine.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
BUILD="$ROOT/build" SECONDS_LIVE=60 PAGES=3 DOMAIN=57 DOCS=1
command_line="ground/web/bench/run-web-bench.sh $*"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$(realpath "$2"); shift 2 ;;
    --seconds) SECONDS_LIVE=$2; shift 2 ;;
    --pages) PAGES=$2; shift 2 ;;
    --domain) DOMAIN=$2; shift 2 ;;
    --no-docs) DOCS=0; shift ;;
    *) echo "run-web-bench: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
. "$ROOT/tests/lib/doc-section.sh"
doc_provenance "$ROOT"
started=$(date -u '+%Y-%m-%d %H:%M UTC') load=$(cut -d' ' -f1-3 /proc/loadavg)
work=$(mktemp -d /tmp/mvip-web-bench.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
say() { echo "run-web-bench: $*" >&2; }
ground="$BUILD/ground/console/mvip-ground"

# The URL `mvip-ground serve` prints in LOG once it listens (bounded wait).
url_in() {
  for _ in $(seq "$2"); do
    grep -o 'http://127.0.0.1:[0-9]*/?token=[0-9a-f]*' "$1" 2>/dev/null && return 0
    sleep 1
  done
  say "no URL in $1: $(tail -5 "$1")"; return 1
}

# ---- 1. live feed to PAGES pages
descriptor="$ROOT/deployment/sim-single-host.yaml"
export MVIP_SECURITY=on MVIP_SECURITY_DIR="$work/security"
"$BUILD/deployment/pki/mvip-pki" init --dir "$MVIP_SECURITY_DIR" "$descriptor" --domain "$DOMAIN" >/dev/null
# bounds, not timings: three Open MCT pages load in 10-60 s each beside the loop
run_for=$((SECONDS_LIVE + 300))
"$BUILD/deployment/launcher/mvip-launch" "$descriptor" --domain "$DOMAIN" --run-for "$run_for" \
  --run-dir "$work/run" --security-dir "$MVIP_SECURITY_DIR" >"$work/launch.log" 2>&1 &
pids+=($!)
"$ground" serve --dds fast --domain "$DOMAIN" --port 0 --duration "$run_for" >"$work/serve.log" 2>&1 &
server=$!
pids+=($server)
url=$(url_in "$work/serve.log" 30)
for mode in levitate isolate; do
  "$ground" mode "$mode" --dds fast --domain "$DOMAIN" >>"$work/modes.log" 2>&1 ||
    { say "mode $mode failed: $(tail -3 "$work/modes.log")"; exit 1; }
done
say "isolating; $PAGES pages for $SECONDS_LIVE s"
live=$(node "$ROOT/ground/web/bench/web-pages-bench.mjs" "$url" "$PAGES" "$SECONDS_LIVE" "$server" "$(getconf CLK_TCK)")
"$ground" mode lock --dds fast --domain "$DOMAIN" >>"$work/modes.log" 2>&1 || true
for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
pids=()
echo "$live" >&2  # every page's figures, for the reader of the run
slow=$(grep -o '[0-9]* [a-z]* dropped to slow pages.*' "$work/serve.log" || echo "? dropped to slow pages")
say "$slow"
unset MVIP_SECURITY_DIR
export MVIP_SECURITY=off  # the archive server and tools below join no bus

# ---- 2. a 1 h historical query
synth="$BUILD/ground/archive/test/mvip-archive-synth"
"$synth" --write-archive "$work/hour.mvip" --count 180000 --spacing-us 20000 --topics mvip/platform_telemetry >/dev/null
"$ground" serve --archive "$work/hour.mvip" --port 0 --duration 300 >"$work/archive-serve.log" 2>&1 &
pids+=($!)
base=$(url_in "$work/archive-serve.log" 240) base=${base%%/?token=*}
query="$base/api/history?key=telemetry.pose%5B0%5D&start=0&end=1e15&size=1400"
times=()
for _ in 1 2 3 4 5; do times+=("$(curl -s -o "$work/history.json" -w '%{time_total}' "$query")"); done
# what the (identical) answers hold: count and span of the returned points
points=$(node -e 'const a=JSON.parse(require("fs").readFileSync(process.argv[1]));console.log(a.length, ((a[a.length-1].timestamp-a[0].timestamp)/1000).toFixed(0))' "$work/history.json")
history_max=$(printf '%s\n' "${times[@]}" | sort -g | tail -1)
history_median=$(printf '%s\n' "${times[@]}" | sort -g | sed -n 3p)

# ---- 3. export of about 1 GB
"$synth" --write-archive "$work/big.mvip" --count 2300000 --spacing-us 100 >/dev/null
bytes=$(stat -c %s "$work/big.mvip")
start_ns=$(date +%s%N)
"$BUILD/ground/archive/mvip-archive" export "$work/big.mvip" --mcap "$work/big.mcap" >/dev/null
export_s=$(( $(date +%s%N) - start_ns ))e-9
mcap_bytes=$(stat -c %s "$work/big.mcap")

section="$work/section.md"
node - "$live" "$history_median" "$history_max" "$points" "$bytes" "$export_s" "$mcap_bytes" "$slow" >"$work/rows.md" <<'JS'
const [live, hMed, hMax, points, bytes, exportS, mcapBytes, slow] = process.argv.slice(2);
const l = JSON.parse(live);
const v = (x, target, ok) => `${x} (target ${target}: ${ok ? "met" : "**not met**"})`;
const [n, span] = points.split(" ");
console.log("| measurement | figure |");
console.log("|---|---|");
console.log(`| ${l.pages} pages, ${l.seconds} s, point age on the page p50 / p99 / p99.9 / max | ${l.p50_ms} / ${v(l.p99_ms, "p99 <= 100 ms", l.p99_ms <= 100)} / ${l.p999_ms} / ${l.max_ms} ms |`);
console.log(`| of which writer -> the server's write of the message, p50 / p99 | ${l.server_p50_ms} / ${l.server_p99_ms} ms |`);
console.log(`| of which the server's write -> the page, p50 / p99 | ${l.after_p50_ms} / ${l.after_p99_ms} ms |`);
console.log(`| points per second per page; ${slow.replace(/^\?/, "unknown")} | ${l.per_page.map((p) => p.points_per_s.toFixed(0)).join(", ")} |`);
console.log(`| server CPU, % of one core | ${v(l.server_cpu_percent.toFixed(1), "< 10 %", l.server_cpu_percent < 10)} |`);
console.log(`| 1 h history query, one point thinned to 1,400 (${n} points over ${span} s), median / max of 5 | ${(+hMed).toFixed(3)} / ${v((+hMax).toFixed(3), "<= 1 s", +hMax <= 1)} s |`);
const mbs = bytes / 1e6 / exportS;
console.log(`| MCAP export of a ${(bytes / 1e9).toFixed(2)} GB archive (MCAP ${(mcapBytes / 1e9).toFixed(2)} GB) | ${(+exportS).toFixed(1)} s, ${v(mbs.toFixed(0) + " MB/s", ">= 100 MB/s", mbs >= 100)} |`);
JS
{
  echo "<!-- bench-web:begin (generated by ground/web/bench/run-web-bench.sh: do not edit by hand) -->"
  echo "Command: \`$command_line\`, commit \`$DOC_COMMIT\`$DOC_DIRTY, $started, $(nproc) CPUs, load average at start $load (1/5/15 min)."
  echo
  cat "$work/rows.md"
  echo "<!-- bench-web:end -->"
} >"$section"
[ "$DOCS" = 1 ] && doc_replace_section "$ROOT/docs/performance.md" bench-web "$section"
cat "$section"
