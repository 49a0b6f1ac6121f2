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
constexpr double kFarDiameters = 2.5;
constexpr int kMaxDepth = 6;

void accumulate(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                const Eigen::Vector3d &x, int depth, SourceInfluence &out) {
    const Eigen::Vector3d g = (a + b + c) / 3.0;
    const double diameter = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const Eigen::Vector3d r = x - g;
    const double d = r.norm();
    if (d > kFarDiameters * diameter || depth == kMaxDepth) {
        const double area = 0.5 * (b - a).cross(c - a).norm();
        if (!(d > 0)) return;
        out.potential -= kInv4Pi * area / d;
        out.velocity += kInv4Pi * area / (d * d * d) * r;
        return;
    }
    const Eigen::Vector3d ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    accumulate(a, ab, ca, x, depth + 1, out);
    accumulate(ab, b, bc, x, depth + 1, out);
    accumulate(ca, bc, c, x, depth + 1, out);
    accumulate(ab, bc, ca, x, depth + 1, out);
}

// ∫ dS / |x - ξ| over the triangle, x in its plane and inside it: the
// triangle is three triangles with apex x, and over one with height h above
// its base, whose ends lie at t1 < t2 along the base from the foot of the
// height, the integral in polar coordinates about x is h (asinh(t2/h) - asinh(t1/h)).
double inverse_distance_in_plane(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                 const Eigen::Vector3d &c, const Eigen::Vector3d &x) {
    const Eigen::Vector3d v[3] = {a, b, c};
    double sum = 0;
    for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3d &p = v[e], &q = v[(e + 1) % 3];
        const double len = (q - p).norm();
        if (!(len > 0)) continue;
        const Eigen::Vector3d along = (q - p) / len;
        const double t1 = (p - x).dot(along), t2 = (q - x).dot(along);
        const double h = ((p - x) - t1 * along).norm();
        if (!(h > 1e-14 * len)) continue;
        sum += h * (std::asinh(t2 / h) - std::asinh(t1 / h));
    }
    return sum;
}

} // namespace

SourceInfluence source_triangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                const Eigen::Vector3d &c, const Eigen::Vector3d &x,
                                bool on_triangle) {
    SourceInfluence out;
    if (on_triangle) {
        out.potential = -kInv4Pi * inverse_distance_in_plane(a, b, c, x);
        return out;
    }
    accumulate(a, b, c, x, 0, out);
    return out;
}

} // namespace undertow::waves
