// The free surface's influence held as a dense real part and a low-rank
// imaginary part (free_surface_patches, low_rank_matrix) against the same
// matrices taken whole.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "bodies.hpp"
#include "mesh/builtin_meshes.hpp"
#include "panel/free_surface_patches.hpp"
#include "panel/low_rank_matrix.hpp"
#include "panel/panel_patches.hpp"

using namespace undertow::waves;

namespace {

// A smooth kernel between two separated clouds of points on a line, plus a
// block in one corner (10 rows of 200, one of the sixteen checked rows
// among them) that the pivots' rows and columns never see.
Eigen::MatrixXd kernel_with_a_hidden_block(Eigen::Index n) {
    Eigen::MatrixXd a(n, n);
    const double size = static_cast<double>(n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            const double x = static_cast<double>(i) / size, y = 3.0 + static_cast<double>(j) / size;
            a(i, j) = i < n - 10 && j < n - 10 ? 1.0 / (y - x) : 0.0;
        }
    for (Eigen::Index i = n - 10; i < n; ++i)
        for (Eigen::Index j = n - 10; j < n; ++j)
            a(i, j) =
                std::cos(0.3 * static_cast<double>(i)) * std::sin(0.2 * static_cast<double>(j));
    return a;
}

LowRankMatrix approximate(const Eigen::MatrixXd &a, double tolerance, Eigen::Index max_rank) {
    return LowRankMatrix::approximate(
        a.rows(), a.cols(), [&](Eigen::Index i) { return Eigen::VectorXd(a.row(i).transpose()); },
        [&](Eigen::Index j) { return Eigen::VectorXd(a.col(j)); }, tolerance, max_rank);
}

} // namespace

TEST(LowRankMatrix, CrossesFitASmoothKernelAndFindABlockTheirPivotsMissed) {
    const Eigen::MatrixXd a = kernel_with_a_hidden_block(200);
    const LowRankMatrix fit = approximate(a, 1e-10, 50);
    ASSERT_GT(fit.rank(), 0);
    EXPECT_LT(fit.rank(), 30); // 1/(y - x) of separated clouds: a few crosses, and the block's one
    EXPECT_LT((fit.dense() - a).norm(), 1e-9 * a.norm());
    // Its product with complex columns is the matrix's.
    const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(200, 6);
    EXPECT_LT((fit.times(x) - a.cast<std::complex<double>>() * x).norm(),
              1e-9 * a.norm() * x.norm());
}

TEST(LowRankMatrix, AMatrixOfFullRankIsTakenWhole) {
    const Eigen::MatrixXd a =
        Eigen::MatrixXd::Identity(60, 60) + 0.01 * Eigen::MatrixXd::Random(60, 60);
    const LowRankMatrix fit = approximate(a, 1e-10, 60 / 8);
    EXPECT_EQ(fit.rank(), -1);
    EXPECT_EQ((fit.dense() - a).norm(), 0.0);
    EXPECT_EQ(approximate(a, 0.0, 0).rank(), -1); // tolerance 0: whole, without crosses
    EXPECT_EQ(LowRankMatrix(5, 7).times(Eigen::MatrixXcd::Ones(7, 2)).norm(), 0.0);
}

// The sphere 0.3 m under the surface at 600 patches, at wave numbers from a
// long wave to one whose waves fade within the sphere's top: the operator's
// products against the whole matrices', and the imaginary part's rank.
TEST(LowRankMatrix, TheFreeSurfaceInfluenceIsTheWholeMatricesToTheTolerance) {
    const TriangleMesh mesh = mesh_from_soup(undertow::meshes::sphere(0.5, 96, 64));
    std::vector<int> all(mesh.faces.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const FreeSurfacePatches patches(mesh, group_patches(mesh, all, 600), 0.8);
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    const Eigen::MatrixXcd sigma = Eigen::MatrixXcd::Random(n, 6);
    for (double k : {0.2, 2.0, 10.0, 40.0}) {
        const FreeSurfacePatches::Influence fast = patches.influence(k),
                                            whole = patches.influence(k, 0);
        EXPECT_EQ(whole.imaginary_rank()[0], -1) << k;
        const auto [rank_k, rank_s] = fast.imaginary_rank();
        EXPECT_GT(rank_k, 0) << k;
        EXPECT_LT(rank_k, n / 8) << k;
        EXPECT_LT(rank_s, n / 8) << k;
        const Eigen::MatrixXcd kf = fast.normal_velocity(sigma), kw = whole.normal_velocity(sigma);
        const Eigen::MatrixXcd sf = fast.potential(sigma), sw = whole.potential(sigma);
        EXPECT_LT((kf - kw).norm(), 1e-9 * kw.norm()) << k;
        EXPECT_LT((sf - sw).norm(), 1e-9 * sw.norm()) << k;
        // The imaginary part is what the waves carry: not negligible here.
        EXPECT_GT(kw.imag().norm(), 1e-4 * kw.norm()) << k;
    }
    // The limits have no waves: no imaginary part at all.
    EXPECT_EQ(patches.influence(0.0).imaginary_rank()[0], 0);
    EXPECT_EQ(patches.influence(INFINITY).imaginary_rank()[0], 0);
}
