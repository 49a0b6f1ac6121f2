#include <gtest/gtest.h>

#include <cmath>

#include "undertow/currents/time_utc.hpp"

using namespace undertow::currents;

TEST(TimeUtc, Iso8601) {
    EXPECT_EQ(*parse_iso8601_utc("1970-01-01T00:00:00Z"), 0.0);
    EXPECT_EQ(*parse_iso8601_utc("2000-12-31"), 978220800.0);
    EXPECT_EQ(*parse_iso8601_utc("2024-10-28T03:00:00Z"), 1730084400.0);
    EXPECT_EQ(*parse_iso8601_utc("2024-10-28 05:00:00+02:00"), 1730084400.0);
    EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2024-10-28T03:00:00.25Z"), 1730084400.25);
    EXPECT_FALSE(parse_iso8601_utc("yesterday"));
    EXPECT_FALSE(parse_iso8601_utc("2024-13-01"));
    EXPECT_FALSE(parse_iso8601_utc("2024-02-30")); // not a calendar day
    EXPECT_EQ(*parse_iso8601_utc("2024-02-29"), 1709164800.0);
    EXPECT_EQ(format_iso8601_utc(1730084400.0), "2024-10-28T03:00:00Z");
}

TEST(TimeUtc, CfUnits) {
    auto u = parse_cf_time_unit("days since 2000-12-31 00:00:00");
    ASSERT_TRUE(u);
    EXPECT_EQ(u->seconds_per_unit, 86400.0);
    EXPECT_EQ(u->reference_unix_s, 978220800.0);
    auto s = parse_cf_time_unit("seconds since 1970-01-01");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->reference_unix_s, 0.0);
    EXPECT_TRUE(parse_cf_time_unit("hours since 1900-01-01 00:00:00.0 0:00"));
    EXPECT_FALSE(parse_cf_time_unit("fortnights since 2000-01-01"));
    EXPECT_FALSE(parse_cf_time_unit("m/s"));
}

TEST(TimeUtc, AbsurdInstantsDoNotOverflow) {
    // Found by fuzz_files: a NetCDF time of -1.5e100 s reached the formatter.
    EXPECT_EQ(format_iso8601_utc(-1.53791e100), "(time out of range)");
    EXPECT_EQ(format_iso8601_utc(NAN), "(time out of range)");
}
