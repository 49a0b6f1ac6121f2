#include "analysis/harmonic_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "analysis/residual_spectrum.hpp"
#include "undertow/sdk/error.hpp"

namespace undertow::currents {
namespace {

constexpr double kCauchyTuning = 2.385; // 95 % efficiency at the normal (Holland and Welsch)
constexpr int kMaxRobustIterations = 50;

double median(std::vector<double> x) {
    if (x.empty()) return 0;
    const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
    std::nth_element(x.begin(), mid, x.end());
    return *mid;
}

struct WeightedSolve {
    Eigen::MatrixXd x;    // coefficients, a column per axis
    Eigen::MatrixXd gram; // (Aᵀ W A)⁻¹
};

WeightedSolve solve_weighted(const Eigen::MatrixXd &A, const Eigen::MatrixXd &b,
                             const Eigen::VectorXd &w) {
    const Eigen::VectorXd sw = w.cwiseSqrt();
    const Eigen::MatrixXd Aw = sw.asDiagonal() * A;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Aw);
    WeightedSolve s;
    s.x = qr.solve(sw.asDiagonal() * b);
    s.gram = (Aw.transpose() * Aw).ldlt().solve(Eigen::MatrixXd::Identity(A.cols(), A.cols()));
    return s;
}

} // namespace

