#include "panel/wave_green_function.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace undertow::waves {

namespace {

constexpr double kTableX = 50.0, kTableP = 24.0;
constexpr double kStep1d = 0.01, kStep2d = 0.05;

// Eight-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 8> kNodes = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

template <class F> double gauss(F &&f, double a, double b) {
    const double h = 0.5 * (b - a), m = 0.5 * (a + b);
    double s = 0;
    for (size_t i = 0; i < kNodes.size(); ++i) s += kWeights[i] * f(m + h * kNodes[i]);
    return h * s;
}

// The four weights of cubic Lagrange interpolation through nodes -1, 0, 1, 2
// at s in [0, 1], and their derivatives in s.
struct Cubic {
    double w[4], d[4];
    explicit Cubic(double s) {
        w[0] = -s * (s - 1) * (s - 2) / 6;
        w[1] = (s + 1) * (s - 1) * (s - 2) / 2;
        w[2] = -(s + 1) * s * (s - 2) / 2;
        w[3] = (s + 1) * s * (s - 1) / 6;
        d[0] = -(3 * s * s - 6 * s + 2) / 6;
        d[1] = (3 * s * s - 4 * s - 1) / 2;
        d[2] = -(3 * s * s - 2 * s - 2) / 2;
        d[3] = (3 * s * s - 1) / 6;
    }
};

// A uniform grid from 0 with one node of padding below (filled by the caller:
// a mirror for an even function, an extrapolation else) and two above.
struct Grid {
    double step;
    int nodes; // 0 .. nodes-1 cover [0, (nodes-1) step]
    // The cell's first stencil node (padded index) and the offset in it.
    void locate(double x, int &i, double &s) const {
        const double t = x / step;
        int c = static_cast<int>(t);
        c = std::clamp(c, 0, nodes - 2);
        s = t - c;
        i = c; // padded index of node c-1
    }
};

// ∫₀^∞ e^{-X sinh v} dv = (π/2) (H₀(X) - Y₀(X)), X > 0.
double struve_minus_neumann_integral(double x) {
    const double v_max = std::asinh(60.0 / x);
    const double width = std::min(0.25, 2.0 / x);
    const int n = std::max(1, static_cast<int>(std::ceil(v_max / width)));
    double s = 0;
    for (int i = 0; i < n; ++i)
        s += gauss([&](double v) { return std::exp(-x * std::sinh(v)); }, v_max * i / n,
                   v_max * (i + 1) / n);
    return s;
}

// L₀(X) + ln X + X - X² ln X / 4 with L₀ = L(X, 0) = -(π/2) (H₀ + Y₀) = -π Y₀ -
// (π/2)(H₀ - Y₀): smooth and flat at X = 0 (the -X of H₀ and the logarithms of
// Y₀, to the order X² ln X, taken out).
double surface_value_regular(double x) {
    if (x == 0) return std::numbers::ln2 - std::numbers::egamma;
    return -std::numbers::pi * std::cyl_neumann(0.0, x) - struve_minus_neumann_integral(x) +
           std::log(x) + x - 0.25 * x * x * std::log(x);
}

// ∫_a^b (e^s - 1 - s - s²/2) / √(X² + s²) ds: the part of the bracket integral
// with neither the cusp nor the X² ln X at X = 0 (the integrals of s/√ and
// s²/2√ are written out).
double bracket_increment(double x, double a, double b) {
    return gauss(
        [&](double s) {
            const double e =
                s < 0.1 ? s * s * s / 6 * (1 + s / 4 * (1 + s / 5 * (1 + s / 6 * (1 + s / 7))))
                        : std::expm1(s) - s - 0.5 * s * s;
            return e / std::hypot(x, s);
        },
        a, b);
}

struct Tables {
    Grid g1{kStep1d, static_cast<int>(std::lround(kTableX / kStep1d)) + 1};
    Grid gx{kStep2d, static_cast<int>(std::lround(kTableX / kStep2d)) + 1};
    Grid gp{kStep2d, static_cast<int>(std::lround(kTableP / kStep2d)) + 1};
    // The surface value's regular part, J₀ and J₁ at each node of g1 (padded),
    // side by side: one stencil and one pass over memory for all three.
    std::vector<std::array<double, 3>> line;
    std::vector<double> k; // padded (x, p), x fastest
    int kx = 0;            // padded row length

