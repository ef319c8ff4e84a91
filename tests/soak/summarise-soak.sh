#!/usr/bin/env bash
# summarise-soak.sh OUT [TICK_HZ]: the summary of a run-soak.sh output folder,
# as Markdown on stdout. Reads samples.tsv, platform.tsv, commands.tsv and
# events.json; a missing or empty input is named, never guessed.
set -euo pipefail
OUT="${1:?usage: summarise-soak.sh OUT [TICK_HZ]}"
HZ="${2:-$(getconf CLK_TCK)}"
for f in samples.tsv platform.tsv commands.tsv; do
  [ -s "$OUT/$f" ] || { echo "summarise-soak: $OUT/$f missing or empty" >&2; exit 2; }
done

count_events() {  # count_events CODE: Events of that code the ground recorder heard
  if [ -s "$OUT/events.json" ]; then jq --argjson c "$1" '[.[] | select(.data.code == $c)] | length' "$OUT/events.json"
  else echo "unknown (no events.json)"; fi
}

echo "| figure | value |"
echo "|---|---|"
awk -F'\t' 'NR > 1 { last = $1 } END { printf "| held (s) | %d |\n", last + 10 }' "$OUT/platform.tsv"
echo "| emergency locks (Event 400) | $(count_events 400) |"
echo "| components lost (Event 300) | $(count_events 300) |"
awk -F'\t' 'NR > 1 && $2 == "EMERGENCY_LOCKED" { n++ } END { printf "| status samples EMERGENCY_LOCKED | %d |\n", n }' "$OUT/platform.tsv"
awk -F'\t' 'NR > 1 { n++; if ($3 != 0) f++ } END { printf "| mode commands (failed) | %d (%d) |\n", n, f }' "$OUT/commands.tsv"
# Control's misses over the hold: the last sample against the first one.
awk -F'\t' 'NR > 1 && $3 != "" { if (!c0) { c0 = $3; m0 = $4 } c1 = $3; m1 = $4 }
  END { if (c1 > c0) printf "| control deadline misses / cycles | %d / %d = %.2e |\n", m1 - m0, c1 - c0, (m1 - m0) / (c1 - c0);
        else print "| control deadline misses / cycles | no control loop statistics heard |" }' "$OUT/platform.tsv"
awk -F'\t' 'NR > 1 && $5 != "" { if (first == "") first = $5; last = $5 }
  END { printf "| /dev/shm entries (first, last) | %s, %s |\n", first, last }' "$OUT/platform.tsv"

echo
echo "| process | CPU % (mean) | RSS first / last (kB) | RSS growth after warm-up (kB/h) | threads first / last | fds first / last |"
echo "|---|---|---|---|---|---|"
# CPU from the tick deltas; RSS growth is a least-squares slope over the
# samples after the first fifth of the run (start-up and discovery).
awk -F'\t' -v hz="$HZ" 'NR > 1 {
    key = $2; if (!(key in t0)) { order[++n] = key; t0[key] = $1; k0[key] = $4; r0[key] = $5; th0[key] = $6; f0[key] = $7 }
    t1[key] = $1; k1[key] = $4; r1[key] = $5; th1[key] = $6; f1[key] = $7
    rows[key] = rows[key] " " $1 ":" $5; if ($1 > tmax) tmax = $1 }
  END {
    total = 0
    for (i = 1; i <= n; i++) {
      key = order[i]; dt = t1[key] - t0[key]
      cpu = dt > 0 ? 100 * (k1[key] - k0[key]) / hz / dt : 0; total += cpu
      split(rows[key], pts, " "); sx = sy = sxx = sxy = m = 0
      for (j in pts) { split(pts[j], p, ":"); if (p[1] < tmax / 5) continue; m++; sx += p[1]; sy += p[2]; sxx += p[1] * p[1]; sxy += p[1] * p[2] }
      slope = (m > 1 && m * sxx - sx * sx > 0) ? (m * sxy - sx * sy) / (m * sxx - sx * sx) * 3600 : 0
      printf "| %s | %.1f | %d / %d | %.0f | %d / %d | %d / %d |\n", key, cpu, r0[key], r1[key], slope, th0[key], th1[key], f0[key], f1[key]
    }
    printf "| all | %.1f | | | | |\n", total
  }' "$OUT/samples.tsv"
