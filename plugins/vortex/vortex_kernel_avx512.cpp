// layer_velocity by hand in AVX-512: the same IEEE operations in the same
// order as the portable loop in vortex_kernel.cpp (each multiply-add fused
// where that one is, the same division, polynomial and lane sum), so the two
// give the same bits. What the compiler did not do with the portable loop:
// keep the sums in registers across the near/far branch (it spilled them to
// the stack, a store-to-load chain per block) and test "all far" on a mask
// instead of reducing a counter.
#include "vortex_avx512.hpp"

#include <cstdint>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// GCC 12's AVX-512 intrinsics pass an undefined vector as the unused
// merge source, which its own -Wmaybe-uninitialized then reports.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#define UNDERTOW_HAVE_AVX512_KERNEL 1
#endif

namespace undertow::vortex {

#ifdef UNDERTOW_HAVE_AVX512_KERNEL

bool avx512_kernel_available() {
    static const bool yes = __builtin_cpu_supports("avx512f");
    return yes;
}

namespace {

#define UNDERTOW_AVX512 __attribute__((target("avx512f")))

UNDERTOW_AVX512 inline __m512d negate(__m512d a) {
    return _mm512_castsi512_pd(
        _mm512_xor_si512(_mm512_castpd_si512(a), _mm512_set1_epi64(INT64_MIN)));
}

// g_of_s of vortex_kernel.cpp, lane by lane.
UNDERTOW_AVX512 inline __m512d g_of_s(__m512d s) {
    __m512d x = negate(s);
    const __m512d lowest = _mm512_set1_pd(-700.0);
    x = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(x, lowest, _CMP_LT_OQ), x, lowest);
    const __m512d shifter = _mm512_set1_pd(6755399441055744.0);
    const __m512d kd_shifted = _mm512_fmadd_pd(x, _mm512_set1_pd(1.4426950408889634), shifter);
    const __m512d kd = _mm512_sub_pd(kd_shifted, shifter);
    const __m512d r = _mm512_fmadd_pd(kd, _mm512_set1_pd(-1.9082149292705877e-10),
                                      _mm512_fmadd_pd(kd, _mm512_set1_pd(-0.6931471803691238), x));
    __m512d p = _mm512_set1_pd(1.0 / 479001600.0);
    for (const double coefficient :
         {1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0,
          1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0})
        p = _mm512_fmadd_pd(p, r, _mm512_set1_pd(coefficient));
    p = _mm512_mul_pd(p, r);
    const __m512i bits = _mm512_castpd_si512(kd_shifted);
    const __m512d two_n =
        _mm512_castsi512_pd(_mm512_slli_epi64(_mm512_add_epi64(bits, _mm512_set1_epi64(1023)), 52));
    return negate(_mm512_fmadd_pd(two_n, p, _mm512_sub_pd(two_n, _mm512_set1_pd(1.0))));
}

// G_of_s: g / s, and 1 where s is not positive.
UNDERTOW_AVX512 inline __m512d G_of_s(__m512d s, __m512d g) {
    const __m512d one = _mm512_set1_pd(1.0);
    const __mmask8 positive = _mm512_cmp_pd_mask(s, _mm512_setzero_pd(), _CMP_GT_OQ);
    const __m512d q = _mm512_div_pd(g, _mm512_mask_blend_pd(positive, one, s));
    return _mm512_mask_blend_pd(positive, one, q);
}

} // namespace

UNDERTOW_AVX512 void layer_velocity_avx512(const LayerSoA &layer, double x, double y, double &u,
                                           double &v) {
    __m512d au = _mm512_setzero_pd(), av = _mm512_setzero_pd();
    const __m512d X = _mm512_set1_pd(x), Y = _mm512_set1_pd(y);
    const __m512d far = _mm512_set1_pd(kFarS), one = _mm512_set1_pd(1.0);
    const double *x0 = layer.x0.data(), *y0 = layer.y0.data(), *c = layer.c.data(),
                 *k = layer.inv_d2.data();
    const size_t n = layer.size();
    for (size_t i = 0; i < n; i += kLanes) {
        const __m512d dx = _mm512_sub_pd(X, _mm512_loadu_pd(x0 + i));
        const __m512d dy = _mm512_sub_pd(Y, _mm512_loadu_pd(y0 + i));
        const __m512d ki = _mm512_loadu_pd(k + i);
        const __m512d s = _mm512_mul_pd(_mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)), ki);
        const __m512d ck = _mm512_mul_pd(_mm512_loadu_pd(c + i), ki);
        // "Near" is "not beyond kFarS", as the portable loop counts it (NaN is near).
        const bool all_far = _mm512_cmp_pd_mask(s, far, _CMP_GT_OQ) == 0xFF;
        const __m512d f = all_far ? _mm512_mul_pd(ck, _mm512_div_pd(one, s))
                                  : _mm512_mul_pd(ck, G_of_s(s, g_of_s(s)));
        au = _mm512_fmadd_pd(negate(f), dy, au);
        av = _mm512_fmadd_pd(f, dx, av);
    }
    alignas(64) double lu[kLanes], lv[kLanes];
    _mm512_store_pd(lu, au);
    _mm512_store_pd(lv, av);
    u = ((lu[0] + lu[1]) + (lu[2] + lu[3])) + ((lu[4] + lu[5]) + (lu[6] + lu[7]));
    v = ((lv[0] + lv[1]) + (lv[2] + lv[3])) + ((lv[4] + lv[5]) + (lv[6] + lv[7]));
}

#else

bool avx512_kernel_available() { return false; }
void layer_velocity_avx512(const LayerSoA &layer, double x, double y, double &u, double &v) {
    layer_velocity_portable(layer, x, y, u, v);
}

#endif

} // namespace undertow::vortex
