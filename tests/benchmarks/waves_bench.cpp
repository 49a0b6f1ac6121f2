// The wave plugin's speed goals (issue 4), each with a baseline from the
// same run: slicing a loaded 1e5-triangle mesh into 200 strips (against the
// assimp load of the same file and the Embree build), 50 frequencies x 8
// headings of transfer functions with cached section coefficients (against
// a model build), the 3-D solve of the corrections at 2000-4000 panels
// (against a strips-only model build) and on a 41 472-face cylinder (against
// the REMUS at the same panels), the free-surface solution of a sphere
// near the surface (against its unbounded solve), one frequency of its mean
// second-order load (against one of those wave numbers), and env_wave_eval through the ABI for a
// regular wave and a 256-component sea (against a bare sum of cosines).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "bodies.hpp"
#include "mesh/builtin_meshes.hpp"
#include "mesh_writer.hpp"
#include "undertow/loader.h"
#include "undertow/waves/free_surface_flow.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/mesh_check.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;

namespace {

const std::string &fine_mesh_path() {
    // The REMUS hull and fins at 450 points around: just over 1e5 triangles.
    static const std::string path = [] {
        auto r = undertow::meshes::remus100(450);
        r.hull.append(r.fins);
        const std::string p =
            (std::filesystem::temp_directory_path() / "undertow_bench_remus_1e5.stl").string();
        undertow::meshes::write_binary_stl(r.hull, p, "bench");
        return p;
    }();
    return path;
}

struct Fine {
    TriangleMesh mesh;
    std::unique_ptr<EmbreeSolid> solid;
    Fine() : mesh(load_mesh(fine_mesh_path())) {
        check_and_repair(mesh);
        solid = std::make_unique<EmbreeSolid>(mesh);
    }
};
Fine &fine() {
    static Fine f;
    return f;
}

void BM_AssimpLoad1e5(benchmark::State &st) {
    for (auto _ : st) benchmark::DoNotOptimize(load_mesh(fine_mesh_path()));
    st.counters["triangles"] = static_cast<double>(fine().mesh.faces.size());
}
BENCHMARK(BM_AssimpLoad1e5)->Unit(benchmark::kMillisecond);

void BM_EmbreeBuild1e5(benchmark::State &st) {
    for (auto _ : st) benchmark::DoNotOptimize(EmbreeSolid(fine().mesh));
}
BENCHMARK(BM_EmbreeBuild1e5)->Unit(benchmark::kMillisecond);

void BM_Slice1e5Into200(benchmark::State &st) {
    Fine &f = fine();
    for (auto _ : st) benchmark::DoNotOptimize(slice_body(f.mesh, *f.solid, 200));
    st.counters["triangles"] = static_cast<double>(f.mesh.faces.size());
}
BENCHMARK(BM_Slice1e5Into200)->Unit(benchmark::kMillisecond);

VehicleBody remus(const StripOptions &options = {}) {
    FinOptions fins;
    return build_vehicle(load_mesh(std::string(UNDERTOW_MESHES) + "/remus100.stl"), "remus100", 40,
                         fins, Water{}, options);
}

// A model build after the first for the same mesh: the 3-D solution comes
// from the process's cache.
void BM_ModelBuildRemus40StripsFlowCached(benchmark::State &st) {
    for (auto _ : st) benchmark::DoNotOptimize(remus());
}
BENCHMARK(BM_ModelBuildRemus40StripsFlowCached)->Unit(benchmark::kMillisecond);

// The baseline: strip theory alone (the section panel solves).
void BM_ModelBuildRemus40StripsOnly(benchmark::State &st) {
    StripOptions o;
    o.corrections_3d = false;
    for (auto _ : st) benchmark::DoNotOptimize(remus(o));
}
BENCHMARK(BM_ModelBuildRemus40StripsOnly)->Unit(benchmark::kMillisecond);

// The 3-D solve itself, uncached, on the REMUS 100 with fins (about 16000
// faces) grouped into at most this many panels.
void BM_FlowSolve3dRemus(benchmark::State &st) {
    static const TriangleMesh mesh = load_mesh(std::string(UNDERTOW_MESHES) + "/remus100.stl");
    size_t panels = 0;
    for (auto _ : st) {
        const PotentialFlow3d flow(mesh, {}, 1025.0, static_cast<size_t>(st.range(0)));
        panels = flow.report().panels;
        benchmark::DoNotOptimize(flow.added_mass());
    }
    st.counters["panels"] = static_cast<double>(panels);
}
BENCHMARK(BM_FlowSolve3dRemus)->Arg(2000)->Arg(3000)->Arg(4000)->Unit(benchmark::kMillisecond);

// The same solve at 3000 panels on a fine but ordinary export, a cylinder of
// 256 × 80 quads (41 472 faces, 14 a panel), and on the REMUS again, as the
// CPU of both threads: the panels, not the faces, should set the cost.
void flow_solve_cpu(benchmark::State &st, const TriangleMesh &mesh) {
    size_t panels = 0;
    for (auto _ : st) {
        const PotentialFlow3d flow(mesh, {}, 1025.0, 3000);
        panels = flow.report().panels;
        benchmark::DoNotOptimize(flow.added_mass());
    }
    st.counters["panels"] = static_cast<double>(panels);
    st.counters["faces"] = static_cast<double>(mesh.faces.size());
}
void BM_FlowSolve3dCylinder41k(benchmark::State &st) {
    static const TriangleMesh mesh =
        mesh_from_soup(undertow::meshes::cylinder(0.0955, 2.0, 256, 80));
    flow_solve_cpu(st, mesh);
}
BENCHMARK(BM_FlowSolve3dCylinder41k)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
void BM_FlowSolve3dRemusCpu(benchmark::State &st) {
    static const TriangleMesh mesh = load_mesh(std::string(UNDERTOW_MESHES) + "/remus100.stl");
    flow_solve_cpu(st, mesh);
}
BENCHMARK(BM_FlowSolve3dRemusCpu)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// The free-surface solution a near-surface model solves at its first use of a
// depth (25 wave numbers), on a sphere of radius 0.5 m (12 096 faces) with its
// top 0.3 m under, at this many patches; the baseline is the same mesh's
// unbounded solve at 3000 panels, which the free-surface solution builds on.
const TriangleMesh &sphere_mesh() {
    static const TriangleMesh mesh = mesh_from_soup(undertow::meshes::sphere(0.5, 96, 64));
    return mesh;
}

const PotentialFlow3d &sphere_unbounded() {
    static const PotentialFlow3d unbounded(sphere_mesh(), {}, 1025.0, 3000);
    return unbounded;
}

void free_surface_solve(benchmark::State &st, const Water &water) {
    const PotentialFlow3d &unbounded = sphere_unbounded();
    setenv("UNDERTOW_FLOW_CACHE", "off", 1); // solved, not read back
    FreeSurfaceReport r;
    for (auto _ : st) {
        const FreeSurfaceFlow flow(sphere_mesh(), {}, water, 0.8, static_cast<size_t>(st.range(0)),
                                   unbounded);
        r = flow.report();
        benchmark::DoNotOptimize(flow.added_mass(2.0));
    }
    st.counters["patches"] = static_cast<double>(r.panels);
    st.counters["wave_numbers"] = r.wave_numbers;
    st.counters["iterations"] = r.iterations; // GMRES's, all wave numbers and the unbounded solve
    // One frequency as the model solves it: a wave number in the sweep, the
    // patches' setup left out (under `taskset -c 0`, one core's).
    st.counters["ms_per_wave_number"] = 1e3 * r.wave_number_seconds / r.wave_numbers;
}
void BM_FreeSurfaceSolveSphere(benchmark::State &st) { free_surface_solve(st, Water{}); }
BENCHMARK(BM_FreeSurfaceSolveSphere)
    ->Arg(600)
    ->Arg(1200)
    ->Arg(3000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The same sphere in 2 m of water, its bottom 0.7 m above the floor: four
// images and a table lookup each per pair instead of one wave term.
void BM_FreeSurfaceSolveSphereFiniteDepth(benchmark::State &st) {
    Water water;
    water.depth = 2.0;
    free_surface_solve(st, water);
}
BENCHMARK(BM_FreeSurfaceSolveSphereFiniteDepth)
    ->Arg(1200)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// One frequency solved directly on a flow whose patches are already made
// (read back from a cache written before the timing): the influence at that
// wave number, the six radiation modes' GMRES, the loads, and the
// diffraction at eight headings by Haskind's relation. Issue 26's goal is
// one core: run it under `taskset -c 0` (the panel loops' two threads then
// share the core).
void BM_FreeSurfaceOneFrequency(benchmark::State &st) {
    const PotentialFlow3d &unbounded = sphere_unbounded();
    const size_t patches = static_cast<size_t>(st.range(0));
    const std::string dir =
        (std::filesystem::temp_directory_path() / "undertow_bench_fs_one").string();
    std::filesystem::remove_all(dir);
    setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
    { const FreeSurfaceFlow solved(sphere_mesh(), {}, Water{}, 0.8, patches, unbounded); }
    const FreeSurfaceFlow flow(sphere_mesh(), {}, Water{}, 0.8, patches, unbounded);
    benchmark::DoNotOptimize(flow.solve(1.0)); // the patches' own matrices, once
    for (auto _ : st) {
        const FreeSurfaceFlow::Solution s = flow.solve(2.0);
        benchmark::DoNotOptimize(s.added_mass);
        for (int h = 0; h < 8; ++h)
            benchmark::DoNotOptimize(flow.diffraction_change(2.0, h * std::numbers::pi / 4));
        st.counters["iterations"] = s.iterations;
    }
    st.counters["patches"] = static_cast<double>(flow.report().panels);
    if (!flow.report().from_cache) st.SkipWithError("the patches were solved, not read back");
    setenv("UNDERTOW_FLOW_CACHE", "off", 1);
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FreeSurfaceOneFrequency)->Arg(1200)->Arg(3000)->Unit(benchmark::kMillisecond);

// The same solution at 1200 patches read back from the disk cache, as a
// later process opening the model at that depth does (the file written by a
// solve before the timing, in a folder of the benchmark's own).
void BM_FreeSurfaceCachedSphere(benchmark::State &st) {
    const PotentialFlow3d &unbounded = sphere_unbounded();
    const std::string dir =
        (std::filesystem::temp_directory_path() / "undertow_bench_fs_cache").string();
    std::filesystem::remove_all(dir);
    setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
    { const FreeSurfaceFlow solved(sphere_mesh(), {}, Water{}, 0.8, 1200, unbounded); }
    bool from_cache = true;
    for (auto _ : st) {
        const FreeSurfaceFlow flow(sphere_mesh(), {}, Water{}, 0.8, 1200, unbounded);
        from_cache = from_cache && flow.report().from_cache;
        benchmark::DoNotOptimize(flow.added_mass(2.0));
    }
    if (!from_cache) st.SkipWithError("the solution was not read back from the cache");
    setenv("UNDERTOW_FLOW_CACHE", "off", 1);
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FreeSurfaceCachedSphere)->Unit(benchmark::kMillisecond);

// One frequency of the mean second-order load (mean_wave_load.hpp) on the
// same sphere at 1200 patches, its solver made once: the scattering solve
// and Lagally's sum. Its baseline is one wave number of the free-surface
// solution above (the same matrix, six right-hand sides).
void BM_MeanLoadSphere(benchmark::State &st) {
    static const MeanWaveLoad load(sphere_mesh(), {}, Water{}, 0.8, 1200);
    for (auto _ : st) benchmark::DoNotOptimize(load.held(2.0, {0.0}));
}
BENCHMARK(BM_MeanLoadSphere)->Unit(benchmark::kMillisecond);

void BM_FlowSolve3dSphere(benchmark::State &st) {
    for (auto _ : st) {
        const PotentialFlow3d flow(sphere_mesh(), {}, 1025.0, 3000);
        benchmark::DoNotOptimize(flow.added_mass());
    }
}
BENCHMARK(BM_FlowSolve3dSphere)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Transfer50x8Cached(benchmark::State &st) {
    static VehicleBody v = remus();
    // The section damping of each encounter frequency is cached after the
    // first sweep; the added mass was solved when the model was built.
    auto sweep = [&] {
        double s = 0;
        for (int i = 0; i < 50; ++i)
            for (int h = 0; h < 8; ++h)
                s += std::abs(v.model->transfer({0.3 + 0.1 * i, h * std::numbers::pi / 4, 0.0, 2.0})
                                  .total[2]);
        return s;
    };
    sweep();
    for (auto _ : st) benchmark::DoNotOptimize(sweep());
}
BENCHMARK(BM_Transfer50x8Cached)->Unit(benchmark::kMillisecond);

undertow_env *open_waves(const char *config) {
    undertow_env *e = nullptr;
    if (undertow_env_open("waves", config, nullptr, &e) != ENV_OK) std::abort();
    return e;
}

void eval_loop(benchmark::State &st, undertow_env *e) {
    env_body_state b{};
    b.struct_size = sizeof b;
    b.position[2] = -2;
    b.orientation[0] = 1;
    b.linear_velocity[0] = 1.5;
    double w[6], t = 0;
    for (auto _ : st) {
        undertow_env_wave_eval(e, t, &b, w);
        t += 0.01;
        benchmark::DoNotOptimize(w);
    }
    st.SetItemsProcessed(st.iterations());
}

void BM_WaveEvalRegular(benchmark::State &st) {
    static undertow_env *e = open_waves(R"({"sea": {"amplitude_m": 0.5, "omega_rad_s": 1.2}})");
    eval_loop(st, e);
}
BENCHMARK(BM_WaveEvalRegular);

void BM_WaveEvalIrregular256(benchmark::State &st) {
    static undertow_env *e = open_waves(
        R"({"sea": {"spectrum": "jonswap", "hs_m": 1.5, "tp_s": 7, "frequencies": 64, "directions": 4}})");
    eval_loop(st, e);
}
BENCHMARK(BM_WaveEvalIrregular256)->Unit(benchmark::kMicrosecond);

void BM_CosineSum256Baseline(benchmark::State &st) {
    // The least any 256-component sea costs: one cosine per component.
    std::vector<double> w(256), k(256), ph(256);
    for (int i = 0; i < 256; ++i) w[i] = 0.5 + 0.01 * i, k[i] = w[i] * w[i] / 9.81, ph[i] = 0.1 * i;
    double t = 0;
    for (auto _ : st) {
        double s = 0;
        for (int i = 0; i < 256; ++i) s += std::cos(w[i] * t - k[i] * 3.0 + ph[i]);
        t += 0.01;
        benchmark::DoNotOptimize(s);
    }
    st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_CosineSum256Baseline)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
