// Least-squares harmonic analysis of a current record: a mean plus cos/sin
// terms of named constituents per axis. Irregular sampling and gaps are
// fine. Without an epoch, phases are relative to t = 0; with one (the UTC
// instant of t = 0), each constituent's column carries its astronomical
// argument V + u and nodal factor f at every sample, and the phases are
// Greenwich lags, as tide tables and UTide give them.
//
// Beside the fitted tide, each constituent's current ellipse with its 95 %
// intervals and signal-to-noise ratio, in UTide's conventions
// (analysis/tidal_ellipse.hpp): the coefficients' covariance from the fit,
// scaled to the residual's power near the constituent's frequency for
// coloured noise (analysis/residual_spectrum.hpp), as UTide's default is.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analysis/tidal_ellipse.hpp"
#include "undertow/currents/tidal_current.hpp"

namespace undertow::currents {

enum class ResidualNoise {
    Coloured, // the residual's band power at each constituent (UTide's default)
    White,    // the least-squares covariance from the residual's variance
};

struct HarmonicOptions {
    // Iteratively reweighted least squares with Cauchy weights (tuning 2.385
    // times a robust scale of the leverage-adjusted residual speed, as
    // UTide's method "robust"): an outlier's weight falls as its residual
    // grows instead of pulling every constituent.
    bool robust = false;
    ResidualNoise noise = ResidualNoise::Coloured;
    // UTide's linearised intervals take each coefficient as uncorrelated
    // with the other three; the default keeps their covariance (the u-v
    // correlation of a channel's residual moves a cross-channel ellipse's
    // intervals by a quarter). True gives UTide's, to set side by side.
    bool uncorrelated_intervals = false;
};

struct ConstituentEstimate {
    const Constituent *constituent = nullptr;
    Eigen::Vector4d coefficients = Eigen::Vector4d::Zero(); // Xu, Yu, Xv, Yv, m/s
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();   // of the coefficients, (m/s)²
    Ellipse ellipse;
    Ellipse half_width_95;
    // (major² + minor²) / (σ_major² + σ_minor²), UTide's SNR: below 2 the
    // constituent is not told from the noise.
    double snr = 0;
};

struct HarmonicFit {
    TideParams params;                             // relative phases, ready for TidalCurrent
    double rms_u = 0, rms_v = 0;                   // residual RMS on the fitted samples, m/s
    std::vector<ConstituentEstimate> constituents; // in the order of the names
    int robust_iterations = 0;                     // 0 for ordinary least squares
    double smallest_weight = 1;                    // of a sample, robust fits
};

// t in model seconds. Throws undertow::Error for an unknown name or too few samples.
HarmonicFit fit_harmonics(const std::vector<double> &t, const std::vector<double> &u,
                          const std::vector<double> &v, const std::vector<std::string> &names,
                          const double *epoch_unix_s = nullptr,
                          const HarmonicOptions &options = {});

} // namespace undertow::currents
