#include "undertow/vortex/forecast_noise.hpp"

#include <algorithm>
#include <cmath>

#include "counter_rng.hpp"
#include "simd_clones.hpp"
#include "sin_cos_kernel.hpp"

namespace undertow::vortex {

namespace {

// Eight points at once, one lane each, through every mode in order: each
// point's sums run over the modes as a scalar loop would, so the lanes are
// independent and every x86-64 level gives the same bits.
struct Lanes {
    double x[kLanes], y[kLanes], z[kLanes];
};
struct LaneSums {
    double u[kLanes], v[kLanes], dux[kLanes], duy[kLanes], dvx[kLanes], dvy[kLanes];
};

// One mode's wave numbers and its phase at time t, the same for all lanes.
struct Mode {
    double kx, ky, kz, phase_t;
};
inline Mode mode_at(const double *const md[5], size_t m, double t) {
    return {md[0][m], md[1][m], md[2][m], std::fma(md[3][m], t, md[4][m])};
}
inline double phase_at(const Mode &k, double x, double y, double z) {
    return std::fma(k.kx, x, std::fma(k.ky, y, std::fma(k.kz, z, k.phase_t)));
}

// Inlined into each clone below, or it is compiled once for the baseline.
template <bool Derivatives>
[[gnu::always_inline]] inline void sum_modes(const double *const mu[5], const double *const mv[5],
                                             size_t modes, const Lanes &p, double t,
                                             LaneSums &out) {
    double u[kLanes] = {}, v[kLanes] = {}, dux[kLanes] = {}, duy[kLanes] = {}, dvx[kLanes] = {},
           dvy[kLanes] = {};
    const double *__restrict px = p.x, *__restrict py = p.y, *__restrict pz = p.z;
    for (size_t m = 0; m < modes; ++m) {
        const Mode ku = mode_at(mu, m, t), kv = mode_at(mv, m, t);
#pragma omp simd
        for (size_t j = 0; j < kLanes; ++j) {
            double su, cu, sv, cv;
            sin_cos(phase_at(ku, px[j], py[j], pz[j]), su, cu);
            sin_cos(phase_at(kv, px[j], py[j], pz[j]), sv, cv);
            u[j] += cu;
            v[j] += cv;
            if constexpr (Derivatives) {
                dux[j] = std::fma(-ku.kx, su, dux[j]);
                duy[j] = std::fma(-ku.ky, su, duy[j]);
                dvx[j] = std::fma(-kv.kx, sv, dvx[j]);
                dvy[j] = std::fma(-kv.ky, sv, dvy[j]);
            }
        }
    }
    for (size_t j = 0; j < kLanes; ++j) {
        out.u[j] = u[j], out.v[j] = v[j];
        out.dux[j] = dux[j], out.duy[j] = duy[j], out.dvx[j] = dvx[j], out.dvy[j] = dvy[j];
    }
}

UNDERTOW_CLONES
void sum_cosines(const double *const mu[5], const double *const mv[5], size_t modes, const Lanes &p,
                 double t, LaneSums &out) {
    sum_modes<false>(mu, mv, modes, p, t, out);
}

UNDERTOW_CLONES
void sum_cosines_and_sines(const double *const mu[5], const double *const mv[5], size_t modes,
                           const Lanes &p, double t, LaneSums &out) {
    sum_modes<true>(mu, mv, modes, p, t, out);
}

// The same sums for one point whose phases may pass kSinCosMaxArgument
// (10^9 periods or lengths away): libm's sin and cos beyond it.
void sum_modes_anywhere(const double *const mu[5], const double *const mv[5], size_t modes,
                        double x, double y, double z, double t, double sums[6]) {
    for (int i = 0; i < 6; ++i) sums[i] = 0.0;
    for (size_t m = 0; m < modes; ++m)
        for (int comp = 0; comp < 2; ++comp) {
            const Mode k = mode_at(comp == 0 ? mu : mv, m, t);
            const double arg = phase_at(k, x, y, z);
            double s, c;
            if (std::fabs(arg) <= kSinCosMaxArgument)
                sin_cos(arg, s, c);
            else
                s = std::sin(arg), c = std::cos(arg);
            sums[comp] += c;
            sums[2 + 2 * comp] = std::fma(-k.kx, s, sums[2 + 2 * comp]);
            sums[3 + 2 * comp] = std::fma(-k.ky, s, sums[3 + 2 * comp]);
        }
}

} // namespace

ForecastNoiseField::ForecastNoiseField(const ForecastNoise &p, uint64_t seed) : p_(p) {
    if (!p_.enabled) return;
    // A Gaussian covariance exp(-r²/2L²) has a Gaussian spectrum: wave numbers
    // drawn from N(0, 1/L²) per axis reproduce it as the mode count grows.
    for (int comp = 0; comp < 2; ++comp) {
        Modes &md = modes_[comp];
        for (int m = 0; m < p_.modes; ++m) {
            const uint64_t a = static_cast<uint64_t>(comp * 4096 + m);
            md.kx.push_back(rng::normal(seed, rng::kNoiseMode, a, 0) / p_.correlation_length_m);
            md.ky.push_back(rng::normal(seed, rng::kNoiseMode, a, 1) / p_.correlation_length_m);
            md.kz.push_back(rng::normal(seed, rng::kNoiseMode, a, 2) / p_.correlation_depth_m);
            md.w.push_back(rng::normal(seed, rng::kNoiseMode, a, 3) / p_.correlation_time_s);
            md.phase.push_back(6.283185307179586 * rng::uniform(seed, rng::kNoiseMode, a, 4));
            const double k[4] = {md.kx.back(), md.ky.back(), md.kz.back(), md.w.back()};
            for (int c = 0; c < 4; ++c) max_k_[c] = std::max(max_k_[c], std::fabs(k[c]));
        }
    }
    amplitude_ = std::sqrt(2.0 / p_.modes);
}

double ForecastNoiseField::relative_sigma(double t) const {
    if (!p_.enabled) return 0.0;
    const double lead = std::max(0.0, t - p_.forecast_time_s);
    return std::min(p_.growth_per_step * lead / p_.forecast_step_s, p_.cap_fraction);
}

void ForecastNoiseField::sample(double t, std::span<const double> xyz, std::span<double> xi,
                                std::span<double> dxi) const {
    const size_t n = xyz.size() / 3, modes = modes_[0].kx.size();
    const bool derivatives = !dxi.empty();
    const double *const mu[5] = {modes_[0].kx.data(), modes_[0].ky.data(), modes_[0].kz.data(),
                                 modes_[0].w.data(), modes_[0].phase.data()};
    const double *const mv[5] = {modes_[1].kx.data(), modes_[1].ky.data(), modes_[1].kz.data(),
                                 modes_[1].w.data(), modes_[1].phase.data()};
    for (size_t q0 = 0; q0 < n; q0 += kLanes) {
        const size_t lanes = std::min(kLanes, n - q0);
        Lanes p{};
        // A bound on the lanes' largest |phase| (each phase below 2 pi at t = 0).
        double reach = 0.0;
        for (size_t j = 0; j < kLanes; ++j) {
            const size_t q = q0 + std::min(j, lanes - 1); // a short block repeats its last point
            p.x[j] = xyz[3 * q], p.y[j] = xyz[3 * q + 1], p.z[j] = std::min(xyz[3 * q + 2], 0.0);
            reach = std::max(reach, std::fabs(p.x[j]) * max_k_[0] + std::fabs(p.y[j]) * max_k_[1] +
                                        std::fabs(p.z[j]) * max_k_[2]);
        }
        reach += std::fabs(t) * max_k_[3] + 6.3;
        LaneSums sums;
        if (reach <= kSinCosMaxArgument) {
            (derivatives ? sum_cosines_and_sines : sum_cosines)(mu, mv, modes, p, t, sums);
        } else {
            for (size_t j = 0; j < lanes; ++j) {
                double one[6];
                sum_modes_anywhere(mu, mv, modes, p.x[j], p.y[j], p.z[j], t, one);
                sums.u[j] = one[0], sums.v[j] = one[1];
                sums.dux[j] = one[2], sums.duy[j] = one[3], sums.dvx[j] = one[4],
                sums.dvy[j] = one[5];
            }
        }
        for (size_t j = 0; j < lanes; ++j) {
            const size_t q = q0 + j;
            xi[2 * q] = amplitude_ * sums.u[j];
            xi[2 * q + 1] = amplitude_ * sums.v[j];
            if (derivatives) {
                dxi[4 * q] = amplitude_ * sums.dux[j];
                dxi[4 * q + 1] = amplitude_ * sums.duy[j];
                dxi[4 * q + 2] = amplitude_ * sums.dvx[j];
                dxi[4 * q + 3] = amplitude_ * sums.dvy[j];
            }
        }
    }
}

} // namespace undertow::vortex
