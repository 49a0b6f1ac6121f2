// The BEM database as the wave model, through the loader: the entry points
// give the file's values (FORMATS.md's samples), Capytaine's and WAMIT's
// forms of one solution agree, the time-domain wrench is the transfer in
// time, every way out of the table warns, and bad configurations are errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "plugin_instance.hpp"
#include "undertow/loader.h"

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kBem = UNDERTOW_SHARED_BEM;

struct Env : PluginInstance {
    explicit Env(const std::string &config) : PluginInstance("waves", config) {}
};

std::string capytaine(const std::string &extra = "") {
    return R"({"model": "database", "database": {"format": "capytaine", "path": ")" + kBem +
           R"(/remus_d2_capytaine.nc"})" + extra + "}";
}

std::string wamit(const std::string &extra = "") {
    return R"({"model": "database", "database": {"format": "wamit", "wamit_indices": "motion_force", "path": ")" +
           kBem + R"(/remus_d2_wamit"})" + extra + "}";
}

env_wave_condition condition(double omega, double heading, double speed, double submergence) {
    return {sizeof(env_wave_condition), 0, omega, heading, speed, submergence};
}

std::complex<double> term(const double *out, int t, int mode) {
    return {out[(t * 6 + mode) * 2], out[(t * 6 + mode) * 2 + 1]};
}

std::string message(undertow_env *e) { return undertow_last_error(e); }

} // namespace

TEST(WavesDatabase, EntryPointsGiveTheFilesValues) {
    Env e(capytaine());
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    double out[48];
    env_wave_condition c = condition(2.0, kPi / 2, 0.0, 2.0);
    ASSERT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_OK) << message(e.env);
    // FORMATS.md: heave excitation at 2 rad/s in beam seas, e^{+iωt}.
    EXPECT_NEAR(term(out, ENV_WAVE_TERM_TOTAL, 2).real(), -111.631, 1e-3);
    EXPECT_NEAR(term(out, ENV_WAVE_TERM_TOTAL, 2).imag(), 0.04601, 1e-5);
    EXPECT_EQ(term(out, ENV_WAVE_TERM_FINS, 2), std::complex<double>(0.0));
    const auto sum =
        term(out, ENV_WAVE_TERM_FROUDE_KRYLOV, 2) + term(out, ENV_WAVE_TERM_DIFFRACTION, 2);
    EXPECT_NEAR(std::abs(sum - term(out, ENV_WAVE_TERM_TOTAL, 2)), 0.0, 1e-9 * 111.6);
    c = condition(2.0, 0.0, 0.0, 2.0);
    ASSERT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_OK);
    EXPECT_NEAR(term(out, ENV_WAVE_TERM_TOTAL, 4).real(), -0.43703, 1e-5);
    EXPECT_NEAR(term(out, ENV_WAVE_TERM_TOTAL, 4).imag(), -4.57092, 1e-5);
    double a[36], b[36];
    ASSERT_EQ(undertow_env_wave_radiation(e.env, &c, a, b), ENV_OK);
    EXPECT_NEAR(a[6 * 2 + 2], 30.7845, 1e-4);
    EXPECT_NEAR(b[6 * 2 + 2], 0.051970, 1e-6);
}

TEST(WavesDatabase, CapytaineAndWamitGiveOneSolution) {
    Env n(capytaine()), w(wamit());
    ASSERT_EQ(n.status, ENV_OK) << n.error;
    ASSERT_EQ(w.status, ENV_OK) << w.error;
    for (double omega : {0.7, 2.0, 2.6, 5.0})
        for (double beta : {0.0, 0.3, 2.0, 4.0}) {
            env_wave_condition c = condition(omega, beta, 0.0, 2.0);
            double xn[48], xw[48], an[36], bn[36], aw[36], bw[36];
            undertow_env_wave_transfer(n.env, &c, xn);
            undertow_env_wave_transfer(w.env, &c, xw);
            undertow_env_wave_radiation(n.env, &c, an, bn);
            undertow_env_wave_radiation(w.env, &c, aw, bw);
            // 7 printed digits, and ω = 2π/PER off the grid by 1e-6: 3e-5 of
            // the largest force or moment between the nodes.
            for (int t = 0; t < 4; ++t) {
                double largest[2] = {0, 0};
                for (int j = 0; j < 6; ++j)
                    largest[j / 3] = std::max(largest[j / 3], std::abs(term(xn, t, j)));
                for (int j = 0; j < 6; ++j)
                    EXPECT_LE(std::abs(term(xw, t, j) - term(xn, t, j)),
                              3e-5 * largest[j / 3] + 1e-12)
                        << "term " << t << " mode " << j << " at " << omega << " rad/s, " << beta;
            }
            double amax = 0, bmax = 0;
            for (int i = 0; i < 36; ++i) {
                amax = std::max(amax, std::fabs(an[i]));
                bmax = std::max(bmax, std::fabs(bn[i]));
            }
            for (int i = 0; i < 36; ++i) {
                EXPECT_NEAR(aw[i], an[i], 3e-5 * amax);
                EXPECT_NEAR(bw[i], bn[i], 3e-5 * bmax);
            }
        }
}

