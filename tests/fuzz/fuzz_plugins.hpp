// The plugins as a fuzz target sees them: opened once with dlopen, called
// through the C entry points exactly as a host would.
#pragma once

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "undertow/env.h"

namespace fuzz {

struct Plugin {
    std::string name;
    env_create_TYPE create = nullptr;
    env_destroy_TYPE destroy = nullptr;
    env_last_error_TYPE last_error = nullptr;
    env_current_eval_TYPE current = nullptr;
    env_current_gradient_TYPE gradient = nullptr;
    env_wave_eval_TYPE wave = nullptr;
    env_wave_kinematics_TYPE kinematics = nullptr; // 1.2
    env_wave_transfer_TYPE transfer = nullptr;
};

inline const std::vector<Plugin> &plugins() {
    static const std::vector<Plugin> all = [] {
        std::vector<Plugin> out;
        for (const char *name : {"uniform", "vortex", "currents", "waves"}) {
            const std::string path =
                std::string(UNDERTOW_PLUGIN_DIR) + "/libundertow_" + name + ".so";
            void *h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!h) {
                std::fprintf(stderr, "fuzz: %s\n", dlerror());
                std::abort();
            }
            Plugin p;
            p.name = name;
            p.create = reinterpret_cast<env_create_TYPE>(dlsym(h, "env_create"));
            p.destroy = reinterpret_cast<env_destroy_TYPE>(dlsym(h, "env_destroy"));
            p.kinematics =
                reinterpret_cast<env_wave_kinematics_TYPE>(dlsym(h, "env_wave_kinematics"));
            p.transfer = reinterpret_cast<env_wave_transfer_TYPE>(dlsym(h, "env_wave_transfer"));
            p.last_error = reinterpret_cast<env_last_error_TYPE>(dlsym(h, "env_last_error"));
            p.current = reinterpret_cast<env_current_eval_TYPE>(dlsym(h, "env_current_eval"));
            p.gradient =
                reinterpret_cast<env_current_gradient_TYPE>(dlsym(h, "env_current_gradient"));
            p.wave = reinterpret_cast<env_wave_eval_TYPE>(dlsym(h, "env_wave_eval"));
            out.push_back(p);
        }
        return out;
    }();
    return all;
}

} // namespace fuzz
