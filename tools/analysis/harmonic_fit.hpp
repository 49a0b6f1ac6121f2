// Least-squares harmonic analysis of a current record: a mean plus cos/sin
// terms of named constituents per axis. Irregular sampling and gaps are
// fine. Without an epoch, phases are relative to t = 0; with one (the UTC
// instant of t = 0), each constituent's column carries its astronomical
// argument V + u and nodal factor f at every sample, and the phases are
// Greenwich lags, as tide tables and UTide give them.
#pragma once

#include <string>
#include <vector>

#include "undertow/currents/tidal_current.hpp"

namespace undertow::currents {

struct HarmonicFit {
    TideParams params;           // relative phases, ready for TidalCurrent
    double rms_u = 0, rms_v = 0; // residual RMS on the fitted samples, m/s
};

// t in model seconds. Throws undertow::Error for an unknown name or too few samples.
HarmonicFit fit_harmonics(const std::vector<double> &t, const std::vector<double> &u,
                          const std::vector<double> &v, const std::vector<std::string> &names,
                          const double *epoch_unix_s = nullptr);

} // namespace undertow::currents
