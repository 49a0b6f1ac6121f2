#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "undertow/sdk/error.hpp"
#include "undertow/vortex/vortex_config.hpp"
#include "undertow/vortex/vortex_field.hpp"

using namespace undertow::vortex;

namespace {

VortexFieldParams config(const std::string &json) {
    undertow::Config c = undertow::Config::parse(json);
    VortexFieldParams p = read_vortex_config(c);
    c.check_all_keys_used();
    return p;
}

std::vector<double> random_points(size_t n, uint64_t seed, double zmin = -120.0,
                                  double zmax = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> h(-1000, 1000), z(zmin, zmax);
    std::vector<double> xyz;
    for (size_t i = 0; i < n; ++i) {
        xyz.push_back(h(rng));
        xyz.push_back(h(rng));
        xyz.push_back(z(rng));
    }
    return xyz;
}

std::vector<double> eval(const VortexField &f, double t, const std::vector<double> &xyz) {
    std::vector<double> uvw(xyz.size());
    f.velocity(t, xyz, uvw);
    return uvw;
}

double max_jump(const std::vector<double> &a, const std::vector<double> &b) {
    double m = 0.0;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
    return m;
}

} // namespace

TEST(VortexField, DivergenceIsZeroAndVorticityMatchesTheAnalyticSum) {
    VortexField f(config(R"({"seed": 11, "vertical_blend": "linear"})"));
    const std::vector<double> xyz = random_points(500, 5, 0.0, 0.0); // surface layer only
    std::vector<double> g(4 * 500);
    f.gradient(0.0, xyz, g);
    const std::vector<Vortex> vs = f.vortices_at(0, 0.0);
    double worst = 0.0;
    for (size_t q = 0; q < 500; ++q) {
        EXPECT_EQ(g[4 * q] + g[4 * q + 3], 0.0); // du/dx + dv/dy, to the bit
        double w = 0.0;
        for (const Vortex &v : vs) {
            const double r2 = std::pow(xyz[3 * q] - v.x, 2) + std::pow(xyz[3 * q + 1] - v.y, 2);
            w += v.sign * v.strength / (M_PI * v.core * v.core) * std::exp(-r2 / (v.core * v.core));
        }
        worst = std::max(worst, std::fabs((g[4 * q + 2] - g[4 * q + 1]) - w));
    }
    EXPECT_LT(worst, 1e-15); // vorticity in 1/s; values are ~1e-2
}

TEST(VortexField, NoJumpAcrossLayersSurfaceDeepestLayerOrChangePeriods) {
    for (const char *blend : {"smooth", "linear"}) {
        VortexField f(config(std::string(R"({"seed": 4, "vertical_blend": ")") + blend + "\"}"));
        const double eps = 1e-7;
        std::vector<double> pts = random_points(300, 9);
        auto at_depth = [&](double z) {
            std::vector<double> p = pts;
            for (size_t i = 0; i < p.size() / 3; ++i) p[3 * i + 2] = z;
            return p;
        };
        // Layer boundaries, the surface (z = 0) and the deepest layer (z = -90).
        for (double z : {0.0, -10.0, -20.0, -50.0, -90.0}) {
            double jump =
                max_jump(eval(f, 100.0, at_depth(z + eps)), eval(f, 100.0, at_depth(z - eps)));
            EXPECT_LT(jump, 1e-7) << blend << " z = " << z;
        }
        // Change periods in smooth mode.
        for (double t : {60.0, 120.0, 600.0, 3600.0})
            EXPECT_LT(max_jump(eval(f, t - 1e-6, pts), eval(f, t + 1e-6, pts)), 1e-7) << t;
    }
}

