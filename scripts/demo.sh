#!/usr/bin/env bash
# The main job on built-in defaults: set up, build, and run the demo, which
# loads each plugin through the loader and prints what it computes, then
# the wave loads on the built-in REMUS 100 and the figures.
# It installs and builds only what the main job needs: the loader, the plugins
# and the tools (no tests, benchmarks or examples); scripts/test.sh adds the rest
# to the same build tree.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/stages.sh
stage "setup (apt-get, main packages)"
bash scripts/setup.sh main
stage "build (libraries, plugins, tools)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUNDERTOW_BUILD_TESTS=OFF \
  -DUNDERTOW_BUILD_BENCHMARKS=OFF -DUNDERTOW_BUILD_EXAMPLES=OFF -DUNDERTOW_BUILD_FIGURES=ON >/dev/null
cmake --build build -j"$(nproc)" --target undertow_main_job
stage "demo"
./build/bin/undertow demo "$@"
if [[ " $* " != *" --json "* ]]; then
  echo
  echo "== wave loads on the built-in REMUS 100, 2 m deep at 1.5 m/s, bow-quartering seas (per m of amplitude)"
  ./build/bin/mesh2forces builtin:remus100 --omega 2 --heading 135 --submergence 2 --speed 1.5 --quiet
  ./build/bin/mesh2forces builtin:remus100 --heading 135 --submergence 2 --speed 1.5 --quiet \
    --sweep 0.3:5:40 --figures build/figures --force > /dev/null
  ./build/bin/undertow-figures vortex --out build/figures --force
  echo "figures written to build/figures/"
fi
