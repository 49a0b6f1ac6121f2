// A standard normal deviate specified to the bit, the same with any
// standard library (std::normal_distribution's algorithm is not): Box-Muller
// on mt19937_64's 53-bit uniforms. The synthetic tables' noise and the
// noise test's null draws share it.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

namespace undertow::diagnose {

inline double normal_deviate(std::mt19937_64 &g) {
    const double u1 = (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(g() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

} // namespace undertow::diagnose
