#!/usr/bin/env bash
# The second compiler and the sanitizers, in one build: clang-14 (Debian's,
# with libstdc++), the same warnings as errors as the GCC build, Debug (so the
# library's invariant asserts are on too), AddressSanitizer and
# UndefinedBehaviorSanitizer, in build/clang. Runs the unit, property,
# differential, demo and bench labels there; any sanitizer report aborts its
# test, which fails (ci/clang.sh: the compiler, sanitizers and options shared
# with ci/fuzz.sh). The mutation label is left out; the bench label only proves
# the benchmarks run.
#
# Then the demo's --smoke metrics.json of this build must be byte-identical to
# the GCC Release build's ($TRANSFORMS_BUILD_DIR, default build/release, as
# ci/test.sh leaves it; its demo is brought up to date first).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/clang.sh"  # root, clang_cmake_args, clang_prepare
build_dir="${TRANSFORMS_SANITIZE_BUILD_DIR:-$root/build/clang}"
gcc_dir="${TRANSFORMS_BUILD_DIR:-$root/build/release}"
jobs="${TRANSFORMS_JOBS:-$(nproc)}"

clang_prepare strict_string_checks=1
bash "$root/ci/build.sh" "$build_dir" Debug "${clang_cmake_args[@]}"
ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" -L '^(unit|property|differential|demo|bench)$'

if [ -f "$gcc_dir/build.ninja" ]; then
  cmake --build "$gcc_dir" --target transforms_demo >/dev/null
else
  bash "$root/ci/build.sh" "$gcc_dir" Release
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
"$gcc_dir/differential/demo/transforms_demo" --smoke --no-svg --out "$scratch/gcc" >/dev/null
"$build_dir/differential/demo/transforms_demo" --smoke --no-svg --out "$scratch/clang" >/dev/null
if ! cmp "$scratch/gcc/metrics.json" "$scratch/clang/metrics.json"; then
  diff "$scratch/gcc/metrics.json" "$scratch/clang/metrics.json" >&2 || true
  echo "sanitize: the demo's --smoke metrics.json differs between GCC ($gcc_dir) and clang ($build_dir)" >&2
  exit 1
fi
echo "sanitize: the demo's --smoke metrics.json is byte-identical between GCC and clang-14"