TEST(WavesDatabase, TimeDomainWrenchIsTheTransferInTime) {
    const double A = 0.2, omega = 2.3, dir = 0.6;
    Env e(capytaine(R"(, "sea": {"amplitude_m": 0.2, "omega_rad_s": 2.3, "direction_deg": )" +
                    std::to_string(dir * 180 / kPi) + "}"));
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    const double k = omega * omega / 9.81;
    for (double yaw : {0.0, 1.1, -2.4})
        for (double t : {0.0, 0.9, 5.3}) {
            env_body_state s{};
            s.struct_size = sizeof s;
            s.position[0] = 1.5;
            s.position[1] = -0.5;
            s.position[2] = -2.0;
            s.orientation[0] = std::cos(yaw / 2);
            s.orientation[3] = std::sin(yaw / 2);
            double w[6], out[48];
            ASSERT_EQ(undertow_env_wave_eval(e.env, t, &s, w), ENV_OK) << message(e.env);
            env_wave_condition c = condition(omega, dir - yaw, 0.0, 2.0);
            ASSERT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_OK);
            const double theta = omega * t - k * (1.5 * std::cos(dir) - 0.5 * std::sin(dir));
            double scale = 0;
            for (int j = 0; j < 6; ++j)
                scale = std::max(scale, std::abs(term(out, ENV_WAVE_TERM_TOTAL, j)) * A);
            for (int j = 0; j < 6; ++j)
                EXPECT_NEAR(
                    w[j], std::real(term(out, ENV_WAVE_TERM_TOTAL, j) * A * std::polar(1.0, theta)),
                    2e-3 * scale)
                    << "yaw " << yaw << " t " << t << " mode " << j;
        }
    double ainf[36];
    std::vector<double> kernel(36 * 100);
    ASSERT_EQ(undertow_env_wave_impulse_response(e.env, 2.0, 0.05, 100, ainf, kernel.data()),
              ENV_OK);
    EXPECT_NEAR(ainf[6 * 2 + 2], 30.0, 1.5); // A33 at 6 rad/s
    EXPECT_GT(kernel[6 * 2 + 2], 0.0);       // K33(0) = (2/π) ∫ B33 dω
}

TEST(WavesDatabase, LeavingTheTableWarns) {
    Env e(capytaine());
    ASSERT_EQ(e.status, ENV_OK) << e.error;
    double out[48];
    env_wave_condition c = condition(8.0, 0.0, 0.0, 2.0);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_WARNING);
    EXPECT_NE(message(e.env).find("outside its frequencies"), std::string::npos) << message(e.env);
    c = condition(2.0, 0.0, 1.5, 2.0);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_WARNING);
    EXPECT_NE(message(e.env).find("zero-speed"), std::string::npos) << message(e.env);
    // Deeper: the exciting load follows the wave's decay, with a warning.
    double at2[48];
    c = condition(2.0, kPi / 2, 0.0, 2.0);
    undertow_env_wave_transfer(e.env, &c, at2);
    c = condition(2.0, kPi / 2, 0.0, 3.0);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_WARNING);
    EXPECT_NE(message(e.env).find("computed 2 m down"), std::string::npos) << message(e.env);
    EXPECT_NEAR(std::abs(term(out, ENV_WAVE_TERM_TOTAL, 2) / term(at2, ENV_WAVE_TERM_TOTAL, 2)),
                std::exp(-4.0 / 9.81), 1e-9);
    // A symmetric hull: waves from the right are the mirror of waves from the left.
    c = condition(2.0, 1.5 * kPi, 0.0, 2.0);
    EXPECT_EQ(undertow_env_wave_transfer(e.env, &c, out), ENV_OK);
    EXPECT_NEAR(term(out, ENV_WAVE_TERM_TOTAL, 2).real(), -111.631, 1e-3);
    // A moving vehicle in a database sea warns at every step.
    Env m(capytaine(R"(, "nominal": {"speed_m_s": 1.0})"));
    ASSERT_EQ(m.status, ENV_OK) << m.error;
    env_body_state s{};
    s.struct_size = sizeof s;
    s.position[2] = -2.0;
    s.orientation[0] = 1;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(m.env, 0.0, &s, w), ENV_WARNING);
}

TEST(WavesDatabase, BadConfigurationsAreErrorsNamingWhat) {
    Env missing(R"({"model": "database", "database": {"path": "/nonexistent/x.nc"}})");
    EXPECT_EQ(missing.status, ENV_ERROR);
    EXPECT_NE(missing.error.find("/nonexistent/x.nc"), std::string::npos) << missing.error;
    Env no_path(R"({"model": "database", "database": {"format": "wamit"}})");
    EXPECT_EQ(no_path.status, ENV_ERROR);
    EXPECT_NE(no_path.error.find("database.path"), std::string::npos) << no_path.error;
    Env no_model(R"({"database": {"path": "x.nc"}})");
    EXPECT_EQ(no_model.status, ENV_ERROR);
    EXPECT_NE(no_model.error.find("model"), std::string::npos) << no_model.error;
    Env water(capytaine(R"(, "water": {"density_kg_m3": 1000})"));
    EXPECT_EQ(water.status, ENV_ERROR);
    EXPECT_NE(water.error.find("not the database's"), std::string::npos) << water.error;
    Env not_nc(R"({"model": "database", "database": {"path": ")" + kBem +
               R"(/remus_d2_wamit.1"}})");
    EXPECT_EQ(not_nc.status, ENV_ERROR);
    EXPECT_NE(not_nc.error.find("remus_d2_wamit.1"), std::string::npos) << not_nc.error;
}
