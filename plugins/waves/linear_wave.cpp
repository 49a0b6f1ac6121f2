#include "linear_wave.hpp"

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

} // namespace undertow::waves
