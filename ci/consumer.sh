#!/usr/bin/env bash
# Proves the installed package works: `cmake --install` the Release build and
# a Debug build of the library into one scratch prefix, then configure, build
# and run ci/consumer/ against it with find_package(transforms), once as a
# Release and once as a Debug project. Each must link its own configuration:
# the Debug consumer's library aborts on a non-unit quaternion (checks on),
# the Release one's does not. In the Release project, transforms_add_check's
# test (the installed transforms_check on the installed toolkit's C ABI shim)
# must pass. Builds the Release tree first if it is missing; the Debug
# library (no harness) is built in build/consumer-debug.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_BUILD_DIR:-$root/build/release}"
debug_dir="${TRANSFORMS_CONSUMER_DEBUG_DIR:-$root/build/consumer-debug}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  bash "$root/ci/build.sh" "$build_dir" Release
fi
bash "$root/ci/build.sh" "$debug_dir" Debug -DTRANSFORMS_BUILD_HARNESS=OFF >/dev/null
cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
cmake --install "$debug_dir" --prefix "$scratch/prefix" >/dev/null
for config in release debug; do
  if [ ! -f "$scratch/prefix/lib/cmake/transforms/transformsTargets-$config.cmake" ]; then
    echo "consumer.sh: after installing both, transformsTargets-$config.cmake is missing" >&2
    exit 1
  fi
done

for config in Release Debug; do
  cmake -S "$root/ci/consumer" -B "$scratch/build-$config" -G Ninja -DCMAKE_BUILD_TYPE=$config \
    -DCMAKE_PREFIX_PATH="$scratch/prefix" >"$scratch/configure-$config.log" 2>&1
  if grep -q "has no Debug configuration" "$scratch/configure-$config.log"; then
    echo "consumer.sh: $config consumer did not find the installed Debug configuration" >&2
    exit 1
  fi
  cmake --build "$scratch/build-$config" >/dev/null
  "$scratch/build-$config/consumer"
  status=0
  "$scratch/build-$config/consumer" --non-unit >"$scratch/non-unit.out" 2>"$scratch/non-unit.err" || status=$?
  if [ "$config" = Debug ]; then
    if [ "$status" -eq 0 ] || ! grep -q "quat_to_matrix requires a unit quaternion" "$scratch/non-unit.err"; then
      echo "consumer.sh: the Debug consumer linked a library without Debug checks" >&2
      exit 1
    fi
    echo "consumer: Debug build linked the Debug library (checks on: $(head -c 60 "$scratch/non-unit.err")...)"
  else
    if [ "$status" -ne 0 ]; then
      echo "consumer.sh: the Release consumer linked a library with Debug checks" >&2
      exit 1
    fi
    echo "consumer: Release build linked the Release library (checks off)"
    # transforms_add_check() from the package: transforms_check on the
    # installed toolkit's C ABI shim must call it correct.
    if ! ctest --test-dir "$scratch/build-$config" -R '^consumer_check$' -V \
      >"$scratch/check.log" 2>&1 || ! grep -q "tests failed out of 1$" "$scratch/check.log"; then
      cat "$scratch/check.log"
      echo "consumer.sh: transforms_add_check's test did not pass on the installed toolkit" >&2
      exit 1
    fi
    echo "consumer: transforms_add_check ran the installed transforms_check: $(grep -m1 -o 'diagnosis: .*' "$scratch/check.log" || true)"
    # A copied atlas adapter (MuJoCo's glue) passes; with its deriv_world
    # mistake compiled in, the checker names the convention it breaks.
    if ! ctest --test-dir "$scratch/build-$config" -R '^consumer_glue' >"$scratch/glue.log" 2>&1; then
      cat "$scratch/glue.log"
      echo "consumer.sh: the copied atlas adapter's checks did not pass" >&2
      exit 1
    fi
    echo "consumer: a copied atlas adapter checked with transforms_add_check: $(grep -c 'Passed' "$scratch/glue.log") of 2 as expected"
  fi
done
