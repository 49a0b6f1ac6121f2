// env_current_eval, env_current_gradient, env_wave_eval and the 1.2 wave
// entry points with arbitrary doubles (NaN, Inf, denormals, 1e308 arise
// from raw bytes) on models of every plugin. Finite points must give finite
// velocities; a wave load the plugin calls valid must be finite.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_plugins.hpp"

namespace {

struct Models {
    std::vector<std::pair<const fuzz::Plugin *, env_model *>> all;
    Models() {
        const char *configs[][2] = {
            {"uniform", "{\"velocity\": [0.2, -0.1, 0.0]}"},
            {"vortex", "{\"seed\": 5, \"noise\": {\"enabled\": true}}"},
            {"vortex",
             "{\"seed\": 6, \"time_evolution\": \"step\", \"vertical_blend\": \"linear\"}"},
            {"currents", "{\"sources\": [{\"type\": \"tide\", \"constituents\": [{\"name\": "
                         "\"M2\", \"u\": [0.5, 10], \"v\": [0.1, 100]}],"
                         " \"depth_profile\": {\"type\": \"log\", \"water_depth_m\": 30}}, "
                         "{\"type\": \"noise\"},"
                         " {\"type\": \"vortex\", \"weight\": 0.2, \"region\": {\"x_m\": [-500, "
                         "500], \"taper_m\": 50}}]}"},
            // The free-surface solution (near the surface or the floor) costs
            // seconds at each new submergence, under the sanitizers more than
            // the fuzzer's budget for one input: it stays off here; its own
            // inputs are the tests' and fuzz_flow_cache's.
            {"waves", "{\"strips\": 12, \"sea\": {\"spectrum\": \"jonswap\", \"frequencies\": 6, "
                      "\"directions\": 2}, \"water\": {\"depth_m\": 40}, "
                      "\"free_surface_3d\": \"off\"}"},
        };
        for (const auto &c : configs)
            for (const fuzz::Plugin &p : fuzz::plugins())
                if (p.name == c[0]) {
                    env_model *m = nullptr;
                    if (p.create(c[1], nullptr, &m) != ENV_OK) __builtin_trap();
                    all.push_back({&p, m});
                }
    }
};

Models *g_models = nullptr;

// Traps with a reason: the compiler folds bare __builtin_trap()s into one.
[[noreturn]] void fail(const char *why, const std::string &plugin) {
    std::fprintf(stderr, "fuzz_eval: %s (plugin %s)\n", why, plugin.c_str());
    __builtin_trap();
}

} // namespace

// Models are made once, before fuzzing, so that LeakSanitizer's per-input
// check does not count them.
extern "C" int LLVMFuzzerInitialize(int *, char ***) {
    g_models = new Models;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Models &models = *g_models;
    if (size < 9) return 0;
    const size_t which = data[0] % models.all.size();
    double t;
    std::memcpy(&t, data + 1, 8);
    const size_t n = (size - 9) / 24;
    std::vector<double> xyz(3 * n), out(4 * n + 8);
    if (n) std::memcpy(xyz.data(), data + 9, 24 * n);
    const auto &[p, m] = models.all[which];
    const env_status st = p->current(m, t, n, n ? xyz.data() : nullptr, n ? out.data() : nullptr);
    if (st == ENV_OK || st == ENV_DISCARD)
        for (size_t i = 0; i < n; ++i) {
            const bool finite_in = std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) &&
                                   std::isfinite(xyz[3 * i + 2]);
            const bool finite_out = std::isfinite(out[3 * i]) && std::isfinite(out[3 * i + 1]) &&
                                    std::isfinite(out[3 * i + 2]);
            // Pure analytical models have a value at every finite point.
            if (finite_in && !finite_out && st == ENV_OK)
                fail("a finite point gave a non-finite current with OK", p->name);
            if (finite_in && !finite_out && std::fabs(t) < 1e15 && p->name != "currents")
                fail("an analytical model gave a non-finite current", p->name);
        }
    p->gradient(m, t, n, n ? xyz.data() : nullptr, n ? out.data() : nullptr);
    env_body_state body{};
    body.struct_size = sizeof(body);
    const size_t take = std::min(size - 9, sizeof(double) * 13);
    std::memcpy(body.position, data + 9, take);
    double w[6];
    const env_status ws = p->wave(m, t, &body, w);
    if (ws <= ENV_WARNING)
        for (double x : w)
            if (!std::isfinite(x)) fail("a wave wrench returned as valid is not finite", p->name);
    if (n) {
        std::vector<double> acc(3 * n);
        p->kinematics(m, t, n, xyz.data(), out.data(), acc.data());
    }
    env_wave_condition c{};
    c.struct_size = sizeof c;
    std::memcpy(&c.omega, data + 9, std::min(size - 9, sizeof(double) * 4));
    double tf[48];
    if (p->transfer(m, &c, tf) <= ENV_WARNING)
        for (double x : tf)
            if (!std::isfinite(x))
                fail("a transfer function returned as valid is not finite", p->name);
    return 0;
}
