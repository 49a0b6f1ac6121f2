#include "strip/far_field_damping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

Matrix6d newman_damping(const std::vector<std::array<std::complex<double>, 6>> &x,
                        const Water &water, double omega) {
    Matrix6d b = Matrix6d::Zero();
    if (x.empty() || !(omega > 0)) return b;
    const double k = wave_number(omega, water.depth, water.gravity);
    const double cg = group_velocity(omega, k, water.depth);
    const double dbeta = 2 * std::numbers::pi / static_cast<double>(x.size());
    for (const auto &xb : x)
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) b(i, j) += std::real(xb[i] * std::conj(xb[j]));
    return b * (k / (8 * std::numbers::pi * water.density * water.gravity * cg) * dbeta);
}

Matrix6d far_field_damping(const std::vector<FlowPanel> &panels, const Water &water, double omega,
                           double submergence, bool symmetric,
                           const std::vector<FreeSurfacePanel> *free_surface) {
    if (panels.empty() || !(omega > 1e-9)) return Matrix6d::Zero();
    // X(β) holds harmonics up to k R in β, R the body's horizontal reach,
    // and |X|² up to 2 k R: the trapezoidal rule with more headings than
    // that is exact.
    double reach = 0;
    for (const FlowPanel &p : panels) reach = std::max(reach, p.point.head<2>().norm());
    const double k = wave_number(omega, water.depth, water.gravity);
    const int n = 2 * (12 + static_cast<int>(std::ceil(2 * k * reach)));
    std::vector<std::array<std::complex<double>, 6>> x;
    x.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double beta = 2 * std::numbers::pi * i / n;
        x.push_back(panel_exciting_load(panels, water, omega, beta, submergence));
        if (free_surface) {
            const auto change =
                panel_exciting_load(*free_surface, water, omega, beta, submergence, false);
            for (int j = 0; j < 6; ++j) x.back()[j] += change[j];
        }
    }
    const Matrix6d b = newman_damping(x, water, omega);
    return symmetric ? PotentialFlow3d::mirror_symmetric(b) : b;
}

std::array<std::complex<double>, 6> symmetric_exciting_load(const PotentialFlow3d &flow,
                                                            const Water &water, double omega,
                                                            double heading, double submergence,
                                                            bool with_froude_krylov) {
    auto x =
        panel_exciting_load(flow.panels(), water, omega, heading, submergence, with_froude_krylov);
    if (!flow.report().port_starboard) return x;
    const auto m =
        panel_exciting_load(flow.panels(), water, omega, -heading, submergence, with_froude_krylov);
    for (int j = 0; j < 6; ++j)
        x[j] = 0.5 * (x[j] + double(PotentialFlow3d::kMirrorSign[j]) * m[j]);
    return x;
}

} // namespace undertow::waves
