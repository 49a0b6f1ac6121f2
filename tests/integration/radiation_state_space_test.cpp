// The radiation memory as a state-space model (include/undertow/radiation.h)
// held against the Cummins convolution it replaces, the energy it may never
// give, and the arguments it must refuse.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "irregular_motion.hpp"
#include "undertow/radiation.h"

namespace {

struct Waves {
    undertow_env *env = nullptr;
    Waves() {
        setenv("UNDERTOW_PLUGIN_PATH", UNDERTOW_PLUGIN_DIR, 1);
        EXPECT_LT(undertow_env_open("waves", "{}", nullptr, &env), ENV_ERROR);
    }
    ~Waves() { undertow_env_destroy(env); }
};

struct Fitted {
    undertow_radiation *model = nullptr;
    undertow_radiation_report report{};
    Fitted(undertow_env *env, double dt, double tolerance = 0.02) {
        report.struct_size = sizeof(undertow_radiation_report);
        EXPECT_EQ(undertow_radiation_fit(env, 2.0, dt, tolerance, &model), ENV_OK)
            << undertow_radiation_last_error(nullptr);
        if (model) {
            EXPECT_EQ(undertow_radiation_get_report(model, &report), ENV_OK);
        }
    }
    ~Fitted() { undertow_radiation_destroy(model); }
};

// One fit at dt 0.01 s for the tests that only step it (a fit is ~2 s, and
// ten times that under the sanitizers).
Waves &waves() {
    static Waves w;
    return w;
}
Fitted &fitted() {
    static Fitted f(waves().env, 0.01);
    return f;
}

// A velocity history with the spread of a vehicle in waves: a few incommensurate
// sines per mode, body FLU.
std::vector<double> velocities(size_t steps, double dt) {
    std::vector<double> v(6 * steps);
    for (size_t n = 0; n < steps; ++n) {
        const double t = dt * static_cast<double>(n);
        for (int i = 0; i < 6; ++i) {
            const double s = i < 3 ? 0.3 : 0.1;
            v[6 * n + static_cast<size_t>(i)] =
                s *
                (std::sin((1.1 + 0.37 * i) * t) + 0.6 * std::sin((2.9 + 0.21 * i) * t + i) +
                 0.3 * std::sin((4.3 + 0.13 * i) * t + 2 * i)) *
                (1 - std::exp(-t)); // from rest
        }
    }
    return v;
}

} // namespace

namespace {

// The state-space load over a motion against the plugin's kernel convolved,
// trapezoidal, as a host does: the relative RMS per mode.
std::array<double, 6> relative_rms_against_convolution(const Fitted &f,
                                                       const std::vector<double> &v, double dt,
                                                       size_t nk) {
    const size_t steps = v.size() / 6;
    std::vector<double> ainf(36), kernel(36 * nk);
    EXPECT_EQ(
        undertow_env_wave_impulse_response(waves().env, 2.0, dt, nk, ainf.data(), kernel.data()),
        ENV_OK);
    std::vector<double> state(f.report.state_size, 0.0), force(6);
    std::array<double, 6> err2{}, ref2{}, out{};
    for (size_t n = 0; n < steps; ++n) {
        EXPECT_EQ(undertow_radiation_step(f.model, 1, &v[6 * n], state.data(), force.data()),
                  ENV_OK);
        double ref[6] = {};
        for (size_t j = 0; j < nk && j <= n; ++j) {
            const double wgt = (j == 0 || j + 1 == nk) ? 0.5 * dt : dt;
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c)
                    ref[r] -= wgt * kernel[36 * j + static_cast<size_t>(6 * r + c)] *
                              v[6 * (n - j) + static_cast<size_t>(c)];
        }
        for (size_t r = 0; r < 6; ++r) {
            err2[r] += (force[r] - ref[r]) * (force[r] - ref[r]);
            ref2[r] += ref[r] * ref[r];
        }
    }
    for (size_t r = 0; r < 6; ++r) out[r] = std::sqrt(err2[r] / ref2[r]);
    return out;
}

} // namespace

