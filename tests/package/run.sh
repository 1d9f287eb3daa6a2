#!/usr/bin/env bash
# Install the library from build DIR into a temporary prefix and build and run a consumer of it.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
cmake -S tests/package -B "$prefix/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" > "$prefix/configure.log" 2>&1 \
  || { cat "$prefix/configure.log"; exit 1; }
cmake --build "$prefix/consumer-build" > /dev/null
"$prefix/consumer-build/consumer"
