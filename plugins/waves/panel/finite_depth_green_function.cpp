#include "panel/finite_depth_green_function.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "panel/wave_green_function.hpp"

namespace undertow::waves {

namespace {

using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Sixteen-point Gauss-Legendre on [-1, 1], the positive half.
constexpr std::array<double, 8> kNodes = {
    0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
    0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kWeights = {
    0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
    0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

enum class Kind { finite, rigid_lid, zero_pressure };

// What multiplies e^{μv} J₀(μR) under S's integral, at any complex μ near the
// positive axis (the header's M).
struct Remainder {
    Kind kind = Kind::finite;
    double k = 0, h = 1, nu = 0, c0 = 0, tail = 0;

    template <class T> T operator()(T mu) const {
        using std::exp;
        if (kind == Kind::zero_pressure) return T(1.0) / (exp(2.0 * mu * h) + 1.0);
        if (kind == Kind::rigid_lid)
            return T(1.0) / (exp(2.0 * mu * h) - 1.0) - exp(-mu * h) / (2.0 * h * mu);
        const T e = exp(-2.0 * mu * h);
        const T n = (mu + nu) / ((mu - nu) - (mu + nu) * e);
        return n - 1.0 - c0 / (mu - k) - tail * (1.0 - exp(-mu * h)) / mu;
    }
};

// Cubic Lagrange weights through nodes -1, 0, 1, 2 at s in [0, 1].
inline std::array<double, 4> cubic(double s) {
    return {-s * (s - 1) * (s - 2) / 6, (s + 1) * (s - 1) * (s - 2) / 2, -(s + 1) * s * (s - 2) / 2,
            (s + 1) * s * (s - 1) / 6};
}

// One image's part of -4π G's real part and its derivatives in R and in v.
using Part = std::array<double, 3>;

// A part on a uniform grid in R from 0 and in v over one class of images, one
// node of padding below and two above on each axis.
struct Table {
    double dr = 1, v_low = 0, dv = 1; // v_low at padded index 1
    int nr = 0, nv = 0;               // padded counts
    std::vector<Part> node;

    Part at(double r, double v) const {
        // Multiplications by the inverse steps: a division each was a sixth
        // of a lookup.
        const double tr = std::clamp(r * inverse_dr, 0.0, last_r);
        const double tv = std::clamp((v - v_low) * inverse_dv, 0.0, last_v);
        const int i = static_cast<int>(tr), m = static_cast<int>(tv);
        const auto wr = cubic(tr - i), wv = cubic(tv - m);
        double s0 = 0, s1 = 0, s2 = 0;
        for (int b = 0; b < 4; ++b) {
            const Part *row = node.data() + static_cast<size_t>(m + b) * nr + i;
            double a0 = 0, a1 = 0, a2 = 0;
            for (int a = 0; a < 4; ++a)
                a0 += wr[a] * row[a][0], a1 += wr[a] * row[a][1], a2 += wr[a] * row[a][2];
            s0 += wv[b] * a0, s1 += wv[b] * a1, s2 += wv[b] * a2;
        }
        return {s0, s1, s2};
    }
    double inverse_dr = 1, inverse_dv = 1, last_r = 0, last_v = 0;
};

// The quadrature of S's integral in μ: nodes and weights times M(μ).
struct Quadrature {
    std::vector<double> mu, weight;
};

Quadrature quadrature(const Remainder &m, double reach, double v_top) {
    Quadrature q;
    const double mu_max = 40 / -v_top; // e^{μv} below e^{-40} beyond
    // M's singularities nearest the axis: ±i k₁ at least π/2h away, and at
    // finite k the pole at -k; the Bessel functions turn every 2π/R.
    const double oscillation = 10 / std::max(reach, 1e-9);
    const double near = m.kind == Kind::finite ? m.k : 0.0;
    // Where M is a difference of near-equal large terms, by Cauchy's formula
    // on the circle |μ - k| = 0.4k instead.
    constexpr int kCircle = 64;
    std::array<cplx, kCircle> on_circle{}, offset{};
    if (m.kind == Kind::finite)
        for (int j = 0; j < kCircle; ++j) {
            offset[static_cast<size_t>(j)] = 0.4 * m.k * std::polar(1.0, 2 * kPi * j / kCircle);
            on_circle[static_cast<size_t>(j)] = m(m.k + offset[static_cast<size_t>(j)]);
        }
    auto value = [&](double mu) {
        if (m.kind == Kind::finite && std::fabs(mu - m.k) < 0.2 * m.k) {
            cplx s = 0;
            for (size_t j = 0; j < kCircle; ++j)
                s += on_circle[j] * offset[j] / (m.k + offset[j] - mu);
            return s.real() / kCircle;
        }
        return m(mu);
    };
    auto panel = [&](double a, double b) {
        const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
        for (size_t i = 0; i < kNodes.size(); ++i)
            for (double sign : {-1.0, 1.0}) {
                const double mu = c + sign * hw * kNodes[i];
                q.mu.push_back(mu);
                q.weight.push_back(hw * kWeights[i] * value(mu));
            }
    };
    // Panels no wider than the distance to the nearest singularity, the
    // oscillation's scale and a tenth of the decay's length.
    std::vector<double> edges = {0.0};
    if (near > 0 && near < mu_max) edges = {0.0, 0.8 * near, 1.2 * near};
    double a = 0;
    for (size_t e = 1; e <= edges.size(); ++e) {
        const double end = e < edges.size() ? edges[e] : mu_max;
        while (a < end) {
            // ±i k_n are at least max(μ, π/2h) from μ, -k is μ + k away.
            double reach_of_poles = std::max(kPi / (2 * m.h), a);
            if (near > 0) reach_of_poles = std::min(reach_of_poles, a + near);
            const double w = std::min({reach_of_poles, oscillation, 4 / -v_top});
            const double b = std::min(end, a + w);
            panel(a, b);
            a = b;
        }
    }
    return q;
}

// One image's closed forms at (R, v), real part: the image itself when
// `with_image` (the first is integrated face by face elsewhere), the
// deep-water principal value at k scaled by c₀ and the tail's logarithm
// (finite k), or the rigid lid's renormalised logarithm.
Part closed_forms(const Remainder &m, double r, double v, bool with_image) {
    Part out{};
    const double rho = std::sqrt(r * r + v * v), h = m.h;
    if (with_image) {
        const double sign = m.kind == Kind::zero_pressure ? -1.0 : 1.0;
        const double rho3 = rho * rho * rho;
        out[0] += sign / rho, out[1] -= sign * r / rho3, out[2] -= sign * v / rho3;
    }
    const double a = h - v, rho_h = std::sqrt(r * r + a * a);
    if (m.kind == Kind::finite) {
        const double k = m.k;
        const WaveTerm w = deep_water_principal_value(k * r, -k * v);
        out[0] += m.c0 * w.l, out[1] += m.c0 * k * w.l_x, out[2] -= m.c0 * k * w.l_p;
        // (2ν - c₀) ln[(h - v + ρ_h) / (ρ - v)].
        out[0] += m.tail * std::log((a + rho_h) / (rho - v));
        out[1] += m.tail * (r / (rho_h * (a + rho_h)) - r / (rho * (rho - v)));
        out[2] += m.tail * (1 / rho - 1 / rho_h);
    } else if (m.kind == Kind::rigid_lid) {
        const double c = 1 / (2 * h);
        out[0] += c * std::log(2 * h / (a + rho_h));
        out[1] -= c * r / (rho_h * (a + rho_h));
        out[2] += c / rho_h;
    }
    return out;
}

// An image in a table over w: at v = offset + slope w, with its closed forms
// or its remainder S alone.
struct Image {
    double offset, slope;
    bool closed;
};

// The images' summed S, and the closed forms of those marked, on the grid in
// (R, w), the w-derivative through each image's slope. Two images that
// depend on the same w (z + ζ, and z - ζ) share one table: one lookup each
// is all a pair then costs for the four.
Table tabulate(const Remainder &m, double reach, double w_low, double w_high, double step,
               const std::vector<Image> &images) {
    Table t;
    t.dr = step, t.dv = step;
    t.nr = static_cast<int>(std::ceil(reach / step)) + 4;
    t.nv = static_cast<int>(std::ceil((w_high - w_low) / step)) + 4;
    t.v_low = w_low;
    t.inverse_dr = t.inverse_dv = 1 / step;
    t.last_r = t.nr - 3.0 - 1e-9, t.last_v = t.nv - 3.0 - 1e-9;
    // The quadrature reaches as far in μ as the image nearest the surface needs.
    double v_top = -INFINITY;
    for (const Image &im : images)
        for (double w : {w_low - step, w_low + (t.nv - 2) * step})
            v_top = std::max(v_top, im.offset + im.slope * w);
    const Quadrature q = quadrature(m, reach + 3 * step, v_top);
    const size_t n = q.mu.size();
    // J₀ and μJ₁ at every R node (from node 1: node 0 is the mirror of 2).
    std::vector<double> j0(n * static_cast<size_t>(t.nr)), j1(j0.size());
    for (int i = 1; i < t.nr; ++i) {
        const double r = (i - 1) * step;
        for (size_t a = 0; a < n; ++a) {
            j0[static_cast<size_t>(i) * n + a] = std::cyl_bessel_j(0.0, q.mu[a] * r);
            j1[static_cast<size_t>(i) * n + a] = q.mu[a] * std::cyl_bessel_j(1.0, q.mu[a] * r);
        }
    }
    t.node.assign(static_cast<size_t>(t.nr) * t.nv, {});
    std::vector<double> e(n), me(n);
    for (int b = 0; b < t.nv; ++b) {
        const double w = w_low + (b - 1) * step;
        for (const Image &im : images) {
            const double v = im.offset + im.slope * w;
            for (size_t a = 0; a < n; ++a)
                e[a] = q.weight[a] * std::exp(q.mu[a] * v), me[a] = q.mu[a] * e[a];
            for (int i = 1; i < t.nr; ++i) {
                const double *c0 = &j0[static_cast<size_t>(i) * n],
                             *c1 = &j1[static_cast<size_t>(i) * n];
                double s = 0, s_r = 0, s_v = 0;
                for (size_t a = 0; a < n; ++a)
                    s += e[a] * c0[a], s_r -= e[a] * c1[a], s_v += me[a] * c0[a];
                if (im.closed) {
                    const Part c = closed_forms(m, (i - 1) * step, v, true);
                    s += c[0], s_r += c[1], s_v += c[2];
                }
                Part &node = t.node[static_cast<size_t>(b) * t.nr + i];
                node[0] += s, node[1] += s_r, node[2] += im.slope * s_v;
            }
        }
        // The values and w-derivatives are even in R, the R-derivatives odd.
        const Part &two = t.node[static_cast<size_t>(b) * t.nr + 2];
        t.node[static_cast<size_t>(b) * t.nr] = {two[0], -two[1], two[2]};
    }
    return t;
}

} // namespace

struct FiniteDepthGreenFunction::Impl {
    Remainder m;
    // Over s = z + ζ: S of the image z + ζ and the image -(z + ζ + 4h)
    // whole. Over d = |z - ζ|: the images z - ζ - 2h and ζ - z - 2h whole.
    Table sum, difference;
};

FiniteDepthGreenFunction::FiniteDepthGreenFunction(double k, double depth, double reach,
                                                   double z_low, double z_high)
    : impl_(std::make_unique<Impl>()) {
    Remainder &m = impl_->m;
    m.h = depth, m.k = k;
    if (std::isinf(k)) {
        m.kind = Kind::zero_pressure;
    } else if (!(k > 0)) {
        m.kind = Kind::rigid_lid, m.k = 0;
    } else {
        const double x = k * depth, e2 = std::exp(-2 * x);
        const double sech2 = 4 * e2 / ((1 + e2) * (1 + e2));
        const double one_minus_tanh = 2 * e2 / (1 + e2);
        m.nu = k * std::tanh(x);
        const double denominator = 2 * m.nu + 2 * depth * k * k * sech2;
        m.c0 = (k + m.nu) * (k + m.nu) / denominator;
        // 2ν - c₀ without the cancellation of two near-equal terms in deep water.
        m.tail =
            ((3 * m.nu + k) * -k * one_minus_tanh + 4 * m.nu * depth * k * k * sech2) / denominator;
    }
    const double height = z_high - z_low, h = depth;
    // S turns on the scale of the image's distance and of the depth, a
    // sixteenth of it a step; a whole image's 1/ρ needs a thirty-second, and
    // its waves a twenty-fourth of 2π/k while they are not below e^{-30} of
    // it. The tables' padding stays below the surface.
    // No step below a hundredth of the body's size, and the first table no
    // nearer the surface than four of those: a body whose top touches the
    // surface would otherwise ask for a table without end. S is continuous
    // up to the surface (its integrand is O(1/μ²)): nearer, its edge value.
    const double smallest = std::max(reach, height) / 100;
    auto step_for = [&](double near_top, double far_distance) {
        double scale = std::min({-near_top, h}) / 16;
        scale = std::min(scale, std::min(far_distance, h) / 32);
        if (m.kind == Kind::finite && m.k * far_distance < 30)
            scale = std::min(scale, 2 * kPi / m.k / 24);
        return std::min(std::max(scale, smallest), -near_top / 4);
    };
    const double sum_high = std::min(2 * z_high, -4 * smallest);
    const double sum_low = std::min(2 * z_low, sum_high);
    impl_->sum = tabulate(m, reach, sum_low, sum_high, step_for(sum_high, 4 * h + 2 * z_low),
                          {{0, 1, false}, {-4 * h, -1, true}});
    impl_->difference = tabulate(m, reach, 0, height, step_for(-2 * h + height, 2 * h - height),
                                 {{-2 * h, 1, true}, {-2 * h, -1, true}});
}

FiniteDepthGreenFunction::~FiniteDepthGreenFunction() = default;
FiniteDepthGreenFunction::FiniteDepthGreenFunction(FiniteDepthGreenFunction &&) noexcept = default;

double FiniteDepthGreenFunction::wave_number() const { return impl_->m.k; }

FiniteDepthValue FiniteDepthGreenFunction::operator()(double r, double z, double zeta,
                                                      bool waves) const {
    const Remainder &m = impl_->m;
    // The image z + ζ near the surface: its closed forms evaluated, its
    // remainder with the image -(z + ζ + 4h) looked up; the images z - ζ - 2h
    // and ζ - z - 2h looked up, even in z - ζ.
    const Part near = closed_forms(m, r, z + zeta, false);
    const Part sum = impl_->sum.at(r, z + zeta);
    const Part difference = impl_->difference.at(r, std::fabs(z - zeta));
    const double turn = z >= zeta ? 1.0 : -1.0;
    FiniteDepthValue out;
    out.real = near[0] + sum[0] + difference[0];
    out.real_r = near[1] + sum[1] + difference[1];
    out.real_z = near[2] + sum[2] + turn * difference[2];
    if (waves) {
        const FiniteDepthValue w = this->waves(r, z, zeta);
        out.imag = w.imag, out.imag_r = w.imag_r, out.imag_z = w.imag_z;
    }
    return out;
}

FiniteDepthValue FiniteDepthGreenFunction::waves(double r, double z, double zeta) const {
    const Remainder &m = impl_->m;
    FiniteDepthValue out;
    if (m.kind != Kind::finite) return out;
    // -iπ c₀ J₀(kR) Σ e^{kvᵢ} over the four images: every exponent is at
    // most 0; ∂vᵢ/∂z alternates +1, -1.
    const double k = m.k, h = m.h;
    const std::array<double, 4> v = {z + zeta, -(z + zeta + 4 * h), z - zeta - 2 * h,
                                     zeta - z - 2 * h};
    double e = 0, e_z = 0;
    for (size_t i = 0; i < 4; ++i) {
        const double x = std::exp(k * v[i]);
        e += x, e_z += (i % 2 == 0 ? k : -k) * x;
    }
    const BesselJ01 j = bessel_j0_j1(k * r);
    out.imag = -kPi * m.c0 * j.j0 * e;
    out.imag_r = kPi * m.c0 * k * j.j1 * e;
    out.imag_z = -kPi * m.c0 * j.j0 * e_z;
    return out;
}

} // namespace undertow::waves
