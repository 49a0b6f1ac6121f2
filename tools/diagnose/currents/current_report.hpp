// report.md and its figures for a current diagnosis: the held-out error
// from the baseline through each cause to the extended model, the causes,
// the extended configuration, and measured against simulated per channel.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/current_record.hpp"

namespace undertow::diagnose {

struct CurrentSeries {
    std::vector<double> base_u, base_v; // the baseline's simulation, m/s
    std::vector<double> ext_u, ext_v;   // the extended model's
};

// Writes dir/report.md (and the PNGs where figures are built) from the
// diagnosis `out`, all or nothing (tools/output); returns the report's path.
std::string write_current_report(const std::string &dir, bool overwrite, const CurrentRecord &rec,
                                 const std::string &plugin, size_t n_train,
                                 const nlohmann::json &out, const CurrentSeries &series);

} // namespace undertow::diagnose
