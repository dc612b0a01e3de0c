#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with, and
# nothing else. Idempotent: a package already installed is skipped, and when
# everything is present it touches neither apt's lists nor the network.
# This is the one list: anything the build, the tests or CI need goes here.
# `ci/install-deps.sh --list` prints it.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libmujoco-dev libqhull-dev   # MuJoCo 2.2; its CMake config needs qhull's headers
  libgl-dev libopengl-dev libglx-dev  # ... and find_dependency(OpenGL)
  libfmt-dev                   # the differential suite's messages
  librapidcheck-dev            # property tests
  libgtest-dev libgmock-dev    # every test
  libeigen3-dev                # second oracle, benchmarks
  libbenchmark-dev             # benchmarks
  libcli11-dev nlohmann-json3-dev  # the demo and the harness tools
  libmpfr-dev libgmp-dev       # the accuracy certificate's correctly rounded reference (differential/accuracy/)
  libceres-dev libgoogle-glog-dev  # third oracle: ceres/rotation.h, header-only (+ glog, which it includes)
  python3-scipy python3-numpy      # fourth oracle: scipy 1.10's Rotation, run at test time
  emscripten                   # the live figure: the toolkit compiled to WebAssembly
  chromium chromium-driver python3-selenium  # the browser tests (label browser)
  clang-14 libclang-rt-14-dev  # the second compiler (ci/sanitize.sh), libFuzzer (ci/fuzz.sh), their sanitizer runtimes
  llvm-14                      # ... llvm-symbolizer for their reports, and the llvm-ar etc. CMake picks
  gcovr                        # line and branch coverage of lib/ (ci/coverage.sh)
  valgrind                     # a CPU without AVX-512 for the batch tests (lib/CMakeLists.txt)
  # The conventions atlas (differential/check/atlas/): the libraries its adapters glue
  libglm-dev liborocos-kdl-dev libbullet-dev libtf2-dev libode-dev libopencv-core-dev
  libassimp-dev libogre-1.12-dev libignition-math-dev qtbase5-dev libmrpt-math-dev
  python3-transforms3d
)

if [ "${1:-}" = --list ]; then # the list itself, one a line (ci/deps-check.sh reads it)
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
# Bounded: an unreachable mirror fails here within minutes, saying so, instead
# of hanging (apt's own default is to wait 120 s per connection, retrying).
apt=(timeout 1200 apt-get -q -o Acquire::http::Timeout=30 -o Acquire::Retries=2)
echo "install-deps: installing ${missing[*]}"
if ! "${sudo[@]}" "${apt[@]}" update ||
  ! DEBIAN_FRONTEND=noninteractive "${sudo[@]}" "${apt[@]}" install -y --no-install-recommends "${missing[@]}"; then
  echo "install-deps: apt-get failed or timed out: is the mirror in /etc/apt/sources.list*" \
    "reachable, and does Debian 12 have every package above?" >&2
  exit 1
fi
