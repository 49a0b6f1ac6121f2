/* A C99 host that links no Undertow library: dlopen a plugin, handshake,
 * create, call every entry point, destroy. Exit 0 only if every answer is
 * the documented one. Usage: abi_c99_host PATH/libundertow_uniform.so */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "undertow/env.h"
#include "undertow/frames.h"
#include "undertow/loader.h"

static int failures = 0;
#define CHECK(cond)                                                                                \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);               \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

static int log_calls = 0;
static void on_log(void *user, env_status level, const char *message) {
    (void)level;
    (void)message;
    CHECK(user == (void *)&log_calls);
    log_calls++;
}

int main(int argc, char **argv) {
    void *h;
    env_get_info_TYPE get_info;
    env_create_TYPE create;
    env_destroy_TYPE destroy;
    env_last_error_TYPE last_error;
    env_current_eval_TYPE current_eval;
    env_wave_eval_TYPE wave_eval;
    env_current_gradient_TYPE gradient;
    env_wave_kinematics_TYPE kinematics;
    env_wave_transfer_TYPE transfer;
    env_wave_radiation_TYPE radiation;
    env_wave_impulse_response_TYPE impulse;
    env_wave_condition cond;
    double tf[ENV_WAVE_TERM_COUNT * ENV_WAVE_MODE_COUNT * 2], am[36], dm[36], acc[6];
    env_loader_info loader;
    env_plugin_info info;
    env_host_callbacks host;
    env_model *model = NULL;
    env_body_state body;
    double xyz[6] = {10.0, -5.0, -3.0, 0.0, 0.0, 2.0};
    double uvw[6];
    double grad[8];
    double wrench[6];
    double v[3] = {1.0, 2.0, 3.0}, w[3];
    int i;

    if (argc != 2) {
        fprintf(stderr, "usage: %s PLUGIN.so\n", argv[0]);
        return 2;
    }
    h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    /* POSIX guarantees void* <-> function pointer round trips for dlsym. */
    *(void **)(&get_info) = dlsym(h, "env_get_info");
    *(void **)(&create) = dlsym(h, "env_create");
    *(void **)(&destroy) = dlsym(h, "env_destroy");
    *(void **)(&last_error) = dlsym(h, "env_last_error");
    *(void **)(&current_eval) = dlsym(h, "env_current_eval");
    *(void **)(&wave_eval) = dlsym(h, "env_wave_eval");
    *(void **)(&gradient) = dlsym(h, "env_current_gradient");
    *(void **)(&kinematics) = dlsym(h, "env_wave_kinematics");
    *(void **)(&transfer) = dlsym(h, "env_wave_transfer");
    *(void **)(&radiation) = dlsym(h, "env_wave_radiation");
    *(void **)(&impulse) = dlsym(h, "env_wave_impulse_response");
    CHECK(get_info && create && destroy && last_error && current_eval && wave_eval && gradient);
    CHECK(kinematics && transfer && radiation && impulse);
    if (failures) return 1;

    memset(&loader, 0, sizeof loader);
    loader.struct_size = sizeof loader;
    loader.min_version = ENV_MAKE_VERSION(1, 0);
    loader.max_version = ENV_INTERFACE_VERSION;
    loader.host_name = "c99 host";
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    CHECK(get_info(&loader, &info) == ENV_OK);
    CHECK(info.version == ENV_INTERFACE_VERSION);
    CHECK(info.capabilities & ENV_CAP_CURRENTS);
    printf("plugin %s %s: %s\n", info.plugin_id, info.plugin_version, info.description);

    memset(&host, 0, sizeof host);
    host.struct_size = sizeof host;
    host.user = &log_calls;
    host.log = on_log;
    CHECK(create("{\"velocity\": [0.5, -0.25, 0.0]}", &host, &model) == ENV_OK);
    CHECK(model != NULL);
    if (!model) return 1;

    CHECK(current_eval(model, 0.0, 2, xyz, uvw) == ENV_OK);
    for (i = 0; i < 2; ++i) {
        CHECK(uvw[3 * i + 0] == 0.5);
        CHECK(uvw[3 * i + 1] == -0.25);
        CHECK(uvw[3 * i + 2] == 0.0);
    }
    CHECK(current_eval(model, 0.0, 0, NULL, NULL) == ENV_OK);
    CHECK(current_eval(model, 0.0, 1, NULL, uvw) == ENV_ERROR);
    CHECK(strlen(last_error(model)) > 0);
    CHECK(gradient(model, 0.0, 2, xyz, grad) == ENV_OK);
    CHECK(grad[0] == 0.0 && grad[7] == 0.0);

    memset(&body, 0, sizeof body);
    body.struct_size = sizeof body;
    body.orientation[0] = 1.0;
    CHECK(wave_eval(model, 0.0, &body, wrench) == ENV_ERROR); /* no waves here */
    CHECK(strstr(last_error(model), "no wave") != NULL);
    /* The 1.2 entry points exist in every plugin and refuse what it lacks. */
    CHECK(kinematics(model, 0.0, 2, xyz, uvw, acc) == ENV_ERROR);
    memset(&cond, 0, sizeof cond);
    cond.struct_size = sizeof cond;
    cond.omega = 1.0;
    cond.submergence = 2.0;
    CHECK(transfer(model, &cond, tf) == ENV_ERROR);
    CHECK(radiation(model, &cond, am, dm) == ENV_ERROR);
    CHECK(impulse(model, 2.0, 0.1, 1, am, dm) == ENV_ERROR);
    CHECK(strstr(last_error(model), "ENV_CAP_WAVE_TRANSFER") != NULL);

    destroy(model);
    destroy(NULL);

    CHECK(create("{\"velocity\": 3}", NULL, &model) == ENV_ERROR);
    CHECK(model == NULL);
    CHECK(strstr(last_error(NULL), "velocity") != NULL);

    env_enu_to_ned(v, w);
    CHECK(w[0] == 2.0 && w[1] == 1.0 && w[2] == -3.0);

    dlclose(h);
    if (failures) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }
    printf("all entry points answered as documented\n");
    return 0;
}
