#include "panel/surface_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>

namespace undertow::waves {

namespace {
// Neighbours per fit: a quadratic has five coefficients besides the value,
// and twice as many points keep the fit well conditioned on an uneven
// patching.
constexpr size_t kNeighbours = 12;
// Neighbours whose normals turn further than this from the point's belong to
// another side of an edge: a fit across it would smear the jump in flow.
const double kSameSideCosine = std::cos(40.0 * 3.14159265358979 / 180.0);
} // namespace

SurfaceGradient::SurfaceGradient(const std::vector<Patch> &patches) {
    const size_t n = patches.size();
    stencils_.resize(n);
    std::vector<int> order(n);
    for (size_t i = 0; i < n; ++i) {
        const Patch &p = patches[i];
        std::vector<double> d2(n);
        for (size_t j = 0; j < n; ++j)
            d2[j] = (patches[j].collocation - p.collocation).squaredNorm();
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](int a, int b) {
            return d2[static_cast<size_t>(a)] < d2[static_cast<size_t>(b)] ||
                   (d2[static_cast<size_t>(a)] == d2[static_cast<size_t>(b)] && a < b);
        });
        Stencil &s = stencils_[i];
        for (int j : order) {
            if (static_cast<size_t>(j) == i) continue;
            if (patches[static_cast<size_t>(j)].normal.dot(p.normal) < kSameSideCosine) continue;
            s.neighbours.push_back(j);
            if (s.neighbours.size() == kNeighbours) break;
        }
        // A tangent frame at the point.
        const Eigen::Vector3d &nn = p.normal;
        const Eigen::Vector3d seed =
            std::fabs(nn.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d t1 = (seed - seed.dot(nn) * nn).normalized(), t2 = nn.cross(t1);
        const int columns = s.neighbours.size() >= 8 ? 5 : 2;
        if (s.neighbours.size() < 3) {
            unfitted_.push_back(static_cast<int>(i));
            s.neighbours.clear();
            continue;
        }
        Eigen::MatrixXd a(static_cast<Eigen::Index>(s.neighbours.size()), columns);
        double scale = 0;
        for (int j : s.neighbours)
            scale = std::max(scale,
                             (patches[static_cast<size_t>(j)].collocation - p.collocation).norm());
        for (size_t r = 0; r < s.neighbours.size(); ++r) {
            const Eigen::Vector3d d =
                (patches[static_cast<size_t>(s.neighbours[r])].collocation - p.collocation) / scale;
            const double u = d.dot(t1), v = d.dot(t2);
            const Eigen::Index row = static_cast<Eigen::Index>(r);
            a(row, 0) = u, a(row, 1) = v;
            if (columns == 5) a(row, 2) = 0.5 * u * u, a(row, 3) = u * v, a(row, 4) = 0.5 * v * v;
        }
        const Eigen::MatrixXd pinv = a.completeOrthogonalDecomposition().pseudoInverse();
        for (size_t r = 0; r < s.neighbours.size(); ++r) {
            const Eigen::Index c = static_cast<Eigen::Index>(r);
            s.weights.push_back((pinv(0, c) * t1 + pinv(1, c) * t2) / scale);
        }
    }
}

std::array<Eigen::MatrixXcd, 3> SurfaceGradient::operator()(const Eigen::MatrixXcd &values) const {
    std::array<Eigen::MatrixXcd, 3> out;
    for (Eigen::MatrixXcd &o : out) o = Eigen::MatrixXcd::Zero(values.rows(), values.cols());
    for (size_t i = 0; i < stencils_.size(); ++i) {
        const Stencil &s = stencils_[i];
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (size_t r = 0; r < s.neighbours.size(); ++r) {
            const auto difference = values.row(s.neighbours[r]) - values.row(row);
            for (size_t d = 0; d < 3; ++d)
                out[d].row(row) += s.weights[r][static_cast<Eigen::Index>(d)] * difference;
        }
    }
    return out;
}

} // namespace undertow::waves
