#include "model_file/model_file.hpp"

#include <filesystem>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::tools {

nlohmann::json read_json_file(const std::string &path, const char *what) {
    const std::string text = undertow::read_regular_file(path, what);
    try {
        return nlohmann::json::parse(text);
    } catch (const std::exception &e) {
        throw undertow::Error(ENV_ERROR, path + ": " + e.what());
    }
}

nlohmann::json read_model_file(const std::string &path) {
    nlohmann::json m = read_json_file(path, "model file");
    // The shape first, in the file's words: {"plugin": 5} gave the JSON
    // library's own "type must be string, but is number".
    if (!m.is_object())
        throw undertow::Error(ENV_ERROR, path + ": a model file is a JSON object {\"plugin\": "
                                                "NAME, \"config\": {...}}");
    if (!m.contains("plugin") || !m["plugin"].is_string())
        throw undertow::Error(ENV_ERROR, path + ": \"plugin\" must be a plugin's name (a string)" +
                                             (m.contains("plugin")
                                                  ? ", got " + m["plugin"].dump().substr(0, 40)
                                                  : ", and it is missing"));
    if (m.contains("config") && !m["config"].is_object())
        throw undertow::Error(ENV_ERROR, path + ": \"config\" must be a JSON object, got " +
                                             m["config"].dump().substr(0, 40));
    if (m.is_object() && m.contains("config_file")) {
        if (m.contains("config"))
            throw undertow::Error(ENV_ERROR,
                                  path + ": give \"config\" or \"config_file\", not both");
        if (!m["config_file"].is_string())
            throw undertow::Error(ENV_ERROR, path + ": \"config_file\" must be a path");
        std::filesystem::path f = m["config_file"].get<std::string>();
        if (f.is_relative()) f = std::filesystem::path(path).parent_path() / f;
        m["config"] = read_json_file(f.string(), "configuration");
        m.erase("config_file");
    }
    return m;
}

} // namespace undertow::tools
