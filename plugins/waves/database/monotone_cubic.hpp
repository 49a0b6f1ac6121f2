// Piecewise cubic Hermite interpolation that keeps the data's shape
// (Fritsch and Carlson 1980, the end slopes as in Moler's pchip): no
// overshoot between samples, so a damping that is positive at the table's
// frequencies stays positive between them.
#pragma once

#include <span>

namespace undertow::waves {

// The value at xq of the interpolant through (x_i, y_i), x strictly
// ascending; held at y_0 below x_0 and y_{n-1} above x_{n-1}. One sample:
// a constant; two: a straight line.
double monotone_cubic(std::span<const double> x, std::span<const double> y, double xq);

} // namespace undertow::waves
