// undertow diagnose for currents: simulate a record with the configured
// model through the plugins' ABI, show what it gets wrong, name the causes
// one at a time while each pays on held-out data, write the extended model
// as a currents plugin configuration, and measure it through the ABI.
#pragma once

#include <nlohmann/json.hpp>

#include "common/diagnose_options.hpp"
#include "common/diagnosis.hpp"
#include "records/current_record.hpp"

namespace undertow::diagnose {

// model: {"plugin": NAME, "config": {...}}. Throws undertow::Error with the
// reason for a model that cannot be built or a record too short to judge.
Diagnosis diagnose_currents(const nlohmann::json &model, const CurrentRecord &rec,
                            const DiagnoseOptions &o);

} // namespace undertow::diagnose