TEST(VortexField, SmoothBlendHasAContinuousDepthDerivative) {
    auto slope_jump = [](const VortexField &f) {
        std::vector<double> pts = random_points(200, 21);
        double worst = 0.0;
        const double h = 1e-3;
        for (double z : {-10.0, -30.0, -80.0}) {
            auto at = [&](double zz) {
                std::vector<double> p = pts;
                for (size_t i = 0; i < p.size() / 3; ++i) p[3 * i + 2] = zz;
                return eval(f, 0.0, p);
            };
            std::vector<double> a = at(z + h), b = at(z), c = at(z - h);
            for (size_t i = 0; i < a.size(); ++i)
                worst = std::max(worst, std::fabs((a[i] - b[i]) / h - (b[i] - c[i]) / h));
        }
        return worst;
    };
    const double smooth = slope_jump(VortexField(config(R"({"seed": 2})")));
    const double linear =
        slope_jump(VortexField(config(R"({"seed": 2, "vertical_blend": "linear"})")));
    EXPECT_LT(smooth, 1e-5);         // C1: left and right slopes agree (1/s)
    EXPECT_GT(linear, 100 * smooth); // the seed's linear blend has kinks
}

TEST(VortexField, AboveTheSurfaceAndBelowTheDeepestLayerHoldTheEndLayers) {
    VortexField f(config(R"({"seed": 8})"));
    std::vector<double> p = {120,   -40, 0.0, 120,     -40, 25.0, 120,   -40,
                             -90.0, 120, -40, -4000.0, 120, -40,  -1e300};
    std::vector<double> u = eval(f, 10.0, p);
    EXPECT_EQ(u[0], u[3]);
    EXPECT_EQ(u[1], u[4]);
    EXPECT_EQ(u[6], u[9]);
    EXPECT_EQ(u[7], u[10]);
    EXPECT_EQ(u[6], u[12]);
    EXPECT_NE(u[0], u[6]);
}

TEST(VortexField, SameSeedSameBitsAnyBatchSplitAndQueryOrder) {
    for (const char *mode : {"smooth", "step"}) {
        const std::string cfg = std::string(R"({"seed": 99, "time_evolution": ")") + mode + "\"}";
        VortexField a(config(cfg)), b(config(cfg));
        std::vector<double> pts = random_points(1000, 1);
        std::vector<double> times = {0.0, 59.9, 60.0, 3600.5, -120.0, 86400.0 * 3, 17.25};
        std::vector<std::vector<double>> forward;
        for (double t : times) forward.push_back(eval(a, t, pts));
        std::reverse(times.begin(), times.end());
        for (size_t k = 0; k < times.size(); ++k) {
            const std::vector<double> &ref = forward[times.size() - 1 - k];
            // Another instance, reverse time order, one point per call.
            for (size_t i = 0; i < 1000; i += 37) {
                double one[3];
                b.velocity(times[k], std::span<const double>(pts.data() + 3 * i, 3), one);
                EXPECT_EQ(std::memcmp(one, ref.data() + 3 * i, sizeof one), 0)
                    << mode << " t=" << times[k];
            }
        }
    }
}

TEST(VortexField, DifferentSeedsGiveDifferentFields) {
    VortexField a(config(R"({"seed": 1})")), b(config(R"({"seed": 2})"));
    std::vector<double> pts = random_points(50, 3);
    EXPECT_GT(max_jump(eval(a, 0, pts), eval(b, 0, pts)), 0.01);
}

TEST(VortexField, StepModeJumpsAtChangePeriodsLikeTheSeed) {
    VortexField f(config(R"({"seed": 5, "time_evolution": "step"})"));
    std::vector<double> pts = random_points(400, 17, 0.0, 0.0);
    std::vector<double> jumps;
    for (int k = 1; k <= 20; ++k) {
        const double t = 60.0 * k;
        std::vector<double> a = eval(f, t - 1e-6, pts), b = eval(f, t + 1e-6, pts);
        for (size_t i = 0; i < pts.size() / 3; ++i)
            jumps.push_back(std::hypot(a[3 * i] - b[3 * i], a[3 * i + 1] - b[3 * i + 1]));
        // Constant inside a period.
        EXPECT_EQ(max_jump(eval(f, t + 1.0, pts), eval(f, t + 59.0, pts)), 0.0);
    }
    std::sort(jumps.begin(), jumps.end());
    const double median = jumps[jumps.size() / 2], p99 = jumps[jumps.size() * 99 / 100];
    // The seed saw jumps of up to 0.05 m/s once a minute.
    EXPECT_GT(median, 1e-3);
    EXPECT_LT(p99, 0.05);
}

