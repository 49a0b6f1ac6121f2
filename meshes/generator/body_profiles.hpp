// Axisymmetric bodies as radius against axial position, and the REMUS 100
// hull of Prestero (2001): a Myring profile.
#pragma once

#include <cmath>

namespace undertow::meshes {

// REMUS 100 (Prestero 2001, table 2.1): lengths in m, angle in rad.
struct Remus100 {
    static constexpr double a = 0.191, a_off = 0.0165, b = 0.654, c = 0.541, c_off = 0.0368;
    static constexpr double n = 2.0, theta = 0.436, d = 0.191;
    static constexpr double l_f = a - a_off + b;      // end of the parallel mid-body, from the nose
    static constexpr double length = l_f + c - c_off; // nose face to tail face

    // Section radius at xi metres aft of the nose face.
    static double radius(double xi) {
        if (xi <= a - a_off) {
            const double s = (xi + a_off - a) / a;
            return d / 2 * std::pow(1.0 - s * s, 1.0 / n);
        }
        if (xi <= l_f) return d / 2;
        const double e = xi - l_f;
        return d / 2 - (3 * d / (2 * c * c) - std::tan(theta) / c) * e * e +
               (d / (c * c * c) - std::tan(theta) / (c * c)) * e * e * e;
    }
};

} // namespace undertow::meshes
