// Exports every 1.0 entry point but env_wave_eval.
#include "undertow/env.h"

extern "C" {
ENV_EXPORT env_status env_get_info(const env_loader_info *, env_plugin_info *info) {
    info->version = ENV_MAKE_VERSION(1, 0);
    info->plugin_id = "bad.missing";
    info->plugin_version = "0";
    return ENV_OK;
}
ENV_EXPORT env_status env_create(const char *, const env_host_callbacks *, env_model **) {
    return ENV_ERROR;
}
ENV_EXPORT void env_destroy(env_model *) {}
ENV_EXPORT const char *env_last_error(const env_model *) { return ""; }
ENV_EXPORT env_status env_current_eval(env_model *, double, size_t, const double *, double *) {
    return ENV_ERROR;
}
}
