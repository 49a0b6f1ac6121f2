// Compiled with -O3 -ffp-contract=off (see CMakeLists.txt): every clone
// below performs the same IEEE operations in the same order, and each fused
// multiply-add is written out as std::fma, which is exactly rounded on every
// target (one instruction on x86-64-v3 and v4, glibc's fma() on older
// machines). So the AVX-512, AVX2 and baseline versions agree to the bit.
#include "undertow/vortex/vortex_kernel.hpp"

#include "simd_clones.hpp"
#include "vortex_avx512.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace undertow::vortex {

namespace {

// 1 - e^{-s} without branches. e^{-s} = 2^n T_j (1 + p(r)) with
// m = 8n + j = round(-8s/ln2), T_j = 2^{j/8} from a table, r = -s - m ln2/8
// in [-ln2/16, ln2/16] and p(r) = expm1(r) by its Taylor series to r^8
// (truncation below 1e-17 relative). Then 1 - e^{-s} = -((2^n T_j - 1) +
// 2^n T_j p): for m = 0 this is -p(r), free of the cancellation that makes
// 1 - exp(-s) lose all digits as s -> 0. vortex_kernel_avx512.cpp does the
// same operations lane by lane.
inline double g_of_s(double s) {
    double x = -s;
    x = x < -700.0 ? -700.0 : x;
    const double kd_shifted = std::fma(x, kExpEighthsPerUnit, kExpShifter);
    const double kd = kd_shifted - kExpShifter;
    const double r = std::fma(kd, kExpEighthLow, std::fma(kd, kExpEighthHigh, x));
    double p = kExpTaylor[0];
    for (int i = 1; i < 8; ++i) p = std::fma(p, r, kExpTaylor[i]);
    p = p * r; // expm1(r)
    const uint64_t bits = std::bit_cast<uint64_t>(kd_shifted);
    const double two_n_t =
        std::bit_cast<double>(((bits >> 3) + kExpBias) << 52) * kExpTable[bits & 7];
    return -std::fma(two_n_t, p, two_n_t - 1.0);
}

// G(s) = (1 - e^{-s})/s, with G(0) = 1.
inline double G_of_s(double s, double g) { return s > 0.0 ? g / (s > 0.0 ? s : 1.0) : 1.0; }

// Q(s) = (s e^{-s} - (1 - e^{-s}))/s^2, with its series where the direct
// form cancels (s < 0.01; the next term is below 1e-13 of the sum).
inline double Q_of_s(double s, double g) {
    const double e = 1.0 - g;
    const double ss = s > 0.0 ? s : 1.0;
    const double direct = (s * e - g) / (ss * ss);
    const double series =
        -0.5 +
        s * (1.0 / 3.0 + s * (-1.0 / 8.0 + s * (1.0 / 30.0 + s * (-1.0 / 144.0 + s / 840.0))));
    return s < 0.01 ? series : direct;
}

// kFarS (vortex_avx512.hpp): layers are sorted along a Morton curve so that
// blocks are spatially compact and most of them are far from any one point.

} // namespace

void LayerSoA::resize_padded(size_t n) {
    const size_t padded = (n + kLanes - 1) / kLanes * kLanes;
    x0.resize(padded, 0.0);
    y0.resize(padded, 0.0);
    c.resize(padded, 0.0);
    inv_d2.resize(padded, 1.0);
    for (size_t i = n; i < padded; ++i) {
        x0[i] = 0.0;
        y0[i] = 0.0;
        c[i] = 0.0;
        inv_d2[i] = 1.0;
    }
}

double one_minus_exp_neg(double s) { return g_of_s(s); }

void layer_velocity(const LayerSoA &layer, double x, double y, double &u, double &v) {
    if (avx512_kernel_available())
        layer_velocity_avx512(layer, x, y, u, v);
    else
        layer_velocity_portable(layer, x, y, u, v);
}

