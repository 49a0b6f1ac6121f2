#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "undertow/vortex/vortex_kernel.hpp"
#include "vortex_avx512.hpp"

using namespace undertow::vortex;

TEST(VortexKernel, OneMinusExpIsAccurateAtEveryScale) {
    double worst = 0.0;
    for (double s = 1e-300; s < 1000.0; s *= 1.01) {
        const double ref = -std::expm1(-s);
        const double got = one_minus_exp_neg(s);
        worst = std::max(worst, std::fabs(got - ref) / ref);
    }
    // A few ulp: the Taylor tail is below 2e-16 and the reduction is exact.
    EXPECT_LT(worst, 1e-15);
    EXPECT_EQ(one_minus_exp_neg(0.0), 0.0);
    EXPECT_EQ(one_minus_exp_neg(1e6), 1.0);
}

namespace {

LayerSoA single(double x0, double y0, double gamma, double delta) {
    LayerSoA L;
    L.resize_padded(1);
    L.x0[0] = x0;
    L.y0[0] = y0;
    L.c[0] = gamma / (2.0 * M_PI);
    L.inv_d2[0] = 1.0 / (delta * delta);
    return L;
}

} // namespace

TEST(VortexKernel, SingleVortexMatchesLambOseenAndTurnsCounterClockwise) {
    const double gamma = 50.0, delta = 30.0;
    LayerSoA L = single(10.0, -20.0, gamma, delta);
    for (double r : {1e-6, 0.1, 5.0, 30.0, 100.0, 1000.0}) {
        double u, v;
        layer_velocity(L, 10.0 + r, -20.0, u, v); // east of the centre
        const double vt = gamma / (2.0 * M_PI * r) * (-std::expm1(-r * r / (delta * delta)));
        EXPECT_NEAR(u, 0.0, 1e-15);
        EXPECT_NEAR(v, vt, 1e-14 * std::max(1.0, vt)) << r; // Γ > 0: northward east of centre
    }
}

TEST(VortexKernel, NoZeroOverZeroAtTheCentre) {
    LayerSoA L = single(3.0, 4.0, 60.0, 25.0);
    double u = 1, v = 1, g[4];
    layer_velocity(L, 3.0, 4.0, u, v);
    EXPECT_EQ(u, 0.0);
    EXPECT_EQ(v, 0.0);
    layer_velocity_gradient(L, 3.0, 4.0, u, v, g);
    // Solid-body rotation at the core: du/dy = -Γ/(2πδ²), dv/dx = +Γ/(2πδ²).
    const double w = 60.0 / (2.0 * M_PI * 625.0);
    EXPECT_NEAR(g[1], -w, 1e-15);
    EXPECT_NEAR(g[2], w, 1e-15);
    EXPECT_EQ(g[0], 0.0);
}

TEST(VortexKernel, GradientMatchesFiniteDifferences) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> pos(-300, 300), gam(-80, 80), del(20, 50);
    LayerSoA L;
    L.resize_padded(21);
    for (size_t i = 0; i < 21; ++i) {
        L.x0[i] = pos(rng);
        L.y0[i] = pos(rng);
        L.c[i] = gam(rng) / (2 * M_PI);
        double d = del(rng);
        L.inv_d2[i] = 1 / (d * d);
    }
    for (int trial = 0; trial < 200; ++trial) {
        double x = pos(rng), y = pos(rng), u, v, g[4];
        layer_velocity_gradient(L, x, y, u, v, g);
        const double h = 1e-3;
        double up, vp, um, vm;
        layer_velocity(L, x + h, y, up, vp);
        layer_velocity(L, x - h, y, um, vm);
        EXPECT_NEAR(g[0], (up - um) / (2 * h), 1e-8);
        EXPECT_NEAR(g[2], (vp - vm) / (2 * h), 1e-8);
        layer_velocity(L, x, y + h, up, vp);
        layer_velocity(L, x, y - h, um, vm);
        EXPECT_NEAR(g[1], (up - um) / (2 * h), 1e-8);
        EXPECT_NEAR(g[3], (vp - vm) / (2 * h), 1e-8);
        double u0, v0;
        layer_velocity(L, x, y, u0, v0);
        EXPECT_EQ(u, u0);
        EXPECT_EQ(v, v0);
    }
}

// The hand-written AVX-512 loop and the portable one (as target_clones
// builds it for this machine, the scalar fallback elsewhere) give the same
// bits: near and far blocks, vortices on the point, tiny cores, and a NaN
// coordinate. (The issue asked for 1e-12; the bits are the stronger claim.)
TEST(VortexKernel, Avx512AndPortableLoopsAgreeToTheBit) {
    if (!avx512_kernel_available()) GTEST_SKIP() << "no AVX-512 on this processor";
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> pos(-500, 500), core(0.5, 80), strength(-3, 3);
    double worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
        LayerSoA layer;
        const size_t n = 1 + static_cast<size_t>(trial % 37) * 3;
        layer.resize_padded(n);
        for (size_t i = 0; i < n; ++i) {
            layer.x0[i] = pos(g), layer.y0[i] = pos(g), layer.c[i] = strength(g);
            const double d = trial % 5 == 0 ? 1e-3 : core(g);
            layer.inv_d2[i] = 1 / (d * d);
        }
        double x = pos(g), y = pos(g);
        if (trial % 7 == 0) x = layer.x0[0], y = layer.y0[0]; // on a vortex: s = 0
        if (trial == 11) x = std::numeric_limits<double>::quiet_NaN();
        double u0, v0, u1, v1;
        layer_velocity_portable(layer, x, y, u0, v0);
        layer_velocity_avx512(layer, x, y, u1, v1);
        if (std::isnan(x)) { // v is NaN in both (u need not be: dy is finite)
            EXPECT_TRUE(std::isnan(v0) && std::isnan(v1));
            EXPECT_EQ(std::isnan(u0), std::isnan(u1));
            if (!std::isnan(u0)) EXPECT_EQ(u0, u1);
            continue;
        }
        EXPECT_EQ(std::bit_cast<uint64_t>(u0), std::bit_cast<uint64_t>(u1)) << trial;
        EXPECT_EQ(std::bit_cast<uint64_t>(v0), std::bit_cast<uint64_t>(v1)) << trial;
        worst = std::max({worst, std::fabs(u0 - u1), std::fabs(v0 - v1)});
    }
    EXPECT_LE(worst, 1e-12);
}
