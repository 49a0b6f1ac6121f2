#!/usr/bin/env bash
# The whole test suite: set up, build, run ctest; then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, and the concurrency tests
# under ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
start=$SECONDS

echo "== build and test (RelWithDebInfo)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
echo "== main suite done after $((SECONDS - start)) s"

echo "== build and test under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  "-DUNDERTOW_SANITIZE=address;undefined" -DUNDERTOW_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E 'abi_gate'
echo "== sanitizer suite done after $((SECONDS - start)) s"

echo "== concurrency tests under ThreadSanitizer"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DUNDERTOW_SANITIZE=thread -DUNDERTOW_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-tsan -j"$jobs"
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/sanitizers/tsan.supp" \
  ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R 'Concurren' --no-tests=error
echo "== concurrency suite done after $((SECONDS - start)) s"

echo "== fuzz targets (libFuzzer, ASan + UBSan), 20 s each"
bash tests/fuzz/run_fuzzers.sh 20
echo "== all suites passed after $((SECONDS - start)) s"