TEST(VortexField, SmoothModeHasABoundedRateOfChange) {
    VortexField f(config(R"({"seed": 5})"));
    std::vector<double> pts = random_points(200, 23, 0.0, 0.0);
    double worst = 0.0;
    for (double t = 0.0; t < 1200.0; t += 7.0) {
        std::vector<double> a = eval(f, t, pts), b = eval(f, t + 1.0, pts);
        worst = std::max(worst, max_jump(a, b));
    }
    EXPECT_GT(worst, 0.0);
    EXPECT_LT(worst, 2e-3); // m/s per s
}

TEST(VortexField, ForecastNoiseGrowsAsTheSeedSaysIsCappedAndCoherent) {
    const std::string base = R"({"seed": 3, "noise": {"enabled": )";
    VortexField clean(config(R"({"seed": 3})"));
    VortexField noisy(
        config(base + R"(true, "correlation_length_m": 50, "correlation_time_s": 600}})"));
    std::vector<double> pts = random_points(4000, 31, -40.0, 0.0);
    std::vector<double> pred = eval(clean, 0.0, pts);
    EXPECT_EQ(max_jump(pred, eval(noisy, 0.0, pts)), 0.0); // no noise at the forecast time
    for (double steps : {4.0, 20.0}) {
        const double t = steps * 10800.0;
        std::vector<double> p = eval(clean, t, pts), n = eval(noisy, t, pts);
        double sum2 = 0.0;
        for (size_t i = 0; i < pts.size() / 3; ++i)
            for (int c = 0; c < 2; ++c) {
                const double speed = std::hypot(p[3 * i], p[3 * i + 1]);
                sum2 += std::pow((n[3 * i + c] - p[3 * i + c]) / speed, 2);
            }
        const double rel = std::sqrt(sum2 / (2.0 * static_cast<double>(pts.size() / 3)));
        EXPECT_NEAR(rel, 0.005 * steps, 0.2 * 0.005 * steps) << steps;
        // Same point, same time: same value.
        EXPECT_EQ(max_jump(n, eval(noisy, t, pts)), 0.0);
        // Smooth in space: 1 cm away changes little.
        std::vector<double> moved = pts;
        for (size_t i = 0; i < moved.size(); i += 3) moved[i] += 0.01;
        EXPECT_LT(max_jump(n, eval(noisy, t, moved)), 1e-3);
    }
    // Capped at 0.5 |V| by default: a lead of 1000 steps gives 0.5, not 5.
    std::vector<double> p = eval(clean, 1000 * 10800.0, pts), n = eval(noisy, 1000 * 10800.0, pts);
    double sum2 = 0.0;
    for (size_t i = 0; i < pts.size() / 3; ++i)
        sum2 += std::pow((n[3 * i] - p[3 * i]) / std::hypot(p[3 * i], p[3 * i + 1]), 2);
    EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(pts.size() / 3)), 0.5, 0.1);
}

// The forecast noise's values, stored as bits: a change of how the noise is
// evaluated (for speed) must leave every bit of the field and its gradient.
// Its sines and cosines are the plugin's own (sin_cos_kernel.hpp), so the
// bits hold on any x86-64 machine and any libm. `libm_made` are the values
// of the same field when glibc's cos and sin made them, with each phase
// summed in another order: a phase of 10^3 rad (three days at the default
// correlation time) is rounded to 1e-13 rad either way, which moves the
// noise by up to sigma * 1e-13. Measured: 2.1e-15 m/s and 2.0e-17 1/s at
// most; allowed 1e-14 and 1e-16.
namespace {
struct Stored {
    double t;
    std::vector<double> uv, grad;
};
void expect_field(const VortexField &f, const std::vector<Stored> &values, bool bits) {
    const std::vector<double> xyz = {0,   0,   0,   -812.5,  433.25, -3.5, 250, -997, -17,
                                     999, 999, -60, -120.75, -640.5, -88,  37,  5,    -41.25};
    for (const Stored &s : values) {
        std::vector<double> uvw(18), g(24);
        f.velocity(s.t, xyz, uvw);
        f.gradient(s.t, xyz, g);
        auto expect = [&](double got, double want, double tolerance, const std::string &what) {
            if (bits)
                EXPECT_EQ(std::bit_cast<uint64_t>(got), std::bit_cast<uint64_t>(want)) << what;
            else
                EXPECT_NEAR(got, want, tolerance) << what;
        };
        for (size_t i = 0; i < 6; ++i) {
            const std::string at = ", point " + std::to_string(i) + ", t " + std::to_string(s.t);
            expect(uvw[3 * i], s.uv[2 * i], 1e-14, "u" + at);
            expect(uvw[3 * i + 1], s.uv[2 * i + 1], 1e-14, "v" + at);
        }
        for (size_t i = 0; i < 24; ++i)
            expect(g[i], s.grad[i], 1e-16,
                   "gradient entry " + std::to_string(i) + ", t " + std::to_string(s.t));
    }
}
} // namespace

