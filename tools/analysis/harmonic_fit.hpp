// Least-squares harmonic analysis of a current record: a mean plus cos/sin
// terms of named constituents per axis, with phases relative to the model
// epoch (t = 0). Irregular sampling and gaps are fine.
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
                          const std::vector<double> &v, const std::vector<std::string> &names);

} // namespace undertow::currents
