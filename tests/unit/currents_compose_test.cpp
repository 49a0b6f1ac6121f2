#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "currents_config.hpp"
#include "undertow/sdk/plugin.hpp"

using namespace undertow::currents;

namespace {

std::vector<double> run(const std::string &json, double t, const std::vector<double> &xyz,
                        std::vector<uint8_t> *valid_out = nullptr) {
    undertow::Config c = undertow::Config::parse(json);
    BuiltModel m = build_currents(c);
    c.check_all_keys_used();
    std::vector<double> uvw(xyz.size());
    std::vector<uint8_t> valid(xyz.size() / 3);
    m.current->eval(t, xyz, uvw, valid);
    if (valid_out) *valid_out = valid;
    return uvw;
}

} // namespace

TEST(Compose, IsLinear) {
    const std::vector<double> xyz = {10, 20, -3, -400, 300, -25, 900, -900, -80};
    const std::string vortex = R"({"type": "vortex", "config": {"seed": 3}})";
    const std::string tide =
        R"({"type": "tide", "mean": [0.1, -0.05], "constituents": [{"name": "M2", "u": [0.5, 30], "v": [0.2, 120]}]})";
    const std::string noise = R"({"type": "noise", "sigma_m_s": 0.04, "seed": 9})";
    auto a = run("{\"sources\": [" + vortex + "]}", 500, xyz);
    auto b = run("{\"sources\": [" + tide + "]}", 500, xyz);
    auto c = run("{\"sources\": [" + noise + "]}", 500, xyz);
    auto sum = run("{\"sources\": [" + vortex + "," + tide + "," + noise + "]}", 500, xyz);
    for (size_t i = 0; i < xyz.size(); ++i) EXPECT_NEAR(sum[i], a[i] + b[i] + c[i], 1e-15);
    auto half =
        run(R"({"sources": [{"type": "vortex", "weight": 0.5, "config": {"seed": 3}}]})", 500, xyz);
    for (size_t i = 0; i < xyz.size(); ++i) EXPECT_NEAR(half[i], 0.5 * a[i], 1e-15);
}

TEST(Compose, RegionsAndTimeWindows) {
    const std::vector<double> xyz = {0, 0, -1, 150, 0, -1, 500, 0, -1};
    const std::string cfg = R"({"sources": [{"type": "uniform", "velocity": [1, 0, 0],
        "region": {"x_m": [-200, 200], "taper_m": 100}, "time_window_s": [0, 100], "ramp_s": 10}]})";
    auto u = run(cfg, 50, xyz);
    EXPECT_EQ(u[0], 1.0);
    EXPECT_GT(u[3], 0.0);
    EXPECT_LT(u[3], 1.0); // in the taper
    EXPECT_EQ(u[6], 0.0); // outside
    EXPECT_EQ(run(cfg, 200, xyz)[0], 0.0);
    EXPECT_NEAR(run(cfg, 5, xyz)[0], 0.5, 1e-12); // half-way up the ramp
}

TEST(Compose, GridWithVortexDetailAndFallbackOverLand) {
    const std::string grid =
        std::string(R"({"type": "grid", "file": ")") + UNDERTOW_DATA_DIR +
        R"(/rtofs_global_wa_coast.nc", "masked": "fallback", "fallback": {"type": "uniform", "velocity": [0, 0, 0]}})";
    std::vector<uint8_t> valid;
    auto u = run(
        std::string(
            R"({"epoch": "2024-10-28T03:00:00Z", "origin": {"lat_deg": 48.0, "lon_deg": -125.5}, "sources": [)") +
            grid + R"(, {"type": "vortex", "weight": 0.3, "config": {"seed": 2}}]})",
        3600, {0, 0, -2, 110000, 183000, -2}, &valid);
    EXPECT_TRUE(valid[0]);
    EXPECT_TRUE(valid[1]); // land, but the fallback answers
    EXPECT_TRUE(std::isfinite(u[0]));
}

