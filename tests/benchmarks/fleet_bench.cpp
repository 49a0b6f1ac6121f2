// Many vehicles, one field: a MuJoCo host stepping 100 REMUS vehicles with
// one batched env_current_eval per step, per vehicle, against the same
// currents asked one vehicle at a time, all in one run.
#include <benchmark/benchmark.h>

#include <vector>

#include "mujoco_host.hpp"
#include "undertow/loader.h"

using namespace undertow::mujoco_host;

namespace {

const char *kVortex = R"({"seed": 4, "vortices_per_layer": 80, "layers": 10})";

std::vector<Eigen::Vector3d> fleet(int n) {
    std::vector<Eigen::Vector3d> s;
    for (int i = 0; i < n; ++i)
        s.push_back({-500.0 + 10.0 * (i % 10), -500.0 + 10.0 * (i / 10), -5.0 - 0.3 * i});
    return s;
}

void BM_FleetStep100Vehicles(benchmark::State &st) {
    HostOptions o;
    o.currents_plugin = "vortex";
    o.currents_config = kVortex;
    o.starts = fleet(100);
    o.mesh_path = UNDERTOW_REMUS_STL;
    o.mjcf_out = "/tmp/undertow_fleet_bench.xml";
    MujocoHost h(o);
    for (auto _ : st) h.step();
    st.SetItemsProcessed(st.iterations() * 100); // vehicle-steps
}
BENCHMARK(BM_FleetStep100Vehicles)->Unit(benchmark::kMicrosecond);

void currents(benchmark::State &st, bool batched) {
    undertow_env *e = nullptr;
    if (undertow_env_open("vortex", kVortex, nullptr, &e) != ENV_OK) std::abort();
    std::vector<double> xyz, uvw(300);
    for (const auto &p : fleet(100)) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    double t = 0;
    for (auto _ : st) {
        if (batched) {
            undertow_env_current_eval(e, t, 100, xyz.data(), uvw.data());
        } else {
            for (int i = 0; i < 100; ++i)
                undertow_env_current_eval(e, t, 1, &xyz[3 * i], &uvw[3 * i]);
        }
        t += 0.01;
        benchmark::DoNotOptimize(uvw.data());
    }
    st.SetItemsProcessed(st.iterations() * 100);
    undertow_env_destroy(e);
}
void BM_Currents100OneBatchedCall(benchmark::State &st) { currents(st, true); }
void BM_Currents100OneCallPerVehicle(benchmark::State &st) { currents(st, false); }
BENCHMARK(BM_Currents100OneBatchedCall)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Currents100OneCallPerVehicle)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
