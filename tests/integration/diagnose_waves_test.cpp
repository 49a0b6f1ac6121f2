// undertow diagnose on wave-load measurements with a hidden effect: a
// generator makes a frequency table from the Froude-Krylov-only model plus
// one effect drawn at random with random parameters (each effect is a term
// of the wave plugin, so the truth is the plugin itself through the ABI),
// plus 2 % noise; the tool must name the effect and recover its parameter,
// and name nothing when there is nothing. Then the seed's story (the full
// model's data against the Froude-Krylov-only model), a tank time series
// made by the time-domain wrench, repeatability and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "records/database_record.hpp"
#include "records/wave_record.hpp"
#include "undertow/loader.h"
#include "undertow/sdk/plugin.hpp"
#include "waves/diagnose_waves.hpp"
#include "waves/wave_effects.hpp"
#include "waves/wave_synthesis.hpp"

using namespace undertow::diagnose;

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kBemDir = std::string(UNDERTOW_SOURCE_DIR) + "/../shared/bem";

// The seed's model: Froude-Krylov only, on a coarser cut for test speed.
const nlohmann::json kBaseline = {
    {"plugin", "waves"},
    {"config", {{"strips", 20}, {"terms", {{"diffraction", false}, {"fins", false}}}}}};

// 7 frequencies, 4 headings, at rest and at 1.5 m/s, 0.75 and 2 m down (560
// measurements): near the surface the wave damping is large enough to see
// through 2 % noise. Five frequencies were tried and lose the seed's story;
// the campaign below uses the same table.
WaveTableGrid test_grid() {
    WaveTableGrid g = default_wave_grid();
    g.omegas = {0.6, 1.0, 1.4, 1.8, 2.2, 2.6, 3.0};
    g.headings_deg = {0, 60, 120, 180};
    g.submergences = {0.75, 2.0};
    return g;
}

struct Hidden {
    std::set<std::string> effects;
    nlohmann::json truth = kBaseline["config"]; // the plugin configuration that made the data
    std::map<std::string, double> value;        // the hidden parameter of each effect
};

Hidden draw(const std::set<std::string> &effects, uint64_t seed) {
    std::mt19937_64 g(seed);
    auto U = [&](double a, double b) {
        return a + (b - a) * static_cast<double>(g() >> 11) * 0x1.0p-53;
    };
    auto sign = [&] { return g() & 1 ? 1.0 : -1.0; };
    Hidden h;
    h.effects = effects;
    auto &t = h.truth["terms"];
    auto &c = h.truth["calibration"];
    c = nlohmann::json::object();
    if (effects.count("diffraction_inertia") || effects.count("radiation_damping")) {
        t["diffraction"] = true;
        c["added_mass_scale"] = 0.0, c["wave_damping_scale"] = 0.0;
    }
    if (effects.count("diffraction_inertia"))
        c["added_mass_scale"] = h.value["diffraction_inertia"] = U(0.5, 1.5);
    if (effects.count("radiation_damping"))
        c["wave_damping_scale"] = h.value["radiation_damping"] = U(0.7, 2.0);
    if (effects.count("fin_lift"))
        t["fins"] = true, c["fin_lift_scale"] = h.value["fin_lift"] = U(0.5, 1.5);
    if (effects.count("time_delay")) c["sensor_delay_s"] = h.value["time_delay"] = U(0.03, 0.3);
    if (effects.count("amplitude_scale"))
        c["wave_amplitude_scale"] = h.value["amplitude_scale"] = 1 + sign() * U(0.05, 0.2);
    if (effects.count("heading_offset"))
        c["heading_offset_deg"] = h.value["heading_offset"] = sign() * U(3, 25);
    if (effects.count("doppler_current"))
        c["current_along_waves_m_s"] = h.value["doppler_current"] = sign() * U(0.15, 0.6);
    return h;
}

