#include "sea/radiation_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace undertow::waves {

std::vector<Matrix6d> radiation_kernel(const std::vector<Matrix6d> &b, double dw, double dt,
                                       size_t n) {
    const size_t m = b.size() - 1;
    // Only the entries some B(ω) holds (a body symmetric port and starboard
    // couples surge, heave and pitch apart from sway, roll and yaw: 10 of
    // 36), and cos(ω t_i) by rotating a phasor from an exact value at the
    // start of each block of times instead of a cosine per term (n = 10^6
    // took 80 s). The rotation's rounding grows with the block's length,
    // 1024 steps: near 1e-14 of the largest term.
    std::vector<int> live;
    for (int e = 0; e < 36; ++e)
        for (size_t j = 0; j <= m; ++j)
            if (b[j].data()[e] != 0.0) {
                live.push_back(e);
                break;
            }
    std::vector<Matrix6d> k(n, Matrix6d::Zero());
    constexpr size_t kBlock = 1024;
    for (size_t i0 = 0; i0 < n; i0 += kBlock) {
        const size_t i1 = std::min(n, i0 + kBlock);
        for (size_t j = 0; j <= m; ++j) {
            const double wgt = (j == 0 || j == m ? 0.5 : 1.0) * dw;
            const double w = static_cast<double>(j) * dw;
            const double turn_c = std::cos(w * dt), turn_s = std::sin(w * dt);
            double c = std::cos(w * static_cast<double>(i0) * dt),
                   sn = std::sin(w * static_cast<double>(i0) * dt);
            const double *bj = b[j].data();
            for (size_t i = i0; i < i1; ++i) {
                double *ki = k[i].data();
                const double f = wgt * c;
                for (int e : live) ki[e] += bj[e] * f;
                const double c_next = c * turn_c - sn * turn_s;
                sn = c * turn_s + sn * turn_c;
                c = c_next;
            }
        }
    }
    for (auto &ki : k) ki *= 2.0 / std::numbers::pi;
    return k;
}
} // namespace undertow::waves
