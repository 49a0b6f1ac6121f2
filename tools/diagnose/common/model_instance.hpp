// A plugin instance opened through the loader for as long as a diagnosis
// needs it: every simulation the tool runs goes through this, the ABI.
#pragma once

#include <string>

#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"

namespace undertow::diagnose {

struct ModelInstance {
    undertow_env *e = nullptr;
    // Throws undertow::Error with the loader's reason.
    ModelInstance(const std::string &plugin, const std::string &config) {
        if (undertow_env_open(plugin.c_str(), config.c_str(), nullptr, &e) != ENV_OK)
            throw Error(ENV_ERROR, "model " + plugin + ": " + undertow_last_error(nullptr));
    }
    ~ModelInstance() { undertow_env_destroy(e); }
    ModelInstance(const ModelInstance &) = delete;
    ModelInstance &operator=(const ModelInstance &) = delete;
};

} // namespace undertow::diagnose
