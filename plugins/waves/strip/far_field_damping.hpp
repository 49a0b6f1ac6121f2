// The wave damping of a submerged body from its exciting load over all
// headings (Newman 1962): the energy a body radiates moving in mode j is the
// energy it would scatter from waves of every heading,
//   B_ij = k / (8π ρ g c_g) ∫₀^{2π} Re{X_i(β) X_j*(β)} dβ,
// X per metre of amplitude, c_g the group velocity in the water's depth (deep
// water: ω k / (4π ρ g²)). The constant was checked against the BEM: with
// the BEM's own X it gives the BEM's B (strip_corrections_test).
#pragma once

#include <complex>
#include <vector>

#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::waves {

// The exciting load of the panels in a wave of heading β, per metre of
// amplitude: Haskind's diffraction X_j = -iωρ ∫ φ_j ∂φ_I/∂n dS (φ_j the
// radiation potential of mode j, so the scattered potential is never
// needed), plus the Froude-Krylov load when asked. The incident flow is
// taken at each panel's centroid: a panel is far shorter than a wavelength.
std::array<std::complex<double>, 6> panel_exciting_load(const std::vector<FlowPanel> &panels,
                                                        const Water &water, double omega,
                                                        double heading, double submergence,
                                                        bool with_froude_krylov = true);

// The same for the solution's panels, made symmetric port and starboard when
// the body is (PotentialFlow3d::mirror_symmetric).
std::array<std::complex<double>, 6> symmetric_exciting_load(const PotentialFlow3d &flow,
                                                            const Water &water, double omega,
                                                            double heading, double submergence,
                                                            bool with_froude_krylov = true);

// B(ω) by the relation above, with enough headings for the trapezoidal rule
// to be exact for the band-limited X(β) of a body of this size; `symmetric`
// drops the couplings a body symmetric port and starboard cannot have.
Matrix6d far_field_damping(const std::vector<FlowPanel> &panels, const Water &water, double omega,
                           double submergence, bool symmetric = false);

// The relation itself, for X given at n equally spaced headings from 0.
Matrix6d newman_damping(const std::vector<std::array<std::complex<double>, 6>> &x,
                        const Water &water, double omega);

} // namespace undertow::waves
