#!/usr/bin/env bash
# Radiation memory for a fleet: libundertow's state-space model stepping 1000
# vehicles by 0.01 s in one call, against the convolution it replaces (100
# vehicles, same run), and its load against the convolution's over 600 s of
# irregular motion.
set -euo pipefail
build=${1:-build}
out=${2:-$build/radiation_bench.json}
"$build/bin/fleet_bench" --benchmark_filter='Radiation' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" --benchmark_out_format=json >&2
/usr/bin/python3 - "$out" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
def ms(name):
    b = runs[name]; f = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * f
big = runs["BM_RadiationStateSpace1000"]
conv = ms("BM_RadiationConvolution100") * 10
print(f"radiation memory, 1000 vehicles: {ms('BM_RadiationStateSpace1000'):.2f} ms per step"
      f"  (goal < 10 ms; the convolution it replaces: {conv:.1f} ms for 1000, from 100 in the same run)")
print(f"state-space against convolution: {100 * big['rms_against_convolution']:.2f} % RMS"
      f"  (goal < 1 %; the worst of surge, sway, heave, pitch, yaw over 600 s of irregular motion)")
PY
