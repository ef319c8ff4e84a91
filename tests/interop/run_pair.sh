#!/usr/bin/env bash
# Runs one interop check: an interop_peer reader and writer as separate
# processes on one domain; passes when both exit 0.
#   run_pair.sh PEER WRITER_STACK READER_STACK TYPE CASE DOMAIN TIMEOUT_S [reader options...]
# The reader starts first, except in the late-join case, where it starts
# only after the writer reported that everything is written. Each peer has
# its own watchdog at TIMEOUT_S; `timeout` here is the backstop.
set -u
[ $# -ge 7 ] || { echo "usage: $0 PEER WRITER_STACK READER_STACK TYPE CASE DOMAIN TIMEOUT_S [reader options...]" >&2; exit 2; }
peer=$1 ws=$2 rs=$3 type=$4 kase=$5 domain=$6 t=$7
shift 7
out=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$out"; }
trap cleanup EXIT
mkdir "$out/sync"
common=(--type "$type" --case "$kase" --domain "$domain" --timeout-s "$t" --sync-dir "$out/sync")
bound=$((${t%.*} + 2))

start_writer() {
  timeout -k 1 "$bound" "$peer" --dds "$ws" --role writer "${common[@]}" >"$out/writer" 2>&1 &
  wpid=$!; pids+=("$wpid")
}
start_reader() {
  timeout -k 1 "$bound" "$peer" --dds "$rs" --role reader "${common[@]}" "$@" >"$out/reader" 2>&1 &
  rpid=$!; pids+=("$rpid")
}

if [ "$kase" = late-join ]; then
  start_writer
  for _ in $(seq 1 $((${t%.*} * 20))); do
    grep -q '^WRITTEN' "$out/writer" 2>/dev/null && break
    kill -0 "$wpid" 2>/dev/null || break
    sleep 0.05
  done
  sleep 0.3  # the reader is now late by any measure
  start_reader "$@"
else
  start_reader "$@"
  start_writer
fi
wait "$rpid"; rrc=$?
wait "$wpid"; wrc=$?
sed "s/^/[reader $rs] /" "$out/reader"
sed "s/^/[writer $ws] /" "$out/writer"
echo "run_pair: $type $kase $ws -> $rs (domain $domain): reader exit $rrc, writer exit $wrc"
[ "$rrc" -eq 0 ] && [ "$wrc" -eq 0 ]
