#!/usr/bin/env bash
# Runs the vortex benchmark and prints the ratios the README quotes, all from
# one run: points per second per core, speed-up over the scalar std::exp
# loop, one-point cost over the per-point batch cost, two threads over one.
set -euo pipefail
build=${1:-build}
out=${2:-$build/vortex_bench.json}
"$build/bin/vortex_bench" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" --benchmark_out_format=json >&2
/usr/bin/python3 - "$out" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
def rate(name): return runs[name]["items_per_second"]
one = rate("BM_VortexBatch/real_time/threads:1")
two = rate("BM_VortexBatch/real_time/threads:2")
base = rate("BM_ScalarStdExpBaseline")
single_ns = 1e9 / rate("BM_VortexSinglePoint")
batch_ns = 1e9 / one
print(f"batch of 1e5, 1 thread : {one/1e6:7.2f} M points/s  ({batch_ns:.0f} ns/point)")
print(f"batch of 1e5, 2 threads: {two/1e6:7.2f} M points/s  (x{two/one:.2f} of one thread)")
print(f"scalar std::exp loop   : {base/1e6:7.2f} M points/s  (vectorised is x{one/base:.1f})")
noise_ns = 1e9 / rate("BM_VortexBatchForecastNoise/32/real_time")
noise8_ns = 1e9 / rate("BM_VortexBatchForecastNoise/8/real_time")
new_ns = 1e9 / rate("BM_VortexBatchNewTime/real_time")
cos_ns = 1e9 / rate("BM_GlibcCos")
print(f"new time per call      : {new_ns:7.0f} ns/point without noise, {noise_ns:.0f} with (x{noise_ns/new_ns:.2f}; goal <= 2): {(noise_ns-new_ns)/64:.2f} ns per cosine, glibc's scalar cos {cos_ns:.1f} ns")
print(f"noise with 8 modes     : {noise8_ns:7.0f} ns/point (x{noise8_ns/new_ns:.2f})")
print(f"one-point call         : {single_ns:7.0f} ns  ({single_ns/batch_ns:.2f} x the per-point batch cost)")
PY
