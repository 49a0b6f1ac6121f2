// The wave plugin through the loader: the time-domain wrench against the
// frequency-domain transfer functions, irregular seas repeat with their
// seed, kinematics against linear theory, radiation and Cummins
// consistency, warnings where strip theory stops holding, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "plugin_instance.hpp"
#include "undertow/loader.h"

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kSource = UNDERTOW_SOURCE_DIR;

struct Env : PluginInstance {
    explicit Env(const std::string &config) : PluginInstance("waves", config) {}
};

env_body_state body_at(double x, double y, double z, double yaw, double speed) {
    env_body_state b{};
    b.struct_size = sizeof b;
    b.position[0] = x;
    b.position[1] = y;
    b.position[2] = z;
    b.orientation[0] = std::cos(yaw / 2);
    b.orientation[3] = std::sin(yaw / 2);
    b.linear_velocity[0] = speed;
    return b;
}

env_wave_condition condition(double omega, double heading, double speed, double submergence) {
    return {sizeof(env_wave_condition), 0, omega, heading, speed, submergence};
}

std::complex<double> term(const double *out, int t, int mode) {
    return {out[(t * 6 + mode) * 2], out[(t * 6 + mode) * 2 + 1]};
}

} // namespace

TEST(WavesPlugin, DefaultsBuildTheRemusAndAdvertiseTheWaveCapabilities) {
    Env e("{}");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    const env_plugin_info *info = undertow_plugin_get_info(undertow_env_plugin(e.env));
    EXPECT_STREQ(info->plugin_id, "undertow.waves");
    EXPECT_EQ(info->version, ENV_INTERFACE_VERSION);
    EXPECT_TRUE(info->capabilities & ENV_CAP_WAVES);
    EXPECT_TRUE(info->capabilities & ENV_CAP_WAVE_KINEMATICS);
    EXPECT_TRUE(info->capabilities & ENV_CAP_WAVE_TRANSFER);
}

