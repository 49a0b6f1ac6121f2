#include "strip/section_free_surface.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/LU>

#include "strip/exponential_integral.hpp"
#include "strip/section_added_mass.hpp"

namespace undertow::waves {

namespace {

using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Potential and gradient (d/dx, d/dy with x horizontal, y up) of the wave
// part W = -2 I + 2πi e^{KY} cos KX of G at X = x - ξ, Y = y + η < 0, where
// I = PV∫ e^{kY} cos kX/(k - K) dk = Re{e^{KZ} E1(KZ)} - π sgn(X) e^{KY} sin KX,
// Z = Y + iX (checked against the integral by quadrature).
struct Wave {
    cplx w, wx, wy;
};
Wave wave_part(double X, double Y, double K) {
    const cplx Z(Y, X);
    const cplx H = std::exp(K * Z) * expint_e1(K * Z);
    const cplx dH = K * H - 1.0 / Z; // dH/dZ
    const double s = X >= 0 ? 1.0 : -1.0;
    const double e = std::exp(K * Y), sn = std::sin(K * X), cs = std::cos(K * X);
    const double I = H.real() - kPi * s * e * sn;
    const double Iy = dH.real() - kPi * s * K * e * sn;
    const double Ix = -dH.imag() - kPi * s * K * e * cs;
    const cplx R = cplx(0, 2 * kPi) * e * cs;
    return {-2.0 * I + R, -2.0 * Ix - cplx(0, 2 * kPi) * K * e * sn, -2.0 * Iy + K * R};
}

} // namespace

SectionInfluence section_free_surface_influence(const Panel &src, const Eigen::Vector2d &q,
                                                bool self, double K, double depth_of_origin,
                                                bool direct) {
    auto world = [&](const Eigen::Vector2d &p) {
        return Eigen::Vector2d(p.x(), p.y() - depth_of_origin);
    };
    Panel s = src;
    s.a = world(src.a);
    s.b = world(src.b);
    const Eigen::Vector2d qw = world(q);
    Panel image = s;
    image.a.y() = -s.a.y();
    image.b.y() = -s.b.y();
    const auto mirrored = rankine_influence(image, qw, false);
    SectionInfluence out;
    if (direct) {
        const auto own = rankine_influence(s, qw, self);
        out.phi = own.phi - mirrored.phi;
        out.vel = (own.vel - mirrored.vel).cast<cplx>();
    } else {
        out.phi = -mirrored.phi;
        out.vel = (-mirrored.vel).cast<cplx>();
    }
    // The wave part is smooth on a panel (it varies on the scale of the
    // wavelength and the depth), so two Gauss points hold it.
    static const double gx[2] = {-0.5773502691896258, 0.5773502691896258};
    for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d p = s.a + 0.5 * (1 + gx[k]) * (s.b - s.a);
        const double wgt = 0.5 * s.length / (2 * kPi);
        const Wave w = wave_part(qw.x() - p.x(), qw.y() + p.y(), K);
        out.phi += wgt * w.w;
        out.vel += wgt * Eigen::Vector2cd(w.wx, w.wy);
    }
    return out;
}

SectionCoefficients section_coefficients_deep_free_surface(const std::vector<Panel> &input,
                                                           double rho, double g, double omega,
                                                           double submergence, size_t max_panels,
                                                           size_t min_panels) {
    SectionCoefficients out;
    const std::vector<Panel> panels =
        subdivide_panels(merge_panels(input, max_panels), std::min(min_panels, max_panels));
    const Eigen::Index n = static_cast<Eigen::Index>(panels.size());
    if (n < 3 || !(omega > 0)) return out;
    const double K = omega * omega / g;
    // Normal velocity and potential at each panel's midpoint: one Green
    // function evaluation serves both (each costs an E1, about 1 µs).
    Eigen::MatrixXcd A(n, n), P(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Panel &pi = panels[i];
        for (Eigen::Index j = 0; j < n; ++j) {
            const SectionInfluence f =
                section_free_surface_influence(panels[j], pi.midpoint(), i == j, K, submergence);
            // Eigen's dot conjugates its left side: the real normal goes there.
            A(i, j) = pi.normal.cast<cplx>().dot(f.vel);
            P(i, j) = f.phi;
        }
    }
    Eigen::MatrixXcd rhs(n, 2);
    for (Eigen::Index i = 0; i < n; ++i) rhs.row(i) = panels[i].normal.transpose().cast<cplx>();
    const Eigen::MatrixXcd sigma = A.partialPivLu().solve(rhs);
    const Eigen::MatrixXcd phi = P * sigma;
    // Force per unit velocity iωρ∮ φ_k n_j dl = -(iω a_jk + b_jk).
    for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) {
            cplx s = 0;
            for (Eigen::Index i = 0; i < n; ++i)
                s += phi(i, k) * panels[i].normal[j] * panels[i].length;
            out.added_mass(j, k) = -rho * s.real();
            out.damping(j, k) = omega * rho * s.imag();
        }
    return out;
}

} // namespace undertow::waves