TEST(VortexField, ForecastNoiseKeepsItsStoredBits) {
    const std::vector<Stored> stored = {
        {0x1.ep+4,
         {-0x1.5dbb4c3720089p-4, 0x1.4ec2eab67dcf5p-4, 0x1.7f4003f85b69ap-6, -0x1.108431969cb08p-4,
          -0x1.18165e110060ep-6, 0x1.2be45e44e6cdp-5, 0x1.c312aa983966p-5, -0x1.3d95e2a94724dp-3,
          -0x1.33d36d47a8282p-6, 0x1.57a2a959ad8b7p-3, -0x1.532517d014fa8p-4, 0x1.6d4a16d707a48p-5},
         {-0x1.96d6eed923dbbp-14, -0x1.efbe12106ffadp-11, -0x1.efaf4f58f7b7p-11,
          0x1.96de3d4b08e27p-14,  -0x1.65621ac038e7p-14,  0x1.4fa3731e05e27p-15,
          0x1.4ff4fccdbfc38p-15,  0x1.659f7dcc79c5bp-14,  -0x1.62bc6fcc34e78p-14,
          0x1.003c5dc7c3932p-16,  0x1.ff454c9f674dep-17,  0x1.62b85b460fb22p-14,
          -0x1.9e7f598ad1695p-12, 0x1.1d7b8508bdf65p-10,  0x1.1d21bec246d3ap-10,
          0x1.9e8db1f11d713p-12,  -0x1.51893a5f6323p-13,  -0x1.09866471d8223p-8,
          0x1.7551e49fa62b7p-9,   0x1.5145435f89c46p-13,  0x1.47fb9e8470f6ep-13,
          -0x1.e118dc5388374p-11, -0x1.e0fc8482b4622p-11, -0x1.47db9afe219f4p-13}},
        {0x1.c2p+12,
         {-0x1.71cee6a653b8cp-4, 0x1.28bd20c4cd1a2p-4, 0x1.d898db62a465cp-6, -0x1.1d4941d6e914bp-4,
          -0x1.fd09bfb934331p-7, 0x1.0e26619bbd9cep-5, 0x1.7ad8f06545177p-5, -0x1.3244255a9ea85p-3,
          -0x1.20a9077d8266p-8, 0x1.37d012d286163p-3, -0x1.54514f44e5d61p-4, 0x1.2060a795a28f9p-5},
         {-0x1.e2b2515cd0132p-15, -0x1.096258b680043p-10, -0x1.ec1ab8c643ebp-11,
          0x1.998b2b0244534p-17,  -0x1.461cf9cbe1dfp-14,  0x1.573bbdec6895p-16,
          0x1.ec9556a66dfcbp-16,  0x1.4f9f08f93d02fp-14,  -0x1.45cfeed67649ap-14,
          0x1.21383de4b0d1ep-16,  0x1.b431f2904c593p-17,  0x1.540290ffc7935p-14,
          -0x1.50308e148617bp-12, 0x1.ff133b3cf8836p-11,  0x1.050db7801b1e1p-10,
          0x1.73e6ba61f668cp-12,  0x1.0989a8fecf93ap-13,  -0x1.1a2fc24214f0cp-8,
          0x1.b86c958b41b48p-9,   0x1.0c26dfce9e456p-13,  0x1.a47ff5e7ef733p-13,
          -0x1.f8c6a7e825ce1p-11, -0x1.d8e7367c8aea6p-11, -0x1.df1c760e3f5edp-13}},
        {0x1.fa404p+17,
         {-0x1.b9413bb2422cbp-4, 0x1.590eb735a4244p-3, 0x1.09827efc2247p-5, -0x1.c0fd78de1c4eep-4,
          -0x1.f4d54d8d5606p-8, 0x1.7d14936ffe428p-7, 0x1.b5a4af4d6813cp-4, -0x1.868e1255c8606p-3,
          -0x1.15e4930ada944p-3, 0x1.50a3c03c364dfp-3, -0x1.fae353309315cp-4, 0x1.f9f40e5d3907p-4},
         {-0x1.e9fdf447ae79p-12,  -0x1.1b9face2e4818p-10, -0x1.896fc66a63573p-10,
          0x1.91e5ee2fced7ep-11,  0x1.35125ec3cc3b4p-14,  -0x1.5a65a552b7a0cp-14,
          0x1.a1f1c1633f89p-13,   0x1.21754a7f06152p-12,  0x1.cd4fb56df8b48p-16,
          -0x1.b4724bb000aadp-14, 0x1.d4ca9ed17c5fap-14,  -0x1.d42a37c0ac5b8p-17,
          -0x1.c26d98301f576p-11, 0x1.b4907aacacd5p-11,   0x1.38999d54321f8p-10,
          0x1.9e0e69978c647p-12,  -0x1.e54163d3a3ab5p-10, -0x1.dbf20b9d84e2p-9,
          0x1.6d3d6ea629c4fp-9,   0x1.955c0c694242fp-11,  0x1.bb033eddc8cp-13,
          -0x1.6d377948b60dap-10, -0x1.94222ab499caap-10, 0x1.c61f49f22c756p-12}},
    };
    VortexField f(config(R"({"seed": 11, "noise": {"enabled": true, "growth_per_step": 0.05}})"));
    expect_field(f, stored, true);
}

