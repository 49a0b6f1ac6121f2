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
    const __m512d shifter = _mm512_set1_pd(kExpShifter);
    const __m512d kd_shifted = _mm512_fmadd_pd(x, _mm512_set1_pd(kExpEighthsPerUnit), shifter);
    const __m512d kd = _mm512_sub_pd(kd_shifted, shifter);
    const __m512d r = _mm512_fmadd_pd(kd, _mm512_set1_pd(kExpEighthLow),
                                      _mm512_fmadd_pd(kd, _mm512_set1_pd(kExpEighthHigh), x));
    __m512d p = _mm512_set1_pd(kExpTaylor[0]);
    for (int i = 1; i < 8; ++i) p = _mm512_fmadd_pd(p, r, _mm512_set1_pd(kExpTaylor[i]));
    p = _mm512_mul_pd(p, r);
    const __m512i bits = _mm512_castpd_si512(kd_shifted);
    const __m512d two_n = _mm512_castsi512_pd(_mm512_slli_epi64(
        _mm512_add_epi64(_mm512_srli_epi64(bits, 3), _mm512_set1_epi64(kExpBias)), 52));
    const __m512d table = _mm512_loadu_pd(kExpTable);
    const __m512d two_n_t = _mm512_mul_pd(two_n, _mm512_permutexvar_pd(bits, table));
    return negate(_mm512_fmadd_pd(two_n_t, p, _mm512_sub_pd(two_n_t, _mm512_set1_pd(1.0))));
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
    struct Block {
        __m512d dx, dy, s, ck;
        bool far;
    };
    auto block = [&](size_t i) UNDERTOW_AVX512 {
        Block b;
        b.dx = _mm512_sub_pd(X, _mm512_loadu_pd(x0 + i));
        b.dy = _mm512_sub_pd(Y, _mm512_loadu_pd(y0 + i));
        const __m512d ki = _mm512_loadu_pd(k + i);
        b.s = _mm512_mul_pd(_mm512_fmadd_pd(b.dx, b.dx, _mm512_mul_pd(b.dy, b.dy)), ki);
        b.ck = _mm512_mul_pd(_mm512_loadu_pd(c + i), ki);
        // "Near" is "not beyond kFarS", as the portable loop counts it (NaN is near).
        b.far = _mm512_cmp_pd_mask(b.s, far, _CMP_GT_OQ) == 0xFF;
        return b;
    };
    auto add = [&](const Block &b, __m512d f) UNDERTOW_AVX512 {
        au = _mm512_fmadd_pd(negate(f), b.dy, au);
        av = _mm512_fmadd_pd(f, b.dx, av);
    };
    // Two blocks a round, so that the two exponentials' Horner chains, each
    // bound by the multiply-add latency, overlap. On a block that is all far
    // the exponential gives g = 1 exactly, so either path gives its bits;
    // the sums still take the blocks in order.
    size_t i = 0;
    for (; i + 2 * kLanes <= n; i += 2 * kLanes) {
        const Block a = block(i), b = block(i + kLanes);
        if (a.far == b.far) { // both far, or both near: the same straight line twice
            const __m512d fa = a.far ? _mm512_mul_pd(a.ck, _mm512_div_pd(one, a.s))
                                     : _mm512_mul_pd(a.ck, G_of_s(a.s, g_of_s(a.s)));
            const __m512d fb = b.far ? _mm512_mul_pd(b.ck, _mm512_div_pd(one, b.s))
                                     : _mm512_mul_pd(b.ck, G_of_s(b.s, g_of_s(b.s)));
            add(a, fa);
            add(b, fb);
        } else {
            add(a, a.far ? _mm512_mul_pd(a.ck, _mm512_div_pd(one, a.s))
                         : _mm512_mul_pd(a.ck, G_of_s(a.s, g_of_s(a.s))));
            add(b, b.far ? _mm512_mul_pd(b.ck, _mm512_div_pd(one, b.s))
                         : _mm512_mul_pd(b.ck, G_of_s(b.s, g_of_s(b.s))));
        }
    }
    for (; i < n; i += kLanes) {
        const Block a = block(i);
        add(a, a.far ? _mm512_mul_pd(a.ck, _mm512_div_pd(one, a.s))
                     : _mm512_mul_pd(a.ck, G_of_s(a.s, g_of_s(a.s))));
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