TEST(WavesPlugin, TimeDomainWrenchIsTheTransferFunctionsInTheTime) {
    // A regular wave: the wrench at any pose and time is Re{A X(β) e^{iθ}}
    // with X from env_wave_transfer at that heading, speed and depth.
    const double A = 0.3, omega = 1.6, dir = 0.7;
    Env e(R"({"sea": {"amplitude_m": 0.3, "omega_rad_s": 1.6, "direction_deg": )" +
          std::to_string(dir * 180 / kPi) +
          R"(}, "nominal": {"submergence_m": 3.0, "speed_m_s": 1.0}})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    const double k = omega * omega / 9.81;
    for (double yaw : {0.0, 0.4, 2.5, -1.2})
        for (double t : {0.0, 1.3, 7.9}) {
            const double x = 3.0, y = -2.0, z = -3.0, U = 1.0;
            env_body_state b = body_at(x, y, z, yaw, U);
            double w[6];
            ASSERT_LE(undertow_env_wave_eval(e.env, t, &b, w), ENV_WARNING)
                << undertow_last_error(e.env);
            env_wave_condition c = condition(omega, dir - yaw, U, 3.0);
            double out[48];
            ASSERT_LE(undertow_env_wave_transfer(e.env, &c, out), ENV_WARNING);
            const double theta = omega * t - k * (x * std::cos(dir) + y * std::sin(dir));
            const std::complex<double> crest =
                A * std::complex<double>(std::cos(theta), std::sin(theta));
            double scale = 0;
            for (int j = 0; j < 6; ++j)
                scale = std::max(scale, std::abs(term(out, ENV_WAVE_TERM_TOTAL, j)) * A);
            for (int j = 0; j < 6; ++j) {
                const double expect = std::real(term(out, ENV_WAVE_TERM_TOTAL, j) * crest);
                // 1° heading table with linear interpolation.
                EXPECT_NEAR(w[j], expect, 2e-3 * scale)
                    << "yaw " << yaw << " t " << t << " mode " << j;
            }
        }
}

TEST(WavesPlugin, DepthAwayFromNominalScalesByTheDecay) {
    Env e(
        R"({"sea": {"amplitude_m": 0.2, "omega_rad_s": 2.0, "direction_deg": 90}, "nominal": {"submergence_m": 2.0}})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    double w[6];
    env_body_state b = body_at(0, 0, -3.0, 0, 0);
    undertow_env_wave_eval(e.env, 0.0, &b, w);
    env_wave_condition c = condition(2.0, kPi / 2, 0, 3.0);
    double out[48];
    undertow_env_wave_transfer(e.env, &c, out);
    EXPECT_NEAR(w[2], std::real(0.2 * term(out, ENV_WAVE_TERM_TOTAL, 2)),
                0.01 * std::abs(0.2 * term(out, 3, 2)));
}

TEST(WavesPlugin, IrregularSeasRepeatWithTheirSeedOnAnyThread) {
    const std::string sea =
        R"({"sea": {"spectrum": "jonswap", "hs_m": 1.5, "tp_s": 7, "frequencies": 32,
        "directions": 4, "spreading_s": 8, "seed": SEED}, "strips": 24})";
    auto config = [&](int seed) {
        std::string s = sea;
        s.replace(s.find("SEED"), 4, std::to_string(seed));
        return s;
    };
    Env a(config(7)), b(config(7)), c(config(8));
    ASSERT_EQ(a.status, ENV_OK) << a.error;
    env_body_state s = body_at(10, 5, -2, 0.3, 1.2);
    std::vector<double> wa(6), wb(6), wc(6), wt(6);
    undertow_env_wave_eval(a.env, 42.0, &s, wa.data());
    undertow_env_wave_eval(b.env, 42.0, &s, wb.data());
    undertow_env_wave_eval(c.env, 42.0, &s, wc.data());
    std::thread th([&] { undertow_env_wave_eval(a.env, 42.0, &s, wt.data()); });
    th.join();
    EXPECT_EQ(wa, wb);
    EXPECT_EQ(wa, wt);
    EXPECT_NE(wa, wc);
}

