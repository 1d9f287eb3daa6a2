#!/usr/bin/env bash
# Build every fuzz target with clang (libFuzzer + ASan + UBSan) and run each for a bounded time,
# starting from the data files of data/ as a seed corpus. Usage: bash fuzz/run.sh SECONDS
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
CXX=clang++ cmake -S fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo > build-fuzz.configure.log 2>&1 \
  || { cat build-fuzz.configure.log; exit 1; }
cmake --build build-fuzz -j "$(nproc)"
# The targets run side by side (each is single-threaded), each logging to its own file.
names=()
pids=()
for exe in build-fuzz/fuzz_*; do
  name=$(basename "$exe")
  corpus=build-fuzz/corpus/$name
  mkdir -p "$corpus"
  seeds=fuzz/seeds/$name
  [ -d "$seeds" ] && cp -n "$seeds"/* "$corpus"/ 2>/dev/null || true
  echo "fuzzing $name for ${seconds}s"
  "$exe" "$corpus" -max_total_time="$seconds" -print_final_stats=0 > "build-fuzz/log-$name.txt" 2>&1 &
  names+=("$name")
  pids+=($!)
done
status=0
for k in "${!pids[@]}"; do
  if wait "${pids[$k]}"; then
    tail -n 3 "build-fuzz/log-${names[$k]}.txt"
  else
    echo "== ${names[$k]} FAILED:"; tail -n 60 "build-fuzz/log-${names[$k]}.txt"; status=1
  fi
done
exit $status
