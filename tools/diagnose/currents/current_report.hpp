// report.md and its figures for a current diagnosis: the held-out error
// from the baseline through each cause to the extended model, the causes,
// the extended configuration, and measured against simulated per channel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnosis.hpp"
#include "records/current_record.hpp"

namespace undertow::diagnose {

struct CurrentSeries {
    std::vector<double> base_u, base_v; // the baseline's simulation, m/s
    std::vector<double> ext_u, ext_v;   // the extended model's
};

// What only the currents report shows, beside the diagnosis.
struct CurrentReportInputs {
    const CurrentRecord &rec;
    const std::string &plugin;
    size_t n_train;
    const CurrentSeries &series;
    const nlohmann::json &classical;              // the classical harmonic analysis' block
    const std::optional<nlohmann::json> &profile; // the mean profile's, for a profile record
};

// Writes dir/report.md (and the PNGs where figures are built), all or
// nothing (tools/output); returns the report's path.
std::string write_current_report(const std::string &dir, bool overwrite, const Diagnosis &d,
                                 const CurrentReportInputs &in);

} // namespace undertow::diagnose
