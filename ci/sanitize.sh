#!/usr/bin/env bash
# The second compiler and the sanitizers, in one build: clang-14 (Debian's,
# with libstdc++), the same warnings as errors as the GCC build, Debug (so the
# library's invariant asserts are on too), AddressSanitizer and
# UndefinedBehaviorSanitizer, in build/clang. Runs the unit, property,
# differential, demo and bench labels there; any sanitizer report aborts its
# test, which fails (ci/clang.sh: the compiler, sanitizers and options shared
# with ci/fuzz.sh). The hand-written mutation label is left out (it tests the
# tests, in Release); the bench label only proves the benchmarks run.
#
# The mutation suite's Debug + ASan/UBSan pass: the generated mutants of the
# CI sample that only this build can kill (Debug-only code, out-of-bounds
# mutants, and the batch code, whose bounds a Release run does not watch) are
# built here and must each be killed by the unit suites (death tests, ASan).
# Opt-in for now (TRANSFORMS_SANITIZE_MUTANTS=1): it was not yet run end to
# end in a fresh root, so .ci/run does not depend on it.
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
mutant_args=()
if [ "${TRANSFORMS_SANITIZE_MUTANTS:-0}" = 1 ]; then
debug_mutants="$(python3 -c '
import json, sys
c = json.load(open(sys.argv[1]))
sample = set(c["ci_sample"])
print(";".join(e["id"] for e in c["mutants"] if e["id"] in sample and
               (e.get("debug_only") or e.get("needs_sanitizer") or
                e["file"].startswith("lib/src/batch"))))' \
  "$root/mutants/catalog/generated.json")"
# (The later -D wins: the mutants are built here, those only.)
mutant_args=(-DTRANSFORMS_BUILD_MUTANTS=ON -DTRANSFORMS_MUTATION_GENERATED_IDS="$debug_mutants")
fi
bash "$root/ci/build.sh" "$build_dir" Debug "${clang_cmake_args[@]}" "${mutant_args[@]}"
ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" -L '^(unit|property|differential|demo|bench)$'

if [ "${TRANSFORMS_SANITIZE_MUTANTS:-0}" = 1 ]; then
  cmake --build "$build_dir" --target transforms_mutation_generated_all --parallel "$jobs"
  "$build_dir/mutants/mutation_driver" --manifest "$build_dir/mutants/manifest-generated.json" \
    --jobs "$jobs" --suites 'unit_*' --output-dir "$build_dir/mutants/results-debug"
fi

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
