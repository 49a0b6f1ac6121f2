// A profiler's mean profile: per depth, the measured mean east and north
// velocity (and their spread over time) beside the baseline's and the
// extended model's, and the measured profile's shear by least squares
// over depth. Only for a record that holds several depths at one time.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "currents/current_report.hpp"
#include "records/current_record.hpp"

namespace undertow::diagnose {

// std::nullopt for a record that is not a profile (fewer than three
// depths, or no time with more than one).
std::optional<nlohmann::json> mean_profile(const CurrentRecord &rec, const CurrentSeries &s);

} // namespace undertow::diagnose
