#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a
# fixed time on a copy of its committed corpus. CI runs 20 s each; for a
# long hunt: tests/fuzz/run_fuzzers.sh 3600
# A crash leaves crash-* files in <build>/findings/<target>/: copy the
# input into tests/fuzz/corpus/<dir>/ so the replay test keeps it.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-20}
# A second argument names a build tree configured with -DUNDERTOW_FUZZ=ON
# (scripts/test.sh passes its ASan build, so that nothing is built twice);
# without it, build-fuzz is configured here.
build=${2:-build-fuzz}
if [[ $# -lt 2 ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DUNDERTOW_FUZZ=ON "-DUNDERTOW_SANITIZE=address;undefined" \
    -DUNDERTOW_BUILD_BENCHMARKS=OFF -DUNDERTOW_BUILD_FIGURES=OFF -DUNDERTOW_BUILD_EXAMPLES=OFF >/dev/null
fi
targets=(fuzz_config fuzz_config_tree fuzz_sdf fuzz_eval fuzz_files fuzz_mesh fuzz_slice fuzz_records fuzz_database fuzz_flow_cache)
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" undertow_waves
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp
declare -A corpora=([fuzz_config]="config" [fuzz_config_tree]="config_tree" [fuzz_sdf]="sdf" [fuzz_eval]="eval" [fuzz_files]="netcdf csv station" [fuzz_mesh]="mesh" [fuzz_slice]="slice" [fuzz_records]="records" [fuzz_database]="database" [fuzz_flow_cache]="flow_cache")
bin=$PWD/$build/bin
for target in "${targets[@]}"; do
  work=$build/findings/$target
  rm -rf "$work" && mkdir -p "$work/corpus"
  for d in ${corpora[$target]}; do cp tests/fuzz/corpus/$d/* "$work/corpus/"; done
  echo "== $target for $seconds s"
  # A fixed seed keeps the CI run repeatable; set UNDERTOW_FUZZ_SEED=0 for a random one.
  # A finding prints its whole report (the stack of a timeout runs to 30
  # frames); a clean run only its statistics.
  # The timeout is above the 20 s in which a BEM database's reader gives up
  # on a NetCDF library stuck on a damaged file (sdk/netcdf_probe: its helper process),
  # so that the reader's own limit is what is tested.
  if ! (cd "$work" && "$bin/$target" -seed="${UNDERTOW_FUZZ_SEED:-1}" -max_total_time="$seconds" \
        -timeout=45 -rss_limit_mb=4096 -print_final_stats=1 corpus >log 2>&1); then
    # CI machines do not outlive the run: the input goes into the log, and
    # the report after it, so that a log's last lines say what was found.
    for f in "$work"/crash-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*; do
      [[ -f $f && $(stat -c %s "$f") -le 65536 ]] || continue
      echo "== $(basename "$f") in base64:" && base64 -w 100 "$f"
    done
    echo "== $target's report:"
    grep -v -e '^#[0-9]' -e '^INFO:' -e 'Suppressions used' -e '^ *count *bytes template' \
      -e '^ *[0-9]* *[0-9]* [A-Za-z_.0-9]*$' -e '^-----' "$work/log" | tail -n 60
    echo "== $target found a problem: its input is in $work (crash-*, timeout-*, oom-*)"
    exit 1
  fi
  tail -n 8 "$work/log"
done
echo "== fuzzing finished: no crash"
