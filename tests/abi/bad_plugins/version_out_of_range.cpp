// Answers the handshake with interface 9.0, which no loader offers.
#include "undertow/env.h"

extern "C" {
ENV_EXPORT env_status env_get_info(const env_loader_info *, env_plugin_info *info) {
    info->version = ENV_MAKE_VERSION(9, 0);
    info->capabilities = ENV_CAP_CURRENTS;
    info->plugin_id = "bad.version";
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
ENV_EXPORT env_status env_wave_eval(env_model *, double, const env_body_state *, double *) {
    return ENV_ERROR;
}
}
