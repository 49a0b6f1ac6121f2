// The second-order load in the time domain against Newman's form written out
// for two components: F(t) = a₁²T₁ + a₂²T₂ + a₁a₂(T₁ + T₂) cos(θ₁ - θ₂),
// each T the model's own mean load, at nodes of the table's grids (so that
// no interpolation enters), and its mean over time against Σ a² T.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sea/slow_drift_table.hpp"
#include "undertow/sdk/config.hpp"
#include "undertow/waves/strip_model.hpp"
#include "undertow/waves/vehicle_body.hpp"
#include "undertow/waves/waves_config.hpp"

using namespace undertow::waves;

namespace {
constexpr double kPi = std::numbers::pi;

// The builtin sphere (r 0.1 m) on 400 patches: these tests are of the table,
// not of the mean load's accuracy (mean_wave_load_test).
const VehicleBody &sphere() {
    static const VehicleBody v = build_vehicle(read_waves_config(
        undertow::Config::parse(R"({"mesh": "builtin:sphere", "free_surface_panels": 400})")));
    return v;
}
} // namespace

TEST(SlowDriftTable, TwoComponentsAreNewmansFormWrittenOut) {
    const VehicleBody &v = sphere();
    const double sub = 0.4, yaw = 0.3;
    // World directions 10° apart and on the 10° grid relative to the yaw.
    const std::vector<WaveComponent> sea{{2.0, 0.3, yaw + kPi / 2, 0.4},
                                         {2.6, 0.2, yaw + kPi / 2 + kPi / 18, -1.1}};
    const SlowDriftTable table(*v.model, sea, sub, Calibration{});
    const Vector6d t1 = v.model->mean_load(2.0, {kPi / 2}, sub).front();
    const Vector6d t2 = v.model->mean_load(2.6, {kPi / 2 + kPi / 18}, sub).front();
    const Eigen::Vector3d p(3.0, -2.0, -sub);
    const double k1 = 2.0 * 2.0 / 9.81, k2 = 2.6 * 2.6 / 9.81;
    for (double t : {0.0, 1.7, 5.3, 11.9}) {
        const double th1 =
            2.0 * t -
            k1 * (p.x() * std::cos(sea[0].direction) + p.y() * std::sin(sea[0].direction)) +
            sea[0].phase;
        const double th2 =
            2.6 * t -
            k2 * (p.x() * std::cos(sea[1].direction) + p.y() * std::sin(sea[1].direction)) +
            sea[1].phase;
        const auto f = table.wrench(t, p, yaw);
        for (int j = 0; j < 6; ++j) {
            const double expected =
                0.09 * t1[j] + 0.04 * t2[j] + 0.06 * (t1[j] + t2[j]) * std::cos(th1 - th2);
            EXPECT_NEAR(f[static_cast<size_t>(j)], expected, 1e-9 * (1 + std::fabs(t1[2])))
                << "t " << t << " mode " << j;
        }
    }
    const auto m = table.mean(yaw);
    EXPECT_NEAR(m[2], 0.09 * t1[2] + 0.04 * t2[2], 1e-9 * t1[2]);
    EXPECT_GT(m[2], 0.0); // towards the surface
}

// Deeper than the nominal depth the load falls with both components' decay.
TEST(SlowDriftTable, ARegularWaveDeeperDownFallsAsItsDecaySquared) {
    const VehicleBody &v = sphere();
    const std::vector<WaveComponent> sea{{2.5, 0.5, 0.0, 0.0}};
    const SlowDriftTable table(*v.model, sea, 0.5, Calibration{});
    const double k = 2.5 * 2.5 / 9.81;
    const auto at = table.wrench(0.0, Eigen::Vector3d(0, 0, -0.5), 0.0);
    const auto deeper = table.wrench(7.0, Eigen::Vector3d(0, 0, -0.8), 0.0);
    EXPECT_NEAR(deeper[2] / at[2], std::exp(-2 * k * 0.3), 1e-12);
}
