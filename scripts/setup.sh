#!/usr/bin/env bash
# Installs everything morphplan needs on Debian 12 and builds it into ./build.
#   bash scripts/setup.sh            # packages + viewer bundle + build
#   bash scripts/setup.sh --deps-only
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PACKAGES=(
  build-essential cmake pkg-config git
  libompl-dev libfcl-dev libccd-dev libeigen3-dev liboctomap-dev libdynamicedt3d-dev
  liburdfdom-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev liblbfgs-dev
  libgtest-dev libgmock-dev libbenchmark-dev coinor-libipopt-dev ccache libxxhash-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  clang libclang-rt-14-dev clang-format
  parallel slurm-wlm munge ompl-demos python3-matplotlib sqlite3
  chromium
  # ROS 1 (ros/, docs/ROS.md): the nodes and export --rosbag (C++), roscore, roslaunch, rosbag
  # and rospy for the ROS tests, robot_state_publisher for the demo launch file.
  libroscpp-dev librosbag-dev libtf2-ros-dev libtf2-msgs-dev libnav-msgs-dev libsensor-msgs-dev
  libtrajectory-msgs-dev libvisualization-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
  python3-rospy python3-roslaunch python3-rosbag ros-robot-state-publisher
  python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-trajectory-msgs python3-tf2-msgs
  pybind11-dev python3-dev python3-numpy python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from elsewhere (NodeSource ships npm inside its nodejs package, which then
# conflicts with Debian's npm), so it is judged by its commands, not its package names.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

if [ -f viewer/package.json ]; then
  echo "setup: building the viewer bundle" >&2
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error >&2 && npm run --silent build >&2)
fi

if [ "${1:-}" = "--deps-only" ]; then exit 0; fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >&2
cmake --build build -j"$(nproc)" >&2
echo "setup: built build/bin/morphplan" >&2
