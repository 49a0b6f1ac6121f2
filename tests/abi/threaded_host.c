/* A threaded C host, as a Dask worker or a thread pool is: threads that each
 * dlopen a plugin, create a model, evaluate it once, destroy it, dlclose the
 * plugin and end: for each plugin alone, then for every plugin at once,
 * round after round. A plugin that
 * pulls in the NetCDF/HDF5 libraries left thread-exit destructors behind
 * that ran after the libraries were unmapped (SIGSEGV at a thread's end).
 * Exit 0 only when every model was made and answered with ENV_OK.
 * Usage: threaded_host PLUGIN_DIR SHARED_DIR */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "undertow/env.h"

enum { kRounds = 3, kThreadsPerPlugin = 2, kPlugins = 5 };

typedef struct {
    const char *library; /* under PLUGIN_DIR */
    char config[1024];
    int waves;
} Case;

static char plugin_dir[512];
static Case cases[kPlugins];
static int failures = 0;
static pthread_mutex_t failures_lock = PTHREAD_MUTEX_INITIALIZER;

static void fail(const Case *c, const char *what, const char *detail) {
    pthread_mutex_lock(&failures_lock);
    fprintf(stderr, "%s: %s%s%s\n", c->library, what, detail ? ": " : "", detail ? detail : "");
    failures++;
    pthread_mutex_unlock(&failures_lock);
}

static void *worker(void *arg) {
    const Case *c = (const Case *)arg;
    char path[1024];
    void *h;
    env_get_info_TYPE get_info;
    env_create_TYPE create;
    env_destroy_TYPE destroy;
    env_last_error_TYPE last_error;
    env_current_eval_TYPE current_eval;
    env_wave_eval_TYPE wave_eval;
    env_loader_info loader;
    env_plugin_info info;
    env_model *model = NULL;
    env_status st;
    snprintf(path, sizeof path, "%s/%s", plugin_dir, c->library);
    h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fail(c, "dlopen", dlerror());
        return NULL;
    }
    *(void **)(&get_info) = dlsym(h, "env_get_info");
    *(void **)(&create) = dlsym(h, "env_create");
    *(void **)(&destroy) = dlsym(h, "env_destroy");
    *(void **)(&last_error) = dlsym(h, "env_last_error");
    *(void **)(&current_eval) = dlsym(h, "env_current_eval");
    *(void **)(&wave_eval) = dlsym(h, "env_wave_eval");
    memset(&loader, 0, sizeof loader);
    loader.struct_size = sizeof loader;
    loader.min_version = ENV_MAKE_VERSION(1, 0);
    loader.max_version = ENV_INTERFACE_VERSION;
    loader.host_name = "threaded host";
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    if (!get_info || get_info(&loader, &info) != ENV_OK) {
        fail(c, "env_get_info", NULL);
    } else if (create(c->config, NULL, &model) != ENV_OK || !model) {
        fail(c, "env_create", last_error ? last_error(NULL) : NULL);
    } else {
        if (c->waves) {
            env_body_state body;
            double wrench[6];
            memset(&body, 0, sizeof body);
            body.struct_size = sizeof body;
            body.position[2] = -2.0;
            body.orientation[0] = 1.0;
            st = wave_eval(model, 10.0, &body, wrench);
        } else {
            const double xyz[3] = {100.0, -200.0, -5.0};
            double uvw[3];
            st = current_eval(model, 3600.0, 1, xyz, uvw);
        }
        if (st != ENV_OK && st != ENV_WARNING) fail(c, "eval", last_error(model));
        destroy(model);
    }
    dlclose(h);
    return NULL;
}

int main(int argc, char **argv) {
    pthread_t threads[kPlugins * kThreadsPerPlugin];
    int round, i;
    if (argc != 3) {
        fprintf(stderr, "usage: %s PLUGIN_DIR SHARED_DIR\n", argv[0]);
        return 2;
    }
    snprintf(plugin_dir, sizeof plugin_dir, "%s", argv[1]);
    cases[0].library = "libundertow_uniform.so";
    snprintf(cases[0].config, sizeof cases[0].config, "{\"velocity\": [0.5, -0.25, 0.0]}");
    cases[1].library = "libundertow_vortex.so";
    snprintf(cases[1].config, sizeof cases[1].config, "{\"seed\": 7, \"vortices_per_layer\": 20}");
    cases[2].library = "libundertow_currents.so";
    snprintf(cases[2].config, sizeof cases[2].config,
             "{\"epoch\": \"2024-10-28T03:00:00Z\", \"origin\": {\"lat_deg\": 48.0, "
             "\"lon_deg\": -125.5}, \"sources\": [{\"type\": \"grid\", \"file\": "
             "\"%s/data/rtofs_global_wa_coast.nc\", \"outside\": \"discard\", \"masked\": "
             "\"fallback\", \"fallback\": {\"type\": \"uniform\", \"velocity\": [0, 0, 0]}}]}",
             argv[2]);
    cases[3].library = "libundertow_waves.so";
    cases[3].waves = 1;
    snprintf(cases[3].config, sizeof cases[3].config,
             "{\"model\": \"database\", \"database\": {\"format\": \"capytaine\", \"path\": "
             "\"%s/bem/remus_d2_capytaine.nc\"}, \"sea\": {\"spectrum\": \"regular\", "
             "\"amplitude_m\": 0.25, \"period_s\": 4}}",
             argv[2]);
    cases[4].library = "libundertow_waves.so";
    cases[4].waves = 1;
    snprintf(cases[4].config, sizeof cases[4].config,
             "{\"mesh\": \"builtin:sphere\", \"strips\": 12, \"corrections\": \"none\"}");
    /* One thread at a time first: the thread that closed the last reference
     * to a plugin is the one whose end runs the libraries' destructors. */
    for (i = 0; i < kPlugins; ++i) {
        if (pthread_create(&threads[0], NULL, worker, &cases[i]) != 0) {
            fprintf(stderr, "pthread_create failed\n");
            return 1;
        }
        pthread_join(threads[0], NULL);
    }
    for (round = 0; round < kRounds; ++round) {
        for (i = 0; i < kPlugins * kThreadsPerPlugin; ++i)
            if (pthread_create(&threads[i], NULL, worker, &cases[i % kPlugins]) != 0) {
                fprintf(stderr, "pthread_create failed\n");
                return 1;
            }
        for (i = 0; i < kPlugins * kThreadsPerPlugin; ++i) pthread_join(threads[i], NULL);
    }
    printf("threaded host: %d rounds of %d threads, %d failure(s)\n", kRounds,
           kPlugins * kThreadsPerPlugin, failures);
    return failures ? 1 : 0;
}
