#include "strip/section_mean_load.hpp"

#include <cmath>
#include <complex>

#include <Eigen/LU>

#include "strip/section_added_mass.hpp"
#include "strip/section_free_surface.hpp"

namespace undertow::waves {

namespace {
using cplx = std::complex<double>;
} // namespace

Eigen::Vector2d section_mean_load(const std::vector<Panel> &input, double rho, double g,
                                  double omega, double submergence, size_t max_panels,
                                  size_t min_panels) {
    const std::vector<Panel> panels =
        subdivide_panels(merge_panels(input, max_panels), std::min(min_panels, max_panels));
    const Eigen::Index n = static_cast<Eigen::Index>(panels.size());
    if (n < 3 || !(omega > 0)) return Eigen::Vector2d::Zero();
    const double K = omega * omega / g;
    // The incident wave for e^{-iωt}, unit amplitude, along +y: φ = -i (g/ω)
    // e^{Kz} e^{iKy} with z up from the surface, so (u_y, u_z) = (iK, K) φ.
    auto incident = [&](const Eigen::Vector2d &q) {
        const double z = q.y() - submergence;
        const cplx phi = cplx(0, -g / omega) * std::exp(K * z) * std::exp(cplx(0, K * q.x()));
        return Eigen::Vector2cd(cplx(0, K) * phi, K * phi);
    };
    Eigen::MatrixXcd a(n, n);
    Eigen::VectorXcd rhs(n);
    // Beside each system row, what the surface adds at that panel's midpoint
    // per unit density on each panel (its images and waves, no Rankine part).
    Eigen::MatrixXcd surface_y(n, n), surface_z(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Panel &pi = panels[static_cast<size_t>(i)];
        for (Eigen::Index j = 0; j < n; ++j) {
            const Panel &pj = panels[static_cast<size_t>(j)];
            const SectionInfluence f =
                section_free_surface_influence(pj, pi.midpoint(), i == j, K, submergence);
            a(i, j) = pi.normal.cast<cplx>().dot(f.vel);
            const SectionInfluence s =
                section_free_surface_influence(pj, pi.midpoint(), false, K, submergence, false);
            surface_y(i, j) = s.vel.x(), surface_z(i, j) = s.vel.y();
        }
        rhs(i) = -pi.normal.cast<cplx>().dot(incident(pi.midpoint()));
    }
    Eigen::VectorXcd sigma = a.partialPivLu().solve(rhs);
    // A closed section held still sends out no net flow: the panels'
    // residue is taken out, spread by length (as in 3-D).
    double length = 0;
    cplx net = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
        length += panels[static_cast<size_t>(j)].length;
        net += panels[static_cast<size_t>(j)].length * sigma(j);
    }
    sigma.array() -= net / length;
    const Eigen::VectorXcd uy = surface_y * sigma, uz = surface_z * sigma;
    Eigen::Vector2d out = Eigen::Vector2d::Zero();
    for (Eigen::Index j = 0; j < n; ++j) {
        const Panel &p = panels[static_cast<size_t>(j)];
        const Eigen::Vector2cd u = incident(p.midpoint()) + Eigen::Vector2cd(uy(j), uz(j));
        const cplx m = sigma(j) * p.length;
        out.x() -= 0.5 * rho * std::real(m * std::conj(u.x()));
        out.y() -= 0.5 * rho * std::real(m * std::conj(u.y()));
    }
    return out;
}

} // namespace undertow::waves
