// What a current model gets wrong, as statistics of the residual (measured
// minus simulated): RMS and bias per channel, its rotary spectrum's peaks,
// and its RMS against depth.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "records/current_record.hpp"

namespace undertow::diagnose {

struct ResidualStats {
    double rms = 0, rms_u = 0, rms_v = 0, bias_u = 0, bias_v = 0;
};
// Over samples [b, e).
ResidualStats residual_stats(const std::vector<double> &ru, const std::vector<double> &rv, size_t b,
                             size_t e);
nlohmann::json to_json(const ResidualStats &s);

// The strongest clockwise and counter-clockwise components of the first n
// samples, over periods from 2 h to a third of the record.
nlohmann::json rotary_peaks(const CurrentRecord &r, const std::vector<double> &ru,
                            const std::vector<double> &rv, size_t n);

// RMS vector error per distinct depth, or in eight equal bins when there are more.
nlohmann::json residual_by_depth(const CurrentRecord &r, const std::vector<double> &ru,
                                 const std::vector<double> &rv);

} // namespace undertow::diagnose
