#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "undertow/currents/station_series.hpp"
#include "undertow/currents/tidal_current.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"

using namespace undertow::currents;

TEST(Tides, ConstituentPeriodsMatchTheTables) {
    // physics.md section 2, hours.
    const std::pair<const char *, double> periods[] = {
        {"M2", 12.4206012}, {"S2", 12.0},       {"N2", 12.6583475}, {"K2", 11.9672361},
        {"K1", 23.9344721}, {"O1", 25.8193417}, {"P1", 24.0658877}, {"Q1", 26.8683505},
        {"M4", 6.2103006},  {"MS4", 6.1033393}, {"M6", 4.1402004}};
    for (const auto &[name, hours] : periods) {
        const Constituent *c = find_constituent(name);
        ASSERT_NE(c, nullptr) << name;
        EXPECT_NEAR(360.0 / c->speed_deg_per_hour, hours, 2e-5) << name;
    }
    EXPECT_EQ(find_constituent("X9"), nullptr);
}

TEST(Tides, CompoundAndShallowWaterSpeedsMatchTheTables) {
    // NOAA CO-OPS harmonic constituent speeds, degrees per hour.
    const std::pair<const char *, double> speeds[] = {
        {"MK3", 44.0251729},  {"2MK3", 42.9271398}, {"SN4", 58.4397295},  {"MK4", 59.0662415},
        {"S6", 90.0},         {"2MS6", 87.9682084}, {"2MN6", 86.4079380}, {"M8", 115.9364166},
        {"LDA2", 29.4556253}, {"EPS2", 27.4238337}, {"R2", 30.0410667},   {"MSN2", 30.5443747}};
    for (const auto &[name, speed] : speeds) {
        const Constituent *c = find_constituent(name);
        ASSERT_NE(c, nullptr) << name;
        EXPECT_NEAR(c->speed_deg_per_hour, speed, 2e-6) << name;
    }
}

TEST(Tides, AstronomicalArgumentAdvancesAtTheConstituentSpeed) {
    const double t0 = *parse_iso8601_utc("2017-01-01T00:00:00Z");
    for (const char *name : {"M2", "K1", "O1", "S2", "N2"}) {
        const Constituent *c = find_constituent(name);
        double v0 = astronomical_argument_deg(*c, t0),
               v1 = astronomical_argument_deg(*c, t0 + 3600.0);
        double d = std::fmod(v1 - v0 + 720.0, 360.0);
        EXPECT_NEAR(d, std::fmod(c->speed_deg_per_hour, 360.0), 1e-6) << name;
    }
    // S2's argument is 2T, twice the mean Sun's hour angle: 0 deg at 00:00 and 12:00 UTC.
    const Constituent *s2 = find_constituent("S2");
    EXPECT_NEAR(std::fmod(astronomical_argument_deg(*s2, t0) + 1e-9, 360.0), 0.0, 1e-6);
    // Nodal factors stay in their known bands.
    double f, u;
    nodal_correction(*find_constituent("K1"), t0, f, u);
    EXPECT_GT(f, 0.88);
    EXPECT_LT(f, 1.12);
    nodal_correction(*find_constituent("M2"), t0, f, u);
    EXPECT_NEAR(f, 1.0, 0.04);
    EXPECT_LT(std::fabs(u), 2.2);
}

TEST(Tides, EllipseAndAxesAgree) {
    const Constituent *m2 = find_constituent("M2");
    TidalComponent k = from_ellipse(m2, 0.8, 0.2, 30.0, 45.0);
    TideParams p;
    p.components = {k};
    TidalCurrent tide(p);
    // Sweep one period: the vector's largest length is the major axis along 30 deg.
    double best = 0, best_dir = 0, smallest = 1e9;
    for (int i = 0; i < 2000; ++i) {
        double u, v;
        tide.at(i * 12.4206012 * 3600 / 2000, u, v);
        const double s = std::hypot(u, v);
        if (s > best) best = s, best_dir = std::atan2(v, u) * 180 / M_PI;
        smallest = std::min(smallest, s);
    }
    EXPECT_NEAR(best, 0.8, 1e-3);
    EXPECT_NEAR(std::fmod(best_dir + 360, 180), 30.0, 0.5);
    EXPECT_NEAR(smallest, 0.2, 1e-3);
}

