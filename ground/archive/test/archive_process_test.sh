#!/usr/bin/env bash
# Process tests of the archive tools on DDS domain 17 (CMake runs them one
# at a time). Every process has a --duration or timeout bound.
#   archive_process_test.sh SCENARIO RECORD REPLAY ARCHIVE SYNTH
# replay_X_to_Y: the synthetic publisher on X is recorded by Y (archive A);
#   A is replayed on X while Y records again (B); diff A B must say identical.
# record_kill9: a recording killed with -9 verifies and holds every sample
#   up to its last reported commit.
# bad_files: missing, truncated, random and foreign-SQLite files give exit 2,
#   an error naming the file, and leave the file as it was.
set -u
scenario=$1 record=$2 replay=$3 archive=$4 synth=$5
domain=17
work=$(mktemp -d "${TMPDIR:-/tmp}/mvip_archive_${scenario}_XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL ($scenario): $*"; exit 1; }

start_recorder() {  # stack archive [extra args]
  local stack=$1 out=$2; shift 2
  "$record" --dds "$stack" --domain $domain --duration 40 -o "$out" --progress "$@" \
    >"$out.stdout" 2>"$out.stderr" &
  rec_pid=$!
  pids+=("$rec_pid")
}
stop_recorder() {  # archive
  kill -INT "$rec_pid"
  wait "$rec_pid" || fail "recorder exited $? ($(cat "$1.stderr"))"
  cat "$1.stdout"
  grep -q "dropped 0 " "$1.stdout" || fail "recorder dropped samples"
}
expect_samples() {  # archive count
  "$archive" verify "$1" || fail "verify $1"
  "$archive" info "$1" | grep -q "samples: $2\$" || fail "$1 does not hold $2 samples: $("$archive" info "$1")"
}

replay_between() {  # publisher/replay stack, recorder stack
  local a=$work/a.mvip b=$work/b.mvip
  start_recorder "$2" "$a"
  timeout 30 "$synth" --dds "$1" --domain $domain --period-ms 5 || fail "synthetic publisher"
  stop_recorder "$a"
  expect_samples "$a" 176
  start_recorder "$2" "$b"
  timeout 30 "$replay" "$a" --dds "$1" --domain $domain --rate 1 --wait-readers 8 || fail "replay"
  stop_recorder "$b"
  "$archive" diff "$a" "$b" || fail "archives differ"
}

record_kill9() {
  local a=$work/a.mvip
  start_recorder fast "$a"
  timeout 30 "$synth" --dds fast --domain $domain --period-ms 15 &
  local synth_pid=$!
  pids+=("$synth_pid")
  for _ in $(seq 100); do  # until a commit of 50+ samples is reported (bounded: 10 s)
    grep -Eq "committed ([5-9][0-9]|[1-9][0-9][0-9])" "$a.stderr" 2>/dev/null && break
    sleep 0.1
  done
  kill -KILL "$rec_pid"
  wait "$rec_pid" 2>/dev/null
  wait "$synth_pid"
  local committed
  committed=$(grep -o "committed [0-9]*" "$a.stderr" | tail -1 | cut -d' ' -f2)
  [ -n "$committed" ] || fail "no commit reported before the kill"
  "$archive" verify "$a" >"$work/verify.out" || fail "verify after kill -9: $(cat "$work/verify.out")"
  cat "$work/verify.out"
  grep -q "not closed cleanly" "$work/verify.out" || fail "verify did not notice the interrupted recording"
  local held
  held=$("$archive" info "$a" | sed -n 's/^  samples: //p')
  echo "committed before kill: $committed, in archive: $held"
  [ "$held" -ge "$committed" ] || fail "archive holds $held samples, $committed were committed"
}

expect_refusal() {  # file, command...
  local file=$1; shift
  local before after rc
  before=$(sha256sum "$file" 2>/dev/null || echo missing)
  "$@" >"$work/out" 2>"$work/err"
  rc=$?
  after=$(sha256sum "$file" 2>/dev/null || echo missing)
  [ $rc -eq 2 ] || fail "'$*' exited $rc, expected 2"
  grep -qF "$file" "$work/err" || fail "'$*' error does not name $file: $(cat "$work/err")"
  [ "$before" = "$after" ] || fail "'$*' changed $file"
  echo "refused as expected: $(cat "$work/err")"
}

bad_files() {
  local good=$work/good.mvip
  start_recorder fast "$good"
  sleep 1
  stop_recorder "$good"
  head -c 8192 /dev/urandom >"$work/random.mvip"
  head -c $(( $(stat -c %s "$good") / 2 + 100 )) "$good" >"$work/truncated.mvip"
  "$synth" --write-foreign-sqlite "$work/foreign.db" || fail "cannot make a foreign SQLite file"
  for f in "$work/missing.mvip" "$work/random.mvip" "$work/truncated.mvip" "$work/foreign.db"; do
    expect_refusal "$f" "$archive" info "$f"
    expect_refusal "$f" "$archive" verify "$f"
    expect_refusal "$f" "$archive" export "$f" --topic mvip/event --format json
    expect_refusal "$f" "$archive" diff "$good" "$f"
    expect_refusal "$f" "$replay" "$f" --dds fast --domain $domain
  done
  [ ! -e "$work/missing.mvip" ] || fail "a tool created the missing file"
  "$record" --dds fast --domain $domain --topics mvip/event,telemetry -o "$work/x.mvip" 2>"$work/err"
  [ $? -eq 2 ] && grep -q "valid topics are mvip/sensor_frame" "$work/err" || fail "unknown topic: $(cat "$work/err")"
  [ ! -e "$work/x.mvip" ] || fail "a refused recording created its file"
  "$record" --dds fast --domain $domain --duration 1 -o "$good" 2>"$work/err"
  [ $? -eq 2 ] && grep -q "already exists" "$work/err" || fail "overwrote an archive: $(cat "$work/err")"
}

case $scenario in
  replay_fast_to_cyclone) replay_between fast cyclone ;;
  replay_cyclone_to_fast) replay_between cyclone fast ;;
  record_kill9) record_kill9 ;;
  bad_files) bad_files ;;
  *) fail "unknown scenario" ;;
esac
echo "PASS ($scenario)"
