#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the figures need.
# Safe to run again; as root (or through sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config clang libclang-rt-14-dev clang-format
  libeigen3-dev nlohmann-json3-dev libtinyxml2-dev libnetcdf-dev netcdf-bin
  libgtest-dev libgmock-dev libbenchmark-dev abigail-tools
  libosmesa6-dev libfreetype-dev libpng-dev fonts-dejavu-core
  cargo rustc librust-libloading-dev libassimp-dev libembree-dev libmujoco-dev
)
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
