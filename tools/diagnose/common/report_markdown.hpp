// The part of a diagnosis report both halves write alike: the causes, each
// with its evidence and parameters, and the extended configuration.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

// The held-out error from the baseline through each named cause to the
// extended model measured through the ABI, from a diagnosis' JSON.
void write_rms_table(std::ostream &md, const std::string &what, const nlohmann::json &diagnosis,
                     int digits);

void write_causes_markdown(std::ostream &md, const nlohmann::json &causes,
                           const nlohmann::json &extended);

} // namespace undertow::diagnose
