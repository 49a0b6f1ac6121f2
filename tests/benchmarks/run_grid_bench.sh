#!/usr/bin/env bash
# Gridded lookup cost per point (window in memory) and memory held, against
# a uniform source in the same run.
set -euo pipefail
build=${1:-build}
out=${2:-$build/grid_bench.json}
"$build/bin/grid_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json >&2
/usr/bin/python3 - "$out" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
g = runs["BM_GridLookupWindowInMemory"]; u = runs["BM_UniformBaseline"]; s = runs["BM_GridSweepThroughRecord"]
print(f"gridded lookup (RTOFS, linear in time): {1e9/g['items_per_second']:.1f} ns/point")
print(f"uniform source baseline              : {1e9/u['items_per_second']:.1f} ns/point")
print(f"window held: {g['window_bytes']/1024:.1f} KiB of a {g['record_bytes']/1024:.1f} KiB record; "
      f"after a sweep through all 64 times: {s['window_bytes']/1024:.1f} KiB")
PY