TEST(VortexField, ForecastNoiseIsTheFieldLibmMadeToItsPhasesRounding) {
    const std::vector<Stored> libm_made = {
        {0x1.ep+4,
         {-0x1.5dbb4c3720089p-4, 0x1.4ec2eab67dcf5p-4, 0x1.7f4003f85b69ap-6, -0x1.108431969cb08p-4,
          -0x1.18165e110060ep-6, 0x1.2be45e44e6cdp-5, 0x1.c312aa983966p-5, -0x1.3d95e2a94724dp-3,
          -0x1.33d36d47a8282p-6, 0x1.57a2a959ad8b7p-3, -0x1.532517d014fa8p-4, 0x1.6d4a16d707a48p-5},
         {-0x1.96d6eed923dbbp-14, -0x1.efbe12106ffadp-11, -0x1.efaf4f58f7b7p-11,
          0x1.96de3d4b08e27p-14,  -0x1.65621ac038e7p-14,  0x1.4fa3731e05e27p-15,
          0x1.4ff4fccdbfc38p-15,  0x1.659f7dcc79c5bp-14,  -0x1.62bc6fcc34e78p-14,
          0x1.003c5dc7c3932p-16,  0x1.ff454c9f674dep-17,  0x1.62b85b460fb22p-14,
          -0x1.9e7f598ad1695p-12, 0x1.1d7b8508bdf65p-10,  0x1.1d21bec246d3ap-10,
          0x1.9e8db1f11d713p-12,  -0x1.51893a5f6323p-13,  -0x1.09866471d8223p-8,
          0x1.7551e49fa62b7p-9,   0x1.5145435f89c46p-13,  0x1.47fb9e8470f6ep-13,
          -0x1.e118dc5388374p-11, -0x1.e0fc8482b4622p-11, -0x1.47db9afe219f4p-13}},
        {0x1.c2p+12,
         {-0x1.71cee6a653b8cp-4, 0x1.28bd20c4cd1a2p-4, 0x1.d898db62a465cp-6, -0x1.1d4941d6e914bp-4,
          -0x1.fd09bfb934331p-7, 0x1.0e26619bbd9cep-5, 0x1.7ad8f06545178p-5, -0x1.3244255a9ea85p-3,
          -0x1.20a9077d82662p-8, 0x1.37d012d286163p-3, -0x1.54514f44e5d61p-4, 0x1.2060a795a28f9p-5},
         {-0x1.e2b2515cd0134p-15, -0x1.096258b680043p-10, -0x1.ec1ab8c643ebp-11,
          0x1.998b2b024453cp-17,  -0x1.461cf9cbe1dfp-14,  0x1.573bbdec6894fp-16,
          0x1.ec9556a66dfccp-16,  0x1.4f9f08f93d02fp-14,  -0x1.45cfeed67649ap-14,
          0x1.21383de4b0d1ep-16,  0x1.b431f2904c594p-17,  0x1.540290ffc7935p-14,
          -0x1.50308e148617cp-12, 0x1.ff133b3cf8836p-11,  0x1.050db7801b1e1p-10,
          0x1.73e6ba61f668bp-12,  0x1.0989a8fecf938p-13,  -0x1.1a2fc24214f0cp-8,
          0x1.b86c958b41b48p-9,   0x1.0c26dfce9e456p-13,  0x1.a47ff5e7ef733p-13,
          -0x1.f8c6a7e825cep-11,  -0x1.d8e7367c8aea6p-11, -0x1.df1c760e3f5edp-13}},
        {0x1.fa404p+17,
         {-0x1.b9413bb24224ap-4, 0x1.590eb735a4258p-3, 0x1.09827efc224bap-5, -0x1.c0fd78de1c548p-4,
          -0x1.f4d54d8d5604p-8, 0x1.7d14936ffe462p-7, 0x1.b5a4af4d680fp-4, -0x1.868e1255c861p-3,
          -0x1.15e4930ada944p-3, 0x1.50a3c03c364ebp-3, -0x1.fae35330930c6p-4, 0x1.f9f40e5d390c2p-4},
         {-0x1.e9fdf447ae81fp-12, -0x1.1b9face2e47ep-10,  -0x1.896fc66a63584p-10,
          0x1.91e5ee2fced88p-11,  0x1.35125ec3cc366p-14,  -0x1.5a65a552b7a24p-14,
          0x1.a1f1c1633f86bp-13,  0x1.21754a7f06164p-12,  0x1.cd4fb56df8894p-16,
          -0x1.b4724bb000ad9p-14, 0x1.d4ca9ed17c58ap-14,  -0x1.d42a37c0ac9bp-17,
          -0x1.c26d98301f4fcp-11, 0x1.b4907aacacd8fp-11,  0x1.38999d5432201p-10,
          0x1.9e0e69978c50ep-12,  -0x1.e54163d3a3aaap-10, -0x1.dbf20b9d84e2dp-9,
          0x1.6d3d6ea629c61p-9,   0x1.955c0c69423fbp-11,  0x1.bb033eddc8a11p-13,
          -0x1.6d377948b607ep-10, -0x1.94222ab499cbep-10, 0x1.c61f49f22c812p-12}},
    };
    VortexField f(config(R"({"seed": 11, "noise": {"enabled": true, "growth_per_step": 0.05}})"));
    expect_field(f, libm_made, false);
}

