// libundertow_currents.so through the ABI with the example configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "undertow/loader.h"

namespace {

std::string config(const char *name) {
    std::ifstream in(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/" + name);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    // Example files name paths relative to the repository root.
    for (const char *dir : {"\"../shared/data\"", "\"examples/configs\""}) {
        const size_t at = s.find(dir);
        if (at != std::string::npos)
            s.replace(at, std::strlen(dir),
                      std::string("\"") + UNDERTOW_SOURCE_DIR + "/" +
                          std::string(dir + 1, std::strlen(dir) - 2) + "\"");
    }
    return s;
}

} // namespace

TEST(CurrentsPlugin, ExampleConfigurationsEvaluate) {
    for (const char *f : {"currents_rtofs_vortex.json", "currents_tide_station.json",
                          "currents_station.json", "currents_gzsim_csv.json"}) {
        undertow_env *env = nullptr;
        ASSERT_EQ(undertow_env_open("currents", config(f).c_str(), nullptr, &env), ENV_OK)
            << f << ": " << undertow_last_error(nullptr);
        double xyz[3] = {0, 0, -3}, uvw[3];
        EXPECT_EQ(undertow_env_current_eval(env, 3600.0, 1, xyz, uvw), ENV_OK)
            << f << ": " << undertow_last_error(env);
        EXPECT_TRUE(std::isfinite(uvw[0]) && std::isfinite(uvw[1])) << f;
        undertow_env_destroy(env);
    }
}

TEST(CurrentsPlugin, PointsWithoutDataAreDiscardedNeverZero) {
    undertow_env *env = nullptr;
    std::string cfg = "{\"sources\": [{\"type\": \"grid\", \"file\": \"" UNDERTOW_SOURCE_DIR
                      "/../shared/data/rtofs_global_wa_coast.nc\"}], \"origin\": {\"lat_deg\": 48, "
                      "\"lon_deg\": -125.5}}";
    ASSERT_EQ(undertow_env_open("currents", cfg.c_str(), nullptr, &env), ENV_OK)
        << undertow_last_error(nullptr);
    std::vector<double> xyz = {0, 0, -1, 5e6, 0, -1, 110000, 183000, -1};
    std::vector<double> uvw(9);
    EXPECT_EQ(undertow_env_current_eval(env, 3600.0, 3, xyz.data(), uvw.data()), ENV_DISCARD);
    EXPECT_NE(std::string(undertow_last_error(env)).find("2 of 3 points have no data"),
              std::string::npos)
        << undertow_last_error(env);
    EXPECT_TRUE(std::isfinite(uvw[0]));
    EXPECT_TRUE(std::isnan(uvw[3]));
    EXPECT_TRUE(std::isnan(uvw[6]));
    undertow_env_destroy(env);
}

TEST(CurrentsPlugin, EmptyConfigIsStillWater) {
    undertow_env *env = nullptr;
    ASSERT_EQ(undertow_env_open("currents", "{}", nullptr, &env), ENV_OK);
    double xyz[3] = {1, 2, -3}, uvw[3] = {1, 1, 1};
    EXPECT_EQ(undertow_env_current_eval(env, 0, 1, xyz, uvw), ENV_OK);
    EXPECT_EQ(uvw[0], 0.0);
    undertow_env_destroy(env);
}
