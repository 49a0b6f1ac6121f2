#!/usr/bin/env bash
# The main job on built-in defaults: set up, build, and run the demo, which
# loads each plugin through the loader and prints what it computes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"
./build/bin/undertow demo "$@"
if [[ " $* " != *" --json "* ]]; then
  ./build/bin/undertow-figures vortex --out build/figures
  echo "figures written to build/figures/"
fi