TEST(WavesPlugin, KinematicsFollowLinearTheory) {
    Env e(
        R"({"sea": {"amplitude_m": 0.5, "omega_rad_s": 1.2, "direction_deg": 30}, "water": {"depth_m": 15}})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    // ω² = g k tanh(k h) at h = 15 m.
    double k = 1.2 * 1.2 / 9.81;
    for (int i = 0; i < 50; ++i)
        k -= (9.81 * k * std::tanh(15 * k) - 1.44) /
             (9.81 * std::tanh(15 * k) + 9.81 * k * 15 / std::pow(std::cosh(15 * k), 2));
    const double xyz[6] = {4, -3, -2, 4, -3, 0.5};
    double v[6], a[6];
    ASSERT_EQ(undertow_env_wave_kinematics(e.env, 3.0, 2, xyz, v, a), ENV_OK);
    const double d = kPi / 6, th = 1.2 * 3.0 - k * (4 * std::cos(d) - 3 * std::sin(d));
    const double amp = 9.81 * 0.5 * k / 1.2;
    const double C = std::cosh(k * 13) / std::cosh(k * 15),
                 S = std::sinh(k * 13) / std::cosh(k * 15);
    EXPECT_NEAR(v[0], amp * C * std::cos(th) * std::cos(d), 1e-12);
    EXPECT_NEAR(v[2], -amp * S * std::sin(th), 1e-12);
    EXPECT_NEAR(a[2], -amp * 1.2 * S * std::cos(th), 1e-12);
    // Above the surface: the surface value.
    EXPECT_NEAR(v[5], -amp * std::tanh(k * 15) * std::sin(th), 1e-12);
}

TEST(WavesPlugin, RadiationIsSymmetricAtRestAndCumminsRecoversTheDamping) {
    Env e(R"({"strips": 24})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    env_wave_condition c = condition(2.5, kPi, 0.0, 1.0);
    double A[36], B[36];
    ASSERT_LE(undertow_env_wave_radiation(e.env, &c, A, B), ENV_WARNING);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            EXPECT_NEAR(A[6 * i + j], A[6 * j + i], 1e-9 * std::fabs(A[6 * 2 + 2]));
            EXPECT_NEAR(B[6 * i + j], B[6 * j + i], 1e-9 * std::fabs(B[6 * 2 + 2]) + 1e-12);
        }
    EXPECT_GT(B[6 * 2 + 2], 0.0);
    // REMUS heave added mass: about ρ times the hull volume (C_a = 1 per strip).
    EXPECT_NEAR(A[6 * 2 + 2], 1025 * 0.0317, 0.1 * 1025 * 0.0317);
    // B(ω) = ∫ K(t) cos ωt dt.
    const double dt = 0.01;
    const size_t n = 3000;
    std::vector<double> K(36 * n);
    double Ainf[36];
    ASSERT_LE(undertow_env_wave_impulse_response(e.env, 1.0, dt, n, Ainf, K.data()), ENV_WARNING);
    EXPECT_NEAR(Ainf[6 * 2 + 2], A[6 * 2 + 2], 1e-9 * A[6 * 2 + 2]);
    double b = 0;
    for (size_t i = 0; i < n; ++i)
        b += (i == 0 ? 0.5 : 1.0) * K[36 * i + 6 * 2 + 2] *
             std::cos(2.5 * static_cast<double>(i) * dt) * dt;
    EXPECT_NEAR(b, B[6 * 2 + 2], 0.03 * B[6 * 2 + 2]);
}

TEST(WavesPlugin, ForwardSpeedCouplingFollowsSTF) {
    // STF: with speed, the heave-pitch coupling damping gains U A33 and the
    // pitch-heave one loses it.
    Env e(R"({"strips": 24})");
    env_wave_condition c0 = condition(2.0, kPi, 0.0, 2.0), c1 = condition(2.0, kPi, 1.5, 2.0);
    double A0[36], B0[36], A1[36], B1[36];
    undertow_env_wave_radiation(e.env, &c0, A0, B0);
    undertow_env_wave_radiation(e.env, &c1, A1, B1);
    const double a33 = A0[6 * 2 + 2];
    EXPECT_NEAR((B1[6 * 2 + 4] - B1[6 * 4 + 2]) - (B0[6 * 2 + 4] - B0[6 * 4 + 2]), 2 * 1.5 * a33,
                0.25 * 1.5 * a33);
}

TEST(WavesPlugin, SaysWhereStripTheoryStopsHolding) {
    Env sphere(R"({"mesh": "builtin:sphere"})");
    ASSERT_EQ(sphere.status, ENV_OK) << sphere.error;
    env_body_state b = body_at(0, 0, -3, 0, 0);
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(sphere.env, 0, &b, w), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(sphere.env)).find("not slender"), std::string::npos);

    Env remus("{}");
    b = body_at(0, 0, -0.2, 0, 0);
    EXPECT_EQ(undertow_env_wave_eval(remus.env, 0, &b, w), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(remus.env)).find("near the surface"),
              std::string::npos);
    b = body_at(0, 0, -3, 0, 0);
    EXPECT_EQ(undertow_env_wave_eval(remus.env, 0, &b, w), ENV_OK);
    // Short waves: the strips' diffraction (added mass times the incident
    // flow at the section's centre) assumes k r small; the 3-D diffraction
    // by Haskind's relation does not.
    env_wave_condition c = condition(12.0, kPi, 0, 3.0);
    double out[48];
    EXPECT_EQ(undertow_env_wave_transfer(remus.env, &c, out), ENV_OK);
    Env strips(R"({"corrections": "none"})");
    EXPECT_EQ(undertow_env_wave_transfer(strips.env, &c, out), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(strips.env)).find("is not small"), std::string::npos);

    Env shallow(R"({"water": {"depth_m": 3.2}, "nominal": {"submergence_m": 3.0}})");
    b = body_at(0, 0, -3, 0, 0);
    EXPECT_EQ(undertow_env_wave_eval(shallow.env, 0, &b, w), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(shallow.env)).find("near the bottom"),
              std::string::npos);
}

