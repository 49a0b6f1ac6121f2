// The part of a diagnosis report both halves write alike: the causes, each
// with its evidence and parameters, and the extended configuration.
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

void write_causes_markdown(std::ostream &md, const nlohmann::json &causes,
                           const nlohmann::json &extended);

} // namespace undertow::diagnose
