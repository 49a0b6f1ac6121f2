// The statistics that keep a diagnosis honest: how large the noise in a
// residual is, judged from the residual itself; whether what is left is
// more than that noise; and whether an effect explains significantly more
// of the held-out data than what is left does by chance.
//
// A residual is complex per row (a wave load's error; a current's
// (u, v) error as u + i v), weighed per row (each wave mode's 1/RMS²).
// Rows are read along sequences, the orders in which a model's error is
// smooth and noise is not: frequency within one condition of a table,
// time within one instrument's stretch without a gap.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

using cplx = std::complex<double>;
using Sequences = std::vector<std::vector<size_t>>;

// E w|e|² of white noise in the residual, from second differences along the
// sequences (for white noise E|Δ²e|² = 6 E|e|²; a smooth error adds only
// its curvature). count: the differences it rests on (0: none).
struct NoiseEstimate {
    double variance = 0;
    size_t count = 0;
};
NoiseEstimate white_noise(const std::vector<cplx> &residual, const std::vector<double> &weight,
                          const Sequences &sequences);

// Is what is left more than noise? The mean weighted square over the
// sequences' rows against the noise estimate (known_variance > 0: the
// measurement's own stated uncertainty instead). The threshold is the
// 99th percentile of the same ratio on white noise of the same shape (400
// seeded draws): significant when the ratio exceeds it.
struct StructureTest {
    bool judged = false; // false: too few differences to estimate the noise
    bool significant = false;
    double statistic = 0, threshold = 0;
    double rms = 0, noise_rms = 0; // sqrt of the weighted mean squares
    size_t rows = 0;
    std::string noise_from; // "second differences" or "stated uncertainty"
};
StructureTest test_structure(const std::vector<cplx> &residual, const std::vector<double> &weight,
                             const Sequences &sequences, double known_variance = 0);
nlohmann::json to_json(const StructureTest &t);

// Does replacing `before` by `after` pay on the held-out rows? gain: the
// fall of the weighted mean square. z: what the change δ takes out of the
// error (Σ 2 Re conj(δ) e_before) over the standard error of the same
// projection of what is left (e_after), with neighbours along the order
// allowed to be correlated (Bartlett weights over √n lags). What is left
// is the noise when the effect is right, and the noise plus whatever the
// library lacks when it is not, so a remainder that is not white does not
// pass for a cause. Under "the effect is not there" z is about standard
// normal.
struct PaymentTest {
    double gain = 0, z = 0;
};
PaymentTest test_payment(const std::vector<cplx> &before, const std::vector<cplx> &after,
                         const std::vector<double> &weight, const std::vector<size_t> &heldout);

// The one-sided normal quantile for level alpha shared by `comparisons`
// tests (Bonferroni).
double critical_z(size_t comparisons, double alpha = 0.01);

} // namespace undertow::diagnose
