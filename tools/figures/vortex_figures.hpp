// The vortex field's figures: the seed report's Figures 7, 12-13 and 16,
// drawn from the model itself.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace undertow::figures {

// Writes the PNG files into out_dir and returns what it measured, one entry
// per figure. config is the vortex plugin's JSON (its keys, its defaults).
nlohmann::json vortex_figures(const std::string &config_json, const std::string &out_dir,
                              bool progress);

} // namespace undertow::figures
