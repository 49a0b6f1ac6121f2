// sin and cos of one argument, in operations a vector loop can run lane by
// lane: the forecast noise needs 64 of them per point, and glibc's scalar
// cos made the noise 13 times the cost of the field it perturbs. The same
// operations on every x86-64 level (simd_clones.hpp), and none from libm, so
// the noise has the same bits on any machine and any libm.
//
// a = q pi/2 + r with q the nearest integer to 2a/pi and |r| <= pi/4; pi/2
// is split in three (Cody and Waite) and each product taken off by one
// fused multiply-add: the first is exact, and r is within an ulp of its own
// size for |a| <= kSinCosMaxArgument. sin r and cos r are their Taylor
// series to r^17 and r^16 (the next terms are below 1e-19 at pi/4); the
// quadrant q mod 4 picks and signs them.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace undertow::vortex {

// Beyond this the three-part split of pi/2 loses bits (q reaches 2^31).
inline constexpr double kSinCosMaxArgument = 1.0e9;

namespace sin_cos_detail {
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kShifter = 0x1.8p52; // 1.5 * 2^52: rounds to an integer
inline constexpr double kHalfPi1 = 0x1.921fb54442d18p+0;
inline constexpr double kHalfPi2 = 0x1.1a62633145c07p-54;
inline constexpr double kHalfPi3 = -0x1.f1976b7ed8fbcp-110;
// (-1)^k / (2k+1)!, k = 8 .. 1, and (-1)^k / (2k)!, k = 8 .. 1.
inline constexpr double kSin[8] = {
    2.8114572543455206e-15, -7.647163731819816e-13, 1.6059043836821613e-10, -2.505210838544172e-08,
    2.7557319223985893e-06, -0.0001984126984126984, 0.008333333333333333,   -0.16666666666666666};
inline constexpr double kCos[8] = {
    4.779477332387385e-14, -1.1470745597729725e-11, 2.08767569878681e-09, -2.755731922398589e-07,
    2.48015873015873e-05,  -0.001388888888888889,   0.041666666666666664, -0.5};
} // namespace sin_cos_detail

// |a| <= kSinCosMaxArgument; beyond it the result is finite but inexact.
inline void sin_cos(double a, double &s, double &c) {
    using namespace sin_cos_detail;
    const double shifted = std::fma(a, kTwoOverPi, kShifter);
    const double q = shifted - kShifter;
    double r = std::fma(-q, kHalfPi1, a);
    r = std::fma(-q, kHalfPi2, r);
    r = std::fma(-q, kHalfPi3, r);
    const double r2 = r * r;
    // Horner's rule written out: a loop inside the caller's vector loop
    // keeps it from vectorising.
    double ps = std::fma(kSin[0], r2, kSin[1]), pc = std::fma(kCos[0], r2, kCos[1]);
    ps = std::fma(ps, r2, kSin[2]), pc = std::fma(pc, r2, kCos[2]);
    ps = std::fma(ps, r2, kSin[3]), pc = std::fma(pc, r2, kCos[3]);
    ps = std::fma(ps, r2, kSin[4]), pc = std::fma(pc, r2, kCos[4]);
    ps = std::fma(ps, r2, kSin[5]), pc = std::fma(pc, r2, kCos[5]);
    ps = std::fma(ps, r2, kSin[6]), pc = std::fma(pc, r2, kCos[6]);
    ps = std::fma(ps, r2, kSin[7]), pc = std::fma(pc, r2, kCos[7]);
    const double sin_r = std::fma(r * r2, ps, r);
    const double cos_r = std::fma(r2, pc, 1.0);
    // q mod 4, from the low bits of the shifted integer (two's complement):
    // its odd values swap sin and cos, and the signs flip by quadrant.
    // Selected with masks, not branches, which some targets would keep.
    const uint64_t quadrant = std::bit_cast<uint64_t>(shifted);
    const uint64_t swap = 0 - (quadrant & 1u); // all ones when odd
    const uint64_t sin_bits = std::bit_cast<uint64_t>(sin_r),
                   cos_bits = std::bit_cast<uint64_t>(cos_r);
    const uint64_t sin_sign = (quadrant & 2u) << 62;
    const uint64_t cos_sign = ((quadrant + 1u) & 2u) << 62;
    s = std::bit_cast<double>(((cos_bits & swap) | (sin_bits & ~swap)) ^ sin_sign);
    c = std::bit_cast<double>(((sin_bits & swap) | (cos_bits & ~swap)) ^ cos_sign);
}

} // namespace undertow::vortex
