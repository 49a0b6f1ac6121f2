// A real matrix held as u vᵀ (n × r and m × r), built by adaptive cross
// approximation with partial pivoting (Bebendorf 2000; Bebendorf and Rjasanow
// 2003): from a few of its rows and columns, never the whole. It fits the
// outgoing waves' part of the free-surface Green function between a body's
// patches, e^{-p} J₀(X), an entire function of the two points (the real part,
// with the image's near-singularity, is not of low rank near the surface), so
// that r stays a few tens where n is thousands: r (n + m) entries instead of
// n m, and a product in r (n + m) m' operations.
#pragma once

#include <functional>

#include <Eigen/Core>

namespace undertow::waves {

class LowRankMatrix {
  public:
    using MatrixXc = Eigen::MatrixXcd;
    using VectorXd = Eigen::VectorXd;
    // Row i (length m) and column j (length n) of the matrix to approximate.
    using RowOf = std::function<VectorXd(Eigen::Index)>;
    using ColumnOf = std::function<VectorXd(Eigen::Index)>;

    LowRankMatrix() = default;
    // The zero n × m matrix.
    LowRankMatrix(Eigen::Index n, Eigen::Index m);

    // Crosses until one changes the approximation by less than `tolerance`
    // times its Frobenius norm and sixteen rows spread over the matrix agree
    // with it to that tolerance (a row that does not is the next pivot); at most `max_rank`
    // crosses, after which the matrix is taken whole from its rows (a rank that high saves
    // nothing).
    static LowRankMatrix approximate(Eigen::Index n, Eigen::Index m, const RowOf &row,
                                     const ColumnOf &column, double tolerance,
                                     Eigen::Index max_rank);

    // This matrix times x (m × c), complex.
    MatrixXc times(const MatrixXc &x) const;
    // The matrix whole (tests).
    Eigen::MatrixXd dense() const;

    Eigen::Index rows() const { return rows_; }
    Eigen::Index cols() const { return cols_; }
    // The crosses kept; -1 when the matrix is held whole.
    Eigen::Index rank() const { return whole_.size() > 0 ? -1 : u_.cols(); }

  private:
    Eigen::Index rows_ = 0, cols_ = 0;
    Eigen::MatrixXd u_, v_; // this ≈ u_ v_ᵀ
    Eigen::MatrixXd whole_; // or, when no low rank was found, the matrix itself
};

} // namespace undertow::waves
