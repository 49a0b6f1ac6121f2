// The hot loop: the velocity (and its horizontal gradient) of a sum of
// Lamb-Oseen vortices at one point. Vortices are stored as structure of
// arrays, padded to a multiple of kLanes with inert vortices (c = 0).
#pragma once

#include <cstddef>
#include <vector>

namespace undertow::vortex {

inline constexpr size_t kLanes = 8;

// One layer at one time. c = Γ · scale / (2π) in m²/s, inv_d2 = 1/δ² in 1/m².
struct LayerSoA {
    std::vector<double> x0, y0, c, inv_d2;
    size_t size() const { return x0.size(); } // padded count
    void resize_padded(size_t n);             // fills padding with inert vortices
};

// u, v in m/s at (x, y). The summation order is fixed (lane j takes
// vortices j, j+8, ...; lanes are added pairwise), so every build target
// and every batch split gives the same bits.
void layer_velocity(const LayerSoA &layer, double x, double y, double &u, double &v);

// du/dx, du/dy, dv/dx, dv/dy in 1/s at (x, y), together with u, v.
void layer_velocity_gradient(const LayerSoA &layer, double x, double y, double &u, double &v,
                             double grad[4]);

// 1 - exp(-s) for s >= 0, accurate for small s too; exposed for tests.
double one_minus_exp_neg(double s);

} // namespace undertow::vortex
