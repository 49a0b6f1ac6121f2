#include "undertow/currents/tidal_current.hpp"

#include <cmath>
#include <limits>

namespace undertow::currents {

TidalComponent from_ellipse(const Constituent *c, double a, double b, double inc_deg,
                            double g_deg) {
    // u = a cosθ cos(x) - b sinθ sin(x), v = a sinθ cos(x) + b cosθ sin(x),
    // x = ωt - g: each axis is one cosine, amplitude and phase below.
    const double th = inc_deg * M_PI / 180.0;
    const double uc = a * std::cos(th), us = -b * std::sin(th); // u = uc cos x + us sin x
    const double vc = a * std::sin(th), vs = b * std::cos(th);
    TidalComponent k;
    k.constituent = c;
    k.amp_u = std::hypot(uc, us);
    k.amp_v = std::hypot(vc, vs);
    // A cos(x - δ) = A cos δ cos x + A sin δ sin x, and x - δ = ωt - (g + δ).
    k.phase_u_deg = g_deg + std::atan2(us, uc) * 180.0 / M_PI;
    k.phase_v_deg = g_deg + std::atan2(vs, vc) * 180.0 / M_PI;
    return k;
}

void TidalCurrent::at(double t, double &u, double &v) const {
    u = p_.mean_u;
    v = p_.mean_v;
    for (const TidalComponent &k : p_.components) {
        double arg_deg, f = 1.0;
        if (p_.utc_phases) {
            const double unix_s = p_.epoch_unix_s + t;
            double un = 0.0;
            nodal_correction(*k.constituent, unix_s, f, un);
            arg_deg = astronomical_argument_deg(*k.constituent, unix_s) + un;
        } else {
            arg_deg = k.constituent->speed_deg_per_hour / 3600.0 * t;
        }
        u += f * k.amp_u * std::cos((arg_deg - k.phase_u_deg) * M_PI / 180.0);
        v += f * k.amp_v * std::cos((arg_deg - k.phase_v_deg) * M_PI / 180.0);
    }
}

void TidalCurrent::eval(double t, std::span<const double> xyz, std::span<double> uvw,
                        std::span<uint8_t> valid) const {
    double u, v;
    at(t, u, v);
    for (size_t q = 0; q < xyz.size() / 3; ++q) {
        const double f = p_.profile.factor(-xyz[3 * q + 2]);
        if (f < 0) {
            uvw[3 * q] = uvw[3 * q + 1] = uvw[3 * q + 2] = std::numeric_limits<double>::quiet_NaN();
            valid[q] = 0;
            continue;
        }
        uvw[3 * q] = f * u;
        uvw[3 * q + 1] = f * v;
        uvw[3 * q + 2] = 0.0;
        valid[q] = 1;
    }
}

std::string TidalCurrent::describe() const {
    std::string s =
        "tide: mean (" + std::to_string(p_.mean_u) + ", " + std::to_string(p_.mean_v) + ") m/s, ";
    for (const auto &k : p_.components) s += k.constituent->name + " ";
    s += p_.utc_phases ? "(UTC phases, nodal corrections)" : "(phases relative to the epoch)";
    return s;
}

} // namespace undertow::currents
