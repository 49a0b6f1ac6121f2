// Several threads evaluate one model while others create and destroy their
// own; every thread must see the same numbers. Run under ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "undertow/loader.h"

#ifndef UNDERTOW_CONCURRENCY_PLUGIN
#define UNDERTOW_CONCURRENCY_PLUGIN "uniform"
#endif

namespace {

struct Case {
    const char *plugin;
    const char *config;
};

void hammer(const Case &c) {
    undertow_env *shared = nullptr;
    ASSERT_EQ(undertow_env_open(c.plugin, c.config, nullptr, &shared), ENV_OK)
        << undertow_last_error(nullptr);
    const size_t n = 257;
    std::vector<double> xyz(3 * n);
    for (size_t i = 0; i < n; ++i) {
        xyz[3 * i] = -900.0 + 7.0 * static_cast<double>(i);
        xyz[3 * i + 1] = 400.0 - 3.0 * static_cast<double>(i);
        xyz[3 * i + 2] = -0.37 * static_cast<double>(i);
    }
    std::vector<double> ref(3 * n);
    ASSERT_EQ(undertow_env_current_eval(shared, 30.0, n, xyz.data(), ref.data()), ENV_OK);

    std::atomic<int> mismatches{0}, failures{0};
    std::vector<std::thread> threads;
    for (int w = 0; w < 3; ++w)
        threads.emplace_back([&, w] {
            std::vector<double> out(3 * n);
            for (int it = 0; it < 40; ++it) {
                // Interleave other times so per-time caches are exercised.
                double t = (it + w) % 3 == 0 ? 30.0 : 30.0 + 61.0 * it;
                if (undertow_env_current_eval(shared, t, n, xyz.data(), out.data()) != ENV_OK)
                    failures++;
                if (t == 30.0 && std::memcmp(out.data(), ref.data(), out.size() * sizeof(double)))
                    mismatches++;
            }
        });
    for (int w = 0; w < 2; ++w)
        threads.emplace_back([&] {
            for (int it = 0; it < 8; ++it) {
                undertow_env *own = nullptr;
                if (undertow_env_open(c.plugin, c.config, nullptr, &own) != ENV_OK) {
                    failures++;
                    continue;
                }
                double p[3] = {1, 2, -3}, u[3];
                if (undertow_env_current_eval(own, 1.0, 1, p, u) != ENV_OK) failures++;
                undertow_env_destroy(own);
            }
        });
    for (auto &t : threads) t.join();
    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(mismatches.load(), 0);
    undertow_env_destroy(shared);
}

} // namespace

TEST(Concurrency, UniformSharedModelAndPrivateModels) {
    hammer({"uniform", R"({"velocity": [0.1, 0.2, 0.0]})"});
}

TEST(Concurrency, VortexSmoothSharedModelAndPrivateModels) { hammer({"vortex", R"({"seed": 3})"}); }

TEST(Concurrency, VortexStepWithNoiseSharedModelAndPrivateModels) {
    hammer({"vortex", R"({"seed": 4, "time_evolution": "step", "noise": {"enabled": true}})"});
}

TEST(Concurrency, CurrentsGridAndVortexSharedModelAndPrivateModels) {
    hammer(
        {"currents",
         "{\"origin\": {\"lat_deg\": 48, \"lon_deg\": -125.5}, \"epoch\": "
         "\"2024-10-28T03:00:00Z\", "
         "\"sources\": [{\"type\": \"grid\", \"file\": \"" UNDERTOW_SOURCE_DIR
         "/../shared/data/rtofs_global_wa_coast.nc\", \"cache_slices\": 2, \"outside\": \"clamp\", "
         "\"masked\": \"nearest\"}, {\"type\": \"vortex\", \"weight\": 0.5}]}"});
}

TEST(Concurrency, WavesSharedModelEvalTransferAndKinematics) {
    // Wrench, transfer functions (through the shared section-damping cache)
    // and kinematics from three threads on one model: the same numbers as
    // one thread, under ThreadSanitizer too.
    undertow_env *e = nullptr;
    ASSERT_EQ(
        undertow_env_open(
            "waves",
            R"({"strips": 16, "sea": {"spectrum": "jonswap", "frequencies": 8, "directions": 2}})",
            nullptr, &e),
        ENV_OK)
        << undertow_last_error(nullptr);
    env_body_state b{};
    b.struct_size = sizeof b;
    b.position[2] = -3;
    b.orientation[0] = 1;
    b.linear_velocity[0] = 1.2;
    auto work = [&](std::vector<double> &out) {
        double w[6], tf[48];
        for (int i = 0; i < 40; ++i) {
            undertow_env_wave_eval(e, 0.1 * i, &b, w);
            out.insert(out.end(), w, w + 6);
            env_wave_condition c{sizeof(env_wave_condition), 0, 0.5 + 0.05 * i, 1.0, 1.2, 3.0};
            undertow_env_wave_transfer(e, &c, tf);
            out.insert(out.end(), tf, tf + 48);
            const double xyz[3] = {1.0 * i, 2, -1};
            double v[3], a[3];
            undertow_env_wave_kinematics(e, 0.1 * i, 1, xyz, v, a);
            out.insert(out.end(), v, v + 3);
        }
    };
    std::vector<double> alone;
    work(alone);
    std::vector<std::vector<double>> outs(3);
    std::vector<std::thread> threads;
    for (auto &o : outs) threads.emplace_back([&, po = &o] { work(*po); });
    for (auto &t : threads) t.join();
    for (const auto &o : outs) EXPECT_EQ(o, alone);
    undertow_env_destroy(e);
}
