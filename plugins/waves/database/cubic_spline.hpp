// Cubic spline interpolation written as weights on the samples: the
// interpolant is linear in the values, so the weights for one query point
// serve every channel (six modes, three terms, real and imaginary parts).
// Not-a-knot ends, or periodic; fourth order for smooth data, where a
// shape-keeping cubic (monotone_cubic.hpp) is third.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace undertow::waves {

class CubicSpline {
  public:
    // x strictly ascending; periodic (period > 0): x within one period.
    // Under four samples, not periodic: the polynomial through them; two
    // periodic: a constant and a cosine.
    explicit CubicSpline(std::vector<double> x, double period = 0);

    // Weights w with value(xq) = Σ w_i y_i; held at the end samples outside
    // [x_0, x_{n-1}] when not periodic.
    void weights(double xq, std::vector<double> &w) const;

  private:
    std::vector<double> x_;
    double period_;
    Eigen::MatrixXd g_; // second derivatives per unit sample: M = g y
};

} // namespace undertow::waves
