#!/usr/bin/env bash
# The two steps of the fuzz tests (tests/fuzz/CMakeLists.txt, docs/security.md "Fuzzing").
#   run_fuzz.sh build SOURCE BUILD CC CXX [LAUNCHER]
#       configure SOURCE with clang and MVIP_FUZZ=ON into BUILD, build the fuzzers (2 jobs)
#   run_fuzz.sh run FUZZER WORK SEEDS REGRESSIONS SECONDS
#       replay every input in REGRESSIONS, then fuzz for SECONDS from WORK/corpus
#       (new inputs land there) and SEEDS (read only); crashes in WORK/artifacts
set -euo pipefail

build() {
  local source=$1 build=$2 cc=$3 cxx=$4 launcher=${5:-}
  local start=$SECONDS
  # Configured once; after that the build regenerates itself when a CMakeLists.txt changes.
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$source" -B "$build" -G Ninja -DMVIP_FUZZ=ON -DMVIP_BUILD_BENCHMARKS=OFF \
    -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
    ${launcher:+-DCMAKE_C_COMPILER_LAUNCHER="$launcher" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} >/dev/null
  cmake --build "$build" --target mvip_fuzzers -j 2
  echo "fuzz build: $((SECONDS - start)) s (configure and build)"
}

run() {
  local fuzzer=$1 work=$2 seeds=$3 regressions=$4 seconds=$5
  mkdir -p "$work/corpus" "$work/artifacts" "$work/tmp"
  export TMPDIR="$work/tmp"  # the targets' scratch files stay in the build tree
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cd "$work"
  local inputs=()
  [ -d "$regressions" ] && mapfile -t inputs < <(find "$regressions" -type f | sort)
  if [ ${#inputs[@]} -gt 0 ]; then
    echo "replaying ${#inputs[@]} regression inputs of $regressions"
    "$fuzzer" -timeout=10 "${inputs[@]}"
  fi
  local dirs=("$work/corpus")
  [ -d "$seeds" ] && dirs+=("$seeds")
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "${dirs[@]}"
}

cmd=$1
shift
case "$cmd" in
  build) build "$@" ;;
  run) run "$@" ;;
  *) echo "run_fuzz.sh: unknown step '$cmd' (build | run)" >&2; exit 2 ;;
esac