TEST(WavesPlugin, RealMeshesAreSlicedOrRefusedWithReasons) {
    const std::string shared = kSource + "/../shared/meshes/";
    for (const char *mesh : {"eca_a9.stl", "lauv_body.stl", "rexrov_no_props.stl"}) {
        Env e(
            std::string(R"({"mesh": ")") + shared + mesh +
            R"(", "strips": 30, "mesh_frame": {"unit_scale": 1}, "nominal": {"submergence_m": 20}})");
        if (e.status != ENV_OK) {
            EXPECT_NE(e.error.find(mesh), std::string::npos) << e.error;
            EXPECT_NE(e.error.find("refused"), std::string::npos) << e.error;
            continue;
        }
        env_wave_condition c = condition(1.0, kPi / 2, 0, 20.0);
        double out[48];
        const env_status st = undertow_env_wave_transfer(e.env, &c, out);
        EXPECT_LE(st, ENV_WARNING) << mesh << ": " << undertow_last_error(e.env);
        for (int i = 0; i < 48; ++i) EXPECT_TRUE(std::isfinite(out[i])) << mesh;
        EXPECT_GT(std::abs(term(out, ENV_WAVE_TERM_FROUDE_KRYLOV, 2)), 0.0) << mesh;
        // The ECA A9's sections contradict its own mesh (issue 14): every
        // call says so.
        if (std::string(mesh) == "eca_a9.stl") {
            EXPECT_EQ(st, ENV_WARNING);
            EXPECT_NE(std::string(undertow_last_error(e.env)).find("cross-check failed"),
                      std::string::npos);
        }
        // The RexROV is a box: strip theory must say it does not hold.
        if (std::string(mesh) == "rexrov_no_props.stl") {
            EXPECT_EQ(st, ENV_WARNING);
            EXPECT_NE(std::string(undertow_last_error(e.env)).find("not slender"),
                      std::string::npos);
        }
    }
}

TEST(WavesPlugin, BadInputIsAnErrorNamingWhatIsWrong) {
    Env unknown(R"({"sea": {"amplitud_m": 1}})");
    EXPECT_EQ(unknown.status, ENV_ERROR);
    EXPECT_NE(unknown.error.find("sea.amplitud_m"), std::string::npos) << unknown.error;
    Env nofile(R"({"mesh": "/nonexistent/hull.stl"})");
    EXPECT_EQ(nofile.status, ENV_ERROR);
    EXPECT_NE(nofile.error.find("/nonexistent/hull.stl"), std::string::npos) << nofile.error;
    Env both(R"({"sea": {"omega_rad_s": 1, "period_s": 6}})");
    EXPECT_EQ(both.status, ENV_ERROR);

    Env e(R"({"strips": 12})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    double out[48], A[36], B[36];
    env_wave_condition c = condition(-1.0, 0, 0, 2);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(e.env)).find("omega"), std::string::npos);
    c = condition(1.0, 0, 0, 2);
    c.struct_size = 8;
    EXPECT_EQ(undertow_env_wave_radiation(e.env, &c, A, B), ENV_ERROR);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, nullptr, out), ENV_ERROR);
    EXPECT_EQ(undertow_env_wave_impulse_response(e.env, 2.0, 0.0, 10, A, out), ENV_ERROR);
    EXPECT_EQ(undertow_env_wave_impulse_response(e.env, 2.0, 0.1, 10, A, nullptr), ENV_ERROR);
    const double xyz[6] = {0, 0, -1, NAN, 0, -1};
    double v[6], a[6];
    EXPECT_EQ(undertow_env_wave_kinematics(e.env, 0, 2, xyz, v, a), ENV_DISCARD);
    EXPECT_TRUE(std::isfinite(v[0]));
    EXPECT_TRUE(std::isnan(v[3]) && std::isnan(a[3]));
    env_body_state b = body_at(0, 0, -2, 0, 0);
    b.orientation[0] = 2;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(e.env, 0, &b, w), ENV_ERROR);
}

