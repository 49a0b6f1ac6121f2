// A copy of the host's log callback, owned by one model.
#pragma once

#include <string>

#include "undertow/env.h"

namespace undertow {

class Logger {
  public:
    Logger() = default;
    explicit Logger(const env_host_callbacks *host) noexcept;

    // Safe from any thread; swallows nothing the host can see: a host
    // callback is C and cannot throw.
    void log(env_status level, const std::string &message) const noexcept;
    void info(const std::string &message) const noexcept { log(ENV_OK, message); }
    void warn(const std::string &message) const noexcept { log(ENV_WARNING, message); }

  private:
    void *user_ = nullptr;
    env_log_fn fn_ = nullptr;
};

// Lets model code attach a message to a WARNING or DISCARD status it returns
// from an eval; the boundary stores it for env_last_error.
void report(const std::string &message);

} // namespace undertow
