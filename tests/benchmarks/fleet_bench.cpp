// Many vehicles, one field: a MuJoCo host stepping 100 REMUS vehicles with
// one batched env_current_eval per step, per vehicle, against the same
// currents asked one vehicle at a time, all in one run.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "irregular_motion.hpp"
#include "mujoco_host.hpp"
#include "radiation_memory.hpp"
#include "undertow/loader.h"
#include "undertow/radiation.h"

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

// The radiation memory of 100 vehicles for one 0.01 s step: the convolution
// over the REMUS 100's 2000-sample kernel (the reference), against
// libundertow's state-space model of the same kernel, all in one call.
struct Memory {
    undertow_env *env = nullptr;
    std::vector<double> kernel = std::vector<double>(36 * 2000);
    undertow_radiation *model = nullptr;
    size_t state_size = 0;
    Memory() {
        setenv("UNDERTOW_PLUGIN_PATH", UNDERTOW_PLUGIN_DIR, 1);
        double ainf[36];
        if (undertow_env_open("waves", "{}", nullptr, &env) >= ENV_ERROR ||
            undertow_env_wave_impulse_response(env, 2.0, 0.01, 2000, ainf, kernel.data()) >=
                ENV_ERROR ||
            undertow_radiation_fit(env, 2.0, 0.01, 0.02, &model) >= ENV_ERROR)
            std::abort();
        undertow_radiation_report r{};
        r.struct_size = sizeof r;
        undertow_radiation_get_report(model, &r);
        state_size = r.state_size;
    }
};
Memory &memory() {
    static Memory m;
    return m;
}
std::array<double, 6> nu_at(size_t vehicle, int step) {
    std::array<double, 6> nu{};
    for (int i = 0; i < 6; ++i)
        nu[static_cast<size_t>(i)] = 0.1 * std::sin(0.01 * step + static_cast<double>(vehicle) + i);
    return nu;
}

void BM_RadiationConvolution100(benchmark::State &st) {
    Memory &m = memory();
    std::vector<undertow::mujoco_host::RadiationMemory> mem(100, {m.kernel, 0.01});
    int step = 0;
    for (auto _ : st) {
        for (size_t v = 0; v < mem.size(); ++v)
            benchmark::DoNotOptimize(mem[v].push(nu_at(v, step)));
        ++step;
    }
}
BENCHMARK(BM_RadiationConvolution100)->Unit(benchmark::kMicrosecond);

void BM_RadiationStateSpace100(benchmark::State &st) {
    Memory &m = memory();
    std::vector<double> state(100 * m.state_size, 0.0), nu(600), force(600);
    int step = 0;
    for (auto _ : st) {
        for (size_t v = 0; v < 100; ++v) {
            const auto n = nu_at(v, step);
            std::copy(n.begin(), n.end(), nu.begin() + static_cast<long>(6 * v));
        }
        undertow_radiation_step(m.model, 100, nu.data(), state.data(), force.data());
        benchmark::DoNotOptimize(force.data());
        ++step;
    }
    st.counters["state_doubles_per_vehicle"] = static_cast<double>(m.state_size);
}
BENCHMARK(BM_RadiationStateSpace100)->Unit(benchmark::kMicrosecond);

// The state-space load against the trapezoidal convolution of the same
// kernel over that run: the largest relative RMS over the modes that carry
// memory (roll's is 1e-9 of heave's). The sea peaks at 0.9 rad/s, where the
// REMUS 2 m down radiates little: the load lives on the flank of B(ω).
double state_space_rms_error() {
    Memory &m = memory();
    const double dt = 0.01;
    const size_t steps = 60000, nk = m.kernel.size() / 36;
    const std::vector<double> v = undertow::testing::irregular_motion(steps, dt);
    std::vector<double> state(m.state_size, 0.0), force(6);
    double err2[6] = {}, ref2[6] = {};
    for (size_t n = 0; n < steps; ++n) {
        undertow_radiation_step(m.model, 1, &v[6 * n], state.data(), force.data());
        double ref[6] = {};
        for (size_t j = 0; j < nk && j <= n; ++j) {
            const double w = (j == 0 || j + 1 == nk) ? 0.5 * dt : dt;
            const double *k = &m.kernel[36 * j], *vel = &v[6 * (n - j)];
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) ref[r] -= w * k[6 * r + c] * vel[c];
        }
        for (int r = 0; r < 6; ++r) {
            err2[r] += std::pow(force[static_cast<size_t>(r)] - ref[r], 2);
            ref2[r] += ref[r] * ref[r];
        }
    }
    double worst = 0;
    for (int r : {0, 1, 2, 4, 5}) worst = std::max(worst, std::sqrt(err2[r] / ref2[r]));
    return worst;
}

// The goal's fleet: 1000 vehicles at 100 Hz, one call a step.
void BM_RadiationStateSpace1000(benchmark::State &st) {
    Memory &m = memory();
    static const double rms = state_space_rms_error();
    const size_t n = 1000;
    std::vector<double> state(n * m.state_size, 0.0), nu(6 * n), force(6 * n);
    int step = 0;
    for (auto _ : st) {
        for (size_t v = 0; v < n; ++v) {
            const auto q = nu_at(v, step);
            std::copy(q.begin(), q.end(), nu.begin() + static_cast<long>(6 * v));
        }
        undertow_radiation_step(m.model, n, nu.data(), state.data(), force.data());
        benchmark::DoNotOptimize(force.data());
        ++step;
    }
    st.counters["rms_against_convolution"] = rms;
}
BENCHMARK(BM_RadiationStateSpace1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
