#!/usr/bin/env bash
# Configures and builds the project: ci/build.sh <build-dir> <build-type> [cmake args...]
# Between the two, ci/deps-check.sh proves the install list covers what the
# configured build uses.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$1"
build_type="$2"
shift 2
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "$@" >/dev/null
# Before building anything: would a fresh Debian 12 machine have all it uses?
bash "$root/ci/deps-check.sh" "$build_dir"
cmake --build "$build_dir" --parallel "${TRANSFORMS_JOBS:-$(nproc)}"
