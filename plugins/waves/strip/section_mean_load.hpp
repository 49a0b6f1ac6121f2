// The 2-D mean second-order force per unit length on a section held under
// the free surface in deep water, a wave travelling along +y: an independent
// 2-D solution (the section's free-surface Green function and panels of
// section_free_surface, nothing of the 3-D code) to hold the 3-D mean load
// against on a long body (Ogilvie 1963 solved the circle by multipoles).
// The pressure integral is taken by Lagally's theorem, as in 3-D
// (mean_wave_load.hpp): -ρ Σ m_j u_j over the panels' sources, u_j the
// incident flow and the surface's images and waves at source j.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "undertow/waves/section.hpp"

namespace undertow::waves {

// (F̄y, F̄z), N/m per m² of wave amplitude, the body origin `submergence` m
// down; panels in the section plane as section_coefficients_deep_free_surface
// takes them.
Eigen::Vector2d section_mean_load(const std::vector<Panel> &panels, double rho, double g,
                                  double omega, double submergence, size_t max_panels = 160,
                                  size_t min_panels = 128);

} // namespace undertow::waves
