// The power of a harmonic fit's residual near each constituent, for
// intervals that hold when the noise is not white (a tidal record's residual
// is red: weather, river flow, internal tides). As in T_TIDE and UTide: the
// residual's one-sided spectral density (Hann window, Lomb-Scargle on the
// Fourier frequencies of the record, so irregular sampling and gaps are
// fine) averaged over the frequency band of the constituent's species,
// without the bins nearest the fitted constituents, times the frequency
// resolution 1 / record length: the variance a sinusoid's two coefficients
// share at that frequency.
#pragma once

#include <vector>

namespace undertow::currents {

// The bands, cycles per hour: long period, diurnal, semidiurnal, terdiurnal,
// quarter-, fifth-, sixth-diurnal and two above (T_TIDE's limits).
struct FrequencyBand {
    double lo_cph, hi_cph;
};
const std::vector<FrequencyBand> &residual_bands();

// t in hours (increasing), e the residual; frequencies of the fitted
// constituents in cycles per hour. Returns, per constituent, the power
// (e's units squared) in its band: the nearest band for a constituent that
// falls between two.
std::vector<double> band_power_at(const std::vector<double> &t_h, const std::vector<double> &e,
                                  const std::vector<double> &constituent_cph);

} // namespace undertow::currents
