// The Cummins radiation kernel from a tabulated damping, for every wave model.
#pragma once

#include <vector>

#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

// K(t_i) = (2/π) ∫ B(ω) cos(ω t_i) dω, t_i = i·dt, i < n, by the trapezoid
// rule on B sampled at ω_j = j·dω, j = 0..m (b[0] is B(0)).
std::vector<Matrix6d> radiation_kernel(const std::vector<Matrix6d> &b, double d_omega, double dt,
                                       size_t n);

} // namespace undertow::waves
