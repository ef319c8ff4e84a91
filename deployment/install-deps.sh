#!/usr/bin/env bash
# Installs every Debian package the project needs to build, test and run.
# Idempotent: packages already present are left alone, and apt is only asked
# to update its lists when something is actually missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  # DDS stacks and their IDL generators
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  # iceoryx's RouDi daemon (iox-roudi): Cyclone DDS shared memory, started by
  # mvip-launch for a partition with shared_memory: true (Debian's libddsc links iceoryx)
  iceoryx
  # maths, config, CLI, logging, JSON, archive
  libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libsqlite3-dev sqlite3 zlib1g-dev
  # the web console (ground/web): its server (Boost.Beast), Node.js for the npm
  # packages pinned by ground/web/package-lock.json, the browser its tests drive,
  # curl for the server's HTTP tests
  libboost-dev nodejs chromium curl
  # DDS Security: the bus checks identity files and mvip-pki makes them with libcrypto
  libssl-dev openssl
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  # fuzzing (tests/fuzz): clang 14 and its libFuzzer / sanitizer runtimes (libclang_rt.fuzzer)
  clang libclang-rt-14-dev
  # verification and loop-benchmark plots (PNG), namespace tests, network checks
  gnuplot-nox iproute2 procps tmux tcpdump
  # soak and hold benchmarks (tests/soak): status parsing, a core kept busy
  jq stress-ng
  # the host's own wake-up latency (cyclictest, tests/latency/run-host-floor.sh)
  rt-tests
)

# The npm packages of ground/web, exactly as its package-lock.json pins them;
# reinstalled only when the lock file is newer than the installed tree.
install_npm_packages() {
  local web
  web="$(cd "$(dirname "${BASH_SOURCE[0]}")/../ground/web" && pwd)"
  if ! command -v npm >/dev/null; then
    echo "install-deps: nodejs has no npm; installing Debian's npm"
    $SUDO apt-get install -y -qq --no-install-recommends npm
  fi
  if [ -f "$web/node_modules/.package-lock.json" ] && [ "$web/node_modules/.package-lock.json" -nt "$web/package-lock.json" ]; then
    echo "install-deps: npm packages of ground/web present"
    return
  fi
  echo "install-deps: npm ci in ground/web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
}

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "install-deps: done"
fi
install_npm_packages