// What each effect's parameter is called, and how close it must come.
const std::map<std::string, std::pair<std::string, double>> kTolerance = {
    {"diffraction_inertia", {"added_mass_scale", 0.03}},
    {"radiation_damping", {"wave_damping_scale", 0.15}},
    {"fin_lift", {"fin_lift_scale", 0.03}},
    {"time_delay", {"sensor_delay_s", 0.005}},
    {"amplitude_scale", {"wave_amplitude_scale", 0.01}},
    {"heading_offset", {"heading_offset_deg", 0.5}},
    {"doppler_current", {"current_along_waves_m_s", 0.03}},
};

// The table goes through the file format and its reader, as a user's would.
nlohmann::json run(const Hidden &h, uint64_t seed, const std::string &name) {
    const WaveRecord made = synthesize_wave_table(h.truth, test_grid(), 0.02, seed);
    const std::string path =
        (std::filesystem::temp_directory_path() / ("undertow_diag_waves_" + name + ".csv"))
            .string();
    write_wave_table(made, path);
    return to_json(diagnose_waves(kBaseline, read_wave_record(path), DiagnoseOptions{}));
}

std::set<std::string> named(const nlohmann::json &r) {
    std::set<std::string> s;
    for (const auto &c : r["causes"]) s.insert(c["effect"].get<std::string>());
    return s;
}

class DiagnoseWavesHidden : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(DiagnoseWavesHidden, EffectIsNamedAndItsParameterRecovered) {
    const std::string effect = GetParam();
    const uint64_t seed = std::hash<std::string>{}(effect) % 100000;
    const Hidden h = draw({effect}, seed);
    const auto r = run(h, seed + 1, effect);
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    const auto &[key, tol] = kTolerance.at(effect);
    EXPECT_NEAR(r["causes"][0]["parameters"][key].get<double>(), h.value.at(effect), tol) << key;
    EXPECT_GT(r["gain"].get<double>(), 1.2);
    // The extended configuration loads and carries the term.
    EXPECT_TRUE(r["extended_config"]["config"]["calibration"].contains(key))
        << r["extended_config"].dump();
}

INSTANTIATE_TEST_SUITE_P(EveryEffect, DiagnoseWavesHidden,
                         ::testing::Values("diffraction_inertia", "radiation_damping", "fin_lift",
                                           "time_delay", "amplitude_scale", "heading_offset",
                                           "doppler_current"));

TEST(DiagnoseWaves, NothingHiddenNamesNothing) {
    for (uint64_t seed : {11u, 12u}) {
        const auto r = run(draw({}, seed), seed, "none" + std::to_string(seed));
        EXPECT_TRUE(r["causes"].empty()) << r["causes"].dump(1);
        EXPECT_NEAR(r["gain"].get<double>(), 1.0, 1e-9);
        // Noise of 2 % per part is 2.8 % of the complex load: what is left.
        EXPECT_NEAR(r["heldout_rms_after"].get<double>(), 0.028, 0.004);
    }
}

TEST(DiagnoseWaves, TwoEffectsGiveTwoCausesEachPaying) {
    const Hidden h = draw({"diffraction_inertia", "time_delay"}, 21);
    const auto r = run(h, 22, "two");
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    for (const auto &c : r["causes"]) {
        EXPECT_LT(c["heldout_rms_after"].get<double>(), c["heldout_rms_before"].get<double>());
        const std::string e = c["effect"];
        const auto &[key, tol] = kTolerance.at(e);
        EXPECT_NEAR(c["parameters"][key].get<double>(), h.value.at(e), tol) << e;
    }
}

TEST(DiagnoseWaves, SameDataSameAnswer) {
    const Hidden h = draw({"heading_offset"}, 31);
    EXPECT_EQ(run(h, 32, "repeat").dump(), run(h, 32, "repeat").dump());
}

TEST(DiagnoseWavesConcurrency, OneThreadAndTwoGiveTheSameAnswerBitForBit) {
    // Small enough for ThreadSanitizer: 8 conditions, five modes.
    WaveTableGrid g = test_grid();
    g.omegas = {0.8, 1.6, 2.4, 3.0};
    g.headings_deg = {60, 150};
    g.speeds = {1.5};
    g.submergences = {1.0};
    const Hidden h = draw({"heading_offset"}, 51);
    const WaveRecord rec = synthesize_wave_table(h.truth, g, 0.02, 52);
    DiagnoseOptions one, two;
    one.threads = 1, two.threads = 2;
    const auto a = to_json(diagnose_waves(kBaseline, rec, one)),
               b = to_json(diagnose_waves(kBaseline, rec, two));
    EXPECT_EQ(a.dump(), b.dump());
}

