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
# The mutation suite's Debug + ASan/UBSan pass: every generated mutant that
# only this build can kill (Debug-only code: a death test must fail; an out-of-
# bounds mutant: ASan must report), all of them, not only the CI sample's, and
# the sample's batch mutants (the batch code's bounds, which a Release run does
# not watch) and the realistic door mutants' sample (mutants/README.md; all 49
# with TRANSFORMS_SANITIZE_DOORS=all), built here and each run against every suite (unit, property,
# differential, the chapter signatures); the driver fails if one survives, or is
# killed other than its catalog entry's must_fail says. The property and
# differential suites run fewer cases there (TRANSFORMS_SANITIZE_MUTANT_CASES,
# _SAMPLES): the pass looks for what only this build sees (a sanitizer report,
# an abort, a bounds assertion), on every code path the suites reach; the
# numbers' strength is the Release pass's (mutants/results/generated.md).
# libstdc++'s bounds assertions are on too (_GLIBCXX_ASSERTIONS): an index past
# a std::span or std::array aborts, naming it, where ASan sees nothing because
# the bytes beyond belong to another live object (two generated mutants are
# killed only so). Only what the five labels run and the mutants are built
# (ci/build.sh with TRANSFORMS_BUILD_LABELS), not every target.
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
labels='^(unit|property|differential|demo|bench)$'
debug_mutants="$(python3 -c '
import json, sys
c = json.load(open(sys.argv[1]))
sample = set(c["ci_sample"])
# The realistic Debug door mutants: CI runs its sample of them, TRANSFORMS_SANITIZE_DOORS=all all.
doors = set(c.get("realistic", {}).get("debug", {}).get("ci_sample", []))
all_doors = sys.argv[2] == "all"
door = lambda e: e.get("operator", "").startswith("door-")
# (Not those killed only on valgrind'"'"'s CPU, the *_without_avx512 suites: valgrind
# cannot run an ASan build, so this manifest has no such suite.)
narrow = lambda e: any("_without_avx512/" in f for f in e.get("must_fail", []))
print(";".join(e["id"] for e in c["mutants"] if not narrow(e) and
               (not door(e) or all_doors or e["id"] in doors) and (
    e.get("debug_only") or e.get("needs_sanitizer") or
    (e["id"] in sample and e["file"].startswith("lib/src/batch")))))' \
  "$root/mutants/catalog/generated.json" "${TRANSFORMS_SANITIZE_DOORS:-sample}")"
# (The later -D wins: the mutants are built here, those only.)
TRANSFORMS_BUILD_LABELS="$labels" TRANSFORMS_BUILD_TARGETS="transforms_mutation_generated_all transforms_demo" \
  bash "$root/ci/build.sh" "$build_dir" Debug "${clang_cmake_args[@]}" \
  -DCMAKE_CXX_FLAGS=-D_GLIBCXX_ASSERTIONS \
  -DTRANSFORMS_BUILD_MUTANTS=ON -DTRANSFORMS_MUTATION_GENERATED_IDS="$debug_mutants"
ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" -L "$labels"
# (Leak checks off here: each of the death tests' children would run one at
# exit, 12 s against 4 s for unit_debug_abort_test alone; the library holds no
# owning pointer a mutant could leak, and the ctest run above checks leaks.)
# Each property suite's cases and each differential suite's random samples,
# beside its fixed hard cases, in that pass (the defaults: 10000 and 50000).
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  TRANSFORMS_PROPERTY_CASES="${TRANSFORMS_SANITIZE_MUTANT_CASES:-200}" \
  TRANSFORMS_DIFF_SAMPLES="${TRANSFORMS_SANITIZE_MUTANT_SAMPLES:-1000}" \
  "$build_dir/mutants/mutation_driver" --manifest "$build_dir/mutants/manifest-generated.json" \
  --jobs "$jobs" --output-dir "$build_dir/mutants/results-debug" ${TRANSFORMS_SANITIZE_RESULTS_FILE:+--results-file "$TRANSFORMS_SANITIZE_RESULTS_FILE"}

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
