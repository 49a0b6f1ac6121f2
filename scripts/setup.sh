#!/usr/bin/env bash
# Installs the Debian 12 packages Undertow needs; safe to run again; as root
# (or through sudo).
#   setup.sh main   what the libraries, plugins, tools (the ROS node and the
#                   Gazebo transport publisher among them) and the Python
#                   package need (the demo, and the README's Python line)
#   setup.sh        everything: also the tests, sanitizers, fuzzers,
#                   benchmarks, the ABI gate, the Rust and MuJoCo examples,
#                   the Python package (Debian's python3-* only) and its tests
set -euo pipefail
main=(
  build-essential cmake pkg-config
  libeigen3-dev nlohmann-json3-dev libtinyxml2-dev libnetcdf-dev libassimp-dev libembree-dev
  libosmesa6-dev libfreetype-dev libpng-dev fonts-dejavu-core
  python3 python3-cffi python3-numpy python3-xarray
  ros-base libroscpp-dev libgeometry-msgs-dev libnav-msgs-dev libtf2-ros-dev
  libtf2-geometry-msgs-dev libignition-transport-dev libignition-msgs-dev
)
tests=(
  clang libclang-rt-14-dev clang-format netcdf-bin
  libgtest-dev libgmock-dev libbenchmark-dev abigail-tools
  cargo rustc librust-libloading-dev libmujoco-dev
  python3-netcdf4 python3-distributed python3-pytest python3-matplotlib
  python3-venv python3-pip python3-setuptools python3-wheel
  python3-rospy python3-rostest python3-nav-msgs python3-geometry-msgs
  ignition-transport-cli libsdformat-dev
)
packages=("${main[@]}")
if [[ ${1:-all} != main ]]; then packages+=("${tests[@]}"); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup: all packages present"
