// Every plugin's env_create on arbitrary configuration text (JSON or SDF):
// a status and a message, never a crash; a model that is made must evaluate.
#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_plugins.hpp"

namespace {
// The wave plugin builds the whole REMUS from "{}" (about a second under
// ASan, more with its 3-D solve), which would leave the other plugins a tenth
// of the fuzzing time. It gets a small body without the 3-D corrections
// unless the input itself names the mesh or strips;
// "" means skip (text that is not a JSON object, such as SDF).
std::string for_waves(const std::string &text) {
    if (text.find("strips") != std::string::npos || text.find("mesh") != std::string::npos)
        return text;
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return "";
    j["mesh"] = "builtin:cylinder";
    j["strips"] = 4;
    // The 3-D solve (seconds under ASan) is the oracles' and the mesh
    // fuzzers' to test; a changed density would redo it on every input.
    if (!j.contains("corrections")) j["corrections"] = "none";
    return j.dump();
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
    fuzz::plugins(); // dlopen once, before fuzzing
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 1 << 16) return 0;
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (const fuzz::Plugin &p : fuzz::plugins()) {
        const std::string input = p.name == "waves" ? for_waves(text) : text;
        if (input.empty()) continue;
        env_model *m = reinterpret_cast<env_model *>(0x1);
        const env_status st = p.create(input.c_str(), nullptr, &m);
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
