// The exponential integral E1(z) = ∫_z^∞ e^{-t}/t dt for complex z, principal
// branch (cut along the negative real axis): the wave part of the 2-D
// free-surface Green function is written with it.
#pragma once

#include <complex>

namespace undertow::waves {

std::complex<double> expint_e1(std::complex<double> z);

} // namespace undertow::waves
