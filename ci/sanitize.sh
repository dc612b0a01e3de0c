#!/usr/bin/env bash
# Builds the project again in its own folder under AddressSanitizer and
# UndefinedBehaviorSanitizer (Debug, so the library's invariant asserts are on
# too) and runs the tests. Any sanitizer report aborts its test, which fails.
# The mutation label is left out: it rebuilds the library a dozen times over
# and tests the tests, not the code; the bench label runs but only proves the
# benchmarks run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_SANITIZE_BUILD_DIR:-$root/build/sanitize}"

bash "$root/ci/install-deps.sh"
bash "$root/ci/build.sh" "$build_dir" Debug -DTRANSFORMS_SANITIZE=address,undefined -DTRANSFORMS_BUILD_MUTANTS=OFF
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build_dir" --output-on-failure --parallel "${TRANSFORMS_JOBS:-$(nproc)}" -LE mutation
