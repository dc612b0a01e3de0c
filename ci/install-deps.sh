#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with, and
# nothing else. Idempotent: a package already installed is skipped, and when
# everything is present it touches neither apt's lists nor the network.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libmujoco-dev libqhull-dev   # MuJoCo 2.2; its CMake config needs qhull's headers
  librapidcheck-dev            # property tests
  libgtest-dev libgmock-dev    # every test
  libeigen3-dev                # second oracle, benchmarks
  libbenchmark-dev             # benchmarks
  libcli11-dev nlohmann-json3-dev  # the demo and the harness tools
  libceres-dev libgoogle-glog-dev  # third oracle: ceres/rotation.h, header-only (+ glog, which it includes)
  python3-scipy python3-numpy      # fourth oracle: scipy 1.10's Rotation, run at test time
)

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
echo "install-deps: installing ${missing[*]}"
"${sudo[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
