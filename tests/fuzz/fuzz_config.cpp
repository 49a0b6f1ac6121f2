// Every plugin's env_create on arbitrary configuration text (JSON or SDF):
// a status and a message, never a crash; a model that is made must evaluate.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_plugins.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
    fuzz::plugins(); // dlopen once, before fuzzing
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 1 << 16) return 0;
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (const fuzz::Plugin &p : fuzz::plugins()) {
        env_model *m = reinterpret_cast<env_model *>(0x1);
        const env_status st = p.create(text.c_str(), nullptr, &m);
        if (st >= ENV_ERROR) {
            if (m != nullptr) __builtin_trap(); // a failed create leaves no model
            if (std::strlen(p.last_error(nullptr)) == 0) __builtin_trap(); // and says why
            continue;
        }
        double xyz[6] = {1.0, -2.0, -3.0, 250.0, 40.0, 1.0}, uvw[6];
        p.current(m, 10.0, 2, xyz, uvw);
        p.destroy(m);
    }
    return 0;
}
