// A host's clock onto a model's time, the one expression every host tool
// writes, so that a test (or another host) that writes it too gets the same
// bits: t = (seconds - epoch) + nanoseconds * 1e-9, in that order.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace undertow::tools {

inline double model_time(int64_t seconds, int64_t nanoseconds, double epoch_unix_s) {
    return (static_cast<double>(seconds) - epoch_unix_s) + static_cast<double>(nanoseconds) * 1e-9;
}

// The configuration's "epoch" (ISO 8601 UTC) in Unix seconds, 0 without one;
// throws undertow::Error naming `what` when it is not a time.
double model_epoch(const nlohmann::json &config, const std::string &what);

} // namespace undertow::tools