    Tables() {
        line.resize(static_cast<size_t>(g1.nodes) + 3);
        for (int i = 0; i < g1.nodes + 2; ++i) {
            const double x = i * g1.step;
            line[static_cast<size_t>(i) + 1] = {surface_value_regular(x), std::cyl_bessel_j(0.0, x),
                                                std::cyl_bessel_j(1.0, x)};
        }
        // Below X = 0: J₀ is even, J₁ odd; the surface value's regular part is
        // extrapolated (it holds an odd part from H₀).
        line[0] = {3 * line[1][0] - 3 * line[2][0] + line[3][0], line[2][1], -line[2][2]};

        kx = gx.nodes + 3;
        const int kp = gp.nodes + 3;
        k.assign(static_cast<size_t>(kx) * kp, 0.0);
        for (int i = 0; i < gx.nodes + 2; ++i) {
            const double x = i * gx.step;
            double j = 0; // ∫₀^p (e^s - 1 - s - s²/2)/√(X² + s²) ds, grown step by step
            for (int m = 0; m < gp.nodes + 2; ++m) {
                const double p = m * gp.step;
                if (m > 0) {
                    const double a = (m - 1) * gp.step;
                    // The first steps of a point near the axis turn at s ≈ X.
                    const int parts = x < gp.step && m == 1 ? 16 : 1;
                    for (int q = 0; q < parts; ++q)
                        j += bracket_increment(x, a + gp.step * q / parts,
                                               a + gp.step * (q + 1) / parts);
                }
                k[static_cast<size_t>(m + 1) * kx + (i + 1)] = std::exp(-p) * j;
            }
        }
        // K is even in X; below p = 0 it is extrapolated.
        for (int m = 0; m < kp; ++m)
            k[static_cast<size_t>(m) * kx] = k[static_cast<size_t>(m) * kx + 2];
        for (int i = 0; i < kx; ++i) k[i] = 3 * k[kx + i] - 3 * k[2 * kx + i] + k[3 * kx + i];
    }

    // The three functions of `line` and their derivatives at x.
    void one(double x, std::array<double, 3> &v, std::array<double, 3> &dv) const {
        int i;
        double s;
        g1.locate(x, i, s);
        const Cubic c(s);
        // Sums in locals: stores through v and dv could alias the table, and
        // kept the compiler writing each partial sum back to memory.
        double v0 = 0, v1 = 0, v2 = 0, d0 = 0, d1 = 0, d2 = 0;
        for (int a = 0; a < 4; ++a) {
            const std::array<double, 3> &node = line[static_cast<size_t>(i + a)];
            v0 += c.w[a] * node[0], v1 += c.w[a] * node[1], v2 += c.w[a] * node[2];
            d0 += c.d[a] * node[0], d1 += c.d[a] * node[1], d2 += c.d[a] * node[2];
        }
        v = {v0, v1, v2};
        dv = {d0 / g1.step, d1 / g1.step, d2 / g1.step};
    }

    // The surface value's regular part alone.
    void surface(double x, double &v, double &dv) const {
        int i;
        double s;
        g1.locate(x, i, s);
        const Cubic c(s);
        double v0 = 0, d0 = 0;
        for (int a = 0; a < 4; ++a) {
            v0 += c.w[a] * line[static_cast<size_t>(i + a)][0];
            d0 += c.d[a] * line[static_cast<size_t>(i + a)][0];
        }
        v = v0, dv = d0 / g1.step;
    }

