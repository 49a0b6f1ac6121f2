// The two implementations behind layer_velocity, private to the plugin:
// the portable loop (compiled for x86-64-v4, v3 and baseline by
// target_clones) and the AVX-512 one written by hand. They give the same
// bits; layer_velocity picks the second where the processor has AVX-512.
#pragma once

#include "undertow/vortex/vortex_kernel.hpp"

namespace undertow::vortex {

// Beyond s = 38.5, e^{-s} < 2^-55 and 1 - e^{-s} is exactly 1.0, so a block
// of vortices that are all that far away may skip the exponential and still
// give the same bits.
inline constexpr double kFarS = 38.5;

bool avx512_kernel_available();
void layer_velocity_portable(const LayerSoA &layer, double x, double y, double &u, double &v);
void layer_velocity_avx512(const LayerSoA &layer, double x, double y, double &u, double &v);

} // namespace undertow::vortex
