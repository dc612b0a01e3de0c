#!/usr/bin/env bash
# Line and branch coverage of lib/ (gcovr) from the unit, property and
# differential labels, in a GCC Debug build with --coverage (build/coverage;
# Debug, so the Debug checks and their death tests count too). Writes
# <build>/coverage/summary.json (gcovr's JSON summary, read by the main job's
# summary and report) and coverage.json (every line), then
# lib/results/coverage.md with `--results-file` (ci/coverage_report.py: the
# totals against the goals, and each uncovered line with the reason given in
# lib/coverage_reasons.json, or "no reason given").
#   bash ci/coverage.sh [--results-file lib/results/coverage.md]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_COVERAGE_BUILD_DIR:-$root/build/coverage}"
jobs="${TRANSFORMS_JOBS:-$(nproc)}"
results_file=""
if [ "${1:-}" = "--results-file" ]; then results_file="$2"; fi

bash "$root/ci/install-deps.sh"
bash "$root/ci/build.sh" "$build_dir" Debug -DCMAKE_CXX_FLAGS=--coverage \
  -DCMAKE_EXE_LINKER_FLAGS=--coverage -DTRANSFORMS_BUILD_MUTANTS=OFF
find "$build_dir" -name '*.gcda' -delete
ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" -L '^(unit|property|differential)$'
out="$build_dir/coverage"
mkdir -p "$out"
# Branches a compiler adds for exceptions it may throw (every call that can
# throw has one) and branches it proves unreachable are not the code's own.
gcovr --root "$root" --object-directory "$build_dir" --filter "$root/lib/src/" \
  --filter "$root/lib/include/" --exclude-throw-branches --exclude-unreachable-branches \
  --json-summary-pretty --json-summary "$out/summary.json" --json "$out/coverage.json" \
  --print-summary
python3 "$root/ci/coverage_report.py" --coverage "$out/coverage.json" --summary "$out/summary.json" \
  --reasons "$root/lib/coverage_reasons.json" --out "$out/coverage.md" \
  ${results_file:+--results-file "$results_file"}
