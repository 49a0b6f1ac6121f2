// The wave damping of a submerged body from its exciting load over all
// headings (Newman 1962): the energy a body radiates moving in mode j is the
// energy it would scatter from waves of every heading,
//   B_ij = k / (8π ρ g c_g) ∫₀^{2π} Re{X_i(β) X_j*(β)} dβ,
// X per metre of amplitude, c_g the group velocity in the water's depth (deep
// water: ω k / (4π ρ g²)). The constant was checked against the BEM: with
// the BEM's own X it gives the BEM's B (strip_corrections_test).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <type_traits>
#include <vector>

#include "undertow/waves/free_surface_flow.hpp"
#include "undertow/waves/linear_wave.hpp"

#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::waves {

// The exciting load of the panels in a wave of heading β, per metre of
// amplitude: Haskind's diffraction X_j = -iωρ ∫ φ_j ∂φ_I/∂n dS (φ_j the
// radiation potential of mode j, so the scattered potential is never
// needed), plus the Froude-Krylov load when asked. The incident flow is
// taken at each panel's centroid: a panel is far shorter than a wavelength.
// Any panel with a `point`, an `area_normal`, an `area_moment` and a
// `potential_flux` ∫ φ_j n dS, real (FlowPanel) or complex (the free
// surface's, free_surface_flow.hpp).
template <class Panel>
std::array<std::complex<double>, 6>
panel_exciting_load(const std::vector<Panel> &panels, const Water &water, double omega,
                    double heading, double submergence, bool with_froude_krylov = true) {
    constexpr std::complex<double> I(0.0, 1.0);
    const double k = wave_number(omega, water.depth, water.gravity);
    const RegularWave w{1.0, omega, 0.0, water.depth, 0.0, water.gravity, k};
    const double rho = water.density, g = water.gravity;
    const double cb = std::cos(heading), sb = std::sin(heading);
    std::array<std::complex<double>, 6> x{};
    for (const Panel &p : panels) {
        const double z = std::clamp(p.point.z() - submergence, -water.depth, 0.0);
        const IncidentWaveAt a = incident_wave_at(w, cb, sb, p.point.x(), p.point.y(), z);
        const std::complex<double> pressure = rho * g * a.c * a.e;
        // The incident velocity at the panel's centroid, against each mode's
        // ∫ φ_j n dS: Haskind's ∫ φ_j ∂φ_0/∂n dS.
        const auto [cx, cy, cz] = incident_velocity(w, cb, sb, a);
        // Column j of the column-major 3 × 6 flux, read through its data:
        // the sanitized builds keep Eigen's block accessors as calls.
        const auto *flux = p.potential_flux.data();
        static_assert(!std::decay_t<decltype(p.potential_flux)>::IsRowMajor);
        for (int j = 0; j < 6; ++j) {
            const auto *f = flux + 3 * j;
            x[j] -= I * omega * rho * (cx * f[0] + cy * f[1] + cz * f[2]);
            if (with_froude_krylov)
                x[j] -= pressure * (j < 3 ? p.area_normal[j] : p.area_moment[j - 3]);
        }
    }
    return x;
}

// The same for the solution's panels, made symmetric port and starboard when
// the body is (PotentialFlow3d::mirror_symmetric).
std::array<std::complex<double>, 6> symmetric_exciting_load(const PotentialFlow3d &flow,
                                                            const Water &water, double omega,
                                                            double heading, double submergence,
                                                            bool with_froude_krylov = true);

// B(ω) by the relation above, with enough headings for the trapezoidal rule
// to be exact for the band-limited X(β) of a body of this size; `symmetric`
// drops the couplings a body symmetric port and starboard cannot have. With
// `free_surface` (the change the free surface makes to ∫ φ_j n dS at this ω,
// FreeSurfaceFlow::panels_at) the relation is exact in deep water, and at low
// frequency more accurate than the radiation potentials' own imaginary part,
// which is a difference of terms larger than itself (ω 1, the sphere 0.3 m
// under: 3 %).
Matrix6d far_field_damping(const std::vector<FlowPanel> &panels, const Water &water, double omega,
                           double submergence, bool symmetric = false,
                           const std::vector<FreeSurfacePanel> *free_surface = nullptr);

// The relation itself, for X given at n equally spaced headings from 0.
Matrix6d newman_damping(const std::vector<std::array<std::complex<double>, 6>> &x,
                        const Water &water, double omega);

} // namespace undertow::waves
