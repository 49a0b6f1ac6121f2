#include "undertow/sdk/log.hpp"

namespace undertow {

Logger::Logger(const env_host_callbacks *host) noexcept {
    // Fields beyond what the host's struct_size covers stay at their defaults.
    if (host && host->struct_size >= offsetof(env_host_callbacks, log) + sizeof(env_log_fn)) {
        user_ = host->user;
        fn_ = host->log;
    }
}

void Logger::log(env_status level, const std::string &message) const noexcept {
    if (fn_) fn_(user_, level, message.c_str());
}

} // namespace undertow
