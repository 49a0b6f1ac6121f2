// undertow diagnose for wave loads: simulate every measurement with the
// configured wave plugin through its ABI, show what it gets wrong (error per
// mode, amplitude ratio and phase error against frequency, the residual
// against frequency, heading, speed, depth and against the incident
// velocity and acceleration), name the causes one at a time while each pays
// on held-out data, write the extended model as a wave plugin configuration
// and measure it through the ABI.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "common/diagnose_options.hpp"
#include "common/diagnosis.hpp"
#include "records/wave_record.hpp"

namespace undertow::diagnose {

// model: {"plugin": "waves", "config": {...}}. A frequency table holds out
// a seeded share of its conditions (every mode of a condition together); a
// time series its last part in time, as read.
Diagnosis diagnose_waves(const nlohmann::json &model, const WaveRecord &rec,
                         const DiagnoseOptions &o, uint64_t split_seed = 1);

} // namespace undertow::diagnose