HarmonicFit fit_harmonics(const std::vector<double> &t, const std::vector<double> &u,
                          const std::vector<double> &v, const std::vector<std::string> &names,
                          const double *epoch_unix_s, const HarmonicOptions &options) {
    std::vector<const Constituent *> cs;
    for (const std::string &n : names) {
        const Constituent *c = find_constituent(n);
        if (!c) throw Error(ENV_ERROR, "harmonic fit: unknown constituent \"" + n + "\"");
        cs.push_back(c);
    }
    struct Inference {
        const Constituent *constituent;
        size_t reference; // index into cs
        double ratio, offset_rad;
    };
    std::vector<Inference> inferred;
    for (const InferredConstituent &in : options.inferred) {
        const Constituent *c = find_constituent(in.name);
        const auto ref = std::find(names.begin(), names.end(), in.reference);
        if (!c) throw Error(ENV_ERROR, "harmonic fit: unknown constituent \"" + in.name + "\"");
        if (std::find(names.begin(), names.end(), in.name) != names.end())
            throw Error(ENV_ERROR, "harmonic fit: " + in.name + " is fitted and inferred at once");
        if (ref == names.end())
            throw Error(ENV_ERROR, "harmonic fit: " + in.name + " is inferred from " +
                                       in.reference + ", which is not fitted");
        if (!epoch_unix_s)
            throw Error(ENV_ERROR, "harmonic fit: inferring " + in.name +
                                       " needs the record's UTC epoch (its ratio and offset "
                                       "are Greenwich quantities)");
        if (!(in.amplitude_ratio >= 0) || !std::isfinite(in.phase_offset_deg))
            throw Error(ENV_ERROR, "harmonic fit: " + in.name +
                                       "'s amplitude ratio must be >= 0 and its offset finite");
        inferred.push_back({c, static_cast<size_t>(ref - names.begin()), in.amplitude_ratio,
                            in.phase_offset_deg * M_PI / 180.0});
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
        // X cos a + Y sin a of the reference, plus R (X cos(a' − Δ) + Y sin(a' − Δ))
        // of the constituent it carries.
        for (const Inference &in : inferred) {
            double f = 1.0, un = 0;
            nodal_correction(*in.constituent, *epoch_unix_s + tt, f, un);
            const double arg =
                (astronomical_argument_deg(*in.constituent, *epoch_unix_s + tt) + un) * M_PI /
                    180.0 -
                in.offset_rad;
            A(r, static_cast<Eigen::Index>(1 + 2 * in.reference)) += in.ratio * f * std::cos(arg);
            A(r, static_cast<Eigen::Index>(2 + 2 * in.reference)) += in.ratio * f * std::sin(arg);
        }
        b(r, 0) = u[static_cast<size_t>(r)];
        b(r, 1) = v[static_cast<size_t>(r)];
    }
    Eigen::VectorXd w = Eigen::VectorXd::Ones(rows);
    WeightedSolve s = solve_weighted(A, b, w);
    HarmonicFit f;
    if (options.robust) {
        for (int it = 0; it < kMaxRobustIterations; ++it) {
            const Eigen::MatrixXd res = b - A * s.x;
            // The residual speed, divided by √(1 − h) so that a sample the
            // fit leans on (high leverage h) is not judged by a residual
            // the fit itself made small.
            std::vector<double> adjusted(static_cast<size_t>(rows));
            for (Eigen::Index r = 0; r < rows; ++r) {
                const double h = w[r] * A.row(r).dot(s.gram * A.row(r).transpose());
                adjusted[static_cast<size_t>(r)] =
                    res.row(r).norm() / std::sqrt(std::max(1 - h, 1e-6));
            }
            const double scale = std::max(median(adjusted) / 0.6745, 1e-300);
            for (Eigen::Index r = 0; r < rows; ++r) {
                const double z = adjusted[static_cast<size_t>(r)] / (kCauchyTuning * scale);
                w[r] = 1 / (1 + z * z);
            }
            const Eigen::MatrixXd before = s.x;
            s = solve_weighted(A, b, w);
            f.robust_iterations = it + 1;
            if ((s.x - before).cwiseAbs().maxCoeff() <= 1e-9 * (1 + s.x.cwiseAbs().maxCoeff()))
                break;
        }
        f.smallest_weight = w.minCoeff();
    }
    const Eigen::MatrixXd &x = s.x;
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

    // The coefficients' covariance: the weighted residual's (co)variances
    // over the degrees of freedom times (Aᵀ W A)⁻¹, the two axes sharing A.
    const double dof = static_cast<double>(rows - cols);
    const Eigen::VectorXd wu = w.cwiseProduct(res.col(0)), wv = w.cwiseProduct(res.col(1));
    const double suu = wu.dot(res.col(0)) / dof, svv = wv.dot(res.col(1)) / dof,
                 suv = wu.dot(res.col(1)) / dof;
    std::vector<double> pu, pv;
    if (options.noise == ResidualNoise::Coloured) {
        std::vector<double> th(t.size()), cph(cs.size()), eu(t.size()), ev(t.size());
        for (size_t r = 0; r < t.size(); ++r) {
            th[r] = t[r] / 3600.0;
            eu[r] = wu[static_cast<Eigen::Index>(r)];
            ev[r] = wv[static_cast<Eigen::Index>(r)];
        }
        for (size_t k = 0; k < cs.size(); ++k) cph[k] = cs[k]->speed_deg_per_hour / 360.0;
        pu = band_power_at(th, eu, cph);
        pv = band_power_at(th, ev, cph);
    }
    for (size_t k = 0; k < cs.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(1 + 2 * k);
        const Eigen::Matrix2d g = s.gram.block(i, i, 2, 2);
        ConstituentEstimate e;
        e.constituent = cs[k];
        e.coefficients << x(i, 0), x(i + 1, 0), x(i, 1), x(i + 1, 1);
        double su = suu, sv = svv, sc = suv;
        if (options.noise == ResidualNoise::Coloured) {
            // A sinusoid fitted at the constituent's frequency takes up the
            // noise of its frequency bin, of power P = S·df, as its mean square
            // (X² + Y²)/2: the two coefficients' variances sum to 2P, shared as
            // the white covariance shares its trace. (Python UTide 8fabe12
            // sums them to P, which halves the variance: on white noise its
            // coloured intervals are 1/√2 of its white ones.)
            const double ku = 2 * pu[k] / std::max(suu * g.trace(), 1e-300),
                         kv = 2 * pv[k] / std::max(svv * g.trace(), 1e-300);
            su *= ku, sv *= kv, sc *= std::sqrt(ku * kv);
        }
        e.covariance.block<2, 2>(0, 0) = su * g;
        e.covariance.block<2, 2>(2, 2) = sv * g;
        e.covariance.block<2, 2>(0, 2) = sc * g;
        e.covariance.block<2, 2>(2, 0) = sc * g;
        f.constituents.push_back(e);
    }
    // An inferred constituent's coefficients are its reference's, scaled by
    // R and turned by Δ: R (X cos(a − Δ) + Y sin(a − Δ)) = X' cos a + Y' sin a.
    for (const Inference &in : inferred) {
        const ConstituentEstimate &ref = f.constituents[in.reference];
        const double c = std::cos(in.offset_rad), sn = std::sin(in.offset_rad);
        Eigen::Matrix2d turn;
        turn << c, -sn, sn, c;
        Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
        J.block<2, 2>(0, 0) = in.ratio * turn;
        J.block<2, 2>(2, 2) = in.ratio * turn;
        ConstituentEstimate e;
        e.constituent = in.constituent;
        e.inferred_from = ref.constituent;
        e.coefficients = J * ref.coefficients;
        e.covariance = J * ref.covariance * J.transpose();
        f.constituents.push_back(e);
        const TidalComponent &rc = f.params.components[in.reference];
        f.params.components.push_back(
            {in.constituent, in.ratio * rc.amp_u, rc.phase_u_deg + in.offset_rad * 180.0 / M_PI,
             in.ratio * rc.amp_v, rc.phase_v_deg + in.offset_rad * 180.0 / M_PI});
    }
    for (ConstituentEstimate &e : f.constituents) {
        e.ellipse = ellipse_of(e.coefficients);
        e.half_width_95 = half_widths_95(e.coefficients,
                                         options.uncorrelated_intervals
                                             ? Eigen::Matrix4d(e.covariance.diagonal().asDiagonal())
                                             : e.covariance);
        const double smaj = e.half_width_95.major / 1.96, smin = e.half_width_95.minor / 1.96;
        e.snr = (e.ellipse.major * e.ellipse.major + e.ellipse.minor * e.ellipse.minor) /
                std::max(smaj * smaj + smin * smin, 1e-300);
    }
    return f;
}

} // namespace undertow::currents
