// GMRES for several right-hand sides at once, in lockstep, so that each
// iteration reads the dense matrix once for all of them (a matrix-vector
// product of a few thousand panels is bound by memory, not arithmetic). The
// exterior Neumann problem is a second-kind equation whose eigenvalues
// cluster about ½: a few tens of iterations reach 1e-10, where a dense
// factorisation of 3000 panels would take seconds. Real (the infinite fluid)
// or complex (the free surface), with complex Givens rotations; for a real
// matrix the arithmetic is the real algorithm's, operation for operation.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "panel/two_halves.hpp"

namespace undertow::waves {

// a v for a dense column-major a and the six columns of v, reading a once:
// four rows at a time against all six columns, 24 sums held in registers while
// a's columns stream past (a general matrix product would first copy a into
// its own blocked layout, which for one pass over a costs about as much as the
// pass: 14 % of a free-surface solve went to that copy). Complex products are
// written out in real arithmetic (the library's operator* checks for
// infinities on every call). Rows split between two threads; each entry sums
// over a's columns in order, so the bits do not depend on the thread count.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>
stream_product(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &a,
               const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &v) {
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    if (v.cols() != 6) return a * v;
    const Eigen::Index n = a.rows(), columns = a.cols();
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 6, Eigen::RowMajor> vr = v;
    Matrix w(n, 6);
    auto rows = [&](Eigen::Index i0, Eigen::Index i1) {
        const Scalar *pa = a.data(), *pv = vr.data();
        Eigen::Index i = i0;
        for (; i + 4 <= i1; i += 4) {
            if constexpr (std::is_same_v<Scalar, double>) {
                double s[4][6] = {};
                for (Eigen::Index j = 0; j < columns; ++j) {
                    const double *col = pa + j * n + i, *vj = pv + 6 * j;
                    for (int r = 0; r < 4; ++r)
                        for (int c = 0; c < 6; ++c) s[r][c] += col[r] * vj[c];
                }
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 6; ++c) w(i + r, c) = s[r][c];
            } else {
                double re[4][6] = {}, im[4][6] = {};
                for (Eigen::Index j = 0; j < columns; ++j) {
                    const Scalar *col = pa + j * n + i, *vj = pv + 6 * j;
                    for (int r = 0; r < 4; ++r) {
                        const double ar = col[r].real(), ai = col[r].imag();
                        for (int c = 0; c < 6; ++c) {
                            const double vr_ = vj[c].real(), vi = vj[c].imag();
                            re[r][c] += ar * vr_ - ai * vi;
                            im[r][c] += ar * vi + ai * vr_;
                        }
                    }
                }
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 6; ++c) w(i + r, c) = Scalar(re[r][c], im[r][c]);
            }
        }
        for (; i < i1; ++i) {
            Scalar s[6] = {};
            for (Eigen::Index j = 0; j < columns; ++j)
                for (int c = 0; c < 6; ++c) s[c] += pa[j * n + i] * pv[6 * j + c];
            for (int c = 0; c < 6; ++c) w(i, c) = s[c];
        }
    };
    in_two_halves((n / 2) / 4 * 4, n, rows);
    return w;
}

// a v for a real dense a and complex v of six columns, reading a once: each
// entry of a meets the real and imaginary parts of all six, half the
// arithmetic and half the memory of a complex a (the free surface's Rankine
// part and the wave part's principal value are real: free_surface_patches).
// Two rows at a time (24 sums in registers); the same order on any split.
inline Eigen::MatrixXcd stream_product(const Eigen::MatrixXd &a, const Eigen::MatrixXcd &v) {
    const Eigen::Index n = a.rows(), columns = a.cols(), m = v.cols();
    if (m != 6) {
        Eigen::MatrixXcd w(n, m);
        w.real() = a * Eigen::MatrixXd(v.real()), w.imag() = a * Eigen::MatrixXd(v.imag());
        return w;
    }
    // Row j: the six real parts, then the six imaginary ones.
    Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::RowMajor> vr(columns, 12);
    vr.leftCols<6>() = v.real(), vr.rightCols<6>() = v.imag();
    Eigen::MatrixXcd w(n, 6);
    auto rows = [&](Eigen::Index i0, Eigen::Index i1) {
        const double *pa = a.data(), *pv = vr.data();
        Eigen::Index i = i0;
        for (; i + 2 <= i1; i += 2) {
            double s[2][12] = {};
            for (Eigen::Index j = 0; j < columns; ++j) {
                const double *col = pa + j * n + i, *vj = pv + 12 * j;
                for (int r = 0; r < 2; ++r)
                    for (int c = 0; c < 12; ++c) s[r][c] += col[r] * vj[c];
            }
            for (int r = 0; r < 2; ++r)
                for (int c = 0; c < 6; ++c) w(i + r, c) = {s[r][c], s[r][6 + c]};
        }
        for (; i < i1; ++i) {
            double s[12] = {};
            for (Eigen::Index j = 0; j < columns; ++j)
                for (int c = 0; c < 12; ++c) s[c] += pa[j * n + i] * pv[12 * j + c];
            for (int c = 0; c < 6; ++c) w(i, c) = {s[c], s[6 + c]};
        }
    };
    in_two_halves((n / 2) / 2 * 2, n, rows);
    return w;
}

