#include "model_file/model_time.hpp"

#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"

namespace undertow::tools {

double model_epoch(const nlohmann::json &config, const std::string &what) {
    if (!config.is_object() || !config.contains("epoch")) return 0.0;
    const auto e = config["epoch"].is_string()
                       ? currents::parse_iso8601_utc(config["epoch"].get<std::string>())
                       : std::nullopt;
    if (!e) throw Error(ENV_ERROR, what + ": \"epoch\" is not an ISO 8601 UTC time");
    return *e;
}

} // namespace undertow::tools
