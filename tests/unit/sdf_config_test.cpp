#include <gtest/gtest.h>

#include "undertow/sdk/config.hpp"
#include "undertow/sdk/error.hpp"

using undertow::Config;

// The block of the seed report's Figure 11, as UUV Simulator world files have it.
static const char *kSeedBlock = R"(
<plugin name="variable_current_plugin" filename="libuuv_underwater_variable_current_plugin.so">
  <current_obj>
    <name>x300</name>
    <link_name>x300/base_link</link_name>
    <flow_velocity_topic>x300/current_velocity</flow_velocity_topic>
  </current_obj>
  <update_rate>1</update_rate>
</plugin>)";

TEST(SdfConfig, SeedBlockIsAcceptedAndHostKeysAreNoted) {
    Config c = Config::parse(kSeedBlock);
    EXPECT_TRUE(c.raw().empty());
    ASSERT_EQ(c.notes().size(), 2u);
    EXPECT_NE(c.notes()[0].find("<current_obj>"), std::string::npos);
    c.check_all_keys_used();
}

TEST(SdfConfig, ElementsBecomeTypedValues) {
    Config c = Config::parse(R"(<plugin name="p" filename="f">
        <seed>42</seed><velocity_scale>2.5</velocity_scale>
        <time_evolution>step</time_evolution>
        <domain_m>-500 500 -500 500</domain_m>
        <noise><enabled>true</enabled></noise>
      </plugin>)");
    EXPECT_EQ(c.integer("seed", 0, 0, 1000), 42);
    EXPECT_EQ(c.number("velocity_scale", 1, 0, 10), 2.5);
    EXPECT_EQ(c.text("time_evolution", ""), "step");
    EXPECT_EQ(c.numbers("domain_m", {}, 4, -1e6, 1e6), (std::vector<double>{-500, 500, -500, 500}));
    EXPECT_TRUE(c.child("noise").boolean("enabled", false));
    c.check_all_keys_used();
}

TEST(SdfConfig, MalformedXmlAndWrongRootAreErrors) {
    EXPECT_THROW(Config::parse("<plugin><seed>1</plugin>"), undertow::Error);
    try {
        Config::parse("<world/>");
        FAIL();
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("one <plugin> element"), std::string::npos);
    }
}

// Issue 18 item 19: a second root element was dropped without a word.
TEST(SdfConfig, ASecondRootIsAnError) {
    try {
        Config::parse("<plugin><seed>1</seed></plugin><plugin><seed>2</seed></plugin>");
        FAIL() << "a second <plugin> was accepted";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("a second <plugin> follows it"), std::string::npos)
            << e.what();
    }
}

TEST(SdfConfig, UnknownElementIsNamed) {
    Config c = Config::parse("<plugin><vortex_count>3</vortex_count></plugin>");
    try {
        c.check_all_keys_used();
        FAIL();
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("'vortex_count' is unknown"), std::string::npos);
    }
}
