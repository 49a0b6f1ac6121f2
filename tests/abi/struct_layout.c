/* Prints the size of every struct in env.h and the offset and size of each
 * field as the C compiler lays them out, as JSON: the answer that the Python
 * package's cffi declarations are checked against
 * (python/tests/test_abi_layout.py). */
#include <stddef.h>
#include <stdio.h>

#include "undertow/env.h"

#define FIELD(s, f)                                                                                \
    printf("%s\"%s\": [%zu, %zu]", first ? "" : ", ", #f, offsetof(s, f), sizeof(((s *)0)->f));    \
    first = 0;
#define BEGIN(s)                                                                                   \
    printf("%s\"%s\": {\"size\": %zu, \"fields\": {", count++ ? ",\n " : "", #s, sizeof(s));       \
    first = 1;
#define END() printf("}}");

int main(void) {
    int count = 0, first = 1;
    printf("{");
    BEGIN(env_loader_info)
    FIELD(env_loader_info, struct_size)
    FIELD(env_loader_info, min_version)
    FIELD(env_loader_info, max_version)
    FIELD(env_loader_info, reserved0)
    FIELD(env_loader_info, host_name)
    END()
    BEGIN(env_plugin_info)
    FIELD(env_plugin_info, struct_size)
    FIELD(env_plugin_info, version)
    FIELD(env_plugin_info, capabilities)
    FIELD(env_plugin_info, reserved0)
    FIELD(env_plugin_info, plugin_id)
    FIELD(env_plugin_info, plugin_version)
    FIELD(env_plugin_info, description)
    END()
    BEGIN(env_host_callbacks)
    FIELD(env_host_callbacks, struct_size)
    FIELD(env_host_callbacks, reserved0)
    FIELD(env_host_callbacks, user)
    FIELD(env_host_callbacks, log)
    END()
    BEGIN(env_body_state)
    FIELD(env_body_state, struct_size)
    FIELD(env_body_state, reserved0)
    FIELD(env_body_state, position)
    FIELD(env_body_state, orientation)
    FIELD(env_body_state, linear_velocity)
    FIELD(env_body_state, angular_velocity)
    END()
    BEGIN(env_wave_condition)
    FIELD(env_wave_condition, struct_size)
    FIELD(env_wave_condition, reserved0)
    FIELD(env_wave_condition, omega)
    FIELD(env_wave_condition, heading)
    FIELD(env_wave_condition, speed)
    FIELD(env_wave_condition, submergence)
    END()
    printf("}\n");
    return 0;
}
