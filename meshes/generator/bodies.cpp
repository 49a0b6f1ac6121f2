#include "bodies.hpp"

#include <algorithm>
#include <cmath>

#include "body_profiles.hpp"

namespace undertow::meshes {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Cosine clustering of n + 1 stations in [a, b], dense at both ends.
std::vector<double> clustered(double a, double b, int n) {
    std::vector<double> s;
    for (int i = 0; i <= n; ++i) s.push_back(a + (b - a) * 0.5 * (1 - std::cos(kPi * i / n)));
    return s;
}

} // namespace

Soup revolve(const std::vector<double> &x, const std::vector<double> &r, int around) {
    Soup s;
    auto P = [&](size_t i, int j) {
        const double phi = 2 * kPi * (j % around) / around;
        return P3{x[i], r[i] * std::cos(phi), r[i] * std::sin(phi)};
    };
    for (size_t i = 0; i + 1 < x.size(); ++i)
        for (int j = 0; j < around; ++j) {
            // Outward: d/dphi x d/dx (see the derivation in docs/meshes.md).
            if (r[i] > 0) s.add(P(i, j), P(i, j + 1), P(i + 1, j));
            if (r[i + 1] > 0) s.add(P(i, j + 1), P(i + 1, j + 1), P(i + 1, j));
        }
    if (r.front() > 0) {
        const P3 c{x.front(), 0, 0};
        for (int j = 0; j < around; ++j) s.add(c, P(0, j + 1), P(0, j)); // faces -x
    }
    if (r.back() > 0) {
        const P3 c{x.back(), 0, 0};
        const size_t l = x.size() - 1;
        for (int j = 0; j < around; ++j) s.add(c, P(l, j), P(l, j + 1)); // faces +x
    }
    return s;
}

Soup fin(const FinSpec &f, int chord_points, int span_points) {
    // Section: NACA 00xx thickness, closed trailing edge, leading edge at +x.
    std::vector<std::array<double, 2>> sec; // (x along chord from the leading edge, t)
    for (int i = 0; i <= chord_points; ++i) {
        const double u = 0.5 * (1 - std::cos(kPi * i / chord_points));
        const double yt = 5 * f.thickness * f.chord *
                          (0.2969 * std::sqrt(u) - 0.1260 * u - 0.3516 * u * u +
                           0.2843 * u * u * u - 0.1036 * u * u * u * u);
        sec.push_back({u * f.chord, yt});
    }
    std::vector<std::array<double, 2>> ring; // around the section: upper side forward, lower back
    for (size_t i = 0; i < sec.size(); ++i) ring.push_back({sec[i][0], sec[i][1]});
    for (size_t i = sec.size() - 2; i >= 1; --i) ring.push_back({sec[i][0], -sec[i][1]});
    const double a = f.angle_deg * kPi / 180.0;
    const P3 er{0, std::cos(a), std::sin(a)}, et{0, -std::sin(a), std::cos(a)};
    const double x_le = f.x_mid + f.chord / 2;
    auto P = [&](int k, size_t m) {
        const double s = f.root_r + f.span * k / span_points;
        const auto &q = ring[m % ring.size()];
        return P3{x_le - q[0], s * er[1] + q[1] * et[1], s * er[2] + q[1] * et[2]};
    };
    Soup out;
    const size_t M = ring.size();
    for (int k = 0; k < span_points; ++k)
        for (size_t m = 0; m < M; ++m) {
            out.add(P(k, m), P(k + 1, m), P(k, m + 1));
            out.add(P(k + 1, m), P(k + 1, m + 1), P(k, m + 1));
        }
    // Root and tip caps: the section is convex, so a fan from its middle works.
    auto centre = [&](int k) {
        const double s = f.root_r + f.span * k / span_points;
        return P3{x_le - f.chord / 2, s * er[1], s * er[2]};
    };
    for (size_t m = 0; m < M; ++m) {
        out.add(centre(0), P(0, m), P(0, m + 1));                               // faces -span
        out.add(centre(span_points), P(span_points, m + 1), P(span_points, m)); // faces +span
    }
    if (out.volume() < 0)
        for (auto &t : out.tris) std::swap(t[1], t[2]);
    return out;
}

Remus remus100(int around) {
    using R = Remus100;
    Remus m;
    std::vector<double> xi;
    for (double v : clustered(0.0, R::a - R::a_off, 40)) xi.push_back(v);
    for (int i = 1; i <= 8; ++i) xi.push_back(R::a - R::a_off + R::b * i / 8.0);
    for (double v : clustered(R::l_f, R::length, 60))
        if (v > R::l_f) xi.push_back(v);
    // Centre of buoyancy of the exact profile (Simpson on a fine grid).
    double vol = 0, mom = 0;
    const int N = 20000;
    for (int i = 0; i <= N; ++i) {
        const double x = R::length * i / N, w = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
        const double a = R::radius(x) * R::radius(x);
        vol += w * a;
        mom += w * a * x;
    }
    m.cb_from_nose = mom / vol;
    std::vector<double> x, r;
    for (auto it = xi.rbegin(); it != xi.rend(); ++it) { // ascending body x = cb - xi
        x.push_back(m.cb_from_nose - *it);
        r.push_back(R::radius(*it));
    }
    m.station_xi = xi;
    for (double v : xi) m.station_r.push_back(R::radius(v));
    m.hull = revolve(x, r, around);
    // Four fins 0.66 m aft of the centre of buoyancy: stern planes along
    // +-y, rudders along +-z. Span and chord give area 6.65e-3 m² and an
    // effective aspect ratio 2 span²/area = 2.21 (Prestero).
    const double area = 6.65e-3, span = std::sqrt(2.21 * area / 2), chord = area / span;
    const double x_mid = -0.66, root = R::radius(m.cb_from_nose - x_mid) - 0.004;
    for (double ang : {0.0, 90.0, 180.0, 270.0})
        m.fins.append(fin({ang, x_mid, root, span + 0.004, chord, 0.12}, 24, 6));
    m.fin_part = fin({90.0, 0.0, root, span + 0.004, chord, 0.12}, 24, 6);
    return m;
}

Soup cylinder(double radius, double length, int around, int stations) {
    std::vector<double> x, r;
    for (int i = 0; i <= stations; ++i)
        x.push_back(-length / 2 + length * i / stations), r.push_back(radius);
    return revolve(x, r, around);
}

Soup prolate_spheroid(double a, double b, int around, int stations) {
    std::vector<double> x, r;
    for (double v : clustered(-a, a, stations)) {
        x.push_back(v);
        r.push_back(b * std::sqrt(std::max(0.0, 1 - (v / a) * (v / a))));
    }
    r.front() = r.back() = 0.0;
    return revolve(x, r, around);
}

Soup sphere(double radius, int around, int stations) {
    return prolate_spheroid(radius, radius, around, stations);
}

} // namespace undertow::meshes
