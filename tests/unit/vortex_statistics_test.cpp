// The seed's table (section 4.1.2), on its 1000 m grid with 10 m spacing,
// averaged over seeds. Oracles: physics.md section 2, measured for random
// rotation senses. Tolerances are the spread of the mean over 16 seeds
// (about +-0.01 m/s) plus the width of the measured range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "undertow/vortex/vortex_config.hpp"
#include "undertow/vortex/vortex_field.hpp"

using namespace undertow::vortex;

namespace {

struct Stats {
    double mean, std;
};

Stats table_row(int vmin, int vmax, double scale, CirculationSign sign, int seeds = 16) {
    double sum = 0, sum2 = 0;
    long count = 0;
    for (int s = 1; s <= seeds; ++s) {
        VortexFieldParams p;
        p.seed = static_cast<uint64_t>(1000 + s);
        p.domain_m = {-500, 500, -500, 500};
        p.vortices_min = vmin;
        p.vortices_max = vmax;
        p.velocity_scale = scale;
        p.sign = sign;
        p.layers = 1;
        VortexField f(p);
        std::vector<double> xyz;
        for (int i = 0; i <= 100; ++i)
            for (int j = 0; j <= 100; ++j) {
                xyz.push_back(-500.0 + 10.0 * i);
                xyz.push_back(-500.0 + 10.0 * j);
                xyz.push_back(0.0);
            }
        std::vector<double> uvw(xyz.size());
        f.velocity(0.0, xyz, uvw);
        for (size_t k = 0; k < uvw.size() / 3; ++k) {
            const double sp = std::hypot(uvw[3 * k], uvw[3 * k + 1]);
            sum += sp;
            sum2 += sp * sp;
            ++count;
        }
    }
    const double mean = sum / static_cast<double>(count);
    const double sd = std::sqrt(sum2 / static_cast<double>(count) - mean * mean);
    std::printf("vortices %d-%d, scale %.0f, %s: mean %.3f m/s, std %.3f m/s over %d seeds\n", vmin,
                vmax, scale, sign == CirculationSign::Positive ? "all positive" : "random sign",
                mean, sd, seeds);
    return {mean, sd};
}

} // namespace

TEST(SeedTable, TwentyVortices) {
    Stats s = table_row(20, 20, 1.0, CirculationSign::Random);
    EXPECT_NEAR(s.mean, 0.125, 0.02) << s.mean; // seed: 0.10 +- 0.05
    EXPECT_NEAR(s.std, 0.07, 0.02) << s.std;
}

TEST(SeedTable, FiftyVortices) {
    Stats s = table_row(50, 50, 1.0, CirculationSign::Random);
    EXPECT_NEAR(s.mean, 0.185, 0.02) << s.mean; // seed: 0.20 +- 0.10
    EXPECT_NEAR(s.std, 0.10, 0.02) << s.std;
}

TEST(SeedTable, HundredVortices) {
    Stats s = table_row(100, 100, 1.0, CirculationSign::Random);
    EXPECT_NEAR(s.mean, 0.28, 0.025) << s.mean; // seed: 0.25
    EXPECT_NEAR(s.std, 0.15, 0.025) << s.std;
}

TEST(SeedTable, FortyToSixtyTimesTwoIsNotTheSeedsHalfMetre) {
    Stats s = table_row(40, 60, 2.0, CirculationSign::Random, 24);
    EXPECT_NEAR(s.mean, 0.39, 0.03) << s.mean;
    EXPECT_NEAR(s.std, 0.21, 0.03) << s.std;
    // The seed's "0.50 +- 0.30" is outside what its own 50-vortex row allows.
    EXPECT_LT(s.mean, 0.45);
}

TEST(SeedTable, AllPositiveCirculationsSpinTheWholeDomain) {
    // With every Γ > 0 the mean grows linearly with the count: this is why
    // the rotation sense must be random to match the seed's rows.
    Stats s = table_row(100, 100, 1.0, CirculationSign::Positive, 6);
    EXPECT_NEAR(s.mean, 0.985, 0.06) << s.mean;
}
