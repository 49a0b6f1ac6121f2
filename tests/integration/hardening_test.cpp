// Regressions for defects found from outside (issue 18 of the tracker), each
// failing before its fix: the boundary counts buffers in bytes, validates
// before it allocates, evaluates a batch with bad points without copying
// it, and lets no non-finite number leave with a status below ERROR.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "undertow/loader.h"

namespace {

struct Env {
    undertow_env *e = nullptr;
    Env(const char *plugin, const char *config) {
        EXPECT_EQ(undertow_env_open(plugin, config, nullptr, &e), ENV_OK)
            << undertow_last_error(nullptr);
    }
    ~Env() { undertow_env_destroy(e); }
};

constexpr const char *kSmallWaves =
    R"({"strips": 10, "sea": {"spectrum": "regular", "omega_rad_s": 1.0, "amplitude_m": 0.5}})";

long peak_rss_kib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

std::string message(const Env &env) { return undertow_last_error(env.e); }

} // namespace

// Item 14: n = SIZE_MAX / 24 + 1 passed a guard that counted doubles, and the
// byte count wrapped.
TEST(Hardening, PointCountIsCheckedInBytes) {
    Env env("uniform", "{}");
    double xyz[3] = {0, 0, -1}, uvw[3];
    const size_t n = std::numeric_limits<size_t>::max() / 24 + 1;
    EXPECT_EQ(undertow_env_current_eval(env.e, 0.0, n, xyz, uvw), ENV_ERROR);
    EXPECT_NE(message(env).find("overflows"), std::string::npos) << message(env);
    double grad[4];
    EXPECT_EQ(undertow_env_current_gradient(env.e, 0.0, std::numeric_limits<size_t>::max() / 32 + 1,
                                            xyz, grad),
              ENV_ERROR);
}

// Item 7: env_wave_kinematics allocated 6n doubles before it looked at t.
TEST(Hardening, KinematicsChecksTimeBeforeAnything) {
    Env env("waves", kSmallWaves);
    double xyz[3] = {0, 0, -2}, vel[3], acc[3];
    const long before = peak_rss_kib();
    EXPECT_EQ(undertow_env_wave_kinematics(env.e, std::nan(""), size_t(1) << 40, xyz, vel, acc),
              ENV_ERROR);
    EXPECT_NE(message(env).find("not finite"), std::string::npos) << message(env);
    EXPECT_LT(peak_rss_kib() - before, 16 * 1024);
}

// Item 7: one NaN point in a batch copied the whole batch (its points and
// results); now the good points go through in bounded chunks.
TEST(Hardening, OneBadPointCopiesNoBatch) {
    Env env("uniform", R"({"velocity": [0.5, -0.25, 0]})");
    const size_t n = 4000000; // 96 MB in, 96 MB out
    std::vector<double> xyz(3 * n, -1.0), uvw(3 * n, 0.0);
    xyz[3 * 1234] = std::nan("");
    const long before = peak_rss_kib();
    EXPECT_EQ(undertow_env_current_eval(env.e, 0.0, n, xyz.data(), uvw.data()), ENV_DISCARD);
    const long grown_kib = peak_rss_kib() - before;
    EXPECT_LT(grown_kib, 32 * 1024) << "the call raised the peak by " << grown_kib / 1024 << " MiB";
    EXPECT_TRUE(std::isnan(uvw[3 * 1234]));
    EXPECT_EQ(uvw[0], 0.5);
    EXPECT_EQ(uvw[3 * (n - 1) + 1], -0.25);
    EXPECT_NE(message(env).find("1 of 4000000 points"), std::string::npos) << message(env);
}

// Item 11: a surge speed of 1e308 gave a NaN wrench with ENV_OK.
TEST(Hardening, AnAbsurdBodyStateIsAnErrorNotANaNWrench) {
    Env env("waves", kSmallWaves);
    env_body_state b{};
    b.struct_size = sizeof b;
    b.position[2] = -2;
    b.orientation[0] = 1;
    b.linear_velocity[0] = 1e308;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(env.e, 1.0, &b, w), ENV_ERROR);
    EXPECT_NE(message(env).find("out of range"), std::string::npos) << message(env);
    b.linear_velocity[0] = 2.0;
    EXPECT_LE(undertow_env_wave_eval(env.e, 1.0, &b, w), ENV_WARNING) << message(env);
    for (double x : w) EXPECT_TRUE(std::isfinite(x));
}
