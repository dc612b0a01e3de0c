#!/usr/bin/env bash
# Line and branch coverage of lib/ (gcovr) from the unit, property and
# differential labels, in a GCC Debug build with --coverage (build/coverage;
# Debug, so the Debug checks and their death tests count too). Builds only the
# targets those labels' tests run (ci/label_targets.py). Writes
# <build>/coverage/summary.json (gcovr's JSON summary, read by the main job's
# summary and report), coverage.json (every line) and coverage.html, then the
# results file (ci/coverage_report.py: the totals against the goals, with and
# without gcovr's branch filters, and each uncovered line and branch with its
# reason from lib/coverage_reasons.json). Fails when an uncovered line or
# branch has no reason there, or a reason matches nothing.
#   bash ci/coverage.sh [--results-file lib/results/coverage.md]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_COVERAGE_BUILD_DIR:-$root/build/coverage}"
jobs="${TRANSFORMS_JOBS:-$(nproc)}"
labels='^(unit|property|differential)$'
results_file=""
if [ "${1:-}" = "--results-file" ]; then results_file="$2"; fi

start=$(date +%s)
bash "$root/ci/install-deps.sh"
# -fprofile-update=atomic: differential_run's worker threads run the toolkit
# concurrently, and plain counter increments race: lost updates made gcov
# derive a negative branch count (check_unit_quaternion, "taken -105"), which
# gcovr refuses to parse, so the main job failed at random.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  "-DCMAKE_CXX_FLAGS=--coverage -fprofile-update=atomic" \
  -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_SHARED_LINKER_FLAGS=--coverage \
  -DTRANSFORMS_BUILD_MUTANTS=OFF >/dev/null
bash "$root/ci/deps-check.sh" "$build_dir"
mapfile -t targets < <(python3 "$root/ci/label_targets.py" "$build_dir" "$labels")
cmake --build "$build_dir" --parallel "$jobs" --target "${targets[@]}"
built=$(date +%s)
find "$build_dir" -name '*.gcda' -delete
ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" -L "$labels"
ran=$(date +%s)
out="$build_dir/coverage"
mkdir -p "$out"
common=(--root "$root" --object-directory "$build_dir" --exclude-directories "$build_dir/CMakeFiles"
        --filter "$root/lib/src/" --filter "$root/lib/include/")
# The unfiltered figures (every branch GCC emits), for the record. (Not in
# parallel with the run below: gcov's .gcov files of the two would collide.)
gcovr "${common[@]}" --json-summary "$out/summary-unfiltered.json"
# Branches GCC adds for the exceptions a call may throw (every call into
# anything not noexcept has one) and branches it proves unreachable are not
# the code's own decisions: excluded (gcovr's standard filters).
gcovr "${common[@]}" --exclude-throw-branches --exclude-unreachable-branches \
  --json-summary-pretty --json-summary "$out/summary.json" --json "$out/coverage.json" \
  --html-details "$out/coverage.html" --print-summary
python3 "$root/ci/coverage_report.py" --coverage "$out/coverage.json" --summary "$out/summary.json" \
  --unfiltered-summary "$out/summary-unfiltered.json" \
  --reasons "$root/lib/coverage_reasons.json" --out "$out/coverage.md" \
  --seconds "build $((built - start)), tests $((ran - built)), gcovr $(($(date +%s) - ran))" \
  ${results_file:+--results-file "$results_file"}