// Eight points share a vector of the noise's kernel; a point whose phases
// pass its bound (here 10^12 m away) sends its block down the scalar path.
// Both must give the same bits, so a point's value does not depend on what
// it is evaluated beside.
TEST(VortexField, ForecastNoiseIsTheSameBesideAFarPoint) {
    VortexField f(config(R"({"seed": 5, "noise": {"enabled": true, "growth_per_step": 0.05}})"));
    const std::vector<double> near = random_points(7, 3, -60.0, 0.0);
    std::vector<double> with_far = near;
    with_far.insert(with_far.end(), {1e12, -3e11, -20.0});
    for (const double t : {3600.0, 86400.0 * 30}) {
        std::vector<double> a(near.size()), b(with_far.size()), ga(near.size() / 3 * 4),
            gb(with_far.size() / 3 * 4);
        f.velocity(t, near, a);
        f.velocity(t, with_far, b);
        f.gradient(t, near, ga);
        f.gradient(t, with_far, gb);
        for (size_t i = 0; i < a.size(); ++i)
            EXPECT_EQ(std::bit_cast<uint64_t>(a[i]), std::bit_cast<uint64_t>(b[i])) << i;
        for (size_t i = 0; i < ga.size(); ++i)
            EXPECT_EQ(std::bit_cast<uint64_t>(ga[i]), std::bit_cast<uint64_t>(gb[i])) << i;
        EXPECT_TRUE(std::isfinite(b.back() + b[b.size() - 3]));
    }
}