TEST(DiagnoseWaves, TheSeedsStoryFroudeKrylovOnlyAgainstTheFullModel) {
    // The seed's strip theory had Froude-Krylov alone, and its phases were
    // far from the data. Data from the full model (every term, computed
    // coefficients), and the tool starting from Froude-Krylov only.
    nlohmann::json full = kBaseline["config"];
    full.erase("terms");
    Hidden h;
    h.truth = full;
    const auto r = run(h, 41, "story");
    // What is wrong: Froude-Krylov alone gives half the heave load (the
    // added mass carries as much again, C_m = 2).
    EXPECT_LT(r["baseline"]["by_channel"]["heave"]["amplitude_ratio"].get<double>(), 0.7);
    ASSERT_GE(r["causes"].size(), 2u) << r["causes"].dump(1);
    EXPECT_EQ(r["causes"][0]["effect"], "diffraction_inertia");
    const auto got = named(r);
    EXPECT_TRUE(got.count("fin_lift"));
    EXPECT_TRUE(got.count("radiation_damping"));
    EXPECT_GT(r["gain"].get<double>(), 10.0);
    for (const auto &c : r["causes"]) {
        const std::string e = c["effect"];
        EXPECT_TRUE(e == "diffraction_inertia" || e == "fin_lift" || e == "radiation_damping") << e;
        EXPECT_NEAR(c["parameters"][kTolerance.at(e).first].get<double>(), 1.0,
                    e == "radiation_damping" ? 0.15 : 0.03)
            << e;
    }
}

namespace {

// A table made noiseless by `truth`, then changed row by row by `spoil`
// (outside the plugin, as a faulty instrument would), then 2 % noise of
// each mode's RMS load.
WaveRecord spoiled_table(const nlohmann::json &truth, uint64_t seed,
                         const std::function<cplx(const WaveMeasurement &)> &spoil) {
    WaveRecord rec = synthesize_wave_table(truth, test_grid(), 0.0, seed);
    std::map<int, std::pair<double, size_t>> rms;
    for (auto &m : rec.rows) {
        m.load = spoil(m);
        auto &[s, n] = rms[m.mode];
        s += std::norm(m.load), ++n;
    }
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    for (auto &m : rec.rows) {
        const auto &[s, n] = rms[m.mode];
        const double sd = 0.02 * std::sqrt(s / static_cast<double>(n));
        const double re = normal(rng), im = normal(rng);
        m.load += sd * cplx(re, im);
    }
    return rec;
}

} // namespace

TEST(DiagnoseWavesHonesty, AMiscalibratedHeaveCellIsAChannelGainAndNothingIsLeft) {
    // The full model's loads, the heave channel alone read 0.9 times too
    // small (a load cell's calibration), 2 % noise; the model is the full
    // model itself. Before channel effects existed this named a current.
    nlohmann::json full = kBaseline["config"];
    full.erase("terms");
    const WaveRecord rec = spoiled_table(
        full, 61, [](const WaveMeasurement &m) { return m.mode == 2 ? 0.9 * m.load : m.load; });
    const auto r =
        to_json(diagnose_waves({{"plugin", "waves"}, {"config", full}}, rec, DiagnoseOptions{}));
    ASSERT_EQ(named(r), std::set<std::string>{"channel_gain_heave"}) << r["causes"].dump(1);
    const auto &p = r["causes"][0]["parameters"];
    EXPECT_NEAR(p["channel_gain"].get<double>(), 0.9, 0.01);
    EXPECT_NEAR(p["channel_phase_deg"].get<double>(), 0.0, 1.0);
    EXPECT_TRUE(r["unexplained"]["judged"].get<bool>());
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    // The extended configuration carries it for the plugin.
    EXPECT_NEAR(r["extended_config"]["config"]["calibration"]["channel_gain"][2].get<double>(), 0.9,
                0.01);
    EXPECT_LT(r["heldout_rms_after"].get<double>(), 0.035);
}