TEST(WavesPlugin, CalibrationTermsActAlikeInTheFrequencyAndTimeDomains) {
    // The terms undertow diagnose fits are the plugin's own: against the
    // neutral model at the transformed condition, a sensor delay multiplies
    // by e^{-i ω_e τ}, the amplitude scale by its factor, the heading offset
    // turns β, the sectional scales combine the diffraction term linearly,
    // and a current along the waves solves the model at the intrinsic
    // frequency σ, where ω = σ + k U_c.
    const std::string base = R"("strips": 16, "sea": {"amplitude_m": 0.3, "omega_rad_s": 1.4,
        "direction_deg": 30}, "nominal": {"submergence_m": 2.5, "speed_m_s": 1.2})";
    Env neutral("{" + base + "}");
    ASSERT_EQ(neutral.status, ENV_OK) << neutral.error;
    const double tau = 0.4, scale = 1.2, offset = 10 * kPi / 180, U = 1.2, omega = 1.4;
    Env cal("{" + base +
            R"(, "calibration": {"sensor_delay_s": 0.4, "wave_amplitude_scale": 1.2,
                "heading_offset_deg": 10, "added_mass_scale": 0.5, "wave_damping_scale": 2}})");
    ASSERT_EQ(cal.status, ENV_OK) << cal.error;
    Env inertia("{" + base + R"(, "calibration": {"wave_damping_scale": 0}})");
    Env damping("{" + base + R"(, "calibration": {"added_mass_scale": 0}})");
    ASSERT_EQ(inertia.status, ENV_OK) << inertia.error;
    ASSERT_EQ(damping.status, ENV_OK) << damping.error;
    for (double beta : {0.3, 1.9, -2.7}) {
        double c_out[48], n_out[48], i_out[48], d_out[48];
        env_wave_condition c = condition(omega, beta, U, 2.5);
        ASSERT_LE(undertow_env_wave_transfer(cal.env, &c, c_out), ENV_WARNING);
        c.heading = beta + offset;
        ASSERT_LE(undertow_env_wave_transfer(neutral.env, &c, n_out), ENV_WARNING);
        ASSERT_LE(undertow_env_wave_transfer(inertia.env, &c, i_out), ENV_WARNING);
        ASSERT_LE(undertow_env_wave_transfer(damping.env, &c, d_out), ENV_WARNING);
        const double we = omega - omega * omega / 9.81 * U * std::cos(beta + offset);
        const std::complex<double> f = scale * std::polar(1.0, -we * tau);
        for (int j = 0; j < 6; ++j) {
            const auto fk = term(n_out, ENV_WAVE_TERM_FROUDE_KRYLOV, j);
            const auto d = 0.5 * term(i_out, ENV_WAVE_TERM_DIFFRACTION, j) +
                           2.0 * term(d_out, ENV_WAVE_TERM_DIFFRACTION, j);
            const auto fins = term(n_out, ENV_WAVE_TERM_FINS, j);
            const double tol = 1e-9 * (std::abs(term(n_out, ENV_WAVE_TERM_TOTAL, j)) + 1);
            EXPECT_NEAR(std::abs(term(c_out, ENV_WAVE_TERM_FROUDE_KRYLOV, j) - f * fk), 0, tol);
            EXPECT_NEAR(std::abs(term(c_out, ENV_WAVE_TERM_DIFFRACTION, j) - f * d), 0, tol);
            EXPECT_NEAR(std::abs(term(c_out, ENV_WAVE_TERM_TOTAL, j) - f * (fk + d + fins)), 0, tol)
                << "mode " << j;
        }
    }
    // In the time domain the delayed load is that of the body τ earlier.
    for (double t : {0.0, 2.1, 5.5}) {
        const double yaw = 0.6, x = 1.0, y = 2.0;
        env_body_state b = body_at(x, y, -2.5, yaw, U);
        double w[6], out[48];
        ASSERT_LE(undertow_env_wave_eval(cal.env, t, &b, w), ENV_WARNING);
        const double dir = 30 * kPi / 180 + offset, k = omega * omega / 9.81;
        env_wave_condition c = condition(omega, 30 * kPi / 180 - yaw, U, 2.5);
        ASSERT_LE(undertow_env_wave_transfer(cal.env, &c, out), ENV_WARNING);
        // The transfer already carries e^{-i ω_e τ}: the phase here is now's.
        const double theta = omega * t - k * (x * std::cos(dir) + y * std::sin(dir));
        double peak = 0;
        for (int j = 0; j < 6; ++j)
            peak = std::max(peak, 0.3 * std::abs(term(out, ENV_WAVE_TERM_TOTAL, j)));
        for (int j = 0; j < 6; ++j)
            EXPECT_NEAR(w[j],
                        std::real(0.3 * term(out, ENV_WAVE_TERM_TOTAL, j) * std::polar(1.0, theta)),
                        3e-3 * peak)
                << "t " << t << " mode " << j;
    }

    // Doppler: deep water, sqrt(g k) + k U_c = ω in closed form for √k.
    const double Uc = 0.4;
    Env doppler(R"({"strips": 16, "sea": {"amplitude_m": 0.3, "omega_rad_s": 1.4,
        "direction_deg": 0}, "nominal": {"submergence_m": 2.5},
        "calibration": {"current_along_waves_m_s": 0.4}})");
    ASSERT_EQ(doppler.status, ENV_OK) << doppler.error;
    const double sk = (-std::sqrt(9.81) + std::sqrt(9.81 + 4 * Uc * omega)) / (2 * Uc);
    const double k = sk * sk, sigma = omega - k * Uc;
    double d_out[48], n_out[48], w[6];
    env_wave_condition c = condition(omega, 0.0, 0.0, 2.5);
    ASSERT_LE(undertow_env_wave_transfer(doppler.env, &c, d_out), ENV_WARNING);
    c.omega = sigma;
    ASSERT_LE(undertow_env_wave_transfer(neutral.env, &c, n_out), ENV_WARNING);
    for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(
            std::abs(term(d_out, ENV_WAVE_TERM_TOTAL, j) - term(n_out, ENV_WAVE_TERM_TOTAL, j)), 0,
            1e-9 * (1 + std::abs(term(n_out, ENV_WAVE_TERM_TOTAL, j))));
    env_body_state b = body_at(4.0, 0.0, -2.5, 0.0, 0.0);
    ASSERT_LE(undertow_env_wave_eval(doppler.env, 3.0, &b, w), ENV_WARNING);
    const std::complex<double> crest = 0.3 * std::polar(1.0, omega * 3.0 - k * 4.0);
    for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(w[j], std::real(term(d_out, ENV_WAVE_TERM_TOTAL, j) * crest),
                    1e-6 * (1 + 0.3 * std::abs(term(d_out, ENV_WAVE_TERM_TOTAL, j))));
    // A current against the waves that blocks them is refused, naming the key.
    Env blocked(R"({"strips": 16, "sea": {"omega_rad_s": 3.0},
        "calibration": {"current_along_waves_m_s": -1.0}})");
    EXPECT_EQ(blocked.status, ENV_ERROR);
    EXPECT_NE(blocked.error.find("current_along_waves_m_s"), std::string::npos) << blocked.error;
}

