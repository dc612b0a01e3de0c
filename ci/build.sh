#!/usr/bin/env bash
# Configures and builds the project: ci/build.sh <build-dir> <build-type> [cmake args...]
# Between the two, ci/deps-check.sh proves the install list covers what the
# configured build uses. With TRANSFORMS_BUILD_LABELS=<ctest label regex> it
# builds only what the tests of those labels run (ci/label_targets.py), plus
# the targets named in TRANSFORMS_BUILD_TARGETS; otherwise everything.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$1"
build_type="$2"
shift 2
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "$@" >/dev/null
# Before building anything: would a fresh Debian 12 machine have all it uses?
bash "$root/ci/deps-check.sh" "$build_dir"
targets=()
if [ -n "${TRANSFORMS_BUILD_LABELS:-}" ]; then
  listed="$(python3 "$root/ci/label_targets.py" "$build_dir" "$TRANSFORMS_BUILD_LABELS")"
  mapfile -t targets <<<"$listed"
  # shellcheck disable=SC2206  # a list of target names, one a word
  targets+=(${TRANSFORMS_BUILD_TARGETS:-})
  echo "build: ${#targets[@]} targets for the labels $TRANSFORMS_BUILD_LABELS${TRANSFORMS_BUILD_TARGETS:+ and $TRANSFORMS_BUILD_TARGETS}"
  targets=(--target "${targets[@]}")
fi
cmake --build "$build_dir" --parallel "${TRANSFORMS_JOBS:-$(nproc)}" "${targets[@]}"
