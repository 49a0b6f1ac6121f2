#include "panel/low_rank_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace undertow::waves {

LowRankMatrix::LowRankMatrix(Eigen::Index n, Eigen::Index m)
    : rows_(n), cols_(m), u_(Eigen::MatrixXd::Zero(n, 0)), v_(Eigen::MatrixXd::Zero(m, 0)) {}

LowRankMatrix LowRankMatrix::approximate(Eigen::Index n, Eigen::Index m, const RowOf &row,
                                         const ColumnOf &column, double tolerance,
                                         Eigen::Index max_rank) {
    LowRankMatrix out(n, m);
    if (n == 0 || m == 0) return out;
    std::vector<VectorXd> us, vs;
    std::vector<bool> row_used(static_cast<size_t>(n), false),
        col_used(static_cast<size_t>(m), false);
    double norm2 = 0; // ‖u vᵀ‖_F², kept up to date cross by cross
    // Row i of what the crosses so far leave.
    auto residual_row = [&](Eigen::Index i) {
        VectorXd r = row(i);
        for (size_t l = 0; l < us.size(); ++l) r -= us[l](i) * vs[l];
        return r;
    };
    auto whole = [&] {
        out.whole_.resize(n, m);
        for (Eigen::Index i = 0; i < n; ++i) out.whole_.row(i) = row(i).transpose();
        out.u_.resize(n, 0), out.v_.resize(m, 0);
        return out;
    };
    if (max_rank <= 0) return whole();
    max_rank = std::min({max_rank, n, m});
    Eigen::Index pivot_row = 0;
    // Rows spread over the matrix, the check that no part was missed: a
    // cross that is small says only that its own row and column are fitted.
    // A part narrower than n/16 rows between two of them can still be missed
    // (the wave part this is for has none: it is smooth over the body).
    const int checks = 16;
    int checked = 0;
    while (true) {
        if (static_cast<Eigen::Index>(us.size()) >= max_rank) return whole();
        row_used[static_cast<size_t>(pivot_row)] = true;
        VectorXd r = residual_row(pivot_row);
        Eigen::Index pivot_col = -1;
        double best = 0;
        for (Eigen::Index j = 0; j < m; ++j)
            if (!col_used[static_cast<size_t>(j)] && std::abs(r(j)) > best)
                best = std::abs(r(j)), pivot_col = j;
        bool small = true;
        if (pivot_col >= 0 && best > 0) {
            col_used[static_cast<size_t>(pivot_col)] = true;
            VectorXd v = r / r(pivot_col);
            VectorXd u = column(pivot_col);
            for (size_t l = 0; l < us.size(); ++l) u -= vs[l](pivot_col) * us[l];
            // ‖Σ u vᵀ‖² grows by ‖u‖²‖v‖² and twice the cross terms.
            double cross = 0;
            for (size_t l = 0; l < us.size(); ++l) cross += us[l].dot(u) * vs[l].dot(v);
            const double step2 = u.squaredNorm() * v.squaredNorm();
            norm2 = std::max(norm2 + step2 + 2 * cross, 0.0);
            small = step2 <= tolerance * tolerance * norm2;
            us.push_back(std::move(u));
            vs.push_back(std::move(v));
        }
        // The next pivot: the largest entry of the last column among the rows
        // not used.
        Eigen::Index next = -1;
        if (!small && !us.empty()) {
            double largest = -1;
            for (Eigen::Index i = 0; i < n; ++i)
                if (!row_used[static_cast<size_t>(i)] && std::abs(us.back()(i)) > largest)
                    largest = std::abs(us.back()(i)), next = i;
        }
        if (next < 0) {
            // Converged on the pivots' rows (or no row is left to pivot on):
            // test rows spread over the rest.
            Eigen::Index missed = -1;
            for (; checked < checks && missed < 0; ++checked) {
                const Eigen::Index i = (checked * n) / checks + n / (2 * checks);
                if (row_used[static_cast<size_t>(i)]) continue;
                if (residual_row(i).squaredNorm() * static_cast<double>(n) >
                    tolerance * tolerance * norm2)
                    missed = i;
            }
            if (missed < 0) break;
            next = missed;
        }
        pivot_row = next;
        if (pivot_row < 0) break;
    }
    const Eigen::Index r = static_cast<Eigen::Index>(us.size());
    out.u_.resize(n, r), out.v_.resize(m, r);
    for (Eigen::Index l = 0; l < r; ++l)
        out.u_.col(l) = us[static_cast<size_t>(l)], out.v_.col(l) = vs[static_cast<size_t>(l)];
    return out;
}

LowRankMatrix::MatrixXc LowRankMatrix::times(const MatrixXc &x) const {
    const Eigen::MatrixXd re = x.real(), im = x.imag();
    MatrixXc out(rows_, x.cols());
    if (whole_.size() > 0) {
        out.real() = whole_ * re, out.imag() = whole_ * im;
    } else if (u_.cols() == 0) {
        out.setZero();
    } else {
        out.real() = u_ * (v_.transpose() * re), out.imag() = u_ * (v_.transpose() * im);
    }
    return out;
}

Eigen::MatrixXd LowRankMatrix::dense() const {
    if (whole_.size() > 0) return whole_;
    return u_ * v_.transpose();
}

} // namespace undertow::waves
