#!/usr/bin/env bash
# The conventions atlas with the second compiler: every adapter (and its
# glue mistakes) and the checker built by clang-14 (Release, no sanitizer: the
# adapters hand doubles beyond float's range to float libraries, which is the
# library's business, not UB of ours to report), in build/clang-atlas, and
# the checker run on each (label atlas). The table itself is compared by the
# GCC build's atlas_table (ci/test.sh): its witnesses' last digits are the
# compiler's, so it is not compared here; nor are the weakness tests, which
# pin a header-only library's answers (glm, tf2, OpenCV's inline functions)
# to the digits GCC's build of it gives.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_ATLAS_CLANG_BUILD_DIR:-$root/build/clang-atlas}"
bash "$root/ci/install-deps.sh"
TRANSFORMS_BUILD_LABELS='^atlas$' TRANSFORMS_BUILD_TARGETS=transforms_check_runner \
  bash "$root/ci/build.sh" "$build_dir" Release \
  -DCMAKE_CXX_COMPILER=clang++-14 -DTRANSFORMS_BUILD_MUTANTS=OFF
ctest --test-dir "$build_dir" --output-on-failure --parallel "${TRANSFORMS_JOBS:-$(nproc)}" \
  -L '^atlas$' -E '^atlas_(table|mistakes)$|_weaknesses$'
