// A well-behaved plugin of interface 1.0 that has a message ready from its
// last failure, so that the loader's own refusals (a 1.1 call on it) can be
// told apart from the plugin's older message.
#include "undertow/env.h"

namespace {
struct Dummy {
    int x;
};
Dummy g_dummy;
} // namespace

extern "C" {
ENV_EXPORT env_status env_get_info(const env_loader_info *, env_plugin_info *info) {
    info->version = ENV_MAKE_VERSION(1, 0);
    info->capabilities = ENV_CAP_CURRENTS;
    info->plugin_id = "test.old_interface";
    info->plugin_version = "0";
    return ENV_OK;
}
ENV_EXPORT env_status env_create(const char *, const env_host_callbacks *, env_model **out) {
    *out = reinterpret_cast<env_model *>(&g_dummy);
    return ENV_OK;
}
ENV_EXPORT void env_destroy(env_model *) {}
ENV_EXPORT const char *env_last_error(const env_model *) { return "old plugin: no currents here"; }
ENV_EXPORT env_status env_current_eval(env_model *, double, size_t, const double *, double *) {
    return ENV_ERROR;
}
ENV_EXPORT env_status env_wave_eval(env_model *, double, const env_body_state *, double *) {
    return ENV_ERROR;
}
}
