#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root from the repository root):
#   bash scripts/wp.sh reproduce [reproduce options]   install, build, run the main job (report/)
#   bash scripts/wp.sh test                            install, build, run every test
# Each step is idempotent: packages already installed and builds up to date are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_PACKAGES=(g++ make cmake git ca-certificates libeigen3-dev libgsl-dev libboost-dev libceres-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib)
TEST_PACKAGES=(clang libclang-rt-14-dev python3-vtk9)
JOBS=$(nproc)
phase() { echo "== [$(date -u +%T)] $*"; }  # a timestamped step of the log

install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    phase "installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {  # build DIR [cmake options]
  local dir=$1; shift
  phase "building $dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
  cmake --build "$dir" -j "$JOBS"
}

run_tests() {
  build build
  phase "tests (Release)"
  ctest --test-dir build --output-on-failure -j "$JOBS"
  phase "tests (AddressSanitizer + UndefinedBehaviorSanitizer)"
  build build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWP_SANITIZE=ON -DWP_BUILD_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 WP_SANITIZED=1 \
    ctest --test-dir build-asan --output-on-failure -j "$JOBS"
  phase "fuzzing the parsers (bounded)"
  bash fuzz/run.sh "${WP_FUZZ_SECONDS:-30}"
  phase "find_package(wetparticles) from another project"
  bash tests/package/run.sh build
  phase "final: every test suite"
  ctest --test-dir build -j "$JOBS"
  phase "done"
}

case "${1:-}" in
  reproduce)
    shift
    install_packages "${BUILD_PACKAGES[@]}"
    build build
    ./build/bin/wetparticles reproduce --jobs "$JOBS" "$@"  # a --jobs in "$@" comes later and wins
    ;;
  test)
    install_packages "${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    run_tests
    ;;
  *)
    echo "usage: bash scripts/wp.sh reproduce [options] | test" >&2
    exit 2
    ;;
esac