TEST(DiagnoseWavesHonesty, ALowPassOutsideTheLibraryIsNeverACauseThatDoesNotPay) {
    // Every channel through a first-order low-pass, 1/(1 + i ω_e τ) with
    // τ = 0.25 s: no effect of the library has this form (a delay has its
    // phase, not its fall in amplitude). Data from the Froude-Krylov model
    // itself, so that only the filter is to be found.
    const double tau = 0.25;
    const WaveRecord rec = spoiled_table(kBaseline["config"], 71, [&](const WaveMeasurement &m) {
        const double k = m.omega * m.omega / 9.80665;
        const double we = std::fabs(m.omega - k * m.speed * std::cos(m.heading));
        return m.load / cplx(1.0, we * tau);
    });
    const auto r = to_json(diagnose_waves(kBaseline, rec, DiagnoseOptions{}));
    for (const auto &c : r["causes"]) {
        // Each named cause paid significantly in its round.
        const std::string e = c["effect"];
        const auto &t = c["tried"][e];
        EXPECT_GT(t["payment_z"].get<double>(), t["critical_z"].get<double>()) << e;
        EXPECT_LT(c["heldout_rms_after"].get<double>(), c["heldout_rms_before"].get<double>());
    }
    // What is left is told truthfully: against the 2 % noise (2.8 % of a
    // complex load), a remainder the test calls noise must be near it.
    ASSERT_TRUE(r["unexplained"]["judged"].get<bool>());
    const bool significant = r["unexplained"]["significant"];
    const double left = r["heldout_rms_after"];
    if (!significant) {
        EXPECT_LT(left, 0.036) << r["unexplained"].dump(1);
    } else {
        EXPECT_GT(left, 0.03) << r["unexplained"].dump(1);
    }
    if (r["causes"].empty()) {
        EXPECT_TRUE(significant);
    }
}