template <class Scalar> struct GmresResult {
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> x;
    int iterations = 0;
    double residual = 0; // the largest of the columns', relative
};

// `product(v)` is a v for the n × m block v. `initial`, if not empty, is the
// first guess (the solution at a neighbouring wave number: the iterations
// then reduce only what differs); the tolerance stays relative to b.
template <class Scalar, class Product>
GmresResult<Scalar>
gmres(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &b_full, double tolerance,
      int max_iterations, Product &&product,
      const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> &initial = {}) {
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    using Eigen::numext::conj;
    const Eigen::Index n = b_full.rows(), m = b_full.cols();
    const bool guessed = initial.rows() == n && initial.cols() == m;
    // What is left to solve for: b, less what the guess already gives.
    const Matrix b = guessed ? Matrix(b_full - product(initial)) : b_full;
    GmresResult<Scalar> out{Matrix::Zero(n, m), 0, 0};
    const int depth = static_cast<int>(std::min<Eigen::Index>(max_iterations, n));
    std::vector<Matrix> basis; // basis[k]: column c is the k-th vector of system c
    basis.reserve(static_cast<size_t>(depth) + 1);
    Matrix h = Matrix::Zero(static_cast<Eigen::Index>(depth) + 1, depth * m);
    Matrix cs = Matrix::Zero(depth, m), sn = Matrix::Zero(depth, m);
    Matrix g = Matrix::Zero(static_cast<Eigen::Index>(depth) + 1, m);
    const Eigen::VectorXd b_norm = b.colwise().norm().transpose(),
                          full_norm = b_full.colwise().norm().transpose();
    std::vector<int> steps(static_cast<size_t>(m), 0); // Krylov dimension reached per system
    std::vector<bool> done(static_cast<size_t>(m), false);
    Matrix v0(n, m);
    for (Eigen::Index c = 0; c < m; ++c) {
        done[static_cast<size_t>(c)] = !(b_norm(c) > tolerance * full_norm(c));
        v0.col(c) = done[static_cast<size_t>(c)]
                        ? Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(n)
                        : Eigen::Matrix<Scalar, Eigen::Dynamic, 1>(b.col(c) / b_norm(c));
        g(0, c) = b_norm(c);
    }
    basis.push_back(std::move(v0));
    for (int k = 0; k < depth; ++k) {
        if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) break;
        Matrix w = product(basis[static_cast<size_t>(k)]);
        ++out.iterations;
        for (Eigen::Index c = 0; c < m; ++c) {
            if (done[static_cast<size_t>(c)]) {
                w.col(c).setZero();
                continue;
            }
            auto hc = h.col(k * m + c);
            for (int i = 0; i <= k; ++i) {
                hc(i) = basis[static_cast<size_t>(i)].col(c).dot(w.col(c));
                w.col(c) -= hc(i) * basis[static_cast<size_t>(i)].col(c);
            }
            hc(k + 1) = w.col(c).norm();
            if (std::abs(hc(k + 1)) > 0) w.col(c) /= hc(k + 1);
            for (int i = 0; i < k; ++i) {
                const Scalar t = conj(cs(i, c)) * hc(i) + conj(sn(i, c)) * hc(i + 1);
                hc(i + 1) = -sn(i, c) * hc(i) + cs(i, c) * hc(i + 1);
                hc(i) = t;
            }
            const double rho = std::hypot(std::abs(hc(k)), std::abs(hc(k + 1)));
            cs(k, c) = hc(k) / rho;
            sn(k, c) = hc(k + 1) / rho;
            hc(k) = rho;
            hc(k + 1) = 0;
            g(k + 1, c) = -sn(k, c) * g(k, c);
            g(k, c) = conj(cs(k, c)) * g(k, c);
            steps[static_cast<size_t>(c)] = k + 1;
            if (std::abs(g(k + 1, c)) < tolerance * full_norm(c))
                done[static_cast<size_t>(c)] = true;
        }
        basis.push_back(std::move(w));
    }
    for (Eigen::Index c = 0; c < m; ++c) {
        const int kc = steps[static_cast<size_t>(c)];
        if (kc == 0) continue;
        Matrix r(kc, kc);
        for (int j = 0; j < kc; ++j) r.col(j) = h.col(j * m + c).head(kc);
        const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> y =
            r.template triangularView<Eigen::Upper>().solve(g.col(c).head(kc));
        for (int j = 0; j < kc; ++j) out.x.col(c) += y(j) * basis[static_cast<size_t>(j)].col(c);
    }
    if (guessed) out.x += initial;
    // The residual of every column from one more product, all columns at once.
    const Matrix r = b_full - product(out.x);
    for (Eigen::Index c = 0; c < m; ++c)
        if (full_norm(c) > 0) out.residual = std::max(out.residual, r.col(c).norm() / full_norm(c));
    return out;
}

} // namespace undertow::waves