TEST(RadiationStateSpace, ReplacesTheConvolutionWithinItsFitError) {
    Fitted &f = fitted();
    ASSERT_TRUE(f.model);
    EXPECT_LE(f.report.fit_error, 0.02);
    EXPECT_GT(f.report.terms, 0u);
    // The fit bounds each transfer function's error relative to its own size
    // over the band, so no motion within the band sees more in its load.
    const double dt = 0.01;
    const std::array<double, 6> rms =
        relative_rms_against_convolution(f, velocities(6000, dt), dt, 2000);
    // Heave, sway, surge, pitch, yaw carry the memory (roll's is 1e-9 of heave's).
    for (int r : {0, 1, 2, 4, 5}) {
        std::printf("mode %d: relative RMS against the convolution %.4f\n", r,
                    rms[static_cast<size_t>(r)]);
        EXPECT_LT(rms[static_cast<size_t>(r)], f.report.fit_error) << "mode " << r;
    }
    std::printf("%u filters, %zu doubles of state, fit error %.4f\n", f.report.terms,
                f.report.state_size, f.report.fit_error);
}

TEST(RadiationStateSpace, WithinOnePercentInASeaOnTheFlankOfItsDamping) {
    // The issue's goal: a sea peaked at 0.9 rad/s (and one at 0.6), where the
    // REMUS 2 m down radiates 10-20 % of its peak damping: 300 s each, the
    // kernel convolved over 10 s (it is 1e-6 of its peak by then).
    Fitted &f = fitted();
    ASSERT_TRUE(f.model);
    const double dt = 0.01;
    for (const double peak : {0.6, 0.9}) {
        const std::array<double, 6> rms = relative_rms_against_convolution(
            f, undertow::testing::irregular_motion(30000, dt, peak), dt, 1000);
        for (int r : {0, 1, 2, 4, 5}) {
            std::printf("sea peaked at %.1f rad/s, mode %d: relative RMS %.4f\n", peak, r,
                        rms[static_cast<size_t>(r)]);
            EXPECT_LT(rms[static_cast<size_t>(r)], 0.01) << "mode " << r << ", peak " << peak;
        }
    }
}

// The fitted model holds the frequency domain it came from: B(ω) = ∫ K(t) cos ωt dt
// and A(ω) = A∞ − (1/ω) ∫ K(t) sin ωt dt (Ogilvie), integrated from the fitted
// kernel, against the plugin's B(ω) and the A(ω) its kernel implies (the
// kernel is made from B alone; where the plugin's own A(ω) does not follow
// its B by Ogilvie's relation, no fit of the kernel could give it).
namespace {
struct Recovery {
    double added_mass = 0; // the fit's A against the kernel's, over |A|
    double damping = 0;    // the fit's B against the plugin's, over its largest
    double model_gap = 0;  // the plugin's A(ω) against its kernel's, over |A|
};
Recovery recovery(undertow_env *env, undertow_radiation *model, double submergence) {
    Recovery r;
    const double dt = 0.01, span = 200.0; // the slowest filter has decayed by then
    const size_t nt = static_cast<size_t>(span / dt) + 1;
    std::vector<double> kernel(36 * nt);
    for (size_t n = 0; n < nt; ++n)
        EXPECT_EQ(undertow_radiation_kernel(model, dt * static_cast<double>(n), &kernel[36 * n]),
                  ENV_OK);
    // The plugin's kernel, 60 s at the same step (it has died away by then).
    const size_t nk = static_cast<size_t>(60.0 / dt) + 1;
    std::vector<double> ainf(36), own(36 * nk);
    EXPECT_EQ(undertow_env_wave_impulse_response(env, submergence, dt, nk, ainf.data(), own.data()),
              ENV_OK);
    std::vector<double> omegas;
    for (double om = 0.25; om <= 8.0; om *= 1.15) omegas.push_back(om);
    std::vector<std::array<double, 36>> added(omegas.size()), damped(omegas.size());
    for (size_t k = 0; k < omegas.size(); ++k) {
        env_wave_condition c{sizeof(env_wave_condition), 0, omegas[k], 0.0, 0.0, submergence};
        EXPECT_LT(undertow_env_wave_radiation(env, &c, added[k].data(), damped[k].data()),
                  ENV_ERROR);
    }
    for (int m : {0, 1, 2, 4, 5}) { // roll's memory is 1e-9 of heave's
        const size_t e = static_cast<size_t>(7 * m);
        double b_max = 0;
        for (size_t k = 0; k < omegas.size(); ++k) b_max = std::max(b_max, std::fabs(damped[k][e]));
        for (size_t k = 0; k < omegas.size(); ++k) {
            double cs = 0, sn = 0, sk = 0; // trapezoidal
            for (size_t n = 0; n < nt; ++n) {
                const double t = dt * static_cast<double>(n), wgt = n == 0 ? 0.5 * dt : dt;
                cs += wgt * kernel[36 * n + e] * std::cos(omegas[k] * t);
                sn += wgt * kernel[36 * n + e] * std::sin(omegas[k] * t);
                if (n < nk) sk += wgt * own[36 * n + e] * std::sin(omegas[k] * t);
            }
            const double a = added[k][e], a_fit = ainf[e] - sn / omegas[k],
                         a_kernel = ainf[e] - sk / omegas[k];
            r.added_mass = std::max(r.added_mass, std::fabs(a_fit - a_kernel) / std::fabs(a));
            r.damping = std::max(r.damping, std::fabs(cs - damped[k][e]) / b_max);
            r.model_gap = std::max(r.model_gap, std::fabs(a - a_kernel) / std::fabs(a));
        }
    }
    return r;
}
} // namespace

