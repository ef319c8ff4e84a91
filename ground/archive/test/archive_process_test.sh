#!/usr/bin/env bash
# Process tests of the archive tools on DDS domain 17 (CMake runs them one
# at a time). Every process has a --duration or timeout bound.
#   archive_process_test.sh SCENARIO RECORD REPLAY ARCHIVE SYNTH
# replay_X_to_Y: the synthetic publisher on X is recorded by Y (archive A);
#   A is replayed on X while Y records again (B); diff A B must say identical.
# record_kill9: a recording killed with -9 verifies, holds every sample
#   up to its last reported commit, and lost at most the last second.
# record_disk_full: the file system fills up under a recording: exit 2 with
#   an error naming the archive, and the archive verifies with every sample
#   committed before (a tmpfs in a mount namespace of the test's own: root).
# record_read_only: a read-only folder: exit 2 naming the archive and the
#   folder, nothing created, an archive already there untouched and readable.
# bad_files: missing, truncated, random and foreign-SQLite files give exit 2,
#   an error naming the file, and leave the file as it was.
set -u
scenario=$1 record=$2 replay=$3 archive=$4 synth=$5
# The file-system scenarios mount in a mount namespace of their own, so
# nothing they mount is seen outside or outlives them; exit 77 (skipped)
# where that is not permitted.
case $scenario in
  record_disk_full|record_read_only)
    if [ -z "${MVIP_ARCHIVE_TEST_MOUNT_NS:-}" ]; then
      MVIP_ARCHIVE_TEST_MOUNT_NS=1 exec unshare --mount --propagation private "$0" "$@"
      echo "SKIP ($scenario): cannot make a mount namespace (unshare -m needs root)"; exit 77
    fi ;;
