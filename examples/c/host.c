/* A C99 host that uses an Undertow plugin with dlopen alone, as a simulator
 * would: handshake, create a model from a JSON file, evaluate a batch of
 * currents and one wave load, print them, and handle every status.
 * Usage: undertow-c-host PLUGIN.so CONFIG.json */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "undertow/env.h"

static const char *status_name(env_status s) {
    switch (s) {
    case ENV_OK:
        return "OK";
    case ENV_WARNING:
        return "WARNING";
    case ENV_DISCARD:
        return "DISCARD";
    case ENV_ERROR:
        return "ERROR";
    case ENV_FATAL:
        return "FATAL";
    default:
        return "unknown status";
    }
}

static void on_log(void *user, env_status level, const char *message) {
    fprintf((FILE *)user, "[plugin %s] %s\n", status_name(level), message);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text;
    long size;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    size = ftell(f);
    fseek(f, 0, SEEK_SET);
    text = size >= 0 ? (char *)malloc((size_t)size + 1) : NULL;
    if (text && fread(text, 1, (size_t)size, f) != (size_t)size) {
        free(text);
        text = NULL;
    }
    if (text) text[size] = '\0';
    fclose(f);
    return text;
}

#define BIND(h, name, var) (*(void **)(&(var)) = dlsym((h), (name)))

int main(int argc, char **argv) {
    env_get_info_TYPE get_info;
    env_create_TYPE create;
    env_destroy_TYPE destroy;
    env_last_error_TYPE last_error;
    env_current_eval_TYPE current_eval;
    env_wave_eval_TYPE wave_eval;
    env_loader_info loader;
    env_plugin_info info;
    env_host_callbacks host;
    env_body_state body;
    env_model *model = NULL;
    env_status st;
    double xyz[12] = {0, 0, 0, 150, -80, -5, -420, 310, -15, 900, 900, -60}; /* world ENU, m */
    double uvw[12], wrench[6];
    char *config;
    void *h;
    int i, rc = 0;

    if (argc != 3) {
        fprintf(stderr, "usage: %s PLUGIN.so CONFIG.json\n", argv[0]);
        return 2;
    }
    h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    if (!BIND(h, "env_get_info", get_info) || !BIND(h, "env_create", create) ||
        !BIND(h, "env_destroy", destroy) || !BIND(h, "env_last_error", last_error) ||
        !BIND(h, "env_current_eval", current_eval) || !BIND(h, "env_wave_eval", wave_eval)) {
        fprintf(stderr, "%s is not an Undertow plugin\n", argv[1]);
        dlclose(h);
        return 1;
    }

    memset(&loader, 0, sizeof loader);
    loader.struct_size = sizeof loader;
    loader.min_version = ENV_MAKE_VERSION(1, 0);
    loader.max_version = ENV_INTERFACE_VERSION;
    loader.host_name = "undertow-c-host";
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    if (get_info(&loader, &info) != ENV_OK) {
        fprintf(stderr, "handshake refused: %s\n", last_error(NULL));
        dlclose(h);
        return 1;
    }
    printf("%s %s, interface %u.%u\n", info.plugin_id, info.plugin_version,
           (unsigned)ENV_VERSION_MAJOR(info.version), (unsigned)ENV_VERSION_MINOR(info.version));

    config = read_file(argv[2]);
    if (!config) {
        fprintf(stderr, "cannot read %s\n", argv[2]);
        dlclose(h);
        return 1;
    }
    memset(&host, 0, sizeof host);
    host.struct_size = sizeof host;
    host.user = stderr;
    host.log = on_log;
    st = create(config, &host, &model);
    free(config);
    if (st >= ENV_ERROR) {
        fprintf(stderr, "create: %s: %s\n", status_name(st), last_error(NULL));
        dlclose(h);
        return 1;
    }

    st = current_eval(model, 60.0, 4, xyz, uvw);
    switch (st) {
    case ENV_OK:
    case ENV_WARNING:
    case ENV_DISCARD: /* NaN marks the points without a value */
        if (st != ENV_OK) printf("currents: %s: %s\n", status_name(st), last_error(model));
        for (i = 0; i < 4; ++i)
            printf("  (%7.1f, %7.1f, %6.1f) m  ->  (%8.4f, %8.4f, %8.4f) m/s\n", xyz[3 * i],
                   xyz[3 * i + 1], xyz[3 * i + 2], uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2]);
        break;
    case ENV_FATAL:
        fprintf(stderr, "currents: FATAL: %s\n", last_error(model));
        rc = 1;
        goto done;
    default:
        printf("currents: %s: %s\n", status_name(st), last_error(model));
        rc = (info.capabilities & ENV_CAP_CURRENTS) ? 1 : 0;
    }

    memset(&body, 0, sizeof body);
    body.struct_size = sizeof body;
    body.position[2] = -3.0;       /* 3 m below the surface */
    body.orientation[0] = 1.0;     /* level, nose east */
    body.linear_velocity[0] = 1.5; /* m/s forward */
    st = wave_eval(model, 60.0, &body, wrench);
    if (st <= ENV_WARNING)
        printf("wave wrench (body FLU): F = (%g, %g, %g) N, M = (%g, %g, %g) N m\n", wrench[0],
               wrench[1], wrench[2], wrench[3], wrench[4], wrench[5]);
    else if (!(info.capabilities & ENV_CAP_WAVES))
        printf("waves: not offered by this plugin (%s)\n", last_error(model));
    else {
        fprintf(stderr, "waves: %s: %s\n", status_name(st), last_error(model));
        rc = 1;
    }
done:
    destroy(model);
    dlclose(h);
    return rc;
}
