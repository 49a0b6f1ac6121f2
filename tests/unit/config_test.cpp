#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>

#include "undertow/sdk/config.hpp"
#include "undertow/sdk/error.hpp"

using undertow::Config;
using undertow::Error;

namespace {

std::string error_of(const std::function<void()> &fn) {
    try {
        fn();
    } catch (const Error &e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Config, EmptyObjectGivesDefaults) {
    Config c = Config::parse("{}");
    EXPECT_EQ(c.number("a", 2.5, 0, 10), 2.5);
    EXPECT_EQ(c.integer("n", 7, 0, 10), 7);
    EXPECT_TRUE(c.boolean("b", true));
    EXPECT_EQ(c.choice("mode", "smooth", {"smooth", "step"}), "smooth");
    c.check_all_keys_used();
}

TEST(Config, MalformedJsonNamesTheProblem) {
    std::string e = error_of([] { Config::parse("{\"a\": 1,"); });
    EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
    e = error_of([] { Config::parse("[1, 2]"); });
    EXPECT_NE(e.find("must be a JSON object"), std::string::npos) << e;
}

TEST(Config, UnknownKeyIsNamed) {
    Config c = Config::parse(R"({"velocity": [1, 2, 3], "velocty": 4})");
    c.numbers("velocity", {0, 0, 0}, 3, -10, 10);
    std::string e = error_of([&] { c.check_all_keys_used(); });
    EXPECT_NE(e.find("'velocty' is unknown"), std::string::npos) << e;
}

TEST(Config, UnknownNestedKeyIsNamedWithItsPath) {
    Config c = Config::parse(R"({"noise": {"enabled": true, "cap": 2}})");
    c.child("noise").boolean("enabled", false);
    std::string e = error_of([&] { c.check_all_keys_used(); });
    EXPECT_NE(e.find("'noise.cap' is unknown"), std::string::npos) << e;
}

TEST(Config, WrongTypeIsNamed) {
    Config c = Config::parse(R"({"layers": "ten"})");
    std::string e = error_of([&] { c.integer("layers", 10, 1, 100); });
    EXPECT_NE(e.find("'layers'"), std::string::npos) << e;
    EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
}

TEST(Config, OutOfRangeIsNamed) {
    Config c = Config::parse(R"({"layers": 0, "scale": -1, "v": [1, 2, 1e9]})");
    std::string e = error_of([&] { c.integer("layers", 10, 1, 100); });
    EXPECT_NE(e.find("'layers': 0 is out of range [1, 100]"), std::string::npos) << e;
    e = error_of([&] { c.number("scale", 1, 0, 10); });
    EXPECT_NE(e.find("'scale'"), std::string::npos) << e;
    e = error_of([&] { c.numbers("v", {}, 3, -100, 100); });
    EXPECT_NE(e.find("element 2"), std::string::npos) << e;
}

TEST(Config, IntervalAcceptsPairOrNumberAndRejectsInverted) {
    Config c = Config::parse(R"({"a": [1, 3], "b": 2, "c": [5, 1]})");
    EXPECT_EQ(c.interval("a", {0, 0}, 0, 10), std::make_pair(1.0, 3.0));
    EXPECT_EQ(c.interval("b", {0, 0}, 0, 10), std::make_pair(2.0, 2.0));
    EXPECT_EQ(c.interval("d", {4, 6}, 0, 10), std::make_pair(4.0, 6.0));
    std::string e = error_of([&] { c.interval("c", {0, 0}, 0, 10); });
    EXPECT_NE(e.find("exceeds upper bound"), std::string::npos) << e;
}

TEST(Config, ChoiceListsTheAllowedValues) {
    Config c = Config::parse(R"({"mode": "jumpy"})");
    std::string e = error_of([&] { c.choice("mode", "smooth", {"smooth", "step"}); });
    EXPECT_NE(e.find("\"jumpy\" is not one of \"smooth\", \"step\""), std::string::npos) << e;
}

TEST(Config, IntegerRejectsFractionsAndHugeValues) {
    Config c = Config::parse(R"({"a": 2.5, "b": 18446744073709551615, "c": 4.0})");
    EXPECT_NE(error_of([&] { c.integer("a", 0, 0, 10); }).find("expected an integer"),
              std::string::npos);
    EXPECT_NE(error_of([&] { c.integer("b", 0, 0, 10); }).find("out of range"), std::string::npos);
    EXPECT_EQ(c.integer("c", 0, 0, 10), 4);
}

TEST(Config, ListsOfObjectsAreCheckedElementByElement) {
    Config c = Config::parse(R"({"sources": [{"type": "a", "w": 1}, {"type": "b", "colour": 2}]})");
    std::vector<Config> l = c.list("sources");
    ASSERT_EQ(l.size(), 2u);
    for (const Config &e : l) e.text("type", "");
    l[0].number("w", 0, 0, 10);
    std::string e = error_of([&] { c.check_all_keys_used(); });
    EXPECT_NE(e.find("'sources[1].colour' is unknown"), std::string::npos) << e;
    EXPECT_NE(error_of([&] { Config::parse(R"({"s": [1]})").list("s"); }).find("not an object"),
              std::string::npos);
}

TEST(Config, NumberBeyondDoubleIsAJsonErrorNotACrash) {
    // Found by fuzz_sdf: nlohmann throws out_of_range, not parse_error, here.
    std::string e = error_of([] { Config::parse("2E44444444440000140789531200"); });
    EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
    e = error_of([] { Config::parse(R"({"seed": 1e999})"); });
    EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
}

// Issue 18 item 22: an unsigned number beyond int64 was read as a signed
// one and reported as "-1".
TEST(Config, AnUnsignedNumberIsReportedAsWritten) {
    Config c = Config::parse(R"({"seed": 18446744073709551615, "small": 9223372036854775807})");
    std::string e = error_of([&] { c.integer("seed", 1, 0, INT64_MAX); });
    EXPECT_NE(e.find("18446744073709551615 is out of range"), std::string::npos) << e;
    EXPECT_EQ(c.integer("small", 1, 0, INT64_MAX), INT64_MAX);
}

// Issue 25, item 15: the door's checks ran as the JSON library's parse
// callback, which is quadratic in an array's length: 10^6 sources parsed
// for minutes before their limit was looked at. The cost must grow with the
// text, not its square (CPU time of 4x the sources against 1x; linear gives
// about 4, the callback parser gave 16).
TEST(Config, ParsingALongArrayCostsInProportionToItsLength) {
    auto cpu_seconds_to_parse = [](int n) {
        std::string text = R"({"sources": [)";
        for (int i = 0; i < n; ++i)
            text += i ? R"(, {"type": "uniform"})" : R"({"type": "uniform"})";
        text += "]}";
        const std::clock_t start = std::clock();
        const undertow::Config c = undertow::Config::parse(text);
        EXPECT_EQ(c.list("sources").size(), static_cast<size_t>(n));
        return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    };
    cpu_seconds_to_parse(1000); // warm up the allocator
    const double one = cpu_seconds_to_parse(50000), four = cpu_seconds_to_parse(200000);
    EXPECT_LT(four / std::max(one, 1e-4), 8.0) << one << " s, then " << four << " s";
}
