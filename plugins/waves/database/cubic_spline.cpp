#include "database/cubic_spline.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace undertow::waves {

CubicSpline::CubicSpline(std::vector<double> x, double period) : x_(std::move(x)), period_(period) {
    const long n = static_cast<long>(x_.size());
    if (period_ > 0 ? n < 3 : n < 4) return; // low order: weights() does it directly
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), d = Eigen::MatrixXd::Zero(n, n);
    auto h = [&](long i) { // x_{i+1} - x_i, cyclic when periodic
        if (period_ > 0) {
            const long j = (i + 1) % n, k = ((i % n) + n) % n;
            return x_[static_cast<size_t>(j)] - x_[static_cast<size_t>(k)] +
                   (j == 0 ? period_ : 0.0);
        }
        return x_[static_cast<size_t>(i + 1)] - x_[static_cast<size_t>(i)];
    };
    auto row = [&](long r, long im, long i, long ip, double h0, double h1) {
        a(r, im) += h0;
        a(r, i) += 2 * (h0 + h1);
        a(r, ip) += h1;
        d(r, ip) += 6 / h1;
        d(r, i) -= 6 / h1 + 6 / h0;
        d(r, im) += 6 / h0;
    };
    if (period_ > 0) {
        for (long i = 0; i < n; ++i) row(i, (i + n - 1) % n, i, (i + 1) % n, h(i - 1 + n), h(i));
    } else {
        for (long i = 1; i + 1 < n; ++i) row(i, i - 1, i, i + 1, h(i - 1), h(i));
        // Not a knot: the third derivative continuous at x_1 and x_{n-2}.
        a(0, 0) = h(1);
        a(0, 1) = -(h(0) + h(1));
        a(0, 2) = h(0);
        a(n - 1, n - 3) = h(n - 2);
        a(n - 1, n - 2) = -(h(n - 3) + h(n - 2));
        a(n - 1, n - 1) = h(n - 3);
    }
    g_ = a.fullPivLu().solve(d);
}

void CubicSpline::weights(double xq, std::vector<double> &w) const {
    const size_t n = x_.size();
    w.assign(n, 0.0);
    if (n == 1) {
        w[0] = 1;
        return;
    }
    if (period_ > 0) {
        xq = std::fmod(xq - x_[0], period_);
        if (xq < 0) xq += period_;
        xq += x_[0];
        if (n == 2) { // two samples of a periodic function: its mean and first harmonic's cosine
            const double c = std::cos(2 * M_PI * (xq - x_[0]) / period_);
            const double c1 = std::cos(2 * M_PI * (x_[1] - x_[0]) / period_);
            w[1] = (1 - c) / (1 - c1);
            w[0] = 1 - w[1];
            return;
        }
    } else {
        if (xq <= x_[0]) {
            w[0] = 1;
            return;
        }
        if (xq >= x_[n - 1]) {
            w[n - 1] = 1;
            return;
        }
        if (n <= 3) { // Lagrange
            for (size_t i = 0; i < n; ++i) {
                double l = 1;
                for (size_t j = 0; j < n; ++j)
                    if (j != i) l *= (xq - x_[j]) / (x_[i] - x_[j]);
                w[i] = l;
            }
            return;
        }
    }
    size_t i = static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), xq) - x_.begin());
    i = i == 0 ? 0 : i - 1;
    const size_t j = i + 1 < n ? i + 1 : 0; // periodic: the last interval wraps
    const double h = (j == 0 ? x_[0] + period_ : x_[j]) - x_[i];
    const double t = (xq - x_[i]) / h, s = 1 - t;
    w[i] += s;
    w[j] += t;
    const double ci = h * h / 6 * (s * s * s - s), cj = h * h / 6 * (t * t * t - t);
    for (size_t k = 0; k < n; ++k)
        w[k] += ci * g_(static_cast<long>(i), static_cast<long>(k)) +
                cj * g_(static_cast<long>(j), static_cast<long>(k));
}

} // namespace undertow::waves
