// A host's view: dlopen the uniform plugin directly and run the handshake.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

#include "undertow/env.h"
#include "undertow/frames.h"
#include "undertow/loader.h"

namespace {

class Handshake : public ::testing::Test {
  protected:
    void SetUp() override {
        handle_ = dlopen(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", RTLD_NOW | RTLD_LOCAL);
        ASSERT_NE(handle_, nullptr) << dlerror();
        get_info_ = reinterpret_cast<env_get_info_TYPE>(dlsym(handle_, "env_get_info"));
        last_error_ = reinterpret_cast<env_last_error_TYPE>(dlsym(handle_, "env_last_error"));
        ASSERT_NE(get_info_, nullptr);
        ASSERT_NE(last_error_, nullptr);
    }
    void TearDown() override {
        if (handle_) dlclose(handle_);
    }
    env_status ask(uint32_t lo, uint32_t hi, env_plugin_info &info) {
        env_loader_info l{};
        l.struct_size = sizeof(l);
        l.min_version = lo;
        l.max_version = hi;
        info = env_plugin_info{};
        info.struct_size = sizeof(info);
        return get_info_(&l, &info);
    }
    void *handle_ = nullptr;
    env_get_info_TYPE get_info_ = nullptr;
    env_last_error_TYPE last_error_ = nullptr;
};

} // namespace

TEST_F(Handshake, AnswersNewestVersionInRange) {
    env_plugin_info info;
    ASSERT_EQ(ask(ENV_MAKE_VERSION(1, 0), ENV_MAKE_VERSION(1, 7), info), ENV_OK);
    EXPECT_EQ(info.version, ENV_INTERFACE_VERSION);
    EXPECT_STREQ(info.plugin_id, "undertow.uniform");
    EXPECT_TRUE(info.capabilities & ENV_CAP_CURRENTS);
    EXPECT_FALSE(info.capabilities & ENV_CAP_WAVES);
    EXPECT_TRUE(info.capabilities & ENV_CAP_CURRENT_GRADIENT);
}

TEST_F(Handshake, AnOlderHostGetsTheOlderInterfaceWithoutNewCapabilities) {
    env_plugin_info info;
    ASSERT_EQ(ask(ENV_MAKE_VERSION(1, 0), ENV_MAKE_VERSION(1, 0), info), ENV_OK);
    EXPECT_EQ(info.version, ENV_MAKE_VERSION(1, 0));
    EXPECT_FALSE(info.capabilities & ENV_CAP_CURRENT_GRADIENT);
}

TEST_F(Handshake, RefusesRangesItCannotServe) {
    env_plugin_info info;
    EXPECT_EQ(ask(ENV_MAKE_VERSION(2, 0), ENV_MAKE_VERSION(3, 0), info), ENV_ERROR);
    EXPECT_NE(std::string(last_error_(nullptr)).find("outside the offered range"),
              std::string::npos);
    EXPECT_EQ(ask(ENV_MAKE_VERSION(0, 1), ENV_MAKE_VERSION(0, 9), info), ENV_ERROR);
    EXPECT_EQ(ask(ENV_MAKE_VERSION(1, 5), ENV_MAKE_VERSION(1, 9), info), ENV_ERROR);
    EXPECT_EQ(ask(ENV_MAKE_VERSION(1, 1), ENV_MAKE_VERSION(1, 0), info), ENV_ERROR);
}

TEST_F(Handshake, RejectsNullAndShortStructs) {
    env_plugin_info info{};
    info.struct_size = sizeof(info);
    EXPECT_EQ(get_info_(nullptr, &info), ENV_ERROR);
    env_loader_info l{};
    l.struct_size = sizeof(l);
    l.min_version = ENV_MAKE_VERSION(1, 0);
    l.max_version = ENV_INTERFACE_VERSION;
    EXPECT_EQ(get_info_(&l, nullptr), ENV_ERROR);
    info.struct_size = 4;
    EXPECT_EQ(get_info_(&l, &info), ENV_ERROR);
    EXPECT_NE(std::string(last_error_(nullptr)).find("too small"), std::string::npos);
}

// An older host with a shorter env_plugin_info gets exactly its prefix.
TEST_F(Handshake, WritesNoMoreThanTheCallerStructSize) {
    struct Short {
        uint32_t struct_size, version, capabilities, reserved0;
        const char *plugin_id;
        const char *sentinel_a;
        const char *sentinel_b;
        const char *guard;
    } s{};
    s.struct_size = static_cast<uint32_t>(offsetof(env_plugin_info, plugin_version));
    s.guard = "untouched";
    s.sentinel_a = "keep";
    env_loader_info l{};
    l.struct_size = sizeof(l);
    l.min_version = ENV_MAKE_VERSION(1, 0);
    l.max_version = ENV_INTERFACE_VERSION;
    ASSERT_EQ(get_info_(&l, reinterpret_cast<env_plugin_info *>(&s)), ENV_OK);
    EXPECT_STREQ(s.plugin_id, "undertow.uniform");
    EXPECT_STREQ(s.sentinel_a, "keep");
    EXPECT_STREQ(s.guard, "untouched");
}

TEST(HeaderLayout, StructsStartWithTheirSizeAndHaveFixedLayouts) {
    EXPECT_EQ(offsetof(env_loader_info, struct_size), 0u);
    EXPECT_EQ(offsetof(env_plugin_info, struct_size), 0u);
    EXPECT_EQ(offsetof(env_host_callbacks, struct_size), 0u);
    EXPECT_EQ(offsetof(env_body_state, struct_size), 0u);
    EXPECT_EQ(sizeof(env_loader_info), 24u);
    EXPECT_EQ(sizeof(env_plugin_info), 40u);
    EXPECT_EQ(sizeof(env_host_callbacks), 24u);
    EXPECT_EQ(sizeof(env_body_state), 8u + 13u * 8u);
    EXPECT_EQ(offsetof(env_body_state, position), 8u);
    EXPECT_EQ(offsetof(env_body_state, orientation), 32u);
    EXPECT_EQ(offsetof(env_body_state, linear_velocity), 64u);
    EXPECT_EQ(offsetof(env_body_state, angular_velocity), 88u);
    EXPECT_EQ(sizeof(env_wave_condition), 40u);
    EXPECT_EQ(offsetof(env_wave_condition, omega), 8u);
    EXPECT_EQ(offsetof(env_wave_condition, heading), 16u);
    EXPECT_EQ(offsetof(env_wave_condition, speed), 24u);
    EXPECT_EQ(offsetof(env_wave_condition, submergence), 32u);
}
