#!/usr/bin/env bash
# Install every Debian bookworm package the build, tests and reports need, then configure
# and build in build/. Idempotent: re-running only installs what is missing and rebuilds.
# Usage: tools/setup.sh [--no-build] [--build-type Release|Debug|RelWithDebInfo] [--sanitize]
#                       [--target NAME]...   (build only these targets, e.g. groundfusion)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_type=Release
do_build=1
sanitize=OFF
build_dir="$here/build"
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-type) build_type="$2"; shift ;;
    --sanitize) sanitize=ON; build_dir="$here/build-asan" ;;
    --target) targets+=(--target "$2"); shift ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

packages=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libceres-dev libeigen3-dev libopencv-dev libgeographiclib-dev
  libegl-dev libegl-mesa0 libgl-dev libgl1-mesa-dri libopengl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  rtklib python3-numpy python3-matplotlib
  clang clang-tidy libclang-rt-14-dev
  # ROS 1 bag interop (interop/ros, GF_BUILD_ROS): rosbag C++/Python, message headers, gencpp
  # for the gnss_comm messages; Debian's rosbag headers also need the ROS 2 pluginlib deps below.
  ros-core-dev librosbag-dev python3-rosbag libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libcv-bridge-dev python3-genmsg python3-gencpp librcpputils-dev librcutils-dev libament-index-cpp-dev
  # Sweeps on a scheduler (tools/slurm_test.sh starts a one-node cluster) and CPU profiles.
  slurm-wlm munge linux-perf
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "$do_build" = 1 ]; then
  jobs=$(nproc)
  extra=()
  # Sanitizer build: -O1 without debug info keeps the heavy Ceres/Eigen templates quick to
  # compile (ASan reports still name file:line through the symbolizer's function names); no
  # benchmarks and no ROS interop (CI time: the bag interop is tested in the Release step).
  [ "$sanitize" = ON ] && extra=(-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DGF_BUILD_BENCH=OFF -DGF_BUILD_ROS=OFF)
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" \
        -DGF_WERROR=ON -DGF_SANITIZE="$sanitize" "${extra[@]}"
  cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
fi
