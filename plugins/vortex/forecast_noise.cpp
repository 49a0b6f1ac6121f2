#include "undertow/vortex/forecast_noise.hpp"

#include <algorithm>
#include <cmath>

#include "counter_rng.hpp"

namespace undertow::vortex {

ForecastNoiseField::ForecastNoiseField(const ForecastNoise &p, uint64_t seed) : p_(p) {
    if (!p_.enabled) return;
    // A Gaussian covariance exp(-r²/2L²) has a Gaussian spectrum: wave numbers
    // drawn from N(0, 1/L²) per axis reproduce it as the mode count grows.
    for (int comp = 0; comp < 2; ++comp) {
        for (int m = 0; m < p_.modes; ++m) {
            const uint64_t a = static_cast<uint64_t>(comp * 4096 + m);
            Mode mode{};
            mode.kx = rng::normal(seed, rng::kNoiseMode, a, 0) / p_.correlation_length_m;
            mode.ky = rng::normal(seed, rng::kNoiseMode, a, 1) / p_.correlation_length_m;
            mode.kz = rng::normal(seed, rng::kNoiseMode, a, 2) / p_.correlation_depth_m;
            mode.w = rng::normal(seed, rng::kNoiseMode, a, 3) / p_.correlation_time_s;
            mode.phase = 6.283185307179586 * rng::uniform(seed, rng::kNoiseMode, a, 4);
            modes_[comp].push_back(mode);
        }
    }
    amplitude_ = std::sqrt(2.0 / p_.modes);
}

double ForecastNoiseField::relative_sigma(double t) const {
    if (!p_.enabled) return 0.0;
    const double lead = std::max(0.0, t - p_.forecast_time_s);
    return std::min(p_.growth_per_step * lead / p_.forecast_step_s, p_.cap_fraction);
}

void ForecastNoiseField::sample(double x, double y, double z, double t, double xi[2],
                                double dxi[4]) const {
    // Without derivatives only the cosine is needed: a loop with sin in it
    // becomes sincos, twice the cost, for the same cosine bits.
    if (!dxi) {
        for (int comp = 0; comp < 2; ++comp) {
            double v = 0.0;
            for (const Mode &m : modes_[comp])
                v += std::cos(m.kx * x + m.ky * y + m.kz * z + m.w * t + m.phase);
            xi[comp] = amplitude_ * v;
        }
        return;
    }
    for (int comp = 0; comp < 2; ++comp) {
        double v = 0.0, dx = 0.0, dy = 0.0;
        for (const Mode &m : modes_[comp]) {
            const double arg = m.kx * x + m.ky * y + m.kz * z + m.w * t + m.phase;
            v += std::cos(arg);
            const double s = std::sin(arg);
            dx -= m.kx * s;
            dy -= m.ky * s;
        }
        xi[comp] = amplitude_ * v;
        dxi[2 * comp] = amplitude_ * dx;
        dxi[2 * comp + 1] = amplitude_ * dy;
    }
}

} // namespace undertow::vortex
