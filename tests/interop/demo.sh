#!/usr/bin/env bash
# The cross-vendor demo: a Fast DDS writer and a Cyclone DDS reader, then the
# reverse, exchange a few samples of every MVIP message type over loopback;
# the reader prints each sample as it arrives and checks it bit for bit.
#   demo.sh BUILD_DIR [--domain N] [--type IdlTypeName]
set -euo pipefail
# Type by type on the plain bus (the wire format, what docs/interop.md is
# about); the secured crossing is tests/security (docs/security.md).
export MVIP_SECURITY=off
build=${1:?usage: demo.sh BUILD_DIR [--domain N] [--type IdlTypeName]}
shift
domain=${MVIP_DDS_DOMAIN:-5}
type=all
while [ $# -gt 0 ]; do
  case "$1" in
    --domain) domain=$2; shift 2 ;;
    --type) type=$2; shift 2 ;;
    *) echo "demo.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
peer="$build/tests/interop/interop_peer"
[ -x "$peer" ] || { echo "demo.sh: $peer not built (run ./mvip build)" >&2; exit 2; }

name() { [ "$1" = fast ] && echo "Fast DDS" || echo "Cyclone DDS"; }

crossing() {
  local w=$1 r=$2 out rc=0
  out=$(mktemp)
  sync=$(mktemp -d)
  echo "=== $(name "$w") writer  ->  $(name "$r") reader  (domain $domain, loopback only) ==="
  "$peer" --dds "$r" --role reader --type "$type" --case demo --demo --domain "$domain" --timeout-s 15 --sync-dir "$sync" >"$out" 2>&1 &
  local reader=$!
  "$peer" --dds "$w" --role writer --type "$type" --case demo --domain "$domain" --timeout-s 15 --sync-dir "$sync" >/dev/null 2>&1 &
  local writer=$!
  wait "$reader" || rc=$?
  wait "$writer" || rc=$?
  # Samples grouped by type (the types travel concurrently), then the verdicts.
  grep ' received ' "$out" | sort -s -t '{' -k1,1 || true
  grep -v ' received ' "$out" | sed 's/^/  /' || true
  rm -rf "$out" "$sync"
  [ $rc -eq 0 ] && echo "    every sample arrived bit-identical" || echo "    FAILED (exit $rc)"
  echo
  return $rc
}

status=0
crossing fast cyclone || status=1
crossing cyclone fast || status=1
exit $status
