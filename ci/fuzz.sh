#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, -fsanitize=fuzzer,address,undefined,
# the library's Debug checks on) in their own build folder and runs each for a
# bounded time over its checked-in corpus: about 60 s in all (11 targets x 5 s,
# and the build). Any finding (a
# broken invariant, a sanitizer report, a crash, a Debug-check abort) fails the
# script; libFuzzer saves the input as <artifacts>/<target>-crash-<sha1>.
#
#   ci/fuzz.sh                              # seed 1, 5 s per target
#   TRANSFORMS_FUZZ_SEED=42 ci/fuzz.sh      # another seed (printed either way)
#   TRANSFORMS_FUZZ_SECONDS=60 ci/fuzz.sh   # longer per target
# Replay a finding: build/fuzz/<dir>/fuzz_<family> <artifact>
#
# The runs are time-bounded, so how far each gets depends on the machine; the
# seed fixes the mutation sequence, and a finding replays from its artifact.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/clang.sh"  # root, clang_cmake_args, clang_prepare
build_dir="${TRANSFORMS_FUZZ_BUILD_DIR:-$root/build/fuzz}"
seed="${TRANSFORMS_FUZZ_SEED:-1}"
seconds="${TRANSFORMS_FUZZ_SECONDS:-5}"

clang_prepare
# -O1 keeps the Debug checks (no NDEBUG) and runs several times faster than -O0.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug "${clang_cmake_args[@]}" \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DTRANSFORMS_FUZZ=ON >/dev/null
cmake --build "$build_dir" --parallel "${TRANSFORMS_JOBS:-$(nproc)}" --target fuzz_quaternion \
  fuzz_rotation fuzz_lie fuzz_kinematics fuzz_frame fuzz_batch fuzz_euler fuzz_se3 fuzz_average \
  fuzz_nearest_rotation fuzz_options

artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
echo "fuzz: seed $seed, ${seconds} s per target (replay: TRANSFORMS_FUZZ_SEED=$seed ci/fuzz.sh)"
failed=()
run() {  # run <binary> <checked-in corpus>
  local binary="$1" corpus="$2" name
  name="$(basename "$binary")"
  local work="$build_dir/fuzz-corpus/$name"  # new inputs go here, not into the source tree
  mkdir -p "$work"
  if "$binary" -seed="$seed" -max_total_time="$seconds" -print_final_stats=1 \
       -artifact_prefix="$artifacts/$name-" "$work" "$corpus" >"$build_dir/$name.log" 2>&1; then
    runs="$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build_dir/$name.log" |
      grep -o '[0-9]*$' || true)"
    echo "fuzz: $name ok (${runs:-?} runs)"
  else
    echo "fuzz: $name FOUND A FAILURE (seed $seed); log $build_dir/$name.log:"
    tail -n 30 "$build_dir/$name.log"
    for artifact in "$artifacts/$name-"*; do
      if [ -e "$artifact" ]; then echo "fuzz: replay: $binary $artifact"; fi
    done
    failed+=("$name")
  fi
}
for family in quaternion rotation lie kinematics frame batch euler se3 average nearest_rotation; do
  run "$build_dir/lib/test/fuzz/fuzz_$family" "$root/lib/test/fuzz/corpus/$family"
done
run "$build_dir/differential/demo/fuzz_options" "$root/differential/demo/test/fuzz/corpus"

if ((${#failed[@]} > 0)); then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}"
  exit 1
fi
echo "fuzz: all 11 targets ran clean"