TEST(RadiationStateSpace, RecoversTheAddedMassAndDampingItWasFittedTo) {
    // The REMUS 2 m down, where A(ω) is its infinite-frequency value (the
    // free surface is left out that deep), and its strips 0.5 m down, whose
    // sections' added mass changes with ω by the free surface.
    Waves &w = waves();
    Fitted &deep = fitted();
    ASSERT_TRUE(deep.model);
    const Recovery d = recovery(w.env, deep.model, 2.0);
    undertow_env *strips = nullptr;
    ASSERT_LT(undertow_env_open("waves", R"({"corrections": "none"})", nullptr, &strips),
              ENV_ERROR);
    undertow_radiation *near = nullptr;
    ASSERT_LT(undertow_radiation_fit(strips, 0.5, 0.01, 0.02, &near), ENV_ERROR);
    const Recovery n = recovery(strips, near, 0.5);
    undertow_radiation_destroy(near);
    undertow_env_destroy(strips);
    for (const auto &[name, r] : {std::pair{"2 m", d}, std::pair{"0.5 m, strips", n}})
        std::printf("%s: A within %.4f of A, B within %.4f of its largest; the plugin's A(w) "
                    "%.4f of A from its kernel's\n",
                    name, r.added_mass, r.damping, r.model_gap);
    // The issue's goal, 2 %. B is the fit's error in frequency, which the fit
    // bounds by its tolerance (0.02) as it bounds the kernel's.
    for (const Recovery &r : {d, n}) {
        EXPECT_LT(r.added_mass, 0.02);
        EXPECT_LT(r.damping, 0.02);
    }
}

TEST(RadiationStateSpace, NeverGivesTheBodyEnergy) {
    // Passive: the work of the memory load on the body, from rest, is never
    // positive, whatever the motion (the fit's filters are positive real and
    // its matrices positive semidefinite).
    Waves &w = waves();
    const double dt = 0.02;
    Fitted f(w.env, dt);
    ASSERT_TRUE(f.model);
    for (unsigned seed : {1u, 2u, 3u}) {
        std::srand(seed);
        std::vector<double> state(f.report.state_size, 0.0), force(6), prev(6, 0.0), v(6);
        double work = 0, scale = 0;
        for (int n = 0; n < 5000; ++n) {
            for (int i = 0; i < 6; ++i)
                v[static_cast<size_t>(i)] =
                    0.9 * prev[static_cast<size_t>(i)] +
                    0.1 * (2.0 * std::rand() / RAND_MAX - 1.0) * (i < 3 ? 1.0 : 0.3);
            ASSERT_EQ(undertow_radiation_step(f.model, 1, v.data(), state.data(), force.data()),
                      ENV_OK);
            for (int i = 0; i < 6; ++i) {
                work += force[static_cast<size_t>(i)] * v[static_cast<size_t>(i)] * dt;
                scale += std::fabs(force[static_cast<size_t>(i)] * v[static_cast<size_t>(i)]) * dt;
            }
            prev = v;
            ASSERT_LE(work, 1e-9 * scale) << "seed " << seed << ", step " << n;
        }
    }
}

