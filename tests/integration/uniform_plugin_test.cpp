// The uniform plugin through the loader: the whole path, and every bad
// input of the ABI foundation's list.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "undertow/loader.h"

namespace {

class Uniform : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(
            undertow_env_open("uniform", R"({"velocity": [0.3, -0.2, 0.01]})", nullptr, &env_),
            ENV_OK)
            << undertow_last_error(nullptr);
        model_ = undertow_env_model(env_);
    }
    void TearDown() override { undertow_env_destroy(env_); }
    std::string error() const { return undertow_last_error(env_); }
    undertow_env *env_ = nullptr;
    env_model *model_ = nullptr;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

} // namespace

TEST_F(Uniform, ReturnsTheConfiguredVector) {
    std::vector<double> xyz = {0, 0, -10, 500, -300, -2, 1e5, 1e5, -4000};
    std::vector<double> uvw(xyz.size());
    ASSERT_EQ(undertow_env_current_eval(env_, 12.5, 3, xyz.data(), uvw.data()), ENV_OK);
    for (int p = 0; p < 3; ++p) {
        EXPECT_EQ(uvw[3 * p + 0], 0.3);
        EXPECT_EQ(uvw[3 * p + 1], -0.2);
        EXPECT_EQ(uvw[3 * p + 2], 0.01);
    }
}

TEST_F(Uniform, AboveTheSurfaceGivesTheSurfaceValueWithOk) {
    double xyz[3] = {1, 2, 5.0}, uvw[3], below[3] = {1, 2, 0.0}, uvw0[3];
    ASSERT_EQ(undertow_env_current_eval(env_, 0, 1, xyz, uvw), ENV_OK);
    ASSERT_EQ(undertow_env_current_eval(env_, 0, 1, below, uvw0), ENV_OK);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(uvw[k], uvw0[k]);
}

TEST_F(Uniform, NullModelIsAnError) {
    double xyz[3] = {0, 0, 0}, uvw[3];
    // Straight to the plugin: the loader's env wrapper cannot pass NULL.
    EXPECT_EQ(undertow_env_current_eval(nullptr, 0, 1, xyz, uvw), ENV_ERROR);
}

TEST_F(Uniform, NullBuffersWithPointsAreErrorsButZeroPointsAreFine) {
    double xyz[3] = {0, 0, 0}, uvw[3];
    EXPECT_EQ(undertow_env_current_eval(env_, 0, 0, nullptr, nullptr), ENV_OK);
    EXPECT_EQ(undertow_env_current_eval(env_, 0, 1, nullptr, uvw), ENV_ERROR);
    EXPECT_NE(error().find("xyz is NULL"), std::string::npos) << error();
    EXPECT_EQ(undertow_env_current_eval(env_, 0, 1, xyz, nullptr), ENV_ERROR);
    EXPECT_NE(error().find("output buffer is NULL"), std::string::npos) << error();
}

TEST_F(Uniform, ANHugeEnoughToOverflowIsAnError) {
    double xyz[3] = {0, 0, 0}, uvw[3];
    EXPECT_EQ(undertow_env_current_eval(env_, 0, std::numeric_limits<size_t>::max() / 2, xyz, uvw),
              ENV_ERROR);
    EXPECT_NE(error().find("overflows"), std::string::npos) << error();
}

TEST_F(Uniform, NonFiniteTimeIsAnError) {
    double xyz[3] = {0, 0, 0}, uvw[3];
    EXPECT_EQ(undertow_env_current_eval(env_, kNaN, 1, xyz, uvw), ENV_ERROR);
    EXPECT_NE(error().find("time t is not finite"), std::string::npos) << error();
    EXPECT_EQ(undertow_env_current_eval(env_, kInf, 1, xyz, uvw), ENV_ERROR);
}

TEST_F(Uniform, NonFinitePointsAreDiscardedAndTheOthersEvaluated) {
    std::vector<double> xyz = {0, 0, -1, kNaN, 0, -1, 0, kInf, -1, 5, 5, -5};
    std::vector<double> uvw(xyz.size(), 99.0);
    EXPECT_EQ(undertow_env_current_eval(env_, 0, 4, xyz.data(), uvw.data()), ENV_DISCARD);
    EXPECT_NE(error().find("2 of 4 points"), std::string::npos) << error();
    EXPECT_NE(error().find("first at index 1"), std::string::npos) << error();
    EXPECT_EQ(uvw[0], 0.3);
    EXPECT_TRUE(std::isnan(uvw[3]) && std::isnan(uvw[4]) && std::isnan(uvw[5]));
    EXPECT_TRUE(std::isnan(uvw[6]));
    EXPECT_EQ(uvw[9], 0.3);
    EXPECT_EQ(uvw[11], 0.01);
}