// Issue 29: no warning at an encounter frequency near zero (0.04 rad/s) or
// below it (-1.79 rad/s printed without comment). Deep water, following
// seas: omega_e = omega - omega^2 U / g.
TEST(WavesPlugin, AnEncounterFrequencyNearZeroOrNegativeIsSaid) {
    Env e(R"({"strips": 12, "corrections": "none"})");
    ASSERT_LE(e.status, ENV_WARNING) << e.error;
    double out[48];
    const double omega = 1.0, k = omega * omega / 9.81;
    const struct {
        double omega_e;
        const char *words;
    } cases[] = {{0.04, "under a tenth of the wave's"}, {-0.53, "is negative"}};
    for (const auto &c : cases) {
        env_wave_condition cond = condition(omega, 0.0, (omega - c.omega_e) / k, 3.0);
        EXPECT_EQ(undertow_env_wave_transfer(e.env, &cond, out), ENV_WARNING);
        const std::string m = undertow_last_error(e.env);
        EXPECT_NE(m.find(c.words), std::string::npos) << m;
    }
    env_wave_condition head = condition(omega, kPi, 2.0, 3.0); // omega_e 1.2: nothing to say
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &head, out), ENV_OK) << undertow_last_error(e.env);
}

// The mean second-order load through the ABI, against the small-body limit
// 2πρg a³k²e^{-2kf} of a sphere (tests/unit/mean_wave_load_test.cpp derives
// it), and what it says where it leaves something out.
TEST(WavesPlugin, MeanLoadIsTheSmallSpheresLimitAndSaysWhatItLeavesOut) {
    Env e(R"({"mesh": "builtin:sphere"})");
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    const env_plugin_info *info = undertow_plugin_get_info(undertow_env_plugin(e.env));
    EXPECT_TRUE(info->capabilities & ENV_CAP_WAVE_MEAN_LOAD);
    const double a = 0.1, f = 1.0, k = 1.0, omega = std::sqrt(9.81 * k);
    env_wave_condition c = condition(omega, 0.7, 0.0, f);
    double out[6];
    ASSERT_EQ(undertow_env_wave_mean_load(e.env, &c, out), ENV_OK) << undertow_last_error(e.env);
    const double limit = 2 * kPi * 1025 * 9.81 * a * a * a * k * k * std::exp(-2 * k * f);
    EXPECT_NEAR(out[2] / limit, 1.0, 0.02);
    EXPECT_LT(std::hypot(out[0], out[1]), 0.01 * out[2]);

    c.speed = 1.5;
    EXPECT_EQ(undertow_env_wave_mean_load(e.env, &c, out), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(e.env)).find("zero speed"), std::string::npos);
    c.speed = 0;
    EXPECT_EQ(undertow_env_wave_mean_load(e.env, &c, nullptr), ENV_ERROR);
    c.submergence = 0.05; // the sphere's top above the surface
    EXPECT_EQ(undertow_env_wave_mean_load(e.env, &c, out), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(e.env)).find("breaches"), std::string::npos);

    Env shallow(R"({"mesh": "builtin:sphere", "water": {"depth_m": 10}})");
    ASSERT_EQ(shallow.status, ENV_OK) << shallow.error;
    c.submergence = f;
    EXPECT_EQ(undertow_env_wave_mean_load(shallow.env, &c, out), ENV_WARNING);
    EXPECT_NE(std::string(undertow_last_error(shallow.env)).find("unbounded fluid"),
              std::string::npos);
    EXPECT_NEAR(out[2] / limit, 1.0, 0.05); // ten diameters of water: nearly deep
}