TEST(VortexField, ModelsStayUnderOneMebibyte) {
    EXPECT_LT(VortexField(config("{}")).footprint_bytes(), size_t{1} << 20);
    EXPECT_LT(VortexField(config(R"({"profile": "study"})")).footprint_bytes(), size_t{1} << 20);
}

TEST(VortexConfig, ProfilesAndOverrides) {
    VortexFieldParams d = config("{}");
    EXPECT_EQ(d.vortices_min, 80);
    EXPECT_EQ(d.layers, 10);
    EXPECT_EQ(d.domain_m[0], -1000.0);
    VortexFieldParams s = config(R"({"profile": "study", "layers": 5})");
    EXPECT_EQ(s.vortices_min, 40);
    EXPECT_EQ(s.vortices_max, 60);
    EXPECT_EQ(s.velocity_scale, 2.0);
    EXPECT_EQ(s.layers, 5);
    EXPECT_EQ(s.domain_m[1], 500.0);
    VortexField f(s);
    EXPECT_GE(f.vortex_count(), 40);
    EXPECT_LE(f.vortex_count(), 60);
}

TEST(VortexConfig, CalibrationHitsTheTargetMeanSpeed) {
    VortexFieldParams p = config(R"({"seed": 7, "target_mean_speed_m_s": 0.3})");
    EXPECT_NEAR(surface_mean_speed(p), 0.3, 1e-12);
    EXPECT_THROW(config(R"({"velocity_scale": 2, "target_mean_speed_m_s": 0.3})"), undertow::Error);
}

TEST(VortexConfig, HugeCountsAreRefusedBeforeAnyAllocation) {
    try {
        config(R"({"vortices_per_layer": 1000000000})");
        FAIL();
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("vortices_per_layer"), std::string::npos) << e.what();
    }
    try {
        config(R"({"vortices_per_layer": 1000, "layers": 5000})");
        FAIL();
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("exceeds the limit"), std::string::npos) << e.what();
    }
    EXPECT_THROW(config(R"({"layers": 1e12})"), undertow::Error);
    EXPECT_THROW(config(R"({"core_radius_range": [0, 10]})"), undertow::Error);
    EXPECT_THROW(config(R"({"domain_m": [5, -5, 0, 1]})"), undertow::Error);
}

TEST(VortexConfig, SdfBlockWithVortexKeys) {
    undertow::Config c = undertow::Config::parse(R"(
      <plugin name="variable_current_plugin" filename="libuuv_underwater_variable_current_plugin.so">
        <current_obj><name>x300</name><link_name>x300/base_link</link_name></current_obj>
        <update_rate>1</update_rate>
        <seed>12</seed>
        <vortices_per_layer>60</vortices_per_layer>
        <time_evolution>step</time_evolution>
        <change_period_s>60</change_period_s>
        <domain_m>-500 500 -500 500</domain_m>
        <noise><enabled>true</enabled></noise>
      </plugin>)");
    VortexFieldParams p = read_vortex_config(c);
    c.check_all_keys_used();
    EXPECT_EQ(p.seed, 12u);
    EXPECT_EQ(p.vortices_max, 60);
    EXPECT_EQ(p.time.mode, TimeMode::Step);
    EXPECT_TRUE(p.noise.enabled);
    EXPECT_EQ(p.domain_m[2], -500.0);
}

TEST(VortexField, TimesBeyondItsRangeAreAnErrorNotUndefinedBehaviour) {
    // Found by fuzz_eval: t = 1.7e298 overflowed the knot index conversion.
    VortexField f(config("{}"));
    std::vector<double> p = {0, 0, -1}, u(3);
    EXPECT_THROW(f.velocity(1.7e298, p, u), undertow::Error);
    EXPECT_THROW(f.velocity(-1e16, p, u), undertow::Error);
    EXPECT_NO_THROW(f.velocity(9e14, p, u));
}