UNDERTOW_CLONES
void layer_velocity_portable(const LayerSoA &layer, double x, double y, double &u, double &v) {
    double au[kLanes] = {}, av[kLanes] = {};
    const double *__restrict x0 = layer.x0.data();
    const double *__restrict y0 = layer.y0.data();
    const double *__restrict c = layer.c.data();
    const double *__restrict k = layer.inv_d2.data();
    const size_t n = layer.size();
    for (size_t i = 0; i < n; i += kLanes) {
        double dx[kLanes], dy[kLanes], s[kLanes];
        long near = 0;
#pragma omp simd reduction(+ : near)
        for (size_t j = 0; j < kLanes; ++j) {
            dx[j] = x - x0[i + j];
            dy[j] = y - y0[i + j];
            s[j] = std::fma(dx[j], dx[j], dy[j] * dy[j]) * k[i + j];
            near += s[j] > kFarS ? 0 : 1;
        }
        if (near == 0) {
#pragma omp simd
            for (size_t j = 0; j < kLanes; ++j) {
                // G_of_s(s, 1.0) with s > 0 known: the same division, no select.
                const double f = c[i + j] * k[i + j] * (1.0 / s[j]);
                au[j] = std::fma(-f, dy[j], au[j]);
                av[j] = std::fma(f, dx[j], av[j]);
            }
        } else {
#pragma omp simd
            for (size_t j = 0; j < kLanes; ++j) {
                const double f = c[i + j] * k[i + j] * G_of_s(s[j], g_of_s(s[j]));
                au[j] = std::fma(-f, dy[j], au[j]);
                av[j] = std::fma(f, dx[j], av[j]);
            }
        }
    }
    u = lane_sum(au);
    v = lane_sum(av);
}

namespace {

template <bool Far>
inline void gradient_block(const double *__restrict x0, const double *__restrict y0,
                           const double *__restrict c, const double *__restrict k, double x,
                           double y, double *au, double *av, double *axx, double *auy,
                           double *avx) {
#pragma omp simd
    for (size_t j = 0; j < kLanes; ++j) {
        const double dx = x - x0[j];
        const double dy = y - y0[j];
        const double kk = k[j];
        const double s = std::fma(dx, dx, dy * dy) * kk;
        const double g = Far ? 1.0 : g_of_s(s);
        const double Gs = G_of_s(s, g);
        const double F = kk * Gs;                 // (1 - e^{-s}) / r^2
        const double Fp = kk * kk * Q_of_s(s, g); // dF/d(r^2)
        const double cc = c[j];
        // Same operations as layer_velocity, so u and v agree to the bit.
        const double f = cc * kk * Gs;
        au[j] = std::fma(-f, dy, au[j]);
        av[j] = std::fma(f, dx, av[j]);
        // du/dx = -dv/dy exactly: one product serves both, so the
        // divergence is zero to the bit.
        axx[j] = axx[j] - 2.0 * cc * Fp * dx * dy;
        auy[j] = auy[j] - cc * (F + 2.0 * Fp * dy * dy);
        avx[j] = avx[j] + cc * (F + 2.0 * Fp * dx * dx);
    }
}

} // namespace

UNDERTOW_CLONES
void layer_velocity_gradient(const LayerSoA &layer, double x, double y, double &u, double &v,
                             double grad[4]) {
    double au[kLanes] = {}, av[kLanes] = {}, axx[kLanes] = {}, auy[kLanes] = {}, avx[kLanes] = {};
    const double *x0 = layer.x0.data();
    const double *y0 = layer.y0.data();
    const double *c = layer.c.data();
    const double *k = layer.inv_d2.data();
    const size_t n = layer.size();
    for (size_t i = 0; i < n; i += kLanes) {
        long near = 0;
#pragma omp simd reduction(+ : near)
        for (size_t j = 0; j < kLanes; ++j) {
            const double dx = x - x0[i + j], dy = y - y0[i + j];
            near += std::fma(dx, dx, dy * dy) * k[i + j] > kFarS ? 0 : 1;
        }
        if (near == 0)
            gradient_block<true>(x0 + i, y0 + i, c + i, k + i, x, y, au, av, axx, auy, avx);
        else
            gradient_block<false>(x0 + i, y0 + i, c + i, k + i, x, y, au, av, axx, auy, avx);
    }
    u = lane_sum(au);
    v = lane_sum(av);
    grad[0] = lane_sum(axx);
    grad[1] = lane_sum(auy);
    grad[2] = lane_sum(avx);
    grad[3] = -grad[0];
}

} // namespace undertow::vortex
