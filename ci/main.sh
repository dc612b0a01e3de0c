#!/usr/bin/env bash
# The README's main job: installs what is missing, builds (Release), runs the
# whole harness label by label (unit, property, differential, accuracy, mutation,
# mutation-generated, check, demo, bench, browser), measures lib/'s coverage
# (ci/coverage.sh, its own Debug build), runs transforms_check on our own
# library and the chapter's demo, writes its live figure, and ends with a
# summary a person can read at a glance (summary.txt) and the same as a page
# (report.html). Exits non-zero if any suite failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_BUILD_DIR:-$root/build/release}"
jobs="${TRANSFORMS_JOBS:-$(nproc)}"

bash "$root/ci/install-deps.sh"
bash "$root/ci/build.sh" "$build_dir" Release

harness="$build_dir/harness"
rm -rf "$harness"
mkdir -p "$harness"
suites="$harness/suites.tsv"
: >"$suites"
failed=0
for label in unit property differential accuracy mutation mutation-generated check demo bench browser; do
  log="$harness/ctest-$label.log"
  start=$(date +%s%N)
  status=PASS
  # -L takes a regular expression: anchor it, so "unit" is only "unit".
  if ! ctest --test-dir "$build_dir" -L "^${label}\$" --output-on-failure --parallel "$jobs" >"$log" 2>&1; then
    status=FAIL
    failed=1
  fi
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  seconds="$((ms / 1000)).$(( (ms % 1000) / 100 ))"
  # ctest's closing line: "100% tests passed, 0 tests failed out of 9"
  line=$(grep -E "tests passed, [0-9]+ tests? failed out of [0-9]+" "$log" | tail -n 1 || true)
  total=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$line")
  failures=$(sed -E 's/.*passed, ([0-9]+) tests? failed.*/\1/' <<<"$line")
  if [ -z "$line" ]; then total=0; failures=0; status=FAIL; failed=1; fi
  printf '%s\t%s\t%s\t%s\t%s\n' "$label" "$status" "$((total - failures))" "$total" "$seconds" >>"$suites"
  echo "main: $label: $status ($((total - failures))/$total), log $log"
  if [ "$status" = FAIL ]; then tail -n 30 "$log"; fi
done

# The chapter's demo, as a learner runs it: its picture and metrics land in
# $harness/demo.
"$build_dir/differential/demo/transforms_demo" --out "$harness/demo" | tee "$harness/demo.log" || failed=1

# The chapter's live figure next to the demo's outputs (the toolkit compiled
# to WebAssembly; the module exists when emcc was found at configure time,
# which CI requires).
if [ -f "$build_dir/differential/demo/web/transforms_live_module.js" ]; then
  "$build_dir/differential/demo/web/transforms_live_page" --out "$harness/demo/live.html" || failed=1
else
  echo "main: no WebAssembly module (emscripten's emcc missing): no live figure"
  if [ "${CI:-}" = true ]; then failed=1; fi
fi

# transforms_check on our own library through its C ABI (the shim), as a
# user would run it on theirs; its report joins the summary.
"$build_dir/differential/check/transforms_check" --lib "$build_dir/differential/check/libtransforms_check_toolkit.so" \
  --json "$harness/check.json" >"$harness/check.txt" || failed=1

# Line and branch coverage of lib/ from the unit, property and differential
# labels (build/coverage).
coverage_dir="${TRANSFORMS_COVERAGE_BUILD_DIR:-$root/build/coverage}"
TRANSFORMS_COVERAGE_BUILD_DIR="$coverage_dir" bash "$root/ci/coverage.sh" >"$harness/coverage.log" 2>&1 ||
  { echo "main: coverage FAILED, log $harness/coverage.log"; tail -n 30 "$harness/coverage.log"; failed=1; }

inputs=(--suites "$suites"
        --differential "$build_dir/differential/reports"
        --kill-matrix "$build_dir/mutants/results/kill_matrix.json"
        --generated-kill-matrix "$build_dir/mutants/results-generated/kill_matrix.json"
        --coverage "$coverage_dir/coverage/summary.json"
        --demo "$harness/demo/metrics.json")
"$build_dir/ci/transforms_harness_summary" "${inputs[@]}" --check "$harness/check.json" | tee "$harness/summary.txt" || failed=1
# The same numbers from the same files, as a page.
"$build_dir/ci/transforms_harness_report" "${inputs[@]}" --out "$harness/report.html" \
  --bench-plot "$root/bench/results/throughput-default.svg" --live-figure demo/live.html || failed=1

if [ "$failed" -ne 0 ]; then
  echo "main: some suite FAILED; logs in $harness"
  exit 1
fi
echo "main: every suite passed; summary in $harness/summary.txt, report $harness/report.html"
