// libundertow_vortex.so through the ABI, as a host sees it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "undertow/loader.h"

namespace {

std::string read(const std::string &path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Env {
    undertow_env *e = nullptr;
    explicit Env(const std::string &config) {
        EXPECT_EQ(undertow_env_open("vortex", config.c_str(), nullptr, &e), ENV_OK)
            << undertow_last_error(nullptr);
    }
    ~Env() { undertow_env_destroy(e); }
};

} // namespace

TEST(VortexPlugin, HandshakeAdvertisesCurrentsAndGradient) {
    undertow_plugin *p = nullptr;
    ASSERT_EQ(undertow_plugin_open("vortex", &p), ENV_OK);
    EXPECT_STREQ(undertow_plugin_get_info(p)->plugin_id, "undertow.vortex");
    EXPECT_EQ(undertow_plugin_get_info(p)->capabilities,
              ENV_CAP_CURRENTS | ENV_CAP_CURRENT_GRADIENT);
    undertow_plugin_close(p);
}

TEST(VortexPlugin, ExampleConfigsLoad) {
    for (const char *f : {"vortex.json", "vortex_study.json", "vortex_step_noise.json"}) {
        std::string cfg = read(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/" + f);
        ASSERT_FALSE(cfg.empty()) << f;
        Env env(cfg);
        ASSERT_NE(env.e, nullptr) << f;
        double xyz[3] = {10, 20, -5}, uvw[3];
        EXPECT_EQ(undertow_env_current_eval(env.e, 100.0, 1, xyz, uvw), ENV_OK) << f;
        EXPECT_GT(std::hypot(uvw[0], uvw[1]), 0.0) << f;
    }
}

TEST(VortexPlugin, SeedSdfBlockIsAValidConfiguration) {
    std::string sdf =
        read(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_seed_world.sdf");
    ASSERT_FALSE(sdf.empty());
    Env env(sdf);
    ASSERT_NE(env.e, nullptr);
}

TEST(VortexPlugin, EmptyConfigIsTheSeedPluginAndDefaultsAreDocumentedBehaviour) {
    Env env("{}");
    std::vector<double> xyz = {0, 0, 3.0, 0, 0, 0.0, 0, 0, -45.0, 0, 0, -90.0, 0, 0, -5000.0};
    std::vector<double> uvw(xyz.size());
    ASSERT_EQ(undertow_env_current_eval(env.e, 0.0, 5, xyz.data(), uvw.data()), ENV_OK);
    EXPECT_EQ(uvw[0], uvw[3]);  // above the surface: the surface value
    EXPECT_EQ(uvw[9], uvw[12]); // below the deepest layer: held
    for (size_t i = 2; i < uvw.size(); i += 3) EXPECT_EQ(uvw[i], 0.0);
}

TEST(VortexPlugin, GradientEntryPointGivesDivergenceFreeFlow) {
    Env env(R"({"seed": 6})");
    std::vector<double> xyz;
    for (int i = 0; i < 64; ++i) {
        xyz.push_back(-900.0 + 28.0 * i);
        xyz.push_back(500.0 - 13.0 * i);
        xyz.push_back(-1.3 * i);
    }
    std::vector<double> g(4 * 64);
    ASSERT_EQ(undertow_env_current_gradient(env.e, 42.0, 64, xyz.data(), g.data()), ENV_OK);
    for (int i = 0; i < 64; ++i) EXPECT_EQ(g[4 * i] + g[4 * i + 3], 0.0);
}

TEST(VortexPlugin, BadKeysAreNamed) {
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_open("vortex", R"({"vortices": 3})", nullptr, &e), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("'vortices' is unknown"),
              std::string::npos);
    EXPECT_EQ(undertow_env_open("vortex", R"({"time_evolution": "jumpy"})", nullptr, &e),
              ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("time_evolution"), std::string::npos);
    EXPECT_EQ(undertow_env_open("vortex", R"({"noise": {"cap": 1}})", nullptr, &e), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("'noise.cap' is unknown"),
              std::string::npos);
}

TEST(VortexPlugin, NonFinitePointsAreDiscardedOthersMatchAFiniteOnlyCall) {
    Env env("{}");
    std::vector<double> xyz = {1, 2, -3, NAN, 0, 0, 40, -50, -12};
    std::vector<double> uvw(9);
    EXPECT_EQ(undertow_env_current_eval(env.e, 5.0, 3, xyz.data(), uvw.data()), ENV_DISCARD);
    std::vector<double> good = {1, 2, -3, 40, -50, -12}, ref(6);
    ASSERT_EQ(undertow_env_current_eval(env.e, 5.0, 2, good.data(), ref.data()), ENV_OK);
    EXPECT_EQ(std::memcmp(uvw.data(), ref.data(), 3 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(uvw.data() + 6, ref.data() + 3, 3 * sizeof(double)), 0);
    EXPECT_TRUE(std::isnan(uvw[3]));
}