TEST(DiagnoseWavesHonesty, OnTheBemsLoadsOnlyModelTermsAreNamedAndTheRestIsSaid) {
    // Data nobody here made: the Capytaine BEM database of the REMUS hull
    // (../shared/bem, excitation = Froude-Krylov + diffraction, zero speed,
    // no noise), against the strips model of that hull. Its waves are
    // exactly as stated and it has no sensor, so no sensor or sea-state
    // effect may be named; what neither strips nor their 3-D corrections
    // carry (about 1 %, docs/waves.md) is left unexplained.
    auto config = [](const std::string &name) {
        nlohmann::json c;
        std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/" + name) >> c;
        return c;
    };
    // The file as undertow diagnose --data reads it: its own nodes, no
    // interpolation by the plugin.
    const WaveRecord rec = read_database_record(kBemDir + "/remus_d2_capytaine.nc");
    const nlohmann::json strips = {{"plugin", "waves"},
                                   {"config", config("waves_remus_hull_strips.json")}};
    const auto r = to_json(diagnose_waves(strips, rec, DiagnoseOptions{}));
    ASSERT_FALSE(r["causes"].empty());
    for (const auto &c : r["causes"])
        EXPECT_EQ(wave_effect_kind(c["effect"]), "model_term") << c.dump(1);
    // A solver's table: no sensor effect is tried (its surge excitation is
    // 0.996 of the converged BEM's, FORMATS.md, which a load cell's gain
    // would fit). The strips' own 3-D corrections first (held-out 0.078 ->
    // 0.008 when measured), with what the 3-D solution on the mesh gives:
    // its added masses against the BEM's at 2 rad/s (measured within 0.4 %;
    // the strips' A22 is 9 % and A55 29 % high) and the heave-pitch
    // coupling that strips miss (measured 0.276 kg m against 0.257).
    EXPECT_TRUE(r.contains("not_tried"));
    const auto &first = r["causes"][0];
    EXPECT_EQ(first["effect"], "corrections_3d") << first.dump(1);
    EXPECT_EQ(first["parameters"]["corrections"], "3d");
    EXPECT_LT(first["heldout_rms_after"].get<double>(),
              0.2 * first["heldout_rms_before"].get<double>());
    const auto &a3 = first["parameters"]["solution"]["corrected_3d"];
    const auto &as = first["parameters"]["solution"]["strips"];
    nlohmann::json ref;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/../shared/bem/reference.json") >> ref;
    nlohmann::json bem_a;
    for (const auto &x : ref["cases"]["remus_d2"]["radiation"])
        if (x["omega"].get<double>() == 2.0) bem_a = x["added_mass"];
    ASSERT_FALSE(bem_a.is_null());
    const std::pair<const char *, std::pair<int, int>> diagonal[] = {{"A11_kg", {0, 0}},
                                                                     {"A22_kg", {1, 1}},
                                                                     {"A33_kg", {2, 2}},
                                                                     {"A55_kg_m2", {4, 4}},
                                                                     {"A66_kg_m2", {5, 5}}};
    for (const auto &[key, ij] : diagonal) {
        const double b = bem_a[ij.first][ij.second];
        EXPECT_NEAR(a3[key].get<double>(), b, 0.01 * b) << key;
    }
    const double bem_a35 = bem_a[2][4];
    EXPECT_NEAR(a3["A35_kg_m"].get<double>(), bem_a35, 0.10 * bem_a35);
    EXPECT_GT(as["A55_kg_m2"].get<double>(), 1.2 * bem_a[4][4].get<double>()); // what they remove
    EXPECT_LT(std::abs(as["A35_kg_m"].get<double>()), 0.05 * bem_a35);
    const auto &u = r["unexplained"];
    ASSERT_TRUE(u["judged"].get<bool>());
    EXPECT_TRUE(u["significant"].get<bool>()) << u.dump(1);
    // Located by mode: what the corrected strips still miss, in most modes.
    EXPECT_GE(u["structured_modes"].size(), 3u) << u["structured_modes"];
    EXPECT_TRUE(u["by_mode"]["heave"]["significant"].get<bool>());
}

TEST(DiagnoseWavesRecords, ABemDatabaseIsMeasurementsInTheProjectsConventions) {
    // Both formats of the one solution (FORMATS.md: 7 printed digits apart)
    // give the same table: every frequency, direction and mode at the file's
    // submergence and depth, zero speed, for 0.1 m waves.
    const WaveRecord nc = read_database_record(kBemDir + "/remus_d2_capytaine.nc");
    DatabaseRecordSettings w;
    w.submergence = 2.0; // the WAMIT files do not hold it
    const WaveRecord wamit = read_database_record(kBemDir + "/remus_d2_wamit.1", w);
    ASSERT_EQ(nc.rows.size(), 6u * 5u * 6u);
    ASSERT_EQ(wamit.rows.size(), nc.rows.size());
    double largest = 0;
    for (const auto &m : nc.rows) largest = std::max(largest, std::abs(m.load));
    for (size_t r = 0; r < nc.rows.size(); ++r) {
        const WaveMeasurement &a = nc.rows[r], &b = wamit.rows[r];
        EXPECT_NEAR(a.omega, b.omega, 1e-6 * a.omega); // WAMIT writes periods
        EXPECT_NEAR(a.heading, b.heading, 1e-12);
        EXPECT_EQ(a.mode, b.mode);
        EXPECT_TRUE(std::isinf(a.depth));
        EXPECT_EQ(a.submergence, 2.0);
        EXPECT_EQ(a.speed, 0.0);
        EXPECT_EQ(a.wave_amplitude, 0.1);
        EXPECT_LE(std::abs(a.load - b.load), 1e-6 * largest) << "row " << r;
    }
    // FORMATS.md's sample, heave at 2 rad/s in beam seas, in e^{+iωt}
    // (the NetCDF's e^{-iωt} conjugated): -111.631 + 0.04601 i N per metre.
    const auto heave = std::find_if(nc.rows.begin(), nc.rows.end(), [](const WaveMeasurement &m) {
        return m.omega == 2.0 && std::abs(m.heading - kPi / 2) < 1e-9 && m.mode == 2;
    });
    ASSERT_NE(heave, nc.rows.end());
    EXPECT_NEAR(heave->load.real(), -11.1631, 1e-4);
    EXPECT_NEAR(heave->load.imag(), 0.004601, 1e-6);
    EXPECT_TRUE(looks_like_database("a/b.nc") && looks_like_database("remus.3"));
    EXPECT_FALSE(looks_like_database("loads.csv"));
}

