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

// A constituent a record is too short to separate from a larger neighbour
// (Rayleigh), carried by it at a ratio known from elsewhere: a longer record
// nearby, or the equilibrium tide (K2/S2 0.27, P1/K1 0.33, Pugh and
// Woodworth 2014). Its ellipse is the reference's, scaled by the ratio and
// lagged by the offset; both are Greenwich quantities, so inference needs
// the record's epoch. The reference's column carries both signals, so the
// reference comes out free of the inferred constituent's beat.
struct InferredConstituent {
    std::string name, reference;
    double amplitude_ratio = 0;  // inferred major axis / the reference's
    double phase_offset_deg = 0; // inferred Greenwich phase − the reference's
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
    std::vector<InferredConstituent> inferred; // each reference must be among the names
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
    // Set for an inferred constituent: its estimate is the reference's,
    // scaled and lagged, with the reference's intervals so scaled.
    const Constituent *inferred_from = nullptr;
};

struct HarmonicFit {
    TideParams params;                             // relative phases, ready for TidalCurrent
    double rms_u = 0, rms_v = 0;                   // residual RMS on the fitted samples, m/s
    std::vector<ConstituentEstimate> constituents; // in the order of the names, then the inferred
    int robust_iterations = 0;                     // 0 for ordinary least squares
    double smallest_weight = 1;                    // of a sample, robust fits
};

// t in model seconds. Throws undertow::Error for an unknown name, too few
// samples, or an inference without an epoch, of a fitted constituent, or
// from a reference that is not fitted.
HarmonicFit fit_harmonics(const std::vector<double> &t, const std::vector<double> &u,
                          const std::vector<double> &v, const std::vector<std::string> &names,
                          const double *epoch_unix_s = nullptr,
                          const HarmonicOptions &options = {});

} // namespace undertow::currents
