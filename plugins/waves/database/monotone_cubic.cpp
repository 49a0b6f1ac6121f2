#include "database/monotone_cubic.hpp"

#include <algorithm>
#include <cmath>

namespace undertow::waves {

namespace {

double end_slope(double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) return 0;
    if (d0 * d1 < 0 && std::fabs(s) > 3 * std::fabs(d0)) return 3 * d0;
    return s;
}

} // namespace

double monotone_cubic(std::span<const double> x, std::span<const double> y, double xq) {
    const size_t n = x.size();
    if (n == 1 || xq <= x[0]) return y[0];
    if (xq >= x[n - 1]) return y[n - 1];
    const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
    const double h = x[i + 1] - x[i], d = (y[i + 1] - y[i]) / h;
    if (n == 2) return y[i] + d * (xq - x[i]);
    auto slope = [&](size_t j) {
        if (j == 0)
            return end_slope(x[1] - x[0], x[2] - x[1], (y[1] - y[0]) / (x[1] - x[0]),
                             (y[2] - y[1]) / (x[2] - x[1]));
        if (j == n - 1)
            return end_slope(x[n - 1] - x[n - 2], x[n - 2] - x[n - 3],
                             (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]),
                             (y[n - 2] - y[n - 3]) / (x[n - 2] - x[n - 3]));
        const double ha = x[j] - x[j - 1], hb = x[j + 1] - x[j];
        const double da = (y[j] - y[j - 1]) / ha, db = (y[j + 1] - y[j]) / hb;
        if (da * db <= 0) return 0.0;
        const double wa = 2 * hb + ha, wb = hb + 2 * ha;
        return (wa + wb) / (wa / da + wb / db);
    };
    const double m0 = slope(i), m1 = slope(i + 1);
    const double t = (xq - x[i]) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * m0 +
           (-2 * t3 + 3 * t2) * y[i + 1] + (t3 - t2) * h * m1;
}

} // namespace undertow::waves
