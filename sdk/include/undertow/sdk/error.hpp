// The one error type of model code: a status of env.h and a message. Kept
// apart from plugin.hpp so that physics files can throw without the SDK's
// configuration and JSON headers.
#pragma once

#include <stdexcept>
#include <string>

#include "undertow/env.h"

namespace undertow {

// Thrown by model code for a failure with a status and a message; the
// boundary turns it into the status and env_last_error's text.
class Error : public std::runtime_error {
  public:
    Error(env_status status, const std::string &message)
        : std::runtime_error(message), status_(status) {}
    env_status status() const noexcept { return status_; }

  private:
    env_status status_;
};

} // namespace undertow
