// Sectional added mass and wave damping with the free surface (deep water):
// the 2-D radiation problem of a section submerged below the mean surface,
// solved with source panels carrying the free-surface Green function
//   G = ln r - ln r1 - 2 PV∫ e^{k(y+η)} cos k(x-ξ) / (k - K) dk + 2πi e^{K(y+η)} cos K(x-ξ),
// K = ω²/g, whose wave part is written with the complex exponential integral.
// The coefficients depend on frequency and submergence, unlike the
// infinite-fluid ones.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "undertow/waves/section.hpp"

namespace undertow::waves {

struct SectionCoefficients {
    Eigen::Matrix2d added_mass = Eigen::Matrix2d::Zero(); // kg/m: (sway, heave) x (sway, heave)
    Eigen::Matrix2d damping = Eigen::Matrix2d::Zero();    // kg/(m s)
};

// panels in the section plane (y, z of body FLU); the body origin lies at
// depth `submergence` below the mean surface. Panels are merged until at
// most max_panels remain and split until at least min_panels are solved.
SectionCoefficients section_coefficients_deep_free_surface(const std::vector<Panel> &panels,
                                                           double rho, double g, double omega,
                                                           double submergence,
                                                           size_t max_panels = 160,
                                                           size_t min_panels = 128);

// At q (section plane) per unit source density on `src`, divided by 2π as
// above, at K = ω²/g: the potential and the velocity (y, z), complex for the
// time factor e^{-iωt}. `direct` false leaves out the panel's own Rankine
// source, keeping its image and wave part (what the rest of the flow sees of
// the free surface).
struct SectionInfluence {
    std::complex<double> phi;
    Eigen::Vector2cd vel;
};
SectionInfluence section_free_surface_influence(const Panel &src, const Eigen::Vector2d &q,
                                                bool self, double K, double submergence,
                                                bool direct = true);

} // namespace undertow::waves
