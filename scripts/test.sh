#!/usr/bin/env bash
# The whole test suite. Each configuration is built once:
#   plain  gcc, RelWithDebInfo: everything, and every test (the campaigns of
#          100 draws are opt-in: DISABLED_ gtests, docs/diagnose.md says how);
#   asan   clang, AddressSanitizer + UndefinedBehaviorSanitizer, instrumented
#          for libFuzzer too: the tests of the libraries, plugins and tools
#          (no benchmarks, examples or figure tools), then the fuzz targets
#          from the same build;
#   tsan   clang, ThreadSanitizer: only the concurrency tests and what they load.
# Each stage's time is printed, and a table of them at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/stages.sh
jobs=$(nproc)
fuzz_seconds=${UNDERTOW_FUZZ_SECONDS:-20}

stage "setup (apt-get)"
bash scripts/setup.sh

stage "plain: build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUNDERTOW_BUILD_TESTS=ON \
  -DUNDERTOW_BUILD_BENCHMARKS=ON -DUNDERTOW_BUILD_FIGURES=ON >/dev/null
cmake --build build -j"$jobs"

stage "plain: tests"
# The waves plugin's 3-D solution, solved once per mesh for the whole suite
# instead of once per test process (the same bits: flow_cache_gives_the_same_bits).
flow_cache() { rm -rf "$1" && mkdir -p "$1" && export UNDERTOW_FLOW_CACHE=$PWD/$1; }
flow_cache build/flow-cache
ctest --test-dir build --output-on-failure -j"$jobs"

stage "asan+ubsan: build"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang "-DUNDERTOW_SANITIZE=address;undefined" -DUNDERTOW_FUZZ=ON \
  -DUNDERTOW_BUILD_BENCHMARKS=OFF -DUNDERTOW_BUILD_FIGURES=OFF -DUNDERTOW_BUILD_EXAMPLES=OFF >/dev/null
cmake --build build-asan -j"$jobs"

stage "asan+ubsan: tests"
# Seeded with the plain stage's solutions (same meshes, same keys): the
# plugin-level tests read them, as a second user process would, and the
# sanitizers watch the reading. The solve itself runs sanitized in the
# unit tests that call it directly (PotentialFlow3d, FreeSurfaceFlow, the
# patch tree) and in flow_cache_gives_the_same_bits, which solves with the
# cache off; a solution read here may differ from clang's own by GMRES's
# 1e-10 (about 3e-9 of A on a sphere), which no test asks finer than.
flow_cache build-asan/flow-cache
cp -p build/flow-cache/flow-*.bin build-asan/flow-cache/ 2>/dev/null || true
# Left out here, run in the plain build: the ABI gate (it reads the plain
# build's DWARF), and the repeats of the wave diagnosis that walk the same
# code with other numbers (six of the seven hidden effects, the same-answer
# rerun, the seed's story, whose rounds of causes from a Froude-Krylov-only
# baseline TwoEffectsGiveTwoCausesEachPaying walks too), five of the
# radiation state-space tests, each a fit of its own (BadArguments walks the
# fit, the step and the kernel), the submerged circle's damping oracle (the
# FreeSurface tests walk its section solve) and the near-surface BEM cases
# (the FreeSurfaceFlow and FiniteDepthFlow tests walk the free-surface
# solve, in deep water and in finite depth), and the
# NOAA station split by a user or turned by a compass (heldout_join_test
# walks the join, the NOAA test the diagnosis), and the NOAA station fitted
# robustly (the spikes test walks the reweighting): under ASan each takes half a minute to four minutes and
# finds nothing the others do not.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" \
  -E 'abi_gate|RadiationStateSpace.(Recovers|ReplacesTheConvolution|WithinOnePercent|NeverGives|ManyVehicles)|Diffraction.SubmergedCircleDamping|NearSurfaceBemCase|NearSurfaceBem.HullInFiniteDepth|DiagnoseWavesHidden.*(radiation_damping|fin_lift|time_delay|amplitude_scale|heading_offset|doppler_current)|DiagnoseWaves.(SameDataSameAnswer|TheSeedsStory)|DiagnoseReal.(ASplitTheUser|ATurnedRecord)|cli_diagnose_waves_judged_on_a_heldout_file|cli_diagnose_robust_tide_on_the_noaa_station'

stage "fuzz targets (${fuzz_seconds} s each, on the asan build)"
bash tests/fuzz/run_fuzzers.sh "$fuzz_seconds" build-asan

stage "tsan: build (concurrency tests only)"
# -O1 -g1: this build's cost is its compile time (its tests take seconds), and
# ThreadSanitizer's reports need function names and lines, not full debug info.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DUNDERTOW_SANITIZE=thread -DUNDERTOW_BUILD_BENCHMARKS=OFF \
  -DUNDERTOW_BUILD_FIGURES=OFF -DUNDERTOW_BUILD_EXAMPLES=OFF \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" >/dev/null
cmake --build build-tsan -j"$jobs" --target undertow_concurrency_tests

stage "tsan: tests"
flow_cache build-tsan/flow-cache
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/sanitizers/tsan.supp" \
  ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R 'Concurren' --no-tests=error