TEST(DiagnoseWavesHonesty, NoiseAloneIsNotSignificant) {
    const Hidden h = draw({}, 13);
    const auto r = run(h, 14, "noise_alone");
    EXPECT_TRUE(r["causes"].empty()) << r["causes"].dump(1);
    ASSERT_TRUE(r["unexplained"]["judged"].get<bool>());
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    // The noise estimated from the data: 2 % per part, 2.8 % of the load.
    EXPECT_NEAR(r["unexplained"]["noise_rms"].get<double>(), 0.028, 0.005);
}

TEST(DiagnoseWaves, TankTimeSeriesIsFittedByLeastSquaresAndDiagnosed) {
    // A multi-frequency tank run made by the plugin's time-domain wrench:
    // one instance per regular component, summed (linear theory), a body
    // held 2 m down in beam seas. The record's η is at the body origin.
    const std::vector<double> omegas = {0.8, 1.2, 1.6, 2.0, 2.4},
                              phases = {0.3, 2.0, 4.1, 1.1, 5.5};
    std::vector<undertow_env *> env;
    for (size_t i = 0; i < omegas.size(); ++i) {
        nlohmann::json c = {{"strips", 20},
                            {"sea",
                             {{"amplitude_m", 0.05},
                              {"omega_rad_s", omegas[i]},
                              {"direction_deg", 90},
                              {"phase_deg", phases[i] * 180 / kPi}}},
                            {"nominal", {{"submergence_m", 2.0}}}};
        undertow_env *e = nullptr;
        ASSERT_EQ(undertow_env_open("waves", c.dump().c_str(), nullptr, &e), ENV_OK)
            << undertow_last_error(nullptr);
        env.push_back(e);
    }
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_diag_waves_tank.csv").string();
    {
        std::ofstream out(path);
        out << "# omega_rad_s: 0.8 1.2 1.6 2.0 2.4\n# heading_deg: 90\n# water_depth_m: inf\n"
               "# submergence_m: 2\n# speed_m_s: 0\nt_s,eta_m,fx_N,fy_N,fz_N,my_Nm,mz_Nm\n";
        out.precision(12);
        env_body_state b{};
        b.struct_size = sizeof b;
        b.position[2] = -2.0;
        b.orientation[0] = 1;
        for (int i = 0; i < 6000; ++i) {
            const double t = 0.1 * i;
            double eta = 0, sum[6] = {0, 0, 0, 0, 0, 0};
            for (size_t k = 0; k < env.size(); ++k) {
                double w[6];
                ASSERT_LE(undertow_env_wave_eval(env[k], t, &b, w), ENV_WARNING);
                for (int j = 0; j < 6; ++j) sum[j] += w[j];
                eta += 0.05 * std::cos(omegas[k] * t + phases[k]);
            }
            out << t << "," << eta;
            for (int j : {0, 1, 2, 4, 5}) out << "," << sum[j];
            out << "\n";
        }
    }
    const WaveRecord rec = read_wave_record(path, 0.3);
    ASSERT_TRUE(rec.time_series);
    // The fitted transfer is the plugin's own, per part.
    for (const auto &m : rec.rows) {
        const size_t k = std::find(omegas.begin(), omegas.end(), m.omega) - omegas.begin();
        ASSERT_LT(k, omegas.size());
        env_wave_condition c{sizeof(env_wave_condition), 0, m.omega, m.heading, 0.0, 2.0};
        double out[48];
        ASSERT_LE(undertow_env_wave_transfer(env[k], &c, out), ENV_WARNING);
        const std::complex<double> x(out[(3 * 6 + m.mode) * 2], out[(3 * 6 + m.mode) * 2 + 1]);
        EXPECT_NEAR(m.wave_amplitude, 0.05, 1e-6);
        if (m.mode == 1 || m.mode == 2 || m.mode == 4) {
            EXPECT_NEAR(std::abs(m.load - 0.05 * x), 0, 3e-3 * std::abs(0.05 * x))
                << kWaveModes[m.mode] << " at " << m.omega;
        }
    }
    for (undertow_env *e : env) undertow_env_destroy(e);
    nlohmann::json fk = kBaseline;
    const auto r = to_json(diagnose_waves(fk, rec, DiagnoseOptions{}));
    ASSERT_FALSE(r["causes"].empty()) << r.dump(1);
    EXPECT_EQ(r["causes"][0]["effect"], "diffraction_inertia");
    EXPECT_NEAR(r["causes"][0]["parameters"]["added_mass_scale"].get<double>(), 1.0, 0.03);
    // Surge carries nothing in beam seas: left out rather than fitted to rounding.
    EXPECT_TRUE(r["ignored_channels"].contains("surge"));
    // Noise-free: what is left is the time-domain table's interpolation.
    EXPECT_LT(r["heldout_rms_after"].get<double>(), 0.01);
}