// A tide built from known constituents is recovered by a least-squares fit
// (mean plus cos/sin per constituent) to its own output.
TEST(Tides, LeastSquaresRecoversKnownConstituents) {
    const char *names[] = {"M2", "S2", "N2", "K1", "O1", "M4"};
    const double amp[] = {0.9, 0.3, 0.18, 0.25, 0.15, 0.04}, pha[] = {40, 75, 20, 200, 170, 300};
    TideParams p;
    p.mean_u = 0.05;
    for (int i = 0; i < 6; ++i)
        p.components.push_back(
            {find_constituent(names[i]), amp[i], pha[i], 0.5 * amp[i], pha[i] + 90});
    TidalCurrent tide(p);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> jitter(-600, 600);
    const int n = 1500;
    Eigen::MatrixXd A(n, 13);
    Eigen::VectorXd b(n);
    for (int r = 0; r < n; ++r) {
        const double t = r * 1200.0 + jitter(rng); // 20 min, irregular, ~21 days
        double u, v;
        tide.at(t, u, v);
        A(r, 0) = 1;
        for (int i = 0; i < 6; ++i) {
            const double w = find_constituent(names[i])->speed_deg_per_hour * M_PI / 180 / 3600;
            A(r, 1 + 2 * i) = std::cos(w * t);
            A(r, 2 + 2 * i) = std::sin(w * t);
        }
        b(r) = u;
    }
    Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    EXPECT_NEAR(x(0), 0.05, 1e-9);
    for (int i = 0; i < 6; ++i) {
        const double a = std::hypot(x(1 + 2 * i), x(2 + 2 * i));
        const double ph = std::fmod(std::atan2(x(2 + 2 * i), x(1 + 2 * i)) * 180 / M_PI + 360, 360);
        EXPECT_NEAR(a, amp[i], 1e-9) << names[i];
        EXPECT_NEAR(ph, pha[i], 1e-6) << names[i];
    }
}

TEST(Tides, UtcPhasesIncludeNodalFactors) {
    TideParams p;
    p.utc_phases = true;
    p.epoch_unix_s = *parse_iso8601_utc("2026-06-01T00:00:00Z");
    p.components = {{find_constituent("K1"), 1.0, 0.0, 0.0, 0.0}};
    TidalCurrent tide(p);
    double f, un;
    nodal_correction(*find_constituent("K1"), p.epoch_unix_s, f, un);
    double u, v;
    tide.at(0.0, u, v);
    const double V = astronomical_argument_deg(*find_constituent("K1"), p.epoch_unix_s);
    EXPECT_NEAR(u, f * std::cos((V + un) * M_PI / 180), 1e-12);
}

TEST(DepthProfiles, LogAndPowerLaws) {
    DepthProfile log;
    log.kind = DepthProfile::Kind::Log;
    log.water_depth_m = 20;
    log.reference_depth_m = 0;
    EXPECT_NEAR(log.factor(0), 1.0, 1e-12);
    EXPECT_LT(log.factor(19), log.factor(10));
    EXPECT_LT(log.factor(21), 0.0); // below the sea floor
    DepthProfile pw;
    pw.kind = DepthProfile::Kind::Power;
    pw.water_depth_m = 20;
    pw.reference_depth_m = 10;
    EXPECT_NEAR(pw.factor(10), 1.0, 1e-12);
    EXPECT_NEAR(pw.factor(0), std::pow(2.0, 1.0 / 7.0), 1e-12);
}

