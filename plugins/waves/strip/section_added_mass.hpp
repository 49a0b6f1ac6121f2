// Sectional added mass in an infinite fluid: the 2-D radiation problem of a
// section's real shape (fins included), solved with constant-strength source
// panels on its boundary (Hess and Smith). Frequency-independent, so each
// section is solved once and kept.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "undertow/waves/section.hpp"

namespace undertow::waves {

// Added mass per unit length, kg/m, for motions along (y, z) of the section
// plane: m(0,0) = a22 (sway), m(1,1) = a33 (heave), m(0,1) = m(1,0) coupling.
// Panels are merged until at most max_panels remain, and split until at
// least min_panels are solved.
Eigen::Matrix2d section_added_mass(const std::vector<Panel> &panels, double rho,
                                   size_t max_panels = 256, size_t min_panels = 192);

// Potential and velocity at q of a source panel of unit density per metre:
// φ = (1/2π) ∫ ln r ds in closed form; self: q is the panel's own midpoint
// (the velocity is then ½ along the normal, on the side it points to).
struct RankineInfluence {
    double phi;
    Eigen::Vector2d vel;
};
RankineInfluence rankine_influence(const Panel &p, const Eigen::Vector2d &q, bool self);

// The panels actually solved, after merging (for tests and figures).
std::vector<Panel> merge_panels(const std::vector<Panel> &panels, size_t max_panels);
std::vector<Panel> subdivide_panels(const std::vector<Panel> &panels, size_t min_panels);

} // namespace undertow::waves
