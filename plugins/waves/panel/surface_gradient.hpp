// The gradient along a surface of a quantity known at its patches'
// collocation points: at each point, a least-squares quadratic in the tangent
// plane through its nearest neighbours of like orientation (the classical
// route of low-order panel codes to the tangential velocity). On a sphere the
// mean wave load it gives is within 1 % of the closed form from 600 patches,
// where the velocity the constant-strength sources induce at the patches'
// own points left it 5 % low at 600 and 1.5 % at 2400 (tried, 2026-12-24).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "panel/panel_patches.hpp"

namespace undertow::waves {

class SurfaceGradient {
  public:
    explicit SurfaceGradient(const std::vector<Patch> &patches);

    // x, y and z of the tangential gradient (n × m each) of `values` (n × m).
    std::array<Eigen::MatrixXcd, 3> operator()(const Eigen::MatrixXcd &values) const;

    // Patches with too few neighbours of their orientation for a fit (an
    // isolated patch, a thin edge): their gradient is left zero.
    const std::vector<int> &unfitted() const { return unfitted_; }

  private:
    struct Stencil {
        std::vector<int> neighbours;
        std::vector<Eigen::Vector3d> weights; // gradient = Σ w_j (f_j - f_i)
    };
    std::vector<Stencil> stencils_;
    std::vector<int> unfitted_;
};

} // namespace undertow::waves
