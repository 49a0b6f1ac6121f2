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
// On the triangle itself (`in_plane`) h = 0: the potential is the sum alone,
// and the velocity's normal part has principal value zero (the jump ±½ is the
// caller's).
struct Integral {
    double value = 0;
    double gradient[3] = {0, 0, 0};
};

// In plain doubles: this runs a few hundred times per panel, and small
// vector expressions cost calls where they are not inlined (sanitized builds).
inline void minus(const double *p, const double *q, double *out) {
    out[0] = p[0] - q[0], out[1] = p[1] - q[1], out[2] = p[2] - q[2];
}
inline double dot(const double *p, const double *q) {
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
}
inline void cross(const double *p, const double *q, double *out) {
    out[0] = p[1] * q[2] - p[2] * q[1];
    out[1] = p[2] * q[0] - p[0] * q[2];
    out[2] = p[0] * q[1] - p[1] * q[0];
}

Integral inverse_distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                          const Eigen::Vector3d &c, const Eigen::Vector3d &x, bool in_plane) {
    Integral out;
    double r[3][3], ab[3], ac[3], n[3];
    minus(a.data(), x.data(), r[0]);
    minus(b.data(), x.data(), r[1]);
    minus(c.data(), x.data(), r[2]);
    minus(r[1], r[0], ab);
    minus(r[2], r[0], ac);
    cross(ab, ac, n);
    const double twice_area = std::sqrt(dot(n, n));
    if (!(twice_area > 0)) return out;
    for (double &v : n) v /= twice_area;
    const double len[3] = {std::sqrt(dot(r[0], r[0])), std::sqrt(dot(r[1], r[1])),
                           std::sqrt(dot(r[2], r[2]))};
    for (int e = 0; e < 3; ++e) {
        const int f = (e + 1) % 3;
        double edge[3], m[3];
        minus(r[f], r[e], edge);
        const double s = std::sqrt(dot(edge, edge));
        const double sum = len[e] + len[f];
        // x on this edge's segment: the edge adds nothing to I (its distance
        // factor is zero) and its logarithm is singular.
        if (!(s > 0) || !(sum - s > 1e-12 * s)) continue;
        cross(edge, n, m);
        const double log_ratio = std::log((sum + s) / (sum - s)) / s;
        out.value += dot(r[e], m) * log_ratio;
        for (int d = 0; d < 3; ++d) out.gradient[d] -= m[d] * log_ratio;
    }
    if (in_plane) return out; // m lies in the plane: the gradient has no normal part
    double r12[3];
    cross(r[1], r[2], r12);
    const double h = -dot(r[0], n), det = dot(r[0], r12);
    const double den = len[0] * len[1] * len[2] + dot(r[0], r[1]) * len[2] +
                       dot(r[0], r[2]) * len[1] + dot(r[1], r[2]) * len[0];
    const double solid = 2 * std::atan2(det, den); // signed: -|Ω| sign(h)
    out.value += h * solid;
    for (int d = 0; d < 3; ++d) out.gradient[d] += solid * n[d];
    return out;
}

} // namespace

SourceInfluence source_triangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                const Eigen::Vector3d &c, const Eigen::Vector3d &x,
                                bool on_triangle) {
    SourceInfluence out;
    double r[3], ab[3], bc[3], ca[3];
    for (int d = 0; d < 3; ++d) {
        r[d] = x[d] - (a[d] + b[d] + c[d]) / 3.0;
        ab[d] = b[d] - a[d], bc[d] = c[d] - b[d], ca[d] = a[d] - c[d];
    }
    const double diameter2 = std::max({dot(ab, ab), dot(bc, bc), dot(ca, ca)});
    const double d2 = dot(r, r);
    if (!on_triangle && d2 > kFarDiameters * kFarDiameters * diameter2) {
        double n[3];
        cross(ab, ca, n);
        const double area = 0.5 * std::sqrt(dot(n, n)), d = std::sqrt(d2);
        out.potential = -kInv4Pi * area / d;
        const double scale = kInv4Pi * area / (d2 * d);
        out.velocity = Eigen::Vector3d(scale * r[0], scale * r[1], scale * r[2]);
        return out;
    }
    const Integral i = inverse_distance(a, b, c, x, on_triangle);
    out.potential = -kInv4Pi * i.value;
    if (!on_triangle)
        out.velocity = -kInv4Pi * Eigen::Vector3d(i.gradient[0], i.gradient[1], i.gradient[2]);
    return out;
}

} // namespace undertow::waves
