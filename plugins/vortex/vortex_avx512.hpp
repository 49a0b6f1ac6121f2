// The two implementations behind layer_velocity, private to the plugin:
// the portable loop (compiled for x86-64-v4, v3 and baseline by
// target_clones) and the AVX-512 one written by hand. They give the same
// bits; layer_velocity picks the second where the processor has AVX-512.
#pragma once

#include <cstdint>

#include "undertow/vortex/vortex_kernel.hpp"

namespace undertow::vortex {

// Beyond s = 38.5, e^{-s} < 2^-55 and 1 - e^{-s} is exactly 1.0, so a block
// of vortices that are all that far away may skip the exponential and still
// give the same bits.
inline constexpr double kFarS = 38.5;

// The exponential of 1 - e^{-s} (vortex_kernel.cpp), shared by both loops.
inline constexpr double kExpShifter = 6755399441055744.0;        // 1.5 * 2^52: rounds to an integer
inline constexpr double kExpEighthsPerUnit = 11.541560327111707; // 8 / ln 2
inline constexpr double kExpEighthHigh =
    -0.08664339754614048; // -ln 2 / 8, high part (few bits: kd * it is exact)
inline constexpr double kExpEighthLow = -2.3852686615882346e-11; // -ln 2 / 8, the rest
// 2^n from kd_shifted's bits: (bits >> 3) holds (1.5 * 2^52) / 8 + n.
inline constexpr uint64_t kExpBias = 1023 - (0x4338000000000000ull >> 3);
inline constexpr double kExpTaylor[8] = {1.0 / 40320, 1.0 / 5040, 1.0 / 720, 1.0 / 120,
                                         1.0 / 24,    1.0 / 6,    0.5,       1.0};
inline constexpr double kExpTable[8] = { // 2^{j/8}
    1.0,
    1.0905077326652577,
    1.189207115002721,
    1.2968395546510096,
    1.4142135623730951,
    1.5422108254079407,
    1.681792830507429,
    1.8340080864093424};

bool avx512_kernel_available();
void layer_velocity_portable(const LayerSoA &layer, double x, double y, double &u, double &v);
void layer_velocity_avx512(const LayerSoA &layer, double x, double y, double &u, double &v);

} // namespace undertow::vortex
