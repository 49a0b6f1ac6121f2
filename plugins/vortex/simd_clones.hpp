// One function body compiled for x86-64-v4 (AVX-512), v3 (AVX2, FMA) and the
// baseline, picked at load time. The loops it marks are written so that all
// three perform the same IEEE operations in the same order (no contraction:
// -ffp-contract=off, each fused multiply-add an explicit std::fma, sums kept
// in eight lanes and added in one fixed order), so they agree to the bit.
// Clang and sanitizer builds compile the baseline alone.
#pragma once

#include "undertow/vortex/vortex_kernel.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(UNDERTOW_NO_CLONES)
#define UNDERTOW_CLONES                                                                            \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define UNDERTOW_CLONES
#endif

namespace undertow::vortex {

static_assert(kLanes == 8, "lane_sum adds eight lanes");

inline double lane_sum(const double a[kLanes]) {
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

} // namespace undertow::vortex
