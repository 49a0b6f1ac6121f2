// Joining a record with the held-out file a user gives: the parts, the
// clock, and the records that must not be joined.
#include <gtest/gtest.h>

#include <cmath>

#include "records/heldout_join.hpp"
#include "undertow/sdk/error.hpp"
#include "waves/wave_error.hpp"

using namespace undertow::diagnose;

namespace {

CurrentRecord record(const std::string &file, size_t n, double epoch, double t0) {
    CurrentRecord r;
    r.file = file;
    r.epoch_unix_s = epoch;
    r.has_epoch = true;
    r.lat_deg = 37.9, r.has_latitude = true;
    for (size_t i = 0; i < n; ++i) {
        r.t.push_back(t0 + 600.0 * static_cast<double>(i));
        r.x.push_back(0), r.y.push_back(0), r.z.push_back(-5);
        r.u.push_back(0.1 * static_cast<double>(i)), r.v.push_back(-0.05);
    }
    return r;
}

std::string refusal(const CurrentRecord &a, const CurrentRecord &b) {
    try {
        join_heldout(a, b);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(HeldoutJoin, TheHeldOutFileFollowsOnTheFittedFilesClock) {
    // The held-out file counts from an hour after the fitted one's epoch.
    const CurrentRecord fit = record("fit.csv", 30, 1.0e9, 0),
                        held = record("held.csv", 12, 1.0e9 + 3600, 0);
    const JoinedCurrentRecord j = join_heldout(fit, held);
    EXPECT_EQ(j.training, 30u);
    ASSERT_EQ(j.rec.size(), 42u);
    EXPECT_EQ(j.rec.t[30], 3600.0);
    EXPECT_EQ(j.rec.t[41], 3600.0 + 11 * 600.0);
    EXPECT_EQ(j.rec.u[31], held.u[1]);
    EXPECT_EQ(j.rec.z.size(), 42u);
    EXPECT_EQ(j.rec.file, "fit.csv");
}

TEST(HeldoutJoin, RecordsThatCannotBeOneAreRefusedNamingBothFiles) {
    const CurrentRecord fit = record("fit.json", 30, 1.0e9, 0);
    CurrentRecord elsewhere = record("other.json", 12, 1.0e9, 0);
    elsewhere.lat_deg = 40.1;
    EXPECT_NE(refusal(fit, elsewhere).find("latitudes"), std::string::npos);
    EXPECT_NE(refusal(fit, elsewhere).find("fit.json"), std::string::npos);
    EXPECT_NE(refusal(fit, elsewhere).find("other.json"), std::string::npos);
    CurrentRecord no_clock = record("plain.csv", 12, 0, 0);
    no_clock.has_epoch = false;
    EXPECT_NE(refusal(fit, no_clock).find("one clock"), std::string::npos);
    CurrentRecord stated = record("stated.csv", 12, 1.0e9, 0);
    stated.u_std.assign(12, 0.01), stated.v_std.assign(12, 0.01);
    EXPECT_NE(refusal(fit, stated).find("standard deviation"), std::string::npos);
    EXPECT_NE(refusal(fit, record("empty.csv", 0, 1.0e9, 0)).find("no measurement"),
              std::string::npos);
}

TEST(HeldoutJoin, WaveRowsOfTheHeldOutFileAreTheHeldOutPart) {
    WaveRecord fit, held;
    fit.file = "tank_a.csv", held.file = "tank_b.csv";
    for (int i = 0; i < 4; ++i) {
        WaveMeasurement m;
        m.omega = 0.5 + 0.25 * i;
        fit.rows.push_back(m);
        if (i < 2) held.rows.push_back(m);
    }
    const WaveRecord j = join_heldout(fit, held);
    ASSERT_EQ(j.rows.size(), 6u);
    // The split is the files', whatever fraction or seed is asked.
    const std::vector<char> train = split_wave_rows(j, 0.5, 7);
    for (size_t r = 0; r < 6; ++r) EXPECT_EQ(train[r], r < 4 ? 1 : 0) << r;

    WaveRecord database = held;
    database.computed = true;
    EXPECT_THROW(join_heldout(fit, database), undertow::Error);
    WaveRecord series = held;
    series.time_series = true;
    EXPECT_THROW(join_heldout(fit, series), undertow::Error);
}
