#!/usr/bin/env bash
# Proves the installed package works: `cmake --install` the Release build into
# a scratch prefix, then configure, build and run ci/consumer/ against it with
# find_package(transforms). Builds the Release tree first if it is missing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_BUILD_DIR:-$root/build/release}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  bash "$root/ci/build.sh" "$build_dir" Release
fi
cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
cmake -S "$root/ci/consumer" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build" >/dev/null
"$scratch/build/consumer"
