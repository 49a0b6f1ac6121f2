// Linear wave theory against the oracles of physics.md section 3.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "undertow/waves/linear_wave.hpp"

using namespace undertow::waves;

TEST(Dispersion, MatchesTheTableToOneTenThousandth) {
    const double inf = std::numeric_limits<double>::infinity();
    struct Row {
        double omega, depth, k;
    } rows[] = {{1, 1, 0.3248}, {1, 10, 0.1216}, {1, inf, 0.1019},
                {2, 1, 0.6853}, {2, 10, 0.4080}, {2, inf, 0.4077},
                {4, 1, 1.7356}, {4, 10, 1.6310}, {4, inf, 1.6310}};
    for (const Row &r : rows)
        EXPECT_NEAR(wave_number(r.omega, r.depth), r.k, 1e-4) << r.omega << " " << r.depth;
    EXPECT_THROW(wave_number(0.0, 10), std::domain_error);
    EXPECT_THROW(wave_number(NAN, 10), std::domain_error);
}

TEST(Dispersion, SatisfiesTheRelationToRoundOff) {
    for (double h : {0.5, 3.0, 30.0, 300.0})
        for (double w : {0.2, 0.7, 1.5, 3.0}) {
            const double k = wave_number(w, h);
            EXPECT_NEAR(kGravity * k * std::tanh(k * h), w * w, 1e-12 * w * w) << w << " " << h;
        }
}

TEST(Dispersion, DopplerShiftedByACurrentAlongTheWaves) {
    // ω = σ(k) + k U_c on the branch continuous with U_c = 0: a following
    // current lengthens the waves, an opposing one shortens them, and a
    // strong enough opposing one blocks them (deep water: ω > g / 4|U_c|).
    const double inf = std::numeric_limits<double>::infinity();
    for (double h : {2.0, 10.0, inf})
        for (double w : {0.4, 1.0, 2.5})
            for (double U : {-0.5, -0.2, 0.0, 0.3, 1.0}) {
                double sigma = 0;
                const double k = wave_number_in_current(w, h, U, sigma);
                if (U < 0 && !std::isfinite(h) && w > kGravity / (4 * -U)) {
                    EXPECT_TRUE(std::isnan(k)) << w << " " << U;
                    continue;
                }
                ASSERT_TRUE(std::isfinite(k)) << w << " " << h << " " << U;
                const double th = std::isfinite(h) ? std::tanh(k * h) : 1.0;
                EXPECT_NEAR(sigma * sigma, kGravity * k * th, 1e-10 * w * w);
                EXPECT_NEAR(sigma + k * U, w, 1e-12 * w);
                const double k0 = wave_number(w, h);
                if (U > 0) {
                    EXPECT_LT(k, k0);
                }
                if (U < 0) {
                    EXPECT_GT(k, k0);
                }
            }
    double sigma = 0;
    EXPECT_TRUE(std::isnan(wave_number_in_current(3.0, inf, -1.0, sigma)));
    EXPECT_TRUE(std::isnan(sigma));
}

TEST(RegularWaves, ElevationVelocityAndPressureAgree) {
    for (double h : {3.0, 15.0, std::numeric_limits<double>::infinity()}) {
        RegularWave w = RegularWave::make(0.5, 1.2, 0.7, h);
        // p = ρ g η at the surface; the vertical velocity there is dη/dt.
        const double x = 3.0, y = -2.0, t = 1.7, dt = 1e-6;
        EXPECT_NEAR(w.dynamic_pressure(1025, x, y, 0.0, t), 1025 * kGravity * w.elevation(x, y, t),
                    1e-9);
        const double deta = (w.elevation(x, y, t + dt) - w.elevation(x, y, t - dt)) / (2 * dt);
        EXPECT_NEAR(w.velocity(x, y, 0.0, t)[2], deta, 1e-6) << h;
        // Acceleration is the time derivative of velocity.
        const auto a = w.acceleration(x, y, -1.0, t);
        for (int i = 0; i < 3; ++i) {
            const double d = (w.velocity(x, y, -1.0, t + dt)[static_cast<size_t>(i)] -
                              w.velocity(x, y, -1.0, t - dt)[static_cast<size_t>(i)]) /
                             (2 * dt);
            EXPECT_NEAR(a[static_cast<size_t>(i)], d, 1e-6);
        }
        // Horizontal velocity points along the travel direction under a crest.
        const auto v = w.velocity(0, 0, -0.5, 0.0);
        EXPECT_NEAR(std::atan2(v[1], v[0]), 0.7, 1e-12);
    }
}

TEST(RegularWaves, FroudeKrylovCircleOracleNumbers) {
    // physics.md section 4, REMUS-size circle, beam seas (κ = 0): per unit
    // length and amplitude, heave ρ g k S(-f) π r² and sway ρ g k C(-f) π r².
    const double rho = 1025, r = 0.0955, inf = std::numeric_limits<double>::infinity();
    struct Row {
        double depth, f, omega, sway, heave;
    } rows[] = {{inf, 0.5, 2, 95.81, 95.81},
                {inf, 0.5, 4, 207.89, 207.89},
                {3, 1, 2, 91.37, 66.51},
                {1.5, 0.5, 2, 139.85, 73.18}};
    for (const Row &row : rows) {
        RegularWave w = RegularWave::make(1.0, row.omega, M_PI / 2, row.depth);
        EXPECT_NEAR(rho * kGravity * w.k * w.C(-row.f) * M_PI * r * r, row.sway, 0.01 * row.sway)
            << row.depth;
        EXPECT_NEAR(rho * kGravity * w.k * w.S(-row.f) * M_PI * r * r, row.heave, 0.01 * row.heave)
            << row.depth;
    }
}

TEST(RegularWaves, EncounterFrequency) {
    const double k = wave_number(1.0, 1e9);
    EXPECT_NEAR(encounter_frequency(1.0, k, 2.0, M_PI), 1.0 + 2.0 * k, 1e-12); // head seas: faster
    EXPECT_NEAR(encounter_frequency(1.0, k, 2.0, 0.0), 1.0 - 2.0 * k, 1e-12);  // following
    EXPECT_NEAR(encounter_frequency(1.0, k, 2.0, M_PI / 2), 1.0, 1e-12);
}
