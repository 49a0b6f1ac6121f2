// Structure-aware configuration fuzzing: the input bytes are not the
// configuration's text but the choices that grow it, so that every input is
// a well-formed configuration and the fuzzer spends its time on what the
// plugins decide: deep fallback chains, many sources, counts at and past
// every limit (vortices x layers, sources, noise modes, sea components,
// strips). A model is made or refused with a message; never a crash, a hang
// or a blow-up (run with -timeout and -rss_limit_mb).
#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_plugins.hpp"

namespace {

using nlohmann::json;

// The choices, one byte each; an exhausted input answers 0.
struct Choices {
    const uint8_t *p;
    size_t n;
    unsigned next() { return n ? (--n, *p++) : 0u; }
    template <class T, size_t N> T pick(const T (&options)[N]) { return options[next() % N]; }
    bool flip() { return next() & 1u; }
};

const long long kCounts[] = {0, 1, 2, 80, 1000, 100000, 100001, 2000000, -1};
const long long kLayers[] = {1, 2, 20, 101, 10000, 10001, 0};
const long long kModes[] = {1, 32, 1024, 1025};
const long long kSources[] = {0, 1, 3, 40, 1024, 1025};
const char *kConstituents[] = {"M2", "S2", "K1", "O1", "N2", "X9"};

json source(Choices &c, int depth);

json vortex_config(Choices &c) {
    json v = json::object();
    if (c.flip()) v["vortices_per_layer"] = c.pick(kCounts);
    if (c.flip()) v["layers"] = c.pick(kLayers);
    if (c.flip()) v["noise"] = {{"enabled", c.flip()}, {"modes", c.pick(kModes)}};
    if (c.flip()) v["seed"] = c.pick(kCounts);
    return v;
}

json source(Choices &c, int depth) {
    static const char *types[] = {"uniform", "vortex",   "grid",  "tide",
                                  "noise",   "inertial", "shear", "boundary_layer"};
    const std::string type = c.pick(types);
    json s = {{"type", type}};
    if (type == "vortex") s["config"] = vortex_config(c);
    if (type == "grid") {
        // No file is read: the interest is the chain of fallbacks behind it.
        s["file"] = c.flip() ? "/nonexistent/grid.nc" : "/dev/zero";
        s["outside"] = "fallback";
        if (depth < 40 && c.flip()) s["fallback"] = source(c, depth + 1);
    }
    if (type == "tide") {
        json list = json::array();
        for (unsigned k = 0, n = c.next() % 12; k < n; ++k)
            list.push_back({{"name", c.pick(kConstituents)}, {"u", {0.1, 10}}, {"v", {0.05, 20}}});
        s["constituents"] = list;
    }
    if (type == "noise") s["modes"] = c.pick(kModes);
    if (type == "boundary_layer" || (type == "tide" && c.flip())) {
        static const char *shapes[] = {"log", "power", "uniform"};
        static const double depths[] = {0.01, 1, 20, 12000, 13000};
        s["depth_profile"] = {{"type", c.pick(shapes)},
                              {"water_depth_m", c.pick(depths)},
                              {"reference_depth_m", c.pick(depths)}};
    }
    if (c.flip()) s["weight"] = c.flip() ? 0.5 : -1e4;
    return s;
}

json waves_config(Choices &c) {
    static const long long strips[] = {2, 4, 8, 501, 1};
    static const long long frequencies[] = {1, 4, 2049, 65536};
    static const long long directions[] = {1, 3, 64};
    // Without the 3-D solve: its first run on a mesh takes over the 20 s
    // per-input limit under the fuzzer's instrumentation (found in CI); the
    // oracles and the mesh fuzzers test it.
    json w = {{"mesh", "builtin:cylinder"}, {"strips", c.pick(strips)}, {"corrections", "none"}};
    if (c.flip())
        w["sea"] = {{"spectrum", "jonswap"},
                    {"significant_height_m", 1.0},
                    {"peak_period_s", 8.0},
                    {"frequencies", c.pick(frequencies)},
                    {"directions", c.pick(directions)}};
    return w;
}

void expect_made_or_refused(const fuzz::Plugin &p, const std::string &config) {
    env_model *m = reinterpret_cast<env_model *>(0x1);
    const env_status st = p.create(config.c_str(), nullptr, &m);
    if (st >= ENV_ERROR) {
        if (m != nullptr) __builtin_trap();                            // no model on failure
        if (std::strlen(p.last_error(nullptr)) == 0) __builtin_trap(); // and a reason
        return;
    }
    if (m == nullptr) __builtin_trap();
    p.destroy(m);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
    fuzz::plugins();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 4096) return 0;
    Choices c{data, size};
    const unsigned target = c.next() % 3;
    for (const fuzz::Plugin &p : fuzz::plugins()) {
        if (target == 0 && p.name == "currents") {
            json sources = json::array();
            for (long long k = 0, n = c.pick(kSources); k < n; ++k) sources.push_back(source(c, 0));
            expect_made_or_refused(p, json{{"sources", sources}}.dump());
        } else if (target == 1 && p.name == "vortex") {
            expect_made_or_refused(p, vortex_config(c).dump());
        } else if (target == 2 && p.name == "waves") {
            expect_made_or_refused(p, waves_config(c).dump());
        }
    }
    return 0;
}
