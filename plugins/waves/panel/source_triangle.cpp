#include "panel/source_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace undertow::waves {

namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;

// The one-point rule is used once the point is this many triangle diameters
// away: its error falls like (diameter / distance)², under 2 % of the
// triangle's own contribution here, and its share of the whole is far less.
// Nearer, the closed form below, which costs a few logarithms and one
// arctangent where a quadrature would need hundreds of points.
constexpr double kFarDiameters = 2.5;

// I = ∫ dS / |x - ξ| over the flat triangle and its gradient in x, in closed
// form (Hess and Smith 1964; Newman 1986): with R_i the corners less x, r_i
// their lengths, s_i the edge lengths, m_i the edges' outward normals in the
// plane and L_i = ln((r_i + r_{i+1} + s_i) / (r_i + r_{i+1} - s_i)),
//   I = Σ (R_i · m_i) L_i + h Ω,   ∇I = Ω n - Σ m_i L_i,
// h the height of x above the plane along n and Ω the solid angle the
// triangle subtends, signed so that h Ω ≤ 0 (van Oosterom and Strackee 1983).
// On the triangle itself (`in_plane`) h = 0 and the normal part is left out:
// its principal value is zero, the jump ±½ the caller's.
struct Integral {
    double value = 0;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

Integral inverse_distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                          const Eigen::Vector3d &c, const Eigen::Vector3d &x, bool in_plane) {
    Integral out;
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);
    const double twice_area = area_normal.norm();
    if (!(twice_area > 0)) return out;
    const Eigen::Vector3d n = area_normal / twice_area;
    const Eigen::Vector3d r[3] = {a - x, b - x, c - x};
    const double len[3] = {r[0].norm(), r[1].norm(), r[2].norm()};
    for (int e = 0; e < 3; ++e) {
        const int f = (e + 1) % 3;
        const Eigen::Vector3d edge = r[f] - r[e];
        const double s = edge.norm();
        const double sum = len[e] + len[f];
        // x on this edge's line segment: the edge adds nothing to I, and its
        // logarithm's weight in the gradient is the caller's principal value.
        if (!(s > 0) || !(sum - s > 1e-12 * s)) continue;
        const Eigen::Vector3d m = edge.cross(n) / s;
        const double log_ratio = std::log((sum + s) / (sum - s));
        out.value += r[e].dot(m) * log_ratio;
        out.gradient -= m * log_ratio;
    }
    if (in_plane) {
        out.gradient -= n * out.gradient.dot(n);
        return out;
    }
    const double h = -r[0].dot(n);
    const double det = r[0].dot(r[1].cross(r[2]));
    const double den = len[0] * len[1] * len[2] + r[0].dot(r[1]) * len[2] +
                       r[0].dot(r[2]) * len[1] + r[1].dot(r[2]) * len[0];
    const double solid = 2 * std::atan2(det, den); // signed: -|Ω| sign(h)
    out.value += h * solid;
    out.gradient += solid * n;
    return out;
}

} // namespace

SourceInfluence source_triangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                const Eigen::Vector3d &c, const Eigen::Vector3d &x,
                                bool on_triangle) {
    SourceInfluence out;
    const Eigen::Vector3d g = (a + b + c) / 3.0;
    const double diameter = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const Eigen::Vector3d r = x - g;
    const double d = r.norm();
    if (!on_triangle && d > kFarDiameters * diameter) {
        const double area = 0.5 * (b - a).cross(c - a).norm();
        out.potential = -kInv4Pi * area / d;
        out.velocity = kInv4Pi * area / (d * d * d) * r;
        return out;
    }
    const Integral i = inverse_distance(a, b, c, x, on_triangle);
    out.potential = -kInv4Pi * i.value;
    out.velocity = -kInv4Pi * i.gradient;
    if (on_triangle) out.velocity.setZero();
    return out;
}

} // namespace undertow::waves
