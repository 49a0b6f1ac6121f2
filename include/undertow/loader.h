/*
 * libundertow: a loader for hosts that prefer one handle per environment
 * over dlopen and dlsym of their own. C99 and C++.
 *
 * undertow_plugin_open finds a plugin, opens it with RTLD_NOW | RTLD_LOCAL,
 * checks every required symbol and runs the version handshake. An
 * undertow_env couples a plugin with one model made from a configuration.
 * Frames, units and status codes are those of env.h.
 */
#ifndef UNDERTOW_LOADER_H
#define UNDERTOW_LOADER_H

#include "undertow/env.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct undertow_plugin undertow_plugin; /* a loaded plugin library */
typedef struct undertow_env undertow_env;       /* a plugin plus one model */

/* Open a plugin. name_or_path is either a path (it contains '/' or ends in
 * ".so") or a plugin name such as "vortex", which is looked up as
 * libundertow_<name>.so in each folder of UNDERTOW_PLUGIN_PATH
 * (colon-separated), then in plugins/ and undertow/plugins/ beside
 * libundertow.so (the build tree puts plugins in build/lib/plugins/).
 * On failure *out is NULL and undertow_last_error() tells why.
 * Thread-safe. */
ENV_EXPORT env_status undertow_plugin_open(const char *name_or_path, undertow_plugin **out);

/* The negotiated handshake answer; valid while the plugin is open. */
ENV_EXPORT const env_plugin_info *undertow_plugin_get_info(const undertow_plugin *plugin);

/* The file that was opened; valid while the plugin is open. */
ENV_EXPORT const char *undertow_plugin_path(const undertow_plugin *plugin);

/* Release the caller's reference. The library is unloaded when the last
 * env made from it is destroyed too. NULL is a no-op. */
ENV_EXPORT void undertow_plugin_close(undertow_plugin *plugin);

/* Create a model on an open plugin (see env_create). The env holds its own
 * reference to the plugin. Thread-safe. */
ENV_EXPORT env_status undertow_env_create(undertow_plugin *plugin, const char *config,
                                          const env_host_callbacks *host, undertow_env **out);

/* Open a plugin and create one model in one call. */
ENV_EXPORT env_status undertow_env_open(const char *name_or_path, const char *config,
                                        const env_host_callbacks *host, undertow_env **out);

/* NULL is a no-op. No other call on env may be running. */
ENV_EXPORT void undertow_env_destroy(undertow_env *env);

/* The plugin behind env; valid while env lives. */
ENV_EXPORT const undertow_plugin *undertow_env_plugin(const undertow_env *env);

/* The raw model, for hosts that call the plugin's entry points themselves. */
ENV_EXPORT env_model *undertow_env_model(undertow_env *env);

/* Same contracts as the env.h functions of the same name. */
ENV_EXPORT env_status undertow_env_current_eval(undertow_env *env, double t, size_t n,
                                                const double *xyz, double *uvw);
ENV_EXPORT env_status undertow_env_current_gradient(undertow_env *env, double t, size_t n,
                                                    const double *xyz, double *grad);
ENV_EXPORT env_status undertow_env_wave_eval(undertow_env *env, double t,
                                             const env_body_state *body, double wrench[6]);

/* The interface 1.2 entry points (env.h); ENV_ERROR with a message when the
 * plugin serves an older interface. */
ENV_EXPORT env_status undertow_env_wave_kinematics(undertow_env *env, double t, size_t n,
                                                   const double *xyz, double *vel, double *acc);
ENV_EXPORT env_status undertow_env_wave_transfer(undertow_env *env,
                                                 const env_wave_condition *condition, double *out);
ENV_EXPORT env_status undertow_env_wave_radiation(undertow_env *env,
                                                  const env_wave_condition *condition,
                                                  double *added_mass, double *damping);
ENV_EXPORT env_status undertow_env_wave_impulse_response(undertow_env *env, double submergence,
                                                         double dt, size_t n,
                                                         double *added_mass_inf, double *kernel);

/* The interface 1.3 entry point (env.h); ENV_ERROR with a message when the
 * plugin serves an older interface. */
ENV_EXPORT env_status undertow_env_wave_mean_load(undertow_env *env,
                                                  const env_wave_condition *condition, double *out);

/* Message of the calling thread's last failed or warned call on env (the
 * loader's own reason, or the plugin's message, whichever came last), or,
 * with env NULL, of its last failed undertow_plugin_open /
 * undertow_env_create / undertow_env_open. "" when there is none; never
 * NULL. Valid until this thread's next call on the same env. A thread keeps
 * the messages of the 64 envs it used most recently (a call that fails or
 * warns, or this function, is a use), as env_last_error does. */
ENV_EXPORT const char *undertow_last_error(const undertow_env *env);

#ifdef __cplusplus
}
#endif

#endif /* UNDERTOW_LOADER_H */
