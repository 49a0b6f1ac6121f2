// Written without the SDK's guard: every entry point throws a C++ exception.
// The loader must contain them, so the host survives.
#include <stdexcept>

#include "undertow/env.h"

namespace {
struct Dummy {
    int x;
};
Dummy g_dummy;
} // namespace

extern "C" {
ENV_EXPORT env_status env_get_info(const env_loader_info *, env_plugin_info *info) {
    if (info->struct_size == 12345) return ENV_OK; // never taken; keeps the compiler honest
    info->version = ENV_MAKE_VERSION(1, 0);
    info->plugin_id = "bad.throws";
    info->plugin_version = "0";
    return ENV_OK;
}
ENV_EXPORT env_status env_create(const char *config, const env_host_callbacks *, env_model **out) {
    if (!config) throw std::runtime_error("boom in create");
    *out = reinterpret_cast<env_model *>(&g_dummy);
    return ENV_OK;
}
ENV_EXPORT void env_destroy(env_model *) { throw std::runtime_error("boom in destroy"); }
ENV_EXPORT const char *env_last_error(const env_model *) { throw std::runtime_error("boom"); }
ENV_EXPORT env_status env_current_eval(env_model *, double, size_t, const double *, double *) {
    throw std::runtime_error("boom in current");
}
ENV_EXPORT env_status env_wave_eval(env_model *, double, const env_body_state *, double *) {
    throw std::logic_error("boom in waves");
}
}