// "body": {"motion": "free"}: the builtin sphere, neutrally buoyant by
// default, rides with the water and its mean load nearly vanishes; a free
// body's motion is the frequency domain's, which a host stepping the body in
// time makes itself, so it does not go with "second_order": true.
TEST(WavesPlugin, AFreeBodysMeanLoadThroughTheAbiAndWhereItIsRefused) {
    Env held(R"({"mesh": "builtin:sphere"})");
    Env free(
        R"({"mesh": "builtin:sphere", "body": {"motion": "free", "inertia_kg_m2": [0.017, 0.017, 0.017]}})");
    ASSERT_EQ(held.status, ENV_OK) << held.error;
    ASSERT_EQ(free.status, ENV_OK) << free.error;
    const double k = 1.0, omega = std::sqrt(9.81 * k);
    env_wave_condition c = condition(omega, 0.7, 0.0, 1.0);
    double h[6], f[6];
    ASSERT_EQ(undertow_env_wave_mean_load(held.env, &c, h), ENV_OK)
        << undertow_last_error(held.env);
    ASSERT_EQ(undertow_env_wave_mean_load(free.env, &c, f), ENV_OK)
        << undertow_last_error(free.env);
    EXPECT_GT(h[2], 0);
    EXPECT_LT(std::fabs(f[2]), 0.02 * h[2]) << f[2] << " against " << h[2];

    Env both(
        R"({"mesh": "builtin:sphere", "second_order": true, "body": {"motion": "free", "inertia_kg_m2": [1, 1, 1]}})");
    EXPECT_EQ(both.status, ENV_ERROR);
    EXPECT_NE(both.error.find("body.motion"), std::string::npos) << both.error;
    EXPECT_NE(both.error.find("\"held\""), std::string::npos) << both.error;
    Env no_inertia(R"({"mesh": "builtin:sphere", "body": {"motion": "free"}})");
    EXPECT_EQ(no_inertia.status, ENV_ERROR);
    EXPECT_NE(no_inertia.error.find("inertia_kg_m2"), std::string::npos) << no_inertia.error;
}