// The closed forms: u(h) = u_r ln(h/z0)/ln(h_r/z0) and u_r (h/h_r)^α, h the
// height above the sea floor; nothing below it; the surface's value above.
TEST(Compose, ABoundaryLayerIsTheLogOrPowerLawOfHeightAboveTheSeaFloor) {
    const std::vector<double> xyz = {0, 0, -4, 0, 0, -12, 0, 0, -19.9, 0, 0, -25, 0, 0, 2};
    std::vector<uint8_t> valid;
    const auto log = run(R"({"sources": [{"type": "boundary_layer", "velocity": [0.3, -0.1],
        "depth_profile": {"type": "log", "water_depth_m": 20, "reference_depth_m": 4,
                          "roughness_m": 0.01}}]})",
                         0, xyz, &valid);
    const double h[] = {16, 8, 0.1, 0, 20};
    for (int q : {0, 1, 2, 4}) {
        const double f = std::log(h[q] / 0.01) / std::log(16 / 0.01);
        EXPECT_EQ(valid[q], 1);
        EXPECT_NEAR(log[3 * q], 0.3 * f, 1e-14) << q;
        EXPECT_NEAR(log[3 * q + 1], -0.1 * f, 1e-14) << q;
        EXPECT_EQ(log[3 * q + 2], 0.0);
    }
    EXPECT_EQ(valid[3], 0); // 5 m into the sea floor
    EXPECT_TRUE(std::isnan(log[9]));
    const auto power = run(R"({"sources": [{"type": "boundary_layer", "velocity": [0.5, 0],
        "depth_profile": {"type": "power", "water_depth_m": 20, "reference_depth_m": 0,
                          "exponent": 0.142857142857}}]})",
                           0, xyz);
    for (int q : {0, 1, 2})
        EXPECT_NEAR(power[3 * q], 0.5 * std::pow(h[q] / 20, 0.142857142857), 1e-14) << q;
    // A uniform profile is the uniform source, said so.
    try {
        run(R"({"sources": [{"type": "boundary_layer", "velocity": [0.5, 0]}]})", 0, xyz);
        ADD_FAILURE() << "a boundary layer without a profile was accepted";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("log or power"), std::string::npos) << e.what();
    }
}

TEST(Compose, UnknownKeysAndTypesAreNamed) {
    auto error_of = [](const std::string &json) {
        try {
            run(json, 0, {0, 0, 0});
        } catch (const undertow::Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error_of(R"({"sources": [{"type": "whirlpool"}]})").find("sources[0].type"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"sources": [{"type": "uniform", "speed": 1}]})")
                  .find("'sources[0].speed' is unknown"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"sources": [{"type": "tide", "constituents": [{"name": "ZZ9"}]}]})")
                  .find("unknown constituent"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"epoch": "soon"})").find("'epoch'"), std::string::npos);
    EXPECT_NE(
        error_of(R"({"sources": [{"type": "grid", "file": "/no/file.nc"}]})").find("/no/file.nc"),
        std::string::npos);
}

#include "analysis/vortex_calibration.hpp"
#include "undertow/currents/netcdf_grid.hpp"

TEST(Calibration, VortexStatisticsMatchTheRtofsSurfaceField) {
    NetcdfGridOptions n;
    n.path = UNDERTOW_DATA_DIR "/rtofs_global_wa_coast.nc";
    NetcdfGridReader r(n);
    const GridSlice s = r.read_slice(0);
    std::vector<double> u, v;
    std::vector<uint8_t> valid;
    for (size_t i = 0; i < s.u.size(); ++i) {
        valid.push_back(!std::isnan(s.u[i]));
        u.push_back(valid.back() ? s.u[i] : 0.0);
        v.push_back(valid.back() ? s.v[i] : 0.0);
    }
    const FieldStats target = grid_statistics(r.axes().x_m, r.axes().y_m, u, v, valid);
    // shared/data/README.md: RTOFS surface speed 0.26 mean, 0.14 spread (over all times).
    EXPECT_NEAR(target.mean_speed, 0.26, 0.03);
    EXPECT_GT(target.correlation_length_m, 10000.0);
    VortexCalibration c = calibrate_vortex(r.axes().x_m, r.axes().y_m, valid, target,
                                           undertow::vortex::VortexFieldParams{});
    EXPECT_NEAR(c.after.mean_speed, target.mean_speed, 1e-9);
    EXPECT_NEAR(c.after.correlation_length_m / target.correlation_length_m, 1.0, 0.25);
    // Before: the default 2 km field seen on a 200 km grid is nearly still water.
    EXPECT_LT(c.before.mean_speed, 0.1 * target.mean_speed);
    EXPECT_LT(std::fabs(c.after.std_speed - target.std_speed),
              std::fabs(c.before.std_speed - target.std_speed));
}