// By hand: diagnose_waves_test --gtest_also_run_disabled_tests --gtest_filter='*Campaign*'
// 104 draws, 13 of each class; prints the confusion matrix for docs/diagnose.md.
TEST(DiagnoseWaves, DISABLED_Campaign104Draws) {
    const std::vector<std::string> classes = {
        "none",       "diffraction_inertia", "radiation_damping", "fin_lift",
        "time_delay", "amplitude_scale",     "heading_offset",    "doppler_current"};
    std::map<std::string, std::map<std::string, int>> confusion;
    int wrong = 0, none_clean = 0, nones = 0, recovered = 0, named_right = 0;
    for (int k = 0; k < 104; ++k) {
        const std::string truth = classes[k % classes.size()];
        const Hidden h = draw(
            truth == "none" ? std::set<std::string>{} : std::set<std::string>{truth}, 7000 + k);
        const auto r = run(h, 3000 + k, "campaign");
        const auto got = named(r);
        const std::string answer = got.empty()       ? "none"
                                   : got.size() == 1 ? *got.begin()
                                                     : "several";
        ++confusion[truth][answer];
        if (answer != truth) ++wrong;
        if (truth == "none") ++nones, none_clean += answer == "none";
        if (truth != "none" && answer == truth) {
            ++named_right;
            const auto &[key, tol] = kTolerance.at(truth);
            recovered += std::fabs(r["causes"][0]["parameters"][key].get<double>() -
                                   h.value.at(truth)) <= tol;
        }
        std::fprintf(stderr, "draw %d: %s -> %s\n", k + 1, truth.c_str(), answer.c_str());
    }
    std::printf("| truth \\ named");
    for (const auto &c : classes) std::printf(" | %s", c.c_str());
    std::printf(" | several |\n");
    for (const auto &t : classes) {
        std::printf("| %s", t.c_str());
        for (const auto &c : classes) std::printf(" | %d", confusion[t][c]);
        std::printf(" | %d |\n", confusion[t]["several"]);
    }
    std::printf("named wrongly: %d of 104; no-effect draws with no cause: %d of %d; parameter "
                "within tolerance: %d of %d\n",
                wrong, none_clean, nones, recovered, named_right);
    EXPECT_LE(wrong, 5);
    EXPECT_GE(none_clean * 100, 95 * nones);
}