TEST(Station, NoaaJsonGivesEastAndNorthVelocity) {
    StationRecord r = read_noaa_station_json(UNDERTOW_DATA_DIR "/noaa_s08010_adcp.json");
    EXPECT_EQ(r.id, "s08010");
    EXPECT_NEAR(r.lat_deg, 37.9162, 1e-9);
    ASSERT_GT(r.unix_s.size(), 18000u);
    // First sample: 67.3 cm/s towards 358 deg true.
    EXPECT_EQ(r.unix_s[0], 1478606640.0);
    EXPECT_NEAR(r.north_m_s[0], 0.673 * std::cos(358 * M_PI / 180), 1e-12);
    EXPECT_NEAR(r.east_m_s[0], 0.673 * std::sin(358 * M_PI / 180), 1e-12);
    double mean = 0;
    for (size_t i = 0; i < r.unix_s.size(); ++i) mean += std::hypot(r.east_m_s[i], r.north_m_s[i]);
    EXPECT_NEAR(mean / static_cast<double>(r.unix_s.size()), 0.48, 0.02); // shared/data/README.md
}

TEST(Station, ACoordinateThatIsNotANumberIsRefused) {
    // Issue 25, item 15: atof read a latitude of "north" as 0.
    const std::string path = testing::TempDir() + "undertow_station_lat.json";
    for (const char *lat : {R"("north")", R"("91.5")", R"("37.9x")"}) {
        std::ofstream(path)
            << R"({"metadata": {"id": "x", "lat": )" << lat
            << R"(, "lon": "-122.4"}, "s": {"0": 10, "600000": 12}, "d": {"0": 90, "600000": 91}})";
        try {
            read_noaa_station_json(path);
            ADD_FAILURE() << "accepted lat " << lat;
        } catch (const undertow::Error &e) {
            EXPECT_NE(std::string(e.what()).find("metadata lat"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    std::ofstream(path)
        << R"({"metadata": {"lat": 37.5, "lon": "-122.4"}, "s": {"0": 10, "600000": 12}, "d": {"0": 90, "600000": 91}})";
    EXPECT_NEAR(read_noaa_station_json(path).lat_deg, 37.5, 1e-12);
    std::remove(path.c_str());
}

TEST(Station, InterpolatesAndRefusesLongGaps) {
    StationRecord r;
    r.unix_s = {0, 600, 10000};
    r.east_m_s = {0, 1, 1};
    r.north_m_s = {0, 0, 0};
    StationOptions o;
    o.max_gap_s = 3600;
    StationCurrent s(r, o);
    double p[3] = {0, 0, -1}, uvw[3];
    uint8_t ok;
    s.eval(300, p, uvw, std::span<uint8_t>(&ok, 1));
    EXPECT_TRUE(ok);
    EXPECT_NEAR(uvw[0], 0.5, 1e-12);
    s.eval(5000, p, uvw, std::span<uint8_t>(&ok, 1));
    EXPECT_FALSE(ok);
    s.eval(-1, p, uvw, std::span<uint8_t>(&ok, 1));
    EXPECT_FALSE(ok);
}

TEST(Station, MalformedFilesAreNamedErrors) {
    const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                             "/undertow_bad_station.json";
    for (const char *body : {"{\"s\": {\"1\": 2", "[1,2]", "{\"s\": {\"abc\": 1}, \"d\": {}}",
                             "{\"s\": {}, \"d\": {}}"}) {
        FILE *f = std::fopen(path.c_str(), "w");
        std::fputs(body, f);
        std::fclose(f);
        try {
            read_noaa_station_json(path);
            FAIL() << body;
        } catch (const undertow::Error &e) {
            EXPECT_NE(std::string(e.what()).find("undertow_bad_station.json"), std::string::npos)
                << e.what();
        }
    }
}

// Issue 18 item 19: "1000" and "1000.0" are one time; one of the two samples
// was kept without a word.
TEST(Station, ATimeWrittenTwiceIsAnError) {
    const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                             "/undertow_twice_station.json";
    FILE *f = std::fopen(path.c_str(), "w");
    std::fputs(R"({"s": {"1000": 10, "1000.0": 20, "2000": 30},)"
               R"( "d": {"1000": 0, "1000.0": 90, "2000": 0}})",
               f);
    std::fclose(f);
    try {
        read_noaa_station_json(path);
        FAIL() << "a time given twice was accepted";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("\"1000\" and \"1000.0\" are the same time"),
                  std::string::npos)
            << e.what();
    }
    std::remove(path.c_str());
}
