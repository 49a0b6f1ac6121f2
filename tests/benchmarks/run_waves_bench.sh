#!/usr/bin/env bash
# Runs the wave benchmark and prints the numbers the README quotes, each with
# the baseline measured in the same run.
set -euo pipefail
build=${1:-build}
out=${2:-$build/waves_bench.json}
"$build/bin/waves_bench" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" --benchmark_out_format=json >&2
/usr/bin/python3 - "$out" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
def ms(name):
    b = runs[name]; f = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * f
tri = runs["BM_Slice1e5Into200"].get("triangles", 0)
print(f"slice {tri:.0f} triangles into 200 strips: {ms('BM_Slice1e5Into200'):8.2f} ms  (goal < 50 ms)")
print(f"  assimp load of that STL          : {ms('BM_AssimpLoad1e5'):8.2f} ms  (slicing is x{ms('BM_Slice1e5Into200')/ms('BM_AssimpLoad1e5'):.2f} of it)")
print(f"  Embree BVH build                 : {ms('BM_EmbreeBuild1e5'):8.2f} ms")
print(f"transfer 50 omegas x 8 headings     : {ms('BM_Transfer50x8Cached'):8.2f} ms  (goal < 1000 ms)")
print(f"  model build (REMUS, 40 strips, 3-D solution cached): {ms('BM_ModelBuildRemus40StripsFlowCached'):8.2f} ms")
strips = ms('BM_ModelBuildRemus40StripsOnly')
for n in (2000, 3000, 4000):
    b = runs[f"BM_FlowSolve3dRemus/{n}"]
    print(f"3-D solve, REMUS 100, {b.get('panels', n):.0f} panels  : {ms(f'BM_FlowSolve3dRemus/{n}'):8.2f} ms  (goal < 2000 ms; x{ms(f'BM_FlowSolve3dRemus/{n}')/strips:.2f} a strips-only model build, {strips:.0f} ms)")
def cpu_ms(name):
    b = runs[name]; f = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["cpu_time"] * f
cyl = cpu_ms("BM_FlowSolve3dCylinder41k/process_time"); rem = cpu_ms("BM_FlowSolve3dRemusCpu/process_time")
print(f"3-D solve at 3000 panels, CPU of both threads: cylinder 41 472 faces {cyl:8.0f} ms, REMUS 18 384 faces {rem:8.0f} ms  (x{cyl/rem:.2f}; goal <= 1.5)")
unb = ms("BM_FlowSolve3dSphere/iterations:1")
for n in (600, 1200, 3000):
    name = f"BM_FreeSurfaceSolveSphere/{n}/iterations:1"
    b = runs[name]
    print(f"free-surface solution, sphere 0.3 m under, {b.get('patches', n):.0f} patches, {b.get('wave_numbers', 25):.0f} wave numbers: {ms(name):8.0f} ms  (goal < 20000 ms; x{ms(name)/unb:.1f} its unbounded 3000-panel solve, {unb:.0f} ms; {ms(name)/b.get('wave_numbers', 25):.0f} ms per wave number)")
solve = ms("BM_FreeSurfaceSolveSphere/1200/iterations:1"); cached = ms("BM_FreeSurfaceCachedSphere")
print(f"  the same read back from the disk cache: {cached:8.1f} ms  (goal < 500 ms; 1/{solve/cached:.0f} of the solve)")
per_k = ms("BM_FreeSurfaceSolveSphere/1200/iterations:1") / runs["BM_FreeSurfaceSolveSphere/1200/iterations:1"].get("wave_numbers", 25)
print(f"mean second-order load, that sphere, 1200 patches, one frequency: {ms('BM_MeanLoadSphere'):8.0f} ms  (x{ms('BM_MeanLoadSphere')/per_k:.2f} one wave number of the free-surface solution)")
reg = ms("BM_WaveEvalRegular") * 1e3; irr = ms("BM_WaveEvalIrregular256") * 1e3; base = ms("BM_CosineSum256Baseline") * 1e3
print(f"env_wave_eval, regular wave         : {reg:8.3f} us  (goal < 1 us)")
print(f"env_wave_eval, 256 components       : {irr:8.3f} us  (goal < 20 us; x{irr/base:.1f} a bare 256-cosine sum, {base:.3f} us)")
PY