TEST(DiagnoseWavesHonesty, AStatedUncertaintyIsUsedForWhatIsLeft) {
    // 2 % noise, stated per row in amplitude_std (through the file format),
    // then understated fourfold: noise as stated, then more than stated.
    WaveRecord rec = synthesize_wave_table(kBaseline["config"], test_grid(), 0.02, 15);
    std::map<int, std::pair<double, size_t>> rms;
    for (const auto &m : rec.rows) {
        auto &[s, n] = rms[m.mode];
        s += std::norm(m.load), ++n;
    }
    auto run_with = [&](double fraction) {
        for (auto &m : rec.rows) {
            const auto &[s, n] = rms[m.mode];
            m.load_std = fraction * std::sqrt(s / static_cast<double>(n));
        }
        const std::string path =
            (std::filesystem::temp_directory_path() / "undertow_diag_waves_stated.csv").string();
        write_wave_table(rec, path);
        return to_json(diagnose_waves(kBaseline, read_wave_record(path), DiagnoseOptions{}));
    };
    auto r = run_with(0.02);
    EXPECT_EQ(r["unexplained"]["noise_from"], "stated uncertainty");
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    r = run_with(0.005);
    EXPECT_TRUE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
}

TEST(DiagnoseWavesBadInput, ErrorsNameTheFileRowAndColumn) {
    auto error_of = [](const std::string &text) {
        const std::string path =
            (std::filesystem::temp_directory_path() / "undertow_diag_waves_bad.csv").string();
        std::ofstream(path) << text;
        try {
            read_wave_record(path);
        } catch (const undertow::Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string header = "omega_rad_s,wave_amplitude_m,heading_deg,water_depth_m,"
                               "submergence_m,speed_m_s,mode,amplitude,phase_deg\n";
    EXPECT_NE(error_of("omega_rad_s,wave_amplitude_m,heading_deg,water_depth_m,submergence_m,"
                       "speed_m_s,mode,amplitude\n")
                  .find("missing column phase_deg"),
              std::string::npos);
    EXPECT_NE(error_of("omega_rad_s,wave_amplitude_m,heading_rad,water_depth_m,submergence_m,"
                       "speed_m_s,mode,amplitude,phase_deg\n")
                  .find("column 3: unit \"rad\" of heading is not one the tool knows"),
              std::string::npos);
    const std::string nan = error_of(header + "1.0,0.1,90,inf,2,0,heave,10,5\n"
                                              "1.2,0.1,90,inf,2,0,heave,nan,5\n");
    EXPECT_NE(nan.find("undertow_diag_waves_bad.csv: row 3, column 8"), std::string::npos) << nan;
    EXPECT_NE(error_of(header + "1.0,0.1,90,inf,2,0,bob,10,5\n").find("\"bob\" is not a mode"),
              std::string::npos);
    EXPECT_NE(error_of(header + "1.0,0.1,90,20,25,0,heave,10,5\n").find("row 2, column 5"),
              std::string::npos);
    // A time series without its conditions, or too short.
    EXPECT_NE(error_of("t_s,eta_m,fz_N\n0,0,0\n").find("missing condition line"),
              std::string::npos);
    EXPECT_NE(error_of("# omega_rad_s: 1\n# heading_deg: 90\n# water_depth_m: inf\n"
                       "# submergence_m: 2\n# speed_m_s: 0\nt_s,eta_m,fz_N\n0,0,0\n1,0,0\n")
                  .find("too few"),
              std::string::npos);
    EXPECT_NE(error_of("# omega_rad_s: 1\n# heading: 90\nt_s,eta_m,fz_N\n")
                  .find("unknown condition \"heading\""),
              std::string::npos);
    // Too few measurements to fit and judge.
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_diag_waves_short.csv").string();
    std::ofstream(path) << header
                        << "1.0,0.1,90,inf,2,0,heave,10,5\n1.2,0.1,90,inf,2,0,heave,12,5\n";
    try {
        to_json(diagnose_waves(kBaseline, read_wave_record(path), DiagnoseOptions{}));
        ADD_FAILURE() << "answered on two measurements";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("too few"), std::string::npos) << e.what();
    }
    // Wave data against a current model is refused by the tool's front.
    EXPECT_THROW(diagnose_waves({{"plugin", "vortex"}}, read_wave_record(path), DiagnoseOptions{}),
                 undertow::Error);
}
