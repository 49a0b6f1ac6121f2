#include "analysis/harmonic_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "undertow/sdk/error.hpp"

namespace undertow::currents {

HarmonicFit fit_harmonics(const std::vector<double> &t, const std::vector<double> &u,
                          const std::vector<double> &v, const std::vector<std::string> &names,
                          const double *epoch_unix_s) {
    std::vector<const Constituent *> cs;
    for (const std::string &n : names) {
        const Constituent *c = find_constituent(n);
        if (!c) throw Error(ENV_ERROR, "harmonic fit: unknown constituent \"" + n + "\"");
        cs.push_back(c);
    }
    const auto rows = static_cast<Eigen::Index>(t.size()),
               cols = static_cast<Eigen::Index>(1 + 2 * cs.size());
    if (rows < 2 * cols)
        throw Error(ENV_ERROR,
                    "harmonic fit: " + std::to_string(t.size()) + " samples are too few");
    Eigen::MatrixXd A(rows, cols);
    Eigen::MatrixXd b(rows, 2);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const double tt = t[static_cast<size_t>(r)];
        A(r, 0) = 1.0;
        for (size_t k = 0; k < cs.size(); ++k) {
            double arg = cs[k]->speed_deg_per_hour * M_PI / 180.0 / 3600.0 * tt, f = 1.0;
            if (epoch_unix_s) {
                double un = 0;
                nodal_correction(*cs[k], *epoch_unix_s + tt, f, un);
                arg = (astronomical_argument_deg(*cs[k], *epoch_unix_s + tt) + un) * M_PI / 180.0;
            }
            A(r, static_cast<Eigen::Index>(1 + 2 * k)) = f * std::cos(arg);
            A(r, static_cast<Eigen::Index>(2 + 2 * k)) = f * std::sin(arg);
        }
        b(r, 0) = u[static_cast<size_t>(r)];
        b(r, 1) = v[static_cast<size_t>(r)];
    }
    const Eigen::MatrixXd x = A.colPivHouseholderQr().solve(b);
    HarmonicFit f;
    f.params.utc_phases = epoch_unix_s != nullptr;
    if (epoch_unix_s) f.params.epoch_unix_s = *epoch_unix_s;
    f.params.mean_u = x(0, 0);
    f.params.mean_v = x(0, 1);
    for (size_t k = 0; k < cs.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(1 + 2 * k);
        // a cos wt + b sin wt = A cos(wt - φ), A = hypot(a, b), φ = atan2(b, a).
        TidalComponent c;
        c.constituent = cs[k];
        c.amp_u = std::hypot(x(i, 0), x(i + 1, 0));
        c.phase_u_deg = std::atan2(x(i + 1, 0), x(i, 0)) * 180.0 / M_PI;
        c.amp_v = std::hypot(x(i, 1), x(i + 1, 1));
        c.phase_v_deg = std::atan2(x(i + 1, 1), x(i, 1)) * 180.0 / M_PI;
        f.params.components.push_back(c);
    }
    const Eigen::MatrixXd res = A * x - b;
    f.rms_u = std::sqrt(res.col(0).squaredNorm() / static_cast<double>(rows));
    f.rms_v = std::sqrt(res.col(1).squaredNorm() / static_cast<double>(rows));
    return f;
}

} // namespace undertow::currents