TEST_F(Uniform, GradientIsZero) {
    double xyz[6] = {0, 0, -1, 3, 4, -5}, g[8];
    ASSERT_EQ(undertow_env_current_gradient(env_, 0, 2, xyz, g), ENV_OK);
    for (double x : g) EXPECT_EQ(x, 0.0);
}

TEST_F(Uniform, WavesAreNotOffered) {
    env_body_state b{};
    b.struct_size = sizeof(b);
    b.orientation[0] = 1;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(env_, 0, &b, w), ENV_ERROR);
    EXPECT_NE(error().find("no wave loads"), std::string::npos) << error();
}

TEST_F(Uniform, WaveEvalChecksItsArgumentsFirst) {
    env_body_state b{};
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(env_, 0, nullptr, w), ENV_ERROR);
    EXPECT_EQ(undertow_env_wave_eval(env_, 0, &b, w), ENV_ERROR);
    EXPECT_NE(error().find("struct_size"), std::string::npos) << error();
    b.struct_size = sizeof(b);
    EXPECT_EQ(undertow_env_wave_eval(env_, 0, &b, w), ENV_ERROR);
    EXPECT_NE(error().find("unit quaternion"), std::string::npos) << error();
}

TEST(UniformCreate, EmptyConfigIsAStillOcean) {
    undertow_env *env = nullptr;
    ASSERT_EQ(undertow_env_open("uniform", "{}", nullptr, &env), ENV_OK);
    double xyz[3] = {1, 1, -1}, uvw[3] = {9, 9, 9};
    ASSERT_EQ(undertow_env_current_eval(env, 0, 1, xyz, uvw), ENV_OK);
    EXPECT_EQ(uvw[0], 0.0);
    undertow_env_destroy(env);
}

TEST(UniformCreate, MalformedJsonUnknownKeyAndWrongTypeAreErrors) {
    struct Case {
        const char *config;
        const char *expect;
    } cases[] = {
        {"{\"velocity\": [1, 2", "not valid JSON"},
        {"{\"velocity\": [1, 2, 3], \"colour\": 1}", "'colour' is unknown"},
        {"{\"velocity\": \"fast\"}", "'velocity': expected an array of 3 numbers"},
        {"{\"velocity\": [1, 2, 1000]}", "out of range"},
        {"<plugin><velocity>1 2</velocity></plugin>", "'velocity'"},
    };
    for (const Case &c : cases) {
        undertow_env *env = nullptr;
        EXPECT_EQ(undertow_env_open("uniform", c.config, nullptr, &env), ENV_ERROR) << c.config;
        EXPECT_EQ(env, nullptr);
        std::string e = undertow_last_error(nullptr);
        EXPECT_NE(e.find(c.expect), std::string::npos) << c.config << " -> " << e;
    }
}

TEST(UniformCreate, SdfBlockConfiguresTheVelocity) {
    undertow_env *env = nullptr;
    ASSERT_EQ(undertow_env_open("uniform",
                                "<plugin name='u' filename='x'><velocity>0.1 0.2 0</velocity>"
                                "<update_rate>1</update_rate></plugin>",
                                nullptr, &env),
              ENV_OK)
        << undertow_last_error(nullptr);
    double xyz[3] = {0, 0, -1}, uvw[3];
    ASSERT_EQ(undertow_env_current_eval(env, 0, 1, xyz, uvw), ENV_OK);
    EXPECT_EQ(uvw[1], 0.2);
    undertow_env_destroy(env);
}

TEST(UniformCreate, HostLogReceivesNotes) {
    struct Sink {
        int calls = 0;
        std::string last;
    } sink;
    env_host_callbacks host{};
    host.struct_size = sizeof(host);
    host.user = &sink;
    host.log = [](void *user, env_status, const char *msg) {
        auto *s = static_cast<Sink *>(user);
        s->calls++;
        s->last = msg;
    };
    undertow_env *env = nullptr;
    ASSERT_EQ(
        undertow_env_open("uniform", "<plugin><update_rate>1</update_rate></plugin>", &host, &env),
        ENV_OK);
    EXPECT_EQ(sink.calls, 1);
    EXPECT_NE(sink.last.find("<update_rate>"), std::string::npos);
    undertow_env_destroy(env);
}

TEST_F(Uniform, TimesBeyondTheDefinedRangeAreErrors) {
    double xyz[3] = {0, 0, 0}, uvw[3];
    EXPECT_EQ(undertow_env_current_eval(env_, -2.4e307, 1, xyz, uvw), ENV_ERROR);
    EXPECT_NE(error().find("beyond +-1e15 s"), std::string::npos) << error();
    EXPECT_EQ(undertow_env_current_eval(env_, 9.9e14, 1, xyz, uvw), ENV_OK);
}
