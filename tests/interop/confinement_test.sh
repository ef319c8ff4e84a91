#!/usr/bin/env bash
# Network confinement, measured while participants of both stacks exchange
# every message type (Fast -> Cyclone on DOMAIN_A, Cyclone -> Fast on DOMAIN_B).
#
#   confinement_test.sh sockets PEER DOMAIN_A DOMAIN_B
#     every UDP socket of the Fast DDS processes (their /proc/PID/fd socket
#     inodes looked up in /proc/net/udp and udp6) is bound to 127.0.0.1.
#   confinement_test.sh capture PEER DOMAIN_A DOMAIN_B
#     a 5 s tcpdump on every non-loopback interface that is up sees zero RTPS
#     packets (UDP whose payload starts with "RTPS"), while the same capture
#     on lo sees the traffic (so the filter demonstrably matches RTPS).
#     Exits 77 (CTest SKIP_RETURN_CODE) when not root, without tcpdump, or
#     with no interface to watch.
set -u
mode=$1 peer=$2 da=$3 db=$4
SKIP=77
out=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$out"; }
trap cleanup EXIT

fail() { echo "FAIL: $*"; exit 1; }

# Starts both pairs; the readers linger so that the sockets can be sampled.
start_pairs() {
  local linger=$1
  mkdir -p "$out/sync_a" "$out/sync_b"
  "$peer" --dds cyclone --role reader --type all --domain "$da" --timeout-s 15 --sync-dir "$out/sync_a" --linger-s "$linger" >"$out/cyc_reader" 2>&1 &
  cyc_reader=$!
  "$peer" --dds fast --role writer --type all --domain "$da" --timeout-s 15 --sync-dir "$out/sync_a" >"$out/fast_writer" 2>&1 &
  fast_writer=$!
  "$peer" --dds fast --role reader --type all --domain "$db" --timeout-s 15 --sync-dir "$out/sync_b" --linger-s "$linger" >"$out/fast_reader" 2>&1 &
  fast_reader=$!
  "$peer" --dds cyclone --role writer --type all --domain "$db" --timeout-s 15 --sync-dir "$out/sync_b" >"$out/cyc_writer" 2>&1 &
  cyc_writer=$!
  pids+=("$cyc_reader" "$fast_writer" "$fast_reader" "$cyc_writer")
}

# Waits for the four peers; fails unless every one exchanged all its data.
check_pairs() {
  local rc=0 p
  for p in cyc_reader fast_writer fast_reader cyc_writer; do
    wait "${!p}" || { rc=1; echo "peer $p failed:"; sed 's/^/  /' "$out/$p"; }
  done
  [ $rc -eq 0 ] || fail "the participants did not exchange their data"
  echo "data exchanged: $(grep -c '^OK reader' "$out/cyc_reader") types Fast -> Cyclone," \
       "$(grep -c '^OK reader' "$out/fast_reader") types Cyclone -> Fast, all bit-identical"
}

# "local_address" (hex ip:port) of every UDP socket of process $1, one per line.
udp_sockets_of() {
  local inodes
  inodes=$(ls -l "/proc/$1/fd" 2>/dev/null | grep -o 'socket:\[[0-9]*\]' | tr -dc '0-9\n' | sort -u)
  [ -n "$inodes" ] || return 0
  awk -v list="$inodes" 'BEGIN { n = split(list, a, "\n"); for (i = 1; i <= n; i++) want[a[i]] = 1 }
       FNR > 1 && ($10 in want) { print FILENAME ": " $2 }' /proc/net/udp /proc/net/udp6
}

sockets_mode() {
  start_pairs 2
  sleep 1.0  # participants created, discovery under way, data flowing
  local fast_lines cyc_lines
  fast_lines=$( (udp_sockets_of "$fast_writer"; udp_sockets_of "$fast_reader") | sort -u)
  cyc_lines=$( (udp_sockets_of "$cyc_reader"; udp_sockets_of "$cyc_writer") | sort -u)
  check_pairs
  echo "Fast DDS UDP sockets:"; echo "$fast_lines" | sed 's/^/  /'
  echo "Cyclone DDS UDP sockets (for the record; Cyclone listens on 0.0.0.0):"; echo "$cyc_lines" | sed 's/^/  /'
  [ -n "$fast_lines" ] || fail "found no UDP socket of the Fast DDS processes (the check would prove nothing)"
  local bad
  bad=$(echo "$fast_lines" | grep -v '/proc/net/udp: 0100007F:' || true)
  [ -z "$bad" ] || fail "Fast DDS has sockets not bound to 127.0.0.1: $bad"
  echo "PASS: all $(echo "$fast_lines" | wc -l) Fast DDS UDP sockets are bound to 127.0.0.1"
}

capture_mode() {
  [ "$(id -u)" -eq 0 ] || { echo "SKIP: the capture needs root (tcpdump)"; exit $SKIP; }
  command -v tcpdump >/dev/null || { echo "SKIP: tcpdump is not installed"; exit $SKIP; }
  local ifaces=() i
  for i in $(ls /sys/class/net); do
    [ "$i" = lo ] && continue
    case "$(cat "/sys/class/net/$i/operstate" 2>/dev/null)" in up|unknown) ifaces+=("$i") ;; esac
  done
  [ ${#ifaces[@]} -gt 0 ] || { echo "SKIP: no non-loopback interface is up: nothing to watch"; exit $SKIP; }
  local filter='udp and ((ip and udp[8:4] = 0x52545053) or (ip6 and ip6[48:4] = 0x52545053))'
  for i in lo "${ifaces[@]}"; do
    timeout 5 tcpdump -i "$i" -nn -p -U -w "$out/$i.pcap" "$filter" 2>"$out/$i.log" &
    pids+=($!)
    eval "cap_$(echo "$i" | tr -c 'a-zA-Z0-9\n' _)=$!"
  done
  for _ in $(seq 1 40); do  # every capture listening before anything starts
    local ready=1
    for i in lo "${ifaces[@]}"; do grep -q 'listening on' "$out/$i.log" || ready=0; done
    [ $ready -eq 1 ] && break
    sleep 0.05
  done
  for i in lo "${ifaces[@]}"; do
    grep -q 'listening on' "$out/$i.log" || { echo "SKIP: cannot capture on $i: $(cat "$out/$i.log")"; exit $SKIP; }
  done
  start_pairs 0
  check_pairs
  wait  # the captures end at their 5 s timeout
  local count leaked=0
  for i in lo "${ifaces[@]}"; do
    count=$(tcpdump -r "$out/$i.pcap" -nn 2>/dev/null | wc -l)
    echo "RTPS packets captured on $i: $count"
    if [ "$i" = lo ]; then
      [ "$count" -gt 0 ] || fail "no RTPS seen even on lo: the capture does not work, so zero elsewhere proves nothing"
    elif [ "$count" -ne 0 ]; then
      leaked=1
      tcpdump -r "$out/$i.pcap" -nn 2>/dev/null | head -5
    fi
  done
  [ $leaked -eq 0 ] || fail "RTPS packets left loopback"
  echo "PASS: zero RTPS packets on ${ifaces[*]} while both stacks exchanged data over lo"
}

case "$mode" in
  sockets) sockets_mode ;;
  capture) capture_mode ;;
  *) echo "usage: $0 sockets|capture PEER DOMAIN_A DOMAIN_B" >&2; exit 2 ;;
esac
