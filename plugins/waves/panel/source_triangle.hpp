// The flow of a Rankine source sheet of unit strength on a flat triangle, the
// building block of the 3-D panel method (Hess and Smith 1964).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace undertow::waves {

struct SourceInfluence {
    double potential = 0;                               // m: φ = -(1/4π) ∫ dS / |x - ξ|
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); // ∇φ, dimensionless
};

// At a point x off the triangle, or at a point of the triangle itself when
// `on_triangle` is set: then the potential is exact and the velocity is the
// principal value's normal part, zero for a flat sheet (the jump ±σ/2 is the
// caller's).
SourceInfluence source_triangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                const Eigen::Vector3d &c, const Eigen::Vector3d &x,
                                bool on_triangle);

} // namespace undertow::waves
