#!/usr/bin/env bash
# mvip-ground serve over HTTP, without a browser: static files, the API, and
# bad requests each answered with a status and a reason.
#   http_api_test.sh MVIP_GROUND ARCHIVE_TOOL_DIR OUT_DIR DOMAIN
set -euo pipefail
ground="$1" out="$3" domain="$4"
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT

# Starts `mvip-ground serve ARGS...` on a free port; sets BASE and TOKEN.
serve() {
  local log="$out/serve-$1.log"; shift
  "$ground" serve --port 0 --duration 60 "$@" >"$log" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do
    url=$(grep -o 'http://127.0.0.1:[0-9]*/?token=[0-9a-f]*' "$log" || true)
    [ -n "$url" ] && break
    sleep 0.1
  done
  [ -n "$url" ] || fail "no URL printed: $(cat "$log")"
  BASE="${url%%/?token=*}"; TOKEN="${url##*token=}"
}
# status BODY_FILE METHOD PATH [curl args...]: prints the HTTP status.
status() { local f="$1" m="$2" p="$3"; shift 3; curl -s --path-as-is -o "$f" -w '%{http_code}' -X "$m" "$@" "$BASE$p"; }
expect() { [ "$1" = "$2" ] || fail "$3: HTTP $1, expected $2 ($(cat "$out/body" 2>/dev/null))"; echo "ok   $3: $1"; }
contains() { grep -q "$1" "$out/body" || fail "$2: body lacks '$1': $(head -c 300 "$out/body")"; }

serve live --dds fast --domain "$domain"
expect "$(status "$out/body" GET /)" 200 "GET / (the Open MCT page)"; contains "openmct.start" "GET /"
expect "$(status "$out/body" GET /openmct/openmct.js)" 200 "GET /openmct/openmct.js (from node_modules)"
expect "$(status "$out/body" GET /app/../../CMakeLists.txt)" 400 "a path with .."
expect "$(status "$out/body" GET /etc/passwd)" 404 "a path outside app/ and openmct/"
expect "$(status "$out/body" GET /api/dictionary)" 200 "GET /api/dictionary"; contains '"telemetry.pose\[0\]"' "dictionary"
expect "$(status "$out/body" GET '/api/history?key=telemetry.pose%5B0%5D&start=0&end=1e15')" 200 "history of a known point"
expect "$(status "$out/body" GET '/api/history?key=nonsense&start=0&end=1')" 404 "history of an unknown point"
expect "$(status "$out/body" GET '/api/history?key=telemetry.pose%5B0%5D&start=yesterday&end=1')" 400 "history with a bad time"
expect "$(status "$out/body" DELETE /api/panel)" 405 "a method the server does not take"
expect "$(status "$out/body" POST /api/command -d '{"command":"LOCK"}')" 403 "a command without the token"; contains "token" "no token"
expect "$(status "$out/body" POST /api/command -H "X-MVIP-Token: wrong" -d '{"command":"LOCK"}')" 403 "a command with a wrong token"
expect "$(status "$out/body" POST /api/command -H "X-MVIP-Token: $TOKEN" -d 'junk')" 400 "a command that is not JSON"
expect "$(status "$out/body" POST /api/command -H "X-MVIP-Token: $TOKEN" -d '{"command":"HOVER"}')" 400 "an unknown command"; contains "LEVITATE" "unknown command"
# No flight system on this domain: the command is sent, nothing answers, and a
# second one meanwhile is refused rather than queued.
expect "$(status "$out/body" POST /api/command -H "X-MVIP-Token: $TOKEN" -d '{"command":"LOCK"}')" 202 "a valid command"
expect "$(status "$out/body" POST /api/command -H "X-MVIP-Token: $TOKEN" -d '{"command":"LOCK"}')" 409 "a command while one runs"
expect "$(status "$out/body" GET /api/panel)" 200 "GET /api/panel"; contains '"commanding":"busy"' "panel while a command runs"

echo "PASS"