    void two(double x, double p, double &v, double &dv_x) const {
        int i, m;
        double s, u;
        gx.locate(x, i, s);
        gp.locate(p, m, u);
        const Cubic cx(s), cp(u);
        v = dv_x = 0;
        for (int b = 0; b < 4; ++b) {
            const double *row = k.data() + static_cast<size_t>(m + b) * kx + i;
            double r = 0, rd = 0;
            for (int a = 0; a < 4; ++a) {
                r += cx.w[a] * row[a];
                rd += cx.d[a] * row[a];
            }
            v += cp.w[b] * r;
            dv_x += cp.w[b] * rd;
        }
        dv_x /= gx.step;
    }
};

const Tables &tables() {
    static const Tables t;
    return t;
}

// -Σ n! P_n(c) / ρ₁^{n+1} and its X-derivative, to the smallest term or to
// 10⁻¹⁴ of the sum.
void non_oscillating_series(double x, double p, double &r, double &r_x) {
    // Multiplications by reciprocals, not divisions, in the loop: three
    // divisions a term were most of its cost, at every pair beyond the table.
    static constexpr int kTerms = 60;
    static const std::array<double, kTerms + 1> inverse = [] {
        std::array<double, kTerms + 1> a{};
        for (int n = 1; n <= kTerms; ++n) a[static_cast<size_t>(n)] = 1.0 / n;
        return a;
    }();
    const double rho = std::sqrt(x * x + p * p), inv_rho = 1 / rho, c = p * inv_rho;
    const double radial = x * inv_rho * inv_rho;
    double pn_1 = 0, pn = 1, dn_1 = 0, dn = 0; // P_{n-1}, P_n and their derivatives
    double factor = inv_rho;                   // n! / ρ₁^{n+1}
    r = 0, r_x = 0;
    double last = INFINITY;
    for (int n = 0; n < kTerms; ++n) {
        const double term = factor * pn;
        if (std::fabs(factor) > last) break; // the asymptotic series turns
        last = std::fabs(factor);
        r -= term;
        r_x += factor * radial * ((n + 1) * pn + c * dn);
        // 10⁻¹⁴ of the sum: four orders under the solves' 10⁻¹⁰, and at
        // ρ₁ ≈ 46 (the highest wave number's top pairs) 18 terms instead of
        // the 30 that 10⁻¹⁸ took.
        if (last < 1e-14 * std::fabs(r)) break;
        const double pn1 = ((2 * n + 1) * c * pn - n * pn_1) * inverse[static_cast<size_t>(n + 1)];
        const double dn1 = dn_1 + (2 * n + 1) * pn;
        pn_1 = pn, pn = pn1, dn_1 = dn, dn = dn1;
        factor *= (n + 1) * inv_rho;
    }
}

// With `Waves` false, L alone: the outgoing waves' e^{-p} J₀ left zero.
template <bool Waves> WaveTerm wave_term(double x, double p) {
    const Tables &t = tables();
    WaveTerm w;
    // x and p are wave numbers times lengths of a body and its depth: no
    // overflow for hypot to guard against, and sqrt is several times faster.
    const double rho = std::sqrt(x * x + p * p), e = std::exp(-p);
    if (x < kTableX && p < kTableP) {
        std::array<double, 3> v, dv;
        double kv, kd;
        if constexpr (Waves)
            t.one(x, v, dv);
        else
            t.surface(x, v[0], dv[0]);
        t.two(x, p, kv, kd);
        const double s = v[0], ds = dv[0];
        const double log = std::log(p + rho), x2 = 0.25 * x * x;
        w.l = e * (s - log * (1 - x2) - rho * (1 + 0.25 * p)) - kv;
        w.l_x =
            e * (ds - x / (rho * (p + rho)) * (1 - x2) + 0.5 * x * log - x / rho * (1 + 0.25 * p)) -
            kd;
        if constexpr (Waves) w.j0 = e * v[1], w.j0_x = -e * v[2];
    } else {
        double r, r_x;
        non_oscillating_series(x, p, r, r_x);
        w.l = r, w.l_x = r_x;
        if (p < kTableP) {
            // Far along the surface (X beyond the table): the oscillating
            // part and the waves, from the Bessel functions themselves.
            w.l -= std::numbers::pi * e * std::cyl_neumann(0.0, x);
            w.l_x += std::numbers::pi * e * std::cyl_neumann(1.0, x);
            if constexpr (Waves) {
                w.j0 = e * std::cyl_bessel_j(0.0, x);
                w.j0_x = -e * std::cyl_bessel_j(1.0, x);
            }
        } else if (Waves && x < kTableX) {
            // Deep (p ≥ 24): the oscillating part of L is below e^{-24} |Y₀| and
            // left out; the waves from the table, as inside it.
            std::array<double, 3> v, dv;
            t.one(x, v, dv);
            w.j0 = e * v[1];
            w.j0_x = -e * v[2];
        }
        // Deeper still and far out: e^{-p} J₀ is below 4·10⁻¹¹ and left out.
    }
    w.l_p = -(w.l + 1 / rho);
    w.j0_p = -w.j0;
    return w;
}

} // namespace

WaveTerm deep_water_wave_term(double x, double p) { return wave_term<true>(x, p); }

BesselJ01 bessel_j0_j1(double x) {
    if (!(x < kTableX)) return {std::cyl_bessel_j(0.0, x), std::cyl_bessel_j(1.0, x)};
    std::array<double, 3> v, dv;
    tables().one(x, v, dv);
    return {v[1], v[2]};
}

WaveTerm deep_water_principal_value(double x, double p) { return wave_term<false>(x, p); }

double deep_water_wave_term_by_quadrature(double x, double p) {
    // PV ∫₀^∞ f(u)/(u-1) du with f = e^{-up} J₀(uX): on [0, 2] the difference
    // quotient (f(u) - f(1))/(u - 1), whose principal value is all of it
    // since PV ∫₀² du/(u-1) = 0; beyond, f/(u-1) as it is.
    auto f = [&](double u) { return std::exp(-u * p) * std::cyl_bessel_j(0.0, u * x); };
    const double f1 = f(1.0);
    double s = 0;
    const int near = 400;
    for (int i = 0; i < near; ++i) {
        const double a = 2.0 * i / near, b = 2.0 * (i + 1) / near;
        s += gauss([&](double u) { return u == 1 ? 0.0 : (f(u) - f1) / (u - 1); }, a, b);
    }
    const double u_max = 2 + 45 / p, width = std::min(0.05, 1.0 / (x + 1));
    const int far = static_cast<int>(std::ceil((u_max - 2) / width));
    for (int i = 0; i < far; ++i)
        s += gauss([&](double u) { return f(u) / (u - 1); }, 2 + (u_max - 2) * i / far,
                   2 + (u_max - 2) * (i + 1) / far);
    return s;
}

} // namespace undertow::waves
