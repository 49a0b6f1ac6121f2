// Speed of the vortex field on its default configuration (80 vortices x 2
// layers per point), through the plugin's own C entry point. The baseline is
// the plain scalar loop with std::exp over the same vortices, in the same
// run, so the ratio survives a noisy shared machine.
// Run: tests/benchmarks/run_vortex_bench.sh BUILD_DIR
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "undertow/env.h"
#include "undertow/vortex/vortex_field.hpp"

namespace {

constexpr size_t kBatch = 100000;

struct Plugin {
    void *handle = nullptr;
    env_create_TYPE create = nullptr;
    env_destroy_TYPE destroy = nullptr;
    env_current_eval_TYPE eval = nullptr;
    env_model *model = nullptr;
    explicit Plugin(const char *config = "{}") {
        handle = dlopen(UNDERTOW_PLUGIN_DIR "/libundertow_vortex.so", RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            std::fprintf(stderr, "%s\n", dlerror());
            std::abort();
        }
        create = reinterpret_cast<env_create_TYPE>(dlsym(handle, "env_create"));
        destroy = reinterpret_cast<env_destroy_TYPE>(dlsym(handle, "env_destroy"));
        eval = reinterpret_cast<env_current_eval_TYPE>(dlsym(handle, "env_current_eval"));
        if (create(config, nullptr, &model) != ENV_OK) std::abort();
    }
    ~Plugin() { destroy(model); }
};

Plugin &plugin() {
    static Plugin p;
    return p;
}

const std::vector<double> &points() {
    static const std::vector<double> xyz = [] {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> h(-1000, 1000), z(-89.0, 0.0);
        std::vector<double> v;
        for (size_t i = 0; i < kBatch; ++i) {
            v.push_back(h(rng));
            v.push_back(h(rng));
            v.push_back(z(rng));
        }
        return v;
    }();
    return xyz;
}

void BM_VortexBatch(benchmark::State &state) {
    Plugin &p = plugin();
    const std::vector<double> &xyz = points();
    std::vector<double> uvw(xyz.size());
    for (auto _ : state) {
        p.eval(p.model, 30.0, kBatch, xyz.data(), uvw.data());
        benchmark::DoNotOptimize(uvw.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
}
BENCHMARK(BM_VortexBatch)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// A batch at a new time per call, as a host stepping a simulation calls it.
void batches_at_new_times(benchmark::State &state, Plugin &p) {
    const std::vector<double> &xyz = points();
    std::vector<double> uvw(xyz.size());
    double t = 30.0;
    for (auto _ : state) {
        p.eval(p.model, t, kBatch, xyz.data(), uvw.data());
        benchmark::DoNotOptimize(uvw.data());
        t += 0.1;
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
}

// With forecast noise on: its default 32 modes per component, or 8.
void BM_VortexBatchForecastNoise(benchmark::State &state) {
    static Plugin full(R"({"noise": {"enabled": true}})");
    static Plugin eight(R"({"noise": {"enabled": true, "modes": 8}})");
    batches_at_new_times(state, state.range(0) == 8 ? eight : full);
}
BENCHMARK(BM_VortexBatchForecastNoise)
    ->Arg(32)
    ->Arg(8)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Without noise: the baseline of the above.
void BM_VortexBatchNewTime(benchmark::State &state) { batches_at_new_times(state, plugin()); }
BENCHMARK(BM_VortexBatchNewTime)->UseRealTime()->Unit(benchmark::kMillisecond);

// What the noise once cost at its root: one glibc cos per mode and component
// (its own vector kernel replaced it; this stays as the reference).
void BM_GlibcCos(benchmark::State &state) {
    std::vector<double> args(4096);
    for (size_t i = 0; i < args.size(); ++i) args[i] = 0.37 * static_cast<double>(i) - 700.0;
    double sink = 0;
    for (auto _ : state) {
        for (double a : args) sink += std::cos(a);
        benchmark::DoNotOptimize(sink);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * args.size()));
}
BENCHMARK(BM_GlibcCos)->Unit(benchmark::kMicrosecond);

void BM_VortexSinglePoint(benchmark::State &state) {
    Plugin &p = plugin();
    const std::vector<double> &xyz = points();
    double uvw[3];
    size_t i = 0;
    for (auto _ : state) {
        p.eval(p.model, 30.0, 1, xyz.data() + 3 * i, uvw);
        benchmark::DoNotOptimize(uvw);
        i = (i + 1) % kBatch;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VortexSinglePoint)->Unit(benchmark::kNanosecond);

// The plain implementation: per point, per layer, per vortex, std::exp.
void BM_ScalarStdExpBaseline(benchmark::State &state) {
    undertow::vortex::VortexFieldParams params;
    undertow::vortex::VortexField field(params);
    std::vector<std::vector<undertow::vortex::Vortex>> layers;
    for (int k = 0; k < params.layers; ++k) layers.push_back(field.vortices_at(k, 30.0));
    const std::vector<double> &xyz = points();
    std::vector<double> uvw(xyz.size());
    for (auto _ : state) {
        for (size_t q = 0; q < kBatch; ++q) {
            const double x = xyz[3 * q], y = xyz[3 * q + 1], d = -xyz[3 * q + 2];
            const int k = static_cast<int>(d / params.layer_spacing_m);
            const double w = d / params.layer_spacing_m - k;
            double uv[2][2] = {};
            for (int l = 0; l < 2; ++l)
                for (const auto &v :
                     layers[static_cast<size_t>(std::min(k + l, params.layers - 1))]) {
                    const double dx = x - v.x, dy = y - v.y, r2 = dx * dx + dy * dy;
                    const double f = v.sign * v.strength / (2 * M_PI * r2) *
                                     (1.0 - std::exp(-r2 / (v.core * v.core)));
                    uv[l][0] -= f * dy;
                    uv[l][1] += f * dx;
                }
            uvw[3 * q] = (1 - w) * uv[0][0] + w * uv[1][0];
            uvw[3 * q + 1] = (1 - w) * uv[0][1] + w * uv[1][1];
            uvw[3 * q + 2] = 0;
        }
        benchmark::DoNotOptimize(uvw.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
}
BENCHMARK(BM_ScalarStdExpBaseline)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
