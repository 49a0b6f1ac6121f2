// The model file every tool reads and `undertow diagnose` writes:
// {"plugin": NAME, "config": {...}}, or {"plugin": NAME, "config_file": PATH}
// with the plugin's configuration in a file beside it, so that one
// configuration serves both a plugin and the tools.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace undertow::tools {

// {"plugin": NAME, "config": {...}} with config_file read in; throws
// undertow::Error naming the file and what is wrong with it.
nlohmann::json read_model_file(const std::string &path);

// A JSON file through the file door (regular, size-capped); `what` names it
// in errors.
nlohmann::json read_json_file(const std::string &path, const char *what);

} // namespace undertow::tools
