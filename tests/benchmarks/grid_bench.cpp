// Gridded lookups once the time window is in memory, against a uniform
// source through the same interface (the cost of the call itself), in the
// same run. Counters report the window's bytes against the record's.
// Run: tests/benchmarks/run_grid_bench.sh BUILD_DIR
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "field_sources.hpp"
#include "undertow/currents/gridded_current.hpp"
#include "undertow/currents/netcdf_grid.hpp"

using namespace undertow::currents;

namespace {

constexpr size_t kBatch = 100000;

GriddedCurrent &rtofs() {
    static GriddedCurrent g = [] {
        NetcdfGridOptions n;
        n.path = UNDERTOW_DATA_DIR "/rtofs_global_wa_coast.nc";
        GridOptions o;
        o.masked = MaskedPolicy::Nearest;
        return GriddedCurrent(std::make_unique<NetcdfGridReader>(n), o);
    }();
    return g;
}

std::vector<double> points() {
    const GridAxes &a = rtofs().axes();
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> x(a.x_m.front(), a.x_m.back()),
        y(a.y_m.front(), a.y_m.back());
    std::vector<double> p;
    for (size_t i = 0; i < kBatch; ++i) p.insert(p.end(), {x(rng), y(rng), -5.0});
    return p;
}

void BM_GridLookupWindowInMemory(benchmark::State &state) {
    GriddedCurrent &g = rtofs();
    const std::vector<double> xyz = points();
    std::vector<double> uvw(xyz.size());
    std::vector<uint8_t> valid(kBatch);
    const double t = g.axes().time_s[5] + 1000.0;
    g.eval(t, xyz, uvw, valid); // load the window
    for (auto _ : state) {
        g.eval(t, xyz, uvw, valid);
        benchmark::DoNotOptimize(uvw.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
    const GridAxes &a = g.axes();
    state.counters["window_bytes"] = static_cast<double>(g.cache_bytes());
    state.counters["record_bytes"] =
        static_cast<double>(a.time_s.size() * a.x_m.size() * a.y_m.size() * 2 * sizeof(float));
}
BENCHMARK(BM_GridLookupWindowInMemory)->Unit(benchmark::kMillisecond);

// A sweep through the whole record: the window slides, memory stays bounded.
void BM_GridSweepThroughRecord(benchmark::State &state) {
    GriddedCurrent &g = rtofs();
    std::vector<double> xyz = points();
    xyz.resize(3 * 1000);
    std::vector<double> uvw(xyz.size());
    std::vector<uint8_t> valid(1000);
    const GridAxes &a = g.axes();
    for (auto _ : state)
        for (double t = a.time_s.front(); t <= a.time_s.back(); t += 3600.0)
            g.eval(t, xyz, uvw, valid);
    state.counters["window_bytes"] = static_cast<double>(g.cache_bytes());
}
BENCHMARK(BM_GridSweepThroughRecord)->Unit(benchmark::kMillisecond);

void BM_UniformBaseline(benchmark::State &state) {
    UniformSource u({0.1, 0.2, 0.0});
    const std::vector<double> xyz = points();
    std::vector<double> uvw(xyz.size());
    std::vector<uint8_t> valid(kBatch);
    for (auto _ : state) {
        u.eval(0.0, xyz, uvw, valid);
        benchmark::DoNotOptimize(uvw.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
}
BENCHMARK(BM_UniformBaseline)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