TEST(RadiationStateSpace, ManyVehiclesInOneCallAreEachAloneToTheBit) {
    Waves &w = waves();
    Fitted &f = fitted();
    ASSERT_TRUE(f.model);
    const size_t n = 5, S = f.report.state_size;
    std::vector<double> states(n * S, 0.0), alone(n * S, 0.0), force(6 * n), one(6);
    const std::vector<double> v = velocities(400, 0.01);
    for (size_t step = 0; step < 400; step += 5) {
        std::vector<double> batch(6 * n);
        for (size_t k = 0; k < n; ++k)
            for (int i = 0; i < 6; ++i)
                batch[6 * k + static_cast<size_t>(i)] =
                    v[6 * ((step + 17 * k) % 400) + static_cast<size_t>(i)];
        ASSERT_EQ(undertow_radiation_step(f.model, n, batch.data(), states.data(), force.data()),
                  ENV_OK);
        for (size_t k = 0; k < n; ++k) {
            ASSERT_EQ(undertow_radiation_step(f.model, 1, &batch[6 * k], &alone[S * k], one.data()),
                      ENV_OK);
            for (int i = 0; i < 6; ++i)
                EXPECT_EQ(std::bit_cast<uint64_t>(one[static_cast<size_t>(i)]),
                          std::bit_cast<uint64_t>(force[6 * k + static_cast<size_t>(i)]));
        }
    }
    // The same inputs fit the same model.
    Fitted g(w.env, 0.01);
    double a[36], b[36];
    ASSERT_EQ(undertow_radiation_kernel(f.model, 1.3, a), ENV_OK);
    ASSERT_EQ(undertow_radiation_kernel(g.model, 1.3, b), ENV_OK);
    for (int i = 0; i < 36; ++i)
        EXPECT_EQ(std::bit_cast<uint64_t>(a[i]), std::bit_cast<uint64_t>(b[i]));
}

TEST(RadiationStateSpace, BadArgumentsAreRefusedWithAReason) {
    Waves &w = waves();
    undertow_radiation *m = reinterpret_cast<undertow_radiation *>(0x1);
    EXPECT_EQ(undertow_radiation_fit(nullptr, 2, 0.01, 0.02, &m), ENV_ERROR);
    EXPECT_EQ(m, nullptr);
    EXPECT_NE(std::string(undertow_radiation_last_error(nullptr)).find("env is NULL"),
              std::string::npos);
    EXPECT_EQ(undertow_radiation_fit(w.env, 2, 0, 0.02, &m), ENV_ERROR);
    EXPECT_NE(std::string(undertow_radiation_last_error(nullptr)).find("dt"), std::string::npos);
    EXPECT_EQ(undertow_radiation_fit(w.env, 2, 0.01, 0.9, &m), ENV_ERROR);
    EXPECT_EQ(undertow_radiation_fit(w.env, -1, 0.01, 0.02, &m), ENV_ERROR);
    EXPECT_NE(std::string(undertow_radiation_last_error(nullptr)).find("kernel"),
              std::string::npos);
    undertow_env *vortex = nullptr;
    ASSERT_LT(undertow_env_open("vortex", "{}", nullptr, &vortex), ENV_ERROR);
    EXPECT_EQ(undertow_radiation_fit(vortex, 2, 0.01, 0.02, &m), ENV_ERROR);
    undertow_env_destroy(vortex);

    // Any model refuses the same way: the coarsest tolerance, a fit of a
    // few filters.
    Fitted f(w.env, 0.01, 0.5);
    ASSERT_TRUE(f.model);
    std::vector<double> state(f.report.state_size, 0.25), before = state, force(6);
    double v[6] = {0.1, 0, NAN, 0, 0, 0};
    EXPECT_EQ(undertow_radiation_step(f.model, 1, v, state.data(), force.data()), ENV_ERROR);
    EXPECT_EQ(state, before);
    EXPECT_TRUE(std::isnan(force[0]));
    EXPECT_NE(std::string(undertow_radiation_last_error(f.model)).find("non-finite"),
              std::string::npos);
    EXPECT_EQ(undertow_radiation_step(f.model, 1, nullptr, state.data(), force.data()), ENV_ERROR);
    undertow_radiation_report small{};
    small.struct_size = 4;
    EXPECT_EQ(undertow_radiation_get_report(f.model, &small), ENV_ERROR);
    EXPECT_EQ(undertow_radiation_kernel(f.model, -1, force.data()), ENV_ERROR);
}
