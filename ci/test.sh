#!/usr/bin/env bash
# The README's test command: installs what is missing, builds (Release), and
# runs ctest with every label. Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${TRANSFORMS_BUILD_DIR:-$root/build/release}"

bash "$root/ci/install-deps.sh"
bash "$root/ci/build.sh" "$build_dir" Release
ctest --test-dir "$build_dir" --output-on-failure --parallel "${TRANSFORMS_JOBS:-$(nproc)}"
