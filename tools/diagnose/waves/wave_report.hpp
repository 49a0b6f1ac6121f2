// report.md and its figures for a wave-load diagnosis: the held-out error
// from the baseline through each cause to the extended model, per mode, the
// residual's phase, the causes and the extended configuration, with figures
// of the amplitude ratio and phase error against frequency.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnosis.hpp"
#include "records/wave_record.hpp"

namespace undertow::diagnose {

struct WaveSeries {
    std::vector<std::complex<double>> base, after; // per row, the baseline's and extended load
    std::vector<double> weight;                    // per row, 0 for a channel left out
};

// Writes dir/report.md and its PNGs, all or nothing (tools/output); returns
// the report's path.
std::string write_wave_report(const std::string &dir, bool overwrite, const WaveRecord &rec,
                              const Diagnosis &d, const WaveSeries &series);

} // namespace undertow::diagnose