// "second_order": true adds the mean load to env_wave_eval: in a regular wave
// the wrench with it less the wrench without is A² times env_wave_mean_load,
// at every time (no slowly varying part with one component).
TEST(WavesPlugin, SecondOrderAddsTheMeanLoadToTheWrench) {
    const std::string sea =
        R"("mesh": "builtin:sphere", "free_surface_panels": 400, "nominal": {"submergence_m": 0.5}, "sea": {"amplitude_m": 0.4, "omega_rad_s": 2.5, "direction_deg": 90})";
    Env on("{" + sea + R"(, "second_order": true})"), off("{" + sea + "}"),
        alone("{" + sea + R"(, "second_order": true, "terms": {"first_order": false}})");
    ASSERT_EQ(on.status, ENV_OK) << on.error;
    ASSERT_EQ(off.status, ENV_OK) << off.error;
    ASSERT_EQ(alone.status, ENV_OK) << alone.error;
    Env nothing("{" + sea + R"(, "terms": {"first_order": false}})");
    EXPECT_EQ(nothing.status, ENV_ERROR);
    EXPECT_NE(nothing.error.find("terms.first_order"), std::string::npos) << nothing.error;
    env_wave_condition c = condition(2.5, kPi / 2, 0.0, 0.5);
    double mean[6];
    ASSERT_EQ(undertow_env_wave_mean_load(on.env, &c, mean), ENV_OK);
    EXPECT_GT(mean[2], 0.0);
    for (double t : {0.0, 0.9, 3.1}) {
        env_body_state b = body_at(1.0, 2.0, -0.5, 0.0, 0.0);
        double w_on[6], w_off[6], w_alone[6];
        ASSERT_LE(undertow_env_wave_eval(on.env, t, &b, w_on), ENV_WARNING);
        ASSERT_LE(undertow_env_wave_eval(off.env, t, &b, w_off), ENV_WARNING);
        ASSERT_LE(undertow_env_wave_eval(alone.env, t, &b, w_alone), ENV_WARNING);
        for (int j = 0; j < 6; ++j) {
            EXPECT_NEAR(w_on[j] - w_off[j], 0.16 * mean[j], 1e-9 * (1 + std::fabs(mean[2])))
                << "t " << t << " mode " << j;
            EXPECT_NEAR(w_alone[j], 0.16 * mean[j], 1e-9 * (1 + std::fabs(mean[2])));
        }
    }
}