esac
domain=17
work=$(mktemp -d "${TMPDIR:-/tmp}/mvip_archive_${scenario}_XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
  for m in "$work/small" "$work/ro"; do mountpoint -q "$m" 2>/dev/null && umount "$m"; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL ($scenario): $*"; exit 1; }

log_of() { echo "$work/$(basename "$1")"; }  # archive: its recorder's .stdout/.stderr, never beside it

start_recorder() {  # stack archive [extra args]
  local stack=$1 out=$2; shift 2
  "$record" --dds "$stack" --domain $domain --duration 40 -o "$out" --progress "$@" \
    >"$(log_of "$out").stdout" 2>"$(log_of "$out").stderr" &
  rec_pid=$!
  pids+=("$rec_pid")
}
stop_recorder() {  # archive
  kill -INT "$rec_pid"
  wait "$rec_pid" || fail "recorder exited $? ($(cat "$(log_of "$1").stderr"))"
  cat "$(log_of "$1").stdout"
  grep -q "dropped 0 " "$(log_of "$1").stdout" || fail "recorder dropped samples"
}
expect_samples() {  # archive count
  "$archive" verify "$1" || fail "verify $1"
  "$archive" info "$1" | grep -q "samples: $2\$" || fail "$1 does not hold $2 samples: $("$archive" info "$1")"
}

# Runs a publisher with --start-paused and starts it once the recorder of
# `archive` matched one writer per topic it records: the two-sided match
# that the publisher alone cannot see (docs/interop.md). Bounded: 20 s.
publish_when_recorder_matched() {  # archive publisher [args]
  local log
  log=$(log_of "$1"); shift
  local go=$work/go
  rm -f "$go" && mkfifo "$go"
  exec 3<>"$go"
  timeout 30 "$@" --start-paused <"$go" &
  local publisher=$!
  pids+=("$publisher")
  local topics="" matched=""
  for _ in $(seq 200); do
    topics=$(sed -n 's/^mvip-record: recording \([0-9]*\) topics.*/\1/p' "$log.stdout")
    matched=$(sed -n 's/^matched writers //p' "$log.stderr" | tail -1)
    [ -n "$topics" ] && [ "$matched" = "$topics" ] && break
    sleep 0.1
  done
  [ -n "$topics" ] && [ "$matched" = "$topics" ] || fail "the recorder matched ${matched:-no} writers of ${topics:-?} topics"
  echo go >&3
  exec 3>&-
  wait "$publisher"
}

replay_between() {  # publisher/replay stack, recorder stack
  local a=$work/a.mvip b=$work/b.mvip
  start_recorder "$2" "$a"
  publish_when_recorder_matched "$a" "$synth" --dds "$1" --domain $domain --period-ms 5 || fail "synthetic publisher"
  stop_recorder "$a"
  # The synthetic publisher writes 16 samples of every type (interop::kValueSamples)
  # and the recorder records every topic of the catalogue.
  local topics
  topics=$(sed -n 's/^mvip-record: recording \([0-9]*\) topics.*/\1/p' "$(log_of "$a").stdout")
  [ -n "$topics" ] || fail "the recorder did not say how many topics it records"
  expect_samples "$a" $((topics * 16))
  start_recorder "$2" "$b"
  publish_when_recorder_matched "$b" "$replay" "$a" --dds "$1" --domain $domain --rate 1 --wait-readers 8 || fail "replay"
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
    grep -Eq "committed ([5-9][0-9]|[1-9][0-9][0-9])" "$(log_of "$a").stderr" 2>/dev/null && break
    sleep 0.1
  done
  local killed_ns
  killed_ns=$(date +%s%N)
  kill -KILL "$rec_pid"
  wait "$rec_pid" 2>/dev/null
  wait "$synth_pid"
  local committed
  committed=$(committed_count "$a")
  [ -n "$committed" ] || fail "no commit reported before the kill"
  "$archive" verify "$a" >"$work/verify.out" || fail "verify after kill -9: $(cat "$work/verify.out")"
  cat "$work/verify.out"
  grep -q "not closed cleanly" "$work/verify.out" || fail "verify did not notice the interrupted recording"
  local held
  held=$("$archive" info "$a" | sed -n 's/^  samples: //p')
  echo "committed before kill: $committed, in archive: $held"
  [ "$held" -ge "$committed" ] || fail "archive holds $held samples, $committed were committed"
  # The publisher was sending every 15 ms up to the kill: what is lost is
  # what arrived after the last commit, at most a second (the commit cadence
  # is 200 ms, docs/archive.md).
  local last_ns lost_ms
  last_ns=$(sqlite3 -readonly "$a" "SELECT MAX(receive_ns) FROM samples")
  lost_ms=$(( (killed_ns - last_ns) / 1000000 ))
  echo "newest sample in the archive received $lost_ms ms before the kill"
  [ "$lost_ms" -le 1000 ] || fail "the kill lost the last $lost_ms ms (more than a second)"
}

committed_count() {  # archive: the last commit the recorder reported
  grep -o "^committed [0-9]*" "$(log_of "$1").stderr" | tail -1 | cut -d' ' -f2
}

wait_for_commit() {  # archive minimum: until a commit of at least `minimum` is reported (bounded: 10 s)
  for _ in $(seq 100); do
    local n
    n=$(committed_count "$1")
    [ -n "$n" ] && [ "$n" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "no commit of $2 samples reported: $(cat "$(log_of "$1").stderr")"
}

wait_for_exit() {  # pid seconds: the exit status, or fail after the bound
  for _ in $(seq $(( $2 * 10 ))); do
    kill -0 "$1" 2>/dev/null || { wait "$1"; return $?; }
    sleep 0.1
  done
  fail "pid $1 still running after $2 s"
}

record_disk_full() {
  local small=$work/small a=$work/small/a.mvip
  mkdir "$small"
  mount -t tmpfs -o size=4m tmpfs "$small" || { echo "SKIP: cannot mount a tmpfs"; exit 77; }
  start_recorder fast "$a"
  timeout 30 "$synth" --dds fast --domain $domain --period-ms 15 &
  pids+=("$!")
  wait_for_commit "$a" 20
  dd if=/dev/zero of="$small/fill" bs=4k 2>/dev/null  # fills it up: ENOSPC ends dd
  local rc
  wait_for_exit "$rec_pid" 20
  rc=$?
  cat "$(log_of "$a").stderr"
  [ "$rc" -eq 2 ] || fail "recorder on a full disk exited $rc, expected 2"
  grep -q "mvip-record: error: archive $a: .*database or disk is full" "$(log_of "$a").stderr" \
    || fail "the error does not name the archive and the full disk"
  local committed held
  committed=$(committed_count "$a")
  "$archive" verify "$a" >"$work/verify.out" || fail "verify on the full disk: $(cat "$work/verify.out")"
  cat "$work/verify.out"
  held=$("$archive" info "$a" | sed -n 's/^  samples: //p')
  echo "committed before the disk was full: $committed, in archive: $held"
  [ "$held" -ge "$committed" ] || fail "archive holds $held samples, $committed were committed"
}

record_read_only() {
  local folder=$work/ro
  mkdir "$folder"
  start_recorder fast "$folder/good.mvip"
  sleep 1
  stop_recorder "$folder/good.mvip"
  mount --bind "$folder" "$folder" && mount -o remount,bind,ro "$folder" \
    || { echo "SKIP: cannot make a read-only bind mount"; exit 77; }
  local before
  before=$(sha256sum "$folder/good.mvip")
  "$record" --dds fast --domain $domain --duration 5 -o "$folder/new.mvip" >"$work/out" 2>"$work/err"
  local rc=$?
  cat "$work/err"
  [ $rc -eq 2 ] || fail "recorder into a read-only folder exited $rc, expected 2"
  grep -q "archive $folder/new.mvip: cannot create it: folder $folder is not writable (Read-only file system)" \
    "$work/err" || fail "the error does not name the archive, the folder and the cause"
  [ ! -e "$folder/new.mvip" ] || fail "a file appeared in the read-only folder"
  "$archive" verify "$folder/good.mvip" || fail "the archive already there does not verify"
  [ "$before" = "$(sha256sum "$folder/good.mvip")" ] || fail "the archive already there changed"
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
  record_disk_full) record_disk_full ;;
  record_read_only) record_read_only ;;
  bad_files) bad_files ;;
  *) fail "unknown scenario" ;;
esac
echo "PASS ($scenario)"
