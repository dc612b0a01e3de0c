#!/bin/sh
# ci/bench.sh: measure the rotation benchmarks and write the report.
#
#   ci/bench.sh [--quick] [--builds "default native"] [--out DIR]
#
# For each build: configure it if it has no CMake cache yet, build
# bench_rotation and bench_report, run the benchmark, then write to DIR
# (default bench/results):
#   bench-<build>.json       Google Benchmark's JSON: the aggregates (median, cv, ...)
#                            of each benchmark, not every repetition
#                            (--benchmark_report_aggregates_only)
#   ratios-<build>.md        the tables: scalar twins, per pair, N = 256, crossovers, kernels, goals, sweep
#   throughput-<build>.svg   throughput against N (log-log), the crossovers marked
#   roofline-<build>.svg     the batch paths against N with the machine's two
#                            limits (peak arithmetic, triad bandwidth) drawn
#   peer-accuracy.md         (default build only) what a faster peer gives up:
#                            bench_peer_accuracy's errors, ours and the peer's
# Builds: "default" (build-bench, Release -O3) and "native" (build-bench-native,
# Release -O3 -DTRANSFORMS_NATIVE=ON, i.e. -march=native).
#
# Options:
#   --quick          one short repetition per benchmark: proves the pipeline
#                    (about a minute); the numbers are not for quoting.
#   --builds LIST    which builds, default "default native".
#   --out DIR        where the results go, default bench/results (bench/README.md
#                    links the files there).
# Environment: TRANSFORMS_BENCH_BUILD_ROOT (default: the repository root) holds
# the build folders; TRANSFORMS_BENCH_ARGS adds Google Benchmark flags;
# TRANSFORMS_BENCH_CPU pins the benchmark to that CPU (taskset -c), on a shared
# machine (its affinity is in the JSON context, "cpus_allowed").
#
# Every ratio is taken within one run (one JSON file). Repetitions are
# interleaved at random (--benchmark_enable_random_interleaving), so a change
# of machine load during the run spreads over all benchmarks instead of
# biasing the ones that happened to run then. Files appear only complete: each
# is written to a temporary name and renamed.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
builds="default native"
out="$root/bench/results"
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --builds) builds="$2"; shift ;;
    --out) out="$2"; shift ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "ci/bench.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
build_root=${TRANSFORMS_BENCH_BUILD_ROOT:-$root}
mkdir -p "$out"

if [ "$quick" -eq 1 ]; then
  run_args="--benchmark_min_time=0.005 --benchmark_repetitions=1"
else
  run_args="--benchmark_min_time=0.05 --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true"
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

for build in $builds; do
  case "$build" in
    default) dir="$build_root/build-bench"; native=OFF ;;
    native) dir="$build_root/build-bench-native"; native=ON ;;
    *) echo "ci/bench.sh: unknown build '$build' (default or native)" >&2; exit 2 ;;
  esac
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRANSFORMS_NATIVE=$native >/dev/null
  fi
  cmake --build "$dir" -j2 --target bench_rotation bench_report bench_peer_accuracy >/dev/null

  echo "== $build: $(uptime)" >&2
  pin=""
  if [ -n "${TRANSFORMS_BENCH_CPU:-}" ]; then pin="taskset -c $TRANSFORMS_BENCH_CPU"; fi
  # shellcheck disable=SC2086  # the argument lists are meant to split
  $pin "$dir/bench/bench_rotation" $run_args --benchmark_display_aggregates_only=true \
    --benchmark_out="$tmp/bench-$build.json" --benchmark_out_format=json \
    ${TRANSFORMS_BENCH_ARGS:-} >"$tmp/console-$build.txt"
  "$dir/bench/bench_report" "$tmp/bench-$build.json" --label "$build" \
    --table "$tmp/ratios-$build.md" --svg "$tmp/throughput-$build.svg" \
    --roofline-svg "$tmp/roofline-$build.svg" >/dev/null
  # No path of this machine in a committed file: the executable by its name.
  python3 -c 'import json, os, sys
d = json.load(open(sys.argv[1]))
d["context"]["executable"] = os.path.basename(d["context"]["executable"])
open(sys.argv[1], "w").write(json.dumps(d, indent=2) + "\n")' "$tmp/bench-$build.json"
  for f in "bench-$build.json" "ratios-$build.md" "throughput-$build.svg" "roofline-$build.svg"; do
    cp "$tmp/$f" "$out/$f.partial" && mv "$out/$f.partial" "$out/$f"
  done
  if [ "$build" = default ]; then
    "$dir/bench/bench_peer_accuracy" >"$tmp/peer-accuracy.md"
    cp "$tmp/peer-accuracy.md" "$out/peer-accuracy.md.partial" && mv "$out/peer-accuracy.md.partial" "$out/peer-accuracy.md"
  fi
  echo "== $build: wrote $out/bench-$build.json, ratios-$build.md, throughput-$build.svg, roofline-$build.svg" >&2

done
