// Sectional added mass and wave damping with the free surface (deep water):
// the 2-D radiation problem of a section submerged below the mean surface,
// solved with source panels carrying the free-surface Green function
//   G = ln r - ln r1 - 2 PV∫ e^{k(y+η)} cos k(x-ξ) / (k - K) dk + 2πi e^{K(y+η)} cos K(x-ξ),
// K = ω²/g, whose wave part is written with the complex exponential integral.
// The coefficients depend on frequency and submergence, unlike the
// infinite-fluid ones.
#pragma once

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

} // namespace undertow::waves
