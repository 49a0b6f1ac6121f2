#include "strip/section_added_mass.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace undertow::waves {

RankineInfluence rankine_influence(const Panel &p, const Eigen::Vector2d &q, bool self) {
    const Eigen::Vector2d t = (p.b - p.a) / p.length;
    const Eigen::Vector2d n(t.y(), -t.x());
    const Eigen::Vector2d r = q - p.a;
    const double xi = r.dot(t);
    const double eta = self ? 0.0 : r.dot(n);
    const double u1 = -xi, u2 = p.length - xi;
    auto prim = [&](double u) {
        const double rr = u * u + eta * eta;
        const double lg = rr > 0 ? u * std::log(rr) : 0.0;
        const double at = eta != 0 ? eta * std::atan(u / eta) : 0.0;
        return 0.5 * (lg - 2.0 * u + 2.0 * at);
    };
    RankineInfluence out;
    out.phi = (prim(u2) - prim(u1)) / (2.0 * std::numbers::pi);
    const double r1 = xi * xi + eta * eta, r2 = u2 * u2 + eta * eta;
    const double v_t = self ? 0.0 : std::log(r1 / r2) / (4.0 * std::numbers::pi);
    const double v_n = self ? 0.5
                            : std::atan2(eta * p.length, eta * eta - xi * (p.length - xi)) /
                                  (2.0 * std::numbers::pi);
    out.vel = v_t * t + v_n * n;
    return out;
}

std::vector<Panel> merge_panels(const std::vector<Panel> &panels, size_t max_panels) {
    std::vector<Panel> cur = panels;
    while (cur.size() > max_panels && max_panels >= 3) {
        std::vector<Panel> next;
        next.reserve(cur.size() / 2 + 1);
        for (size_t i = 0; i < cur.size(); ++i) {
            if (i + 1 < cur.size() && cur[i].contour == cur[i + 1].contour &&
                cur[i].b == cur[i + 1].a) {
                Panel m = cur[i];
                m.b = cur[i + 1].b;
                m.length = (m.b - m.a).norm();
                if (m.length > 0) {
                    const Eigen::Vector2d d = (m.b - m.a) / m.length;
                    m.normal = Eigen::Vector2d(d.y(), -d.x());
                    next.push_back(m);
                    ++i;
                    continue;
                }
            }
            next.push_back(cur[i]);
        }
        if (next.size() == cur.size()) break; // nothing left to merge
        cur.swap(next);
    }
    return cur;
}

std::vector<Panel> subdivide_panels(const std::vector<Panel> &panels, size_t min_panels) {
    if (panels.empty() || panels.size() >= min_panels) return panels;
    const size_t m = (min_panels + panels.size() - 1) / panels.size();
    std::vector<Panel> out;
    out.reserve(m * panels.size());
    for (const Panel &p : panels)
        for (size_t j = 0; j < m; ++j) {
            Panel q = p;
            q.a = p.a + (p.b - p.a) * (static_cast<double>(j) / static_cast<double>(m));
            q.b = p.a + (p.b - p.a) * (static_cast<double>(j + 1) / static_cast<double>(m));
            q.length = p.length / static_cast<double>(m);
            out.push_back(q);
        }
    return out;
}

Eigen::Matrix2d section_added_mass(const std::vector<Panel> &input, double rho, size_t max_panels,
                                   size_t min_panels) {
    // Constant-strength panels converge only like 1/N at the corners a
    // polygon section has (measured: a 64-gon as 64 panels is 2 % high, as
    // 256 panels 0.4 %), so coarse cuts are split before solving.
    const std::vector<Panel> panels =
        subdivide_panels(merge_panels(input, max_panels), std::min(min_panels, max_panels));
    const Eigen::Index n = static_cast<Eigen::Index>(panels.size());
    if (n < 3) return Eigen::Matrix2d::Zero();
    Eigen::MatrixXd normal_vel(n, n), potential(n, n);
    // Normal velocity at each panel's midpoint; the potential averaged over
    // each panel with two Gauss points, since the added mass integrates it.
    const double g = 0.5 / std::sqrt(3.0);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Panel &pi = panels[i];
        const Eigen::Vector2d q = pi.midpoint();
        const Eigen::Vector2d q1 = pi.a + (0.5 - g) * (pi.b - pi.a),
                              q2 = pi.a + (0.5 + g) * (pi.b - pi.a);
        for (Eigen::Index j = 0; j < n; ++j) {
            normal_vel(i, j) = rankine_influence(panels[j], q, i == j).vel.dot(pi.normal);
            potential(i, j) = 0.5 * (rankine_influence(panels[j], q1, i == j).phi +
                                     rankine_influence(panels[j], q2, i == j).phi);
        }
    }
    // Unit velocity along y and along z: dphi/dn = n_y, n_z on the body.
    Eigen::MatrixXd rhs(n, 2);
    for (Eigen::Index i = 0; i < n; ++i) rhs.row(i) = panels[i].normal.transpose();
    const Eigen::MatrixXd sigma = normal_vel.partialPivLu().solve(rhs);
    const Eigen::MatrixXd phi = potential * sigma;
    // a_jk = -rho ∮ phi_k n_j dl.
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    for (Eigen::Index i = 0; i < n; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k)
                a(j, k) -= rho * phi(i, k) * panels[i].normal[j] * panels[i].length;
    return 0.5 * (a + a.transpose()); // symmetric in exact arithmetic
}

} // namespace undertow::waves
