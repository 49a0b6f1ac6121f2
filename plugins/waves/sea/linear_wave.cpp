#include "undertow/waves/linear_wave.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace undertow::waves {

double wave_number(double omega, double depth, double g) {
    if (!(omega > 0) || !std::isfinite(omega) || !(g > 0))
        throw std::domain_error("wave_number: omega must be finite and > 0");
    const double deep = omega * omega / g;
    if (!(depth > 0) || !std::isfinite(depth) || deep * depth > 20.0)
        return deep; // tanh(kh) = 1 to 1e-17
    double k = std::max(deep, omega / std::sqrt(g * depth));
    for (int it = 0; it < 50; ++it) {
        const double th = std::tanh(k * depth);
        const double f = g * k * th - omega * omega;
        const double df = g * th + g * k * depth * (1.0 - th * th);
        const double step = f / df;
        k -= step;
        if (std::fabs(step) < 1e-15 * k) break;
    }
    return k;
}

double group_velocity(double omega, double k, double depth) {
    const double kh = k * depth;
    if (!std::isfinite(depth) || kh > 20.0) return 0.5 * omega / k;
    return 0.5 * omega / k * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

double wave_number_in_current(double omega, double depth, double current, double &sigma, double g) {
    const double k0 = wave_number(omega, depth, g);
    sigma = omega;
    if (current == 0) return k0;
    auto intrinsic = [&](double k) {
        const double th = std::isfinite(depth) && depth > 0 ? std::tanh(k * depth) : 1.0;
        return std::sqrt(g * k * th);
    };
    auto f = [&](double k) { return intrinsic(k) + k * current - omega; };
    // f(0) = -ω < 0. With the current, f is increasing and k < k0; against
    // it, f rises to a maximum (at k = g / 4U² in deep water) and the root
    // below that maximum is the one continuous with U_c = 0.
    double lo = 0, hi = k0;
    if (current < 0) {
        while (f(hi) < 0) {
            const double next = 2 * hi;
            if (f(next) < f(hi) || next > 1e6) { // past the maximum: look for it
                double a = 0, b = next;
                for (int it = 0; it < 200; ++it) {
                    const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
                    if (f(m1) < f(m2))
                        a = m1;
                    else
                        b = m2;
                }
                if (f(0.5 * (a + b)) < 0) {
                    sigma = std::numeric_limits<double>::quiet_NaN();
                    return sigma;
                }
                hi = 0.5 * (a + b);
                break;
            }
            hi = next;
        }
    }
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double m = 0.5 * (lo + hi);
        (f(m) < 0 ? lo : hi) = m;
    }
    const double k = 0.5 * (lo + hi);
    sigma = omega - k * current;
    return k;
}

RegularWave RegularWave::make(double amplitude, double omega, double direction, double depth,
                              double phase) {
    RegularWave w{amplitude, omega, direction, depth, phase};
    w.k = wave_number(omega, depth, w.g);
    return w;
}

std::array<double, 3> RegularWave::velocity(double x, double y, double z, double t) const {
    const double th = theta(x, y, t), a = g * amplitude * k / omega;
    const double horizontal = a * C(z) * std::cos(th);
    return {horizontal * std::cos(direction), horizontal * std::sin(direction),
            -a * S(z) * std::sin(th)};
}

std::array<double, 3> RegularWave::acceleration(double x, double y, double z, double t) const {
    const double th = theta(x, y, t), a = g * amplitude * k;
    const double horizontal = -a * C(z) * std::sin(th);
    return {horizontal * std::cos(direction), horizontal * std::sin(direction),
            -a * S(z) * std::cos(th)};
}

std::vector<std::string> encounter_warnings(double omega, double k, double speed, double heading) {
    const double we = encounter_frequency(omega, k, speed, heading);
    std::vector<std::string> w;
    auto number = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.3g", v);
        return std::string(b);
    };
    if (we < 0)
        w.push_back("encounter frequency " + number(we) + " rad/s is negative (wave " +
                    number(omega) + " rad/s): the body overtakes following waves, U cos(beta) " +
                    "above their phase speed; the loads are those at |omega_e| with the " +
                    "encounter phase running backwards, and radiation is taken at |omega_e|");
    if (std::fabs(we) < 0.1 * omega)
        w.push_back("encounter frequency " + number(we) + " rad/s is under a tenth of the wave's " +
                    number(omega) + " rad/s: the body nearly rides with the waves; wave " +
                    "damping tends to zero and added mass to its low-frequency value there, " +
                    "and a slowly turning load is far from any steady state a run reaches");
    return w;
}

} // namespace undertow::waves
