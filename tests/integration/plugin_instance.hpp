// A plugin instance a test opens through the loader and closes at the end
// of its scope, with the open's status and the loader's message kept for
// the test to check (a configuration may be meant to fail).
#pragma once

#include <string>

#include "undertow/loader.h"

struct PluginInstance {
    PluginInstance(const char *plugin, const std::string &config) {
        status = undertow_env_open(plugin, config.c_str(), nullptr, &env);
        error = undertow_last_error(nullptr);
    }
    ~PluginInstance() { undertow_env_destroy(env); }
    PluginInstance(const PluginInstance &) = delete;
    PluginInstance &operator=(const PluginInstance &) = delete;
    undertow_env *env = nullptr;
    env_status status;
    std::string error;
};
