// undertow diagnose on records with a hidden effect: a generator makes data
// from the baseline model through the ABI, adds one effect drawn at random
// with random parameters (or none, or two) and measurement noise; the tool
// must name the effect and recover its parameters, and name nothing when
// there is nothing. Then the real NOAA record, and bad input.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "currents/current_effects.hpp"
#include "currents/diagnose_currents.hpp"
#include "records/current_record.hpp"
#include "records/heldout_join.hpp"
#include "records/record_limits.hpp"
#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/plugin.hpp"

using namespace undertow::diagnose;

namespace {

constexpr double kPi = std::numbers::pi;
const nlohmann::json kModel = {
    {"plugin", "vortex"}, {"config", {{"seed", 9}, {"vortices_per_layer", 30}, {"layers", 5}}}};

struct Hidden {
    std::set<std::string> effects;
    double mean_u = 0, mean_v = 0;
    double m2 = 0, m2_phase = 0, k1 = 0, k1_phase = 0;
    double inertial_amp = 0, latitude = 0, inertial_phase = 0;
    double du_dz = 0, dv_dz = 0;
    // A bottom boundary layer's mean, (h / h_ref)^alpha or ln(h / z0) / ln(h_ref / z0)
    // times (layer_u, layer_v), h the height above the bed, h_ref the top bin's.
    std::string layer;
    double layer_u = 0, layer_v = 0, alpha = 0, z0 = 0;
};

// 14 days every 10 min along a slow track that dives between 5 and 45 m.
// A record file of the baseline model's currents: the model open, the CSV
// header written, 0.02 m/s of noise to add per channel.
struct RecordWriter {
    std::mt19937_64 rng;
    std::normal_distribution<double> noise{0.0, 0.02};
    undertow_env *env = nullptr;
    std::string path;
    std::ofstream out;
    RecordWriter(uint64_t seed, const std::string &name)
        : rng(seed),
          path((std::filesystem::temp_directory_path() / ("undertow_diag_" + name + ".csv"))
                   .string()),
          out(path) {
        if (undertow_env_open("vortex", kModel["config"].dump().c_str(), nullptr, &env) != ENV_OK)
            std::abort();
        out << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n";
    }
    ~RecordWriter() { undertow_env_destroy(env); }
};

std::string make_record(const Hidden &h, uint64_t seed, const std::string &name) {
    RecordWriter w(seed, name);
    auto &[rng, noise, env, path, out] = w;
    const double f = 2 * 7.2921e-5 * std::sin(h.latitude * kPi / 180);
    const double wm2 = 2 * kPi / (12.4206012 * 3600), wk1 = 2 * kPi / (23.9344721 * 3600);
    for (int i = 0; i < 2016; ++i) {
        const double t = 600.0 * i, x = 100 + 0.02 * t / 60, y = -50 + 0.01 * t / 60;
        const double z = -25 - 20 * std::sin(2 * kPi * t / (5.3 * 3600));
        const double xyz[3] = {x, y, z};
        double uvw[3];
        undertow_env_current_eval(env, t, 1, xyz, uvw);
        double u = uvw[0], v = uvw[1];
        u += h.mean_u + h.m2 * std::cos(wm2 * t - h.m2_phase) +
             h.k1 * std::cos(wk1 * t - h.k1_phase);
        v += h.mean_v + 0.6 * h.m2 * std::cos(wm2 * t - h.m2_phase - 0.7) +
             0.5 * h.k1 * std::cos(wk1 * t - h.k1_phase);
        u += h.inertial_amp * std::cos(f * t - h.inertial_phase);
        v -= h.inertial_amp * std::sin(f * t - h.inertial_phase);
        u += h.du_dz * z, v += h.dv_dz * z;
        out << t << "," << x << "," << y << "," << z << "," << u + noise(rng) << ","
            << v + noise(rng) << "\n";
    }
    return path;
}

// A moored ADCP as the issue draws it: 14 bins from 2 to 28 m above the bed
// of 30 m of water, two days every 10 min, 2 cm/s noise; the hidden shear is
// about the surface, as make_record's.
std::string make_profile_record(const Hidden &h, uint64_t seed, const std::string &name) {
    RecordWriter w(seed, name);
    auto &[rng, noise, env, path, out] = w;
    const double wm2 = 2 * kPi / (12.4206012 * 3600);
    for (int i = 0; i < 288; ++i) {
        const double t = 600.0 * i;
        for (int bin = 0; bin < 14; ++bin) {
            const double z = -30 + 2 + 2 * bin, xyz[3] = {100, -50, z};
            double uvw[3];
            undertow_env_current_eval(env, t, 1, xyz, uvw);
            const double wk1 = 2 * kPi / (23.9344721 * 3600), above = z + 30, top = 28;
            const double layer = h.layer == "power" ? std::pow(above / top, h.alpha)
                                 : h.layer == "log" ? std::log(above / h.z0) / std::log(top / h.z0)
                                                    : 0.0;
            double u = uvw[0] + h.mean_u + h.m2 * std::cos(wm2 * t - h.m2_phase) +
                       h.k1 * std::cos(wk1 * t - h.k1_phase) + h.du_dz * z + layer * h.layer_u;
            double v = uvw[1] + h.mean_v + 0.6 * h.m2 * std::cos(wm2 * t - h.m2_phase - 0.7) +
                       0.5 * h.k1 * std::cos(wk1 * t - h.k1_phase) + h.dv_dz * z +
                       layer * h.layer_v;
            out << t << ",100,-50," << z << "," << u + noise(rng) << "," << v + noise(rng) << "\n";
        }
    }
    return path;
}

Hidden draw(const std::set<std::string> &effects, uint64_t seed) {
    std::mt19937_64 g(seed);
    auto U = [&](double a, double b) {
        return a + (b - a) * static_cast<double>(g() >> 11) * 0x1.0p-53;
    };
    auto sign = [&] { return g() & 1 ? 1.0 : -1.0; };
    Hidden h;
    h.effects = effects;
    if (effects.count("mean_flow"))
        h.mean_u = sign() * U(0.05, 0.2), h.mean_v = sign() * U(0.05, 0.2);
    if (effects.count("tide"))
        h.m2 = U(0.15, 0.4), h.m2_phase = U(0, 2 * kPi), h.k1 = U(0.05, 0.15),
        h.k1_phase = U(0, 2 * kPi);
    if (effects.count("inertial_oscillation"))
        h.inertial_amp = U(0.06, 0.2), h.latitude = U(35, 60), h.inertial_phase = U(0, 2 * kPi);
    if (effects.count("vertical_shear"))
        h.du_dz = sign() * U(0.002, 0.006), h.dv_dz = sign() * U(0.002, 0.006);
    if (effects.count("depth_profile")) {
        h.layer = g() & 1 ? "power" : "log";
        h.layer_u = sign() * U(0.1, 0.3), h.layer_v = sign() * U(0.1, 0.3);
        h.alpha = U(0.1, 0.3), h.z0 = std::pow(10.0, U(-4, -2));
    }
    return h;
}

nlohmann::json run(const Hidden &h, uint64_t seed, const std::string &name) {
    const CurrentRecord rec = read_current_record(make_record(h, seed, name));
    return to_json(diagnose_currents(kModel, rec, DiagnoseOptions{}));
}

std::set<std::string> named(const nlohmann::json &r) {
    std::set<std::string> s;
    for (const auto &c : r["causes"]) s.insert(c["effect"].get<std::string>());
    return s;
}

// A campaign's count: each draw's answer (none, one effect, or several)
// against its truth, the misses printed.
struct Tally {
    std::map<std::string, std::map<std::string, int>> confusion;
    int wrong = 0, none_clean = 0;
    std::string add(int k, const std::string &truth, const nlohmann::json &r) {
        const auto got = named(r);
        const std::string answer = got.empty()       ? "none"
                                   : got.size() == 1 ? *got.begin()
                                                     : "several";
        ++confusion[truth][answer];
        if (answer != truth) {
            ++wrong;
            std::printf("draw %d: %s named %s\n", k, truth.c_str(), r["causes"].dump().c_str());
        }
        if (truth == "none" && answer == "none") ++none_clean;
        return answer;
    }
};

// A campaign's confusion matrix as a markdown table's rows.
void print_confusion(const std::vector<std::string> &classes,
                     std::map<std::string, std::map<std::string, int>> &confusion) {
    std::printf("truth \\ named");
    for (const auto &c : classes) std::printf(" | %s", c.c_str());
    std::printf(" | several\n");
    for (const auto &t : classes) {
        std::printf("%s", t.c_str());
        for (const auto &c : classes) std::printf(" | %d", confusion[t][c]);
        std::printf(" | %d\n", confusion[t]["several"]);
    }
}

} // namespace

TEST(DiagnoseHidden, MeanFlowIsNamedAndRecovered) {
    const Hidden h = draw({"mean_flow"}, 101);
    const auto r = run(h, 1, "mean");
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    EXPECT_NEAR(r["causes"][0]["parameters"]["u_m_s"].get<double>(), h.mean_u, 0.005);
    EXPECT_NEAR(r["causes"][0]["parameters"]["v_m_s"].get<double>(), h.mean_v, 0.005);
    EXPECT_GT(r["gain"].get<double>(), 1.5);
}

TEST(DiagnoseHidden, TideIsNamedAndItsM2Recovered) {
    const Hidden h = draw({"tide"}, 202);
    const auto r = run(h, 2, "tide");
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    double m2 = -1;
    for (const auto &c : r["causes"][0]["parameters"]["constituents"])
        if (c["name"] == "M2") m2 = c["u"][0].get<double>();
    EXPECT_NEAR(m2, h.m2, 0.1 * h.m2);
}

TEST(DiagnoseHidden, InertialOscillationIsNamedWithItsLatitude) {
    const Hidden h = draw({"inertial_oscillation"}, 303);
    const auto r = run(h, 3, "inertial");
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    const auto &p = r["causes"][0]["parameters"];
    EXPECT_EQ(p["rotation"], "clockwise");
    EXPECT_NEAR(p["implied_latitude_deg"].get<double>(), h.latitude, 2.0);
    EXPECT_NEAR(p["amplitude_m_s"].get<double>(), h.inertial_amp, 0.15 * h.inertial_amp);
}

TEST(DiagnoseHidden, VerticalShearIsNamedAndRecovered) {
    const Hidden h = draw({"vertical_shear"}, 404);
    const auto r = run(h, 4, "shear");
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    EXPECT_NEAR(r["causes"][0]["parameters"]["du_dz_1_s"].get<double>(), h.du_dz,
                0.15 * std::fabs(h.du_dz));
    EXPECT_NEAR(r["causes"][0]["parameters"]["dv_dz_1_s"].get<double>(), h.dv_dz,
                0.15 * std::fabs(h.dv_dz));
    // What is wrong shows against depth: the deepest bin's error is the largest.
    const auto &d = r["residual_by_depth"];
    ASSERT_EQ(d.size(), 8u);
    EXPECT_GT(d.front()["rms_m_s"].get<double>(), 2 * d.back()["rms_m_s"].get<double>())
        << d.dump();
}

// The profile: a shear of 0.003 1/s under an M2 tide, and alone.
// Fitted apart, a tide's mean took half of it, and alone it came back as a
// mean, 0.0022 1/s and a tide that was not there.
TEST(DiagnoseHidden, AProfilesShearUnderATideIsItsOwnNotTheTidesMean) {
    Hidden h;
    h.effects = {"tide", "vertical_shear"};
    h.m2 = 0.3, h.m2_phase = 1.0, h.du_dz = 0.003;
    const auto r = to_json(diagnose_currents(
        kModel, read_current_record(make_profile_record(h, 31, "adcp_tide")), DiagnoseOptions{}));
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    for (const auto &c : r["causes"])
        if (c["effect"] == "vertical_shear") {
            std::printf("under a tide: du/dz %.5f, dv/dz %.5f 1/s\n",
                        c["parameters"]["du_dz_1_s"].get<double>(),
                        c["parameters"]["dv_dz_1_s"].get<double>());
            EXPECT_NEAR(c["parameters"]["du_dz_1_s"].get<double>(), 0.003, 0.0003) << c.dump(1);
            EXPECT_NEAR(c["parameters"]["dv_dz_1_s"].get<double>(), 0.0, 0.0003) << c.dump(1);
        }
}

TEST(DiagnoseHidden, AProfilesShearAloneNamesNoPhantomTide) {
    Hidden h;
    h.effects = {"vertical_shear"};
    h.du_dz = 0.003;
    const auto r = to_json(diagnose_currents(
        kModel, read_current_record(make_profile_record(h, 32, "adcp_shear")), DiagnoseOptions{}));
    ASSERT_EQ(named(r), h.effects) << r["causes"].dump(1);
    const auto &p = r["causes"][0]["parameters"];
    std::printf("alone: du/dz %.5f, dv/dz %.5f 1/s, %.4f m/s at %.1f m\n",
                p["du_dz_1_s"].get<double>(), p["dv_dz_1_s"].get<double>(),
                p["velocity_at_z_ref_m_s"][0].get<double>(), p["z_ref_m"].get<double>());
    EXPECT_NEAR(p["du_dz_1_s"].get<double>(), 0.003, 0.0003) << p.dump(1);
    EXPECT_NEAR(p["dv_dz_1_s"].get<double>(), 0.0, 0.0003) << p.dump(1);
    // About the record's mid-depth, 15 m down, the shear about the surface
    // is a mean of 0.003 x -15 m.
    EXPECT_NEAR(p["z_ref_m"].get<double>(), -15.0, 1e-9);
    EXPECT_NEAR(p["velocity_at_z_ref_m_s"][0].get<double>(), -0.045, 0.005) << p.dump(1);
}

TEST(DiagnoseHidden, NothingHiddenNamesNothing) {
    for (uint64_t seed : {505u, 606u}) {
        const auto r = run(draw({}, seed), seed, "none" + std::to_string(seed));
        EXPECT_TRUE(r["causes"].empty()) << r["causes"].dump(1);
        EXPECT_NEAR(r["gain"].get<double>(), 1.0, 1e-9);
    }
}

TEST(DiagnoseHidden, TwoEffectsGiveTwoCauses) {
    const Hidden h = draw({"tide", "inertial_oscillation"}, 707);
    const auto r = run(h, 7, "two");
    EXPECT_EQ(named(r), h.effects) << r["causes"].dump(1);
    // Each cause paid on held-out data when it was added.
    for (const auto &c : r["causes"])
        EXPECT_LT(c["heldout_rms_after"].get<double>(), c["heldout_rms_before"].get<double>());
}

TEST(DiagnoseHidden, SameDataSameAnswer) {
    const Hidden h = draw({"tide", "mean_flow"}, 808);
    EXPECT_EQ(run(h, 8, "repeat").dump(), run(h, 8, "repeat").dump());
}

// By hand: diagnose_test --gtest_also_run_disabled_tests --gtest_filter='*Campaign*'
// 100 draws, 20 of each class; prints the confusion matrix for docs/diagnose.md.
TEST(DiagnoseHidden, DISABLED_Campaign100Draws) {
    const std::vector<std::string> classes = {"none", "tide", "mean_flow", "inertial_oscillation",
                                              "vertical_shear"};
    Tally tally;
    for (int k = 0; k < 100; ++k) {
        const std::string truth = classes[k % 5];
        const Hidden h = draw(
            truth == "none" ? std::set<std::string>{} : std::set<std::string>{truth}, 9000 + k);
        const auto r = run(h, 5000 + k, "campaign");
        tally.add(k, truth, r);
    }
    print_confusion(classes, tally.confusion);
    std::printf("named wrongly: %d of 100; no-effect draws with no cause: %d of 20\n", tally.wrong,
                tally.none_clean);
    EXPECT_LE(tally.wrong, 5);
    EXPECT_GE(tally.none_clean, 19);
}

// By hand: diagnose_test --gtest_also_run_disabled_tests --gtest_filter='*ProfileCampaign*'
// 100 moored-profiler records (make_profile_record, the sea floor known), 20
// of each class, a boundary layer's shape drawn as a power law or a log layer;
// prints the confusion matrix and the parameters' misses for docs/diagnose.md.
TEST(DiagnoseHidden, DISABLED_ProfileCampaign100Draws) {
    const std::vector<std::string> classes = {"none", "tide", "mean_flow", "vertical_shear",
                                              "depth_profile"};
    Tally tally;
    int params_ok = 0, params_judged = 0;
    for (int k = 0; k < 100; ++k) {
        const std::string truth = classes[k % 5];
        const Hidden h = draw(
            truth == "none" ? std::set<std::string>{} : std::set<std::string>{truth}, 7000 + k);
        CurrentRecord rec = read_current_record(make_profile_record(h, 3000 + k, "profiles"));
        rec.seabed_depth_m = 30;
        const auto r = to_json(diagnose_currents(kModel, rec, DiagnoseOptions{}));
        const std::string answer = tally.add(k, truth, r);
        if (answer != truth || truth == "none") continue;
        // The parameters, against the tolerances of docs/diagnose.md.
        const auto &p = r["causes"][0]["parameters"];
        bool ok = true;
        if (truth == "vertical_shear")
            ok = std::fabs(p["du_dz_1_s"].get<double>() - h.du_dz) < 0.1 * std::fabs(h.du_dz) &&
                 std::fabs(p["dv_dz_1_s"].get<double>() - h.dv_dz) < 0.1 * std::fabs(h.dv_dz);
        if (truth == "mean_flow")
            ok = std::fabs(p["u_m_s"].get<double>() - h.mean_u) < 0.005 &&
                 std::fabs(p["v_m_s"].get<double>() - h.mean_v) < 0.005;
        if (truth == "tide")
            for (const auto &c : p["constituents"])
                if (c["name"] == "M2") ok = std::fabs(c["u"][0].get<double>() - h.m2) < 0.1 * h.m2;
        if (truth == "depth_profile")
            ok = p["shape"] == h.layer && std::fabs(p["mean_at_reference_m_s"][0].get<double>() -
                                                    h.layer_u) < 0.05 * std::fabs(h.layer_u);
        ++params_judged;
        if (ok)
            ++params_ok;
        else
            std::printf("draw %d: %s parameters %s\n", k, truth.c_str(), p.dump().c_str());
    }
    print_confusion(classes, tally.confusion);
    std::printf("named wrongly: %d of 100; no-effect draws with no cause: %d of 20; parameters "
                "within tolerance: %d of %d\n",
                tally.wrong, tally.none_clean, params_ok, params_judged);
    EXPECT_LE(tally.wrong, 5);
    EXPECT_GE(tally.none_clean, 19);
    EXPECT_GE(params_ok, params_judged * 95 / 100);
}

TEST(DiagnoseReal, NoaaStationNamesTideFirstAndMeetsTheHeldOutError) {
    const CurrentRecord rec =
        read_current_record(std::string(UNDERTOW_SHARED_DATA) + "/noaa_s08010_adcp.json");
    nlohmann::json model;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_default.json") >>
        model;
    DiagnoseOptions o;
    o.report_dir = (std::filesystem::temp_directory_path() / "undertow_diagnose_noaa").string();
    o.overwrite_report = true; // this test's own folder, from its earlier runs
    const auto r = to_json(diagnose_currents(model, rec, o));
    ASSERT_FALSE(r["causes"].empty());
    EXPECT_EQ(r["causes"][0]["effect"], "tide");
    EXPECT_GT(r["heldout_rms_before"].get<double>(), 0.4);
    // The classical answer beside it, on the same split (the first 70 % of
    // the samples, 422 days, SA resolved): a harmonic analysis of the
    // record alone (38 constituents, nodal corrections) gives 0.1345 m/s
    // held out; the 11 constituents plus a mean, 0.1428 (numpy).
    const auto &classical = r["classical_harmonic_analysis"];
    ASSERT_TRUE(classical["fitted"].get<bool>()) << classical.dump();
    EXPECT_NEAR(classical["heldout_rms"].get<double>(), 0.1345, 0.002);
    // Against UTide choosing its own 67 constituents on the same training
    // part and reconstructing the held-out part (tests/oracles/utide/):
    // 0.1388 m/s by least squares, its Python default; 0.1345 robust, its
    // MATLAB default. The tool's least squares does better than the one and
    // within 0.1 % of the other (measured 0.13456 against 0.13451).
    nlohmann::json utide;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) +
                  "/tests/oracles/utide/noaa_s08010_training.json") >>
        utide;
    const double utide_ols = utide["auto_heldout"]["ols"]["heldout_rms_m_s"],
                 utide_robust = utide["auto_heldout"]["robust"]["heldout_rms_m_s"];
    EXPECT_LT(classical["heldout_rms"].get<double>(), utide_ols);
    EXPECT_LT(classical["heldout_rms"].get<double>(), 1.001 * utide_robust);
    // The extended model does at least as well, and meets the issue's
    // 0.143: the random vortex field only adds error, and the tool says so
    // by scaling it to nothing.
    EXPECT_LE(r["heldout_rms_after"].get<double>(), 0.143);
    EXPECT_LE(r["heldout_rms_after"].get<double>(), classical["heldout_rms"].get<double>() + 1e-6);
    bool scaled_away = false;
    for (const auto &c : r["causes"])
        if (c["effect"] == "baseline_scale")
            scaled_away = c["parameters"]["scale"].get<double>() < 0.05;
    EXPECT_TRUE(scaled_away) << r["causes"].dump(1);
    // What is left is weather, not noise: significant, and said so.
    EXPECT_TRUE(r["unexplained"]["significant"].get<bool>());
    EXPECT_TRUE(std::filesystem::exists(o.report_dir + "/report.md"));
}

TEST(DiagnoseReal, ASplitTheUserMakesIsJudgedAgainstTheClassicalFitOnTheSameTraining) {
    // The NOAA station cut as a user would cut it, into two files of the
    // station's own format: the middle quarter of its span held out (the
    // fit has what came before and after it), each file with its own epoch.
    const std::string path = std::string(UNDERTOW_SHARED_DATA) + "/noaa_s08010_adcp.json";
    nlohmann::json whole;
    std::ifstream(path) >> whole;
    double first = INFINITY, last = -INFINITY;
    for (const auto &[key, v] : whole["s"].items()) {
        const double t = std::stod(key) / 1000;
        first = std::min(first, t), last = std::max(last, t);
    }
    const double from = first + 0.375 * (last - first), to = first + 0.625 * (last - first);
    nlohmann::json fit = {{"metadata", whole["metadata"]}}, held = fit;
    for (const char *series : {"s", "d", "b"})
        for (const auto &[key, v] : whole[series].items()) {
            const double t = std::stod(key) / 1000;
            (t >= from && t < to ? held : fit)[series][key] = v;
        }
    const auto dir = std::filesystem::temp_directory_path();
    const std::string fit_path = (dir / "undertow_noaa_fit.json").string(),
                      held_path = (dir / "undertow_noaa_heldout.json").string();
    std::ofstream(fit_path) << fit.dump();
    std::ofstream(held_path) << held.dump();

    const CurrentRecord original = read_current_record(path);
    const JoinedCurrentRecord joined =
        join_heldout(read_current_record(fit_path), read_current_record(held_path));
    ASSERT_EQ(joined.rec.size(), original.size());
    // The held-out times are back on the fitted file's clock, which is the
    // whole record's (its first sample is the record's).
    size_t k = joined.training;
    for (size_t i = 0; i < original.size(); ++i)
        if (original.t[i] >= from - first && original.t[i] < to - first) {
            ASSERT_LT(k, joined.rec.size());
            EXPECT_NEAR(joined.rec.t[k], original.t[i], 1e-6);
            EXPECT_EQ(joined.rec.u[k], original.u[i]);
            ++k;
        }
    EXPECT_EQ(k, joined.rec.size());

    nlohmann::json model;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_default.json") >>
        model;
    DiagnoseOptions o;
    o.training_samples = joined.training;
    o.heldout_file = held_path;
    const auto r = to_json(diagnose_currents(model, joined.rec, o));
    EXPECT_EQ(r["data"]["training"].get<size_t>(), joined.training);
    EXPECT_EQ(r["data"]["heldout_file"], held_path);
    ASSERT_FALSE(r["causes"].empty());
    EXPECT_EQ(r["causes"][0]["effect"], "tide");
    // The goal on any split: the extended model does at least as
    // well on the held-out file as a least-squares fit of the constituents
    // the same training part resolves. Both fit the same constituents to the
    // same samples (the extended model on what 2 % of the vortex field
    // leaves, through the ABI), so "as well" is equal to a part in 10⁴.
    const auto &classical = r["classical_harmonic_analysis"];
    ASSERT_TRUE(classical["fitted"].get<bool>()) << classical.dump();
    EXPECT_LE(r["heldout_rms_after"].get<double>(),
              classical["heldout_rms"].get<double>() * (1 + 1e-4));
    EXPECT_LT(r["heldout_rms_after"].get<double>(), 0.5 * r["heldout_rms_before"].get<double>());
    std::printf("held-out file: baseline %.4f, extended %.4f, classical %.4f m/s\n",
                r["heldout_rms_before"].get<double>(), r["heldout_rms_after"].get<double>(),
                classical["heldout_rms"].get<double>());
}

TEST(DiagnoseReal, ATurnedRecordAgainstItsOwnTideModelIsOneAngleNotEveryConstituent) {
    // The station's record as a compass 7° off would give it (every
    // direction 7° clockwise), against the tide model the tool fits to the
    // untouched record. A tide correction of every constituent explains the
    // same as one angle: the angle must be named, and nothing else. What
    // the weather leaves, neither explains: the angle is not refused for it.
    const CurrentRecord rec =
        read_current_record(std::string(UNDERTOW_SHARED_DATA) + "/noaa_s08010_adcp.json");
    nlohmann::json vortex;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_default.json") >>
        vortex;
    const auto first = to_json(diagnose_currents(vortex, rec, DiagnoseOptions{}));
    CurrentRecord turned = rec;
    const double a = 7.0 * std::numbers::pi / 180;
    for (size_t i = 0; i < rec.size(); ++i) {
        turned.u[i] = rec.u[i] * std::cos(a) + rec.v[i] * std::sin(a);
        turned.v[i] = -rec.u[i] * std::sin(a) + rec.v[i] * std::cos(a);
    }
    const auto r = to_json(diagnose_currents(first["extended_config"], turned, DiagnoseOptions{}));
    ASSERT_EQ(r["causes"].size(), 1u) << r["causes"].dump(1);
    EXPECT_EQ(r["causes"][0]["effect"], "compass_offset");
    EXPECT_NEAR(r["causes"][0]["parameters"]["compass_offset_deg"].get<double>(), -7.0, 0.5);
    // The turned record's held-out error falls back to the untouched one's.
    EXPECT_NEAR(r["heldout_rms_after"].get<double>(), first["heldout_rms_after"].get<double>(),
                1e-3);
}

TEST(DiagnoseReal, AnAdcpBurstIsReadAsProfilesAndItsMeanProfileReported) {
    // A real Nortek Signature1000 burst in DOLfYN's NetCDF: 100 pings of 28
    // bins, upward-looking from the sea floor at about 9.7 m.
    const std::string path = std::string(UNDERTOW_SHARED_DATA) + "/adcp_sig1000_profile_burst.nc";
    const CurrentRecord rec = read_current_record(path);
    EXPECT_TRUE(rec.upward_looking);
    EXPECT_NEAR(rec.instrument_depth_m, 9.715 * 0.9946, 0.01); // the mean pressure, in metres
    // Bins 1.2 m to 8.7 m above it are under water; the 12 above the surface are not read.
    std::set<double> depths(rec.z.begin(), rec.z.end());
    EXPECT_EQ(depths.size(), 16u);
    for (double z : rec.z) EXPECT_LT(z, 0.0);
    // The shallowest bin's mean east velocity, from the file by a separate
    // read (NetCDF's own API, NaN pings skipped).
    int id = 0, var = 0;
    ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(id, "vel", &var), NC_NOERR);
    std::vector<float> vel(4 * 28 * 100);
    ASSERT_EQ(nc_get_var_float(id, var, vel.data()), NC_NOERR);
    nc_close(id);
    double sum = 0;
    int count = 0;
    for (int t = 0; t < 100; ++t)
        if (std::isfinite(vel[15 * 100 + t]) && std::isfinite(vel[(28 + 15) * 100 + t]))
            sum += vel[15 * 100 + t], ++count;
    nlohmann::json model;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_default.json") >>
        model;
    DiagnoseOptions o;
    o.report_dir = (std::filesystem::temp_directory_path() / "undertow_diagnose_adcp").string();
    o.overwrite_report = true;
    const auto r = to_json(diagnose_currents(model, rec, o));
    ASSERT_TRUE(r.contains("profile"));
    const auto &p = r["profile"];
    EXPECT_EQ(p["depths"].size(), 16u);
    EXPECT_EQ(p["instrument"]["looking"], "up");
    const auto &top = p["depths"].back(); // the shallowest, the 16th bin
    EXPECT_EQ(top["samples"].get<double>(), count);
    EXPECT_NEAR(top["measured_m_s"][0].get<double>(), sum / count, 1e-6);
    // The flow grows towards the surface (northward, 0.22 to 0.35 m/s).
    EXPECT_GT(p["measured_shear_1_s"]["dv_dz"].get<double>(), 0.01);
    // What the vortex field misses first is that profile, named as a
    // bottom boundary layer's shape (measured: a log layer of roughness
    // 4.5 cm, with the power law h^0.225 fitting alike, 0.0743 against
    // 0.0742 m/s), and it pays on the last 30 s.
    ASSERT_FALSE(r["causes"].empty()) << r["not_named"].dump(1);
    EXPECT_EQ(r["causes"][0]["effect"], "depth_profile");
    const auto &shape = r["causes"][0]["parameters"];
    const auto &power = shape["shape"] == "power" ? shape : shape["other_shape"];
    const auto &log = shape["shape"] == "log" ? shape : shape["other_shape"];
    EXPECT_GT(power["exponent"].get<double>(), 0.05);
    EXPECT_LT(power["exponent"].get<double>(), 0.5);
    EXPECT_GT(log["roughness_m"].get<double>(), 1e-4); // a rough sea floor's
    EXPECT_LT(log["roughness_m"].get<double>(), 0.2);
    EXPECT_LT(r["heldout_rms_after"].get<double>(), 0.5 * r["heldout_rms_before"].get<double>());
    // The extended model holds it as what it is, a boundary layer.
    bool layer = false;
    for (const auto &src : r["extended_config"]["config"]["sources"])
        layer = layer ||
                (src["type"] == "boundary_layer" && src["depth_profile"]["type"] == shape["shape"]);
    EXPECT_TRUE(layer) << r["extended_config"].dump(1);
    EXPECT_TRUE(std::filesystem::exists(o.report_dir + "/diagnose_profile.png"));
    EXPECT_TRUE(std::filesystem::exists(o.report_dir + "/extended_config.json"));
}

TEST(DiagnoseRecords, AProfileCsvRepeatsItsTimeAcrossDepths) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_diag_profile.csv").string();
    {
        std::ofstream out(path);
        out << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n0,0,0,-1,0.3,0\n0,0,0,-2,0.25,0\n60,0,0,-1,0.31,0\n"
               "60,0,0,-2,0.24,0\n";
    }
    const CurrentRecord rec = read_current_record(path);
    EXPECT_EQ(rec.size(), 4u);
    {
        std::ofstream out(path);
        out << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n60,0,0,-1,0.3,0\n0,0,0,-2,0.25,0\n";
    }
    try {
        read_current_record(path);
        ADD_FAILURE() << "a time going back was read";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("times must not decrease"), std::string::npos)
            << e.what();
    }
}

TEST(DiagnoseHonesty, ACompassOffsetIsASensorEffectAndNothingIsLeft) {
    // The vortex field's own current, reported by a meter whose compass is
    // 8 degrees off (turned counter-clockwise), with 2 cm/s noise.
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_diag_compass.csv").string();
    {
        undertow_env *env = nullptr;
        ASSERT_EQ(undertow_env_open("vortex", kModel["config"].dump().c_str(), nullptr, &env),
                  ENV_OK);
        std::mt19937_64 rng(81);
        std::normal_distribution<double> noise(0.0, 0.02);
        const double a = 8 * kPi / 180;
        std::ofstream out(path);
        out << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n";
        for (int i = 0; i < 2016; ++i) {
            const double t = 600.0 * i, xyz[3] = {100 + 0.02 * t / 60, -50 + 0.01 * t / 60, -20};
            double uvw[3];
            undertow_env_current_eval(env, t, 1, xyz, uvw);
            const double u = std::cos(a) * uvw[0] - std::sin(a) * uvw[1];
            const double v = std::sin(a) * uvw[0] + std::cos(a) * uvw[1];
            out << t << "," << xyz[0] << "," << xyz[1] << "," << xyz[2] << "," << u + noise(rng)
                << "," << v + noise(rng) << "\n";
        }
        undertow_env_destroy(env);
    }
    const auto r = to_json(diagnose_currents(kModel, read_current_record(path), DiagnoseOptions{}));
    ASSERT_EQ(named(r), std::set<std::string>{"compass_offset"}) << r["causes"].dump(1);
    EXPECT_NEAR(r["causes"][0]["parameters"]["compass_offset_deg"].get<double>(), 8.0, 0.5);
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    // The extended configuration's sensor block reproduces it through the ABI.
    EXPECT_NEAR(r["extended_config"]["config"]["sensor"]["compass_offset_deg"].get<double>(), 8.0,
                0.5);
    EXPECT_NEAR(r["heldout_rms_after"].get<double>(), 0.02 * std::sqrt(2.0), 0.004);
}

// Ten days at 37.9 N (the NOAA station's latitude, inertial period 19.5 h)
// with a rotation of 0.1 m/s: counter-clockwise at 24.9 h, a diurnal
// residual no inertial oscillation there can be, or clockwise at 19.5 h.
// Where the record states its latitude only the second is inertial; without
// it, the first is taken as inertial at a latitude of -29 degrees.
TEST(DiagnoseHonesty, ARotationTheRecordsLatitudeCannotHoldIsNotInertial) {
    auto record = [](double period_h, double sense, bool with_latitude) {
        CurrentRecord r;
        std::mt19937_64 rng(21);
        std::normal_distribution<double> noise(0, 0.01);
        const double w = 2 * std::numbers::pi / (period_h * 3600);
        for (int i = 0; i < 10 * 48; ++i) {
            const double t = 1800.0 * i;
            r.t.push_back(t), r.x.push_back(0), r.y.push_back(0), r.z.push_back(-5);
            r.u.push_back(0.1 * std::cos(w * t) + noise(rng));
            r.v.push_back(-sense * 0.1 * std::sin(w * t) + noise(rng)); // sense +1: clockwise
        }
        r.has_latitude = with_latitude, r.lat_deg = 37.9;
        return r;
    };
    auto fit = [](const CurrentRecord &r) {
        std::string why;
        auto e = fit_current_effect("inertial_oscillation", r, r.u, r.v, r.size(), why);
        EXPECT_TRUE(e.has_value()) << why;
        return e ? e->parameters : nlohmann::json();
    };
    const auto unplaced = fit(record(24.9, -1, false));
    EXPECT_EQ(unplaced["rotation"], "counter-clockwise");
    EXPECT_NEAR(unplaced["amplitude_m_s"].get<double>(), 0.1, 0.01);
    const auto placed = fit(record(24.9, -1, true));
    EXPECT_EQ(placed["rotation"], "clockwise");
    EXPECT_GE(placed["period_h"].get<double>(), 19.5 / 1.3);
    EXPECT_LE(placed["period_h"].get<double>(), 19.5 / 0.9);
    EXPECT_LT(placed["amplitude_m_s"].get<double>(), 0.03) << placed.dump();
    const auto inertial = fit(record(19.5, 1, true));
    EXPECT_EQ(inertial["rotation"], "clockwise");
    EXPECT_NEAR(inertial["amplitude_m_s"].get<double>(), 0.1, 0.01);
    EXPECT_NEAR(inertial["implied_latitude_deg"].get<double>(), 37.9, 2.0);
    std::printf("24.9 h counter-clockwise: %s; placed at 37.9 N: %s\n", unplaced.dump().c_str(),
                placed.dump().c_str());
}

// Twenty days of an M2 ellipse, 3 % of the samples spikes of 2 m/s (a
// fouled beam): the least-squares tide's M2 moves by a few cm/s, the robust
// one (--robust) stays within its own interval of the truth, and says how it
// was fitted.
TEST(DiagnoseHonesty, ARobustTideIsNotPulledBySpikes) {
    CurrentRecord r;
    std::mt19937_64 rng(33);
    std::normal_distribution<double> noise(0, 0.02);
    std::uniform_real_distribution<double> pick(0, 1);
    const double w = 2 * std::numbers::pi / (12.4206012 * 3600);
    for (int i = 0; i < 20 * 48; ++i) {
        const double t = 1800.0 * i;
        r.t.push_back(t), r.x.push_back(0), r.y.push_back(0), r.z.push_back(-5);
        r.u.push_back(0.5 * std::cos(w * t - 1) + noise(rng) +
                      (pick(rng) < 0.03 ? (pick(rng) < 0.5 ? 2 : -2) : 0));
        r.v.push_back(0.1 * std::sin(w * t - 1) + noise(rng));
    }
    auto m2_of = [&](bool robust) {
        std::string why;
        const auto e =
            fit_current_effect("tide", r, r.u, r.v, r.size(), why, {}, {}, {.robust_tide = robust});
        EXPECT_TRUE(e.has_value()) << why;
        EXPECT_EQ(e->parameters["fit"]["method"],
                  robust ? "robust (IRLS, Cauchy weights)" : "least squares");
        for (const auto &c : e->parameters["ellipses"])
            if (c["name"] == "M2") return c;
        return nlohmann::json();
    };
    const auto plain = m2_of(false), robust = m2_of(true);
    const double plain_error = std::fabs(plain["major_m_s"].get<double>() - 0.5),
                 robust_error = std::fabs(robust["major_m_s"].get<double>() - 0.5);
    std::printf("M2 major off by %.4f m/s (least squares) and %.4f (robust, +- %.4f)\n",
                plain_error, robust_error, robust["ci95"]["major_m_s"].get<double>());
    EXPECT_LT(robust_error, robust["ci95"]["major_m_s"].get<double>());
    EXPECT_GT(plain_error, 3 * robust_error);
}

TEST(DiagnoseHonesty, NoiseAloneIsNotSignificant) {
    const auto r = run(draw({}, 909), 9, "noise_only");
    EXPECT_TRUE(r["causes"].empty()) << r["causes"].dump(1);
    ASSERT_TRUE(r["unexplained"]["judged"].get<bool>());
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    // 2 cm/s per channel is 2.8 cm/s of the vector.
    EXPECT_NEAR(r["unexplained"]["noise_rms"].get<double>(), 0.028, 0.004);
}

TEST(DiagnoseHonesty, StatedUncertaintiesAreUsedForWhatIsLeft) {
    // The same noise-only record, with its 2 cm/s stated per sample, and
    // understated as 0.5 cm/s: the first is noise as stated, the second is
    // more than the file says its noise is.
    const std::string plain = make_record(draw({}, 919), 19, "stated");
    auto with_std = [&](double sd, const std::string &name) {
        std::ifstream in(plain);
        const std::string path =
            (std::filesystem::temp_directory_path() / ("undertow_diag_" + name + ".csv")).string();
        std::ofstream out(path);
        std::string line;
        std::getline(in, line);
        out << line << ",u_std_m_s,v_std_m_s\n";
        while (std::getline(in, line)) out << line << "," << sd << "," << sd << "\n";
        return path;
    };
    auto r = to_json(diagnose_currents(kModel, read_current_record(with_std(0.02, "stated_right")),
                                       DiagnoseOptions{}));
    EXPECT_EQ(r["unexplained"]["noise_from"], "stated uncertainty");
    EXPECT_NEAR(r["unexplained"]["noise_rms"].get<double>(), 0.02 * std::sqrt(2.0), 1e-9);
    EXPECT_FALSE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
    r = to_json(diagnose_currents(kModel, read_current_record(with_std(0.005, "stated_low")),
                                  DiagnoseOptions{}));
    EXPECT_TRUE(r["unexplained"]["significant"].get<bool>()) << r["unexplained"].dump(1);
}

TEST(DiagnoseHonesty, AMeanIsAMeanFlowOrABiasAndTheToolSaysItCannotTell) {
    const auto r = run(draw({"mean_flow"}, 101), 1, "mean_or_bias");
    ASSERT_EQ(r["causes"].size(), 1u) << r["causes"].dump(1);
    EXPECT_FALSE(r["causes"][0]["certain"].get<bool>());
    // A sensor's bias explains the record as well; a tide's mean may too,
    // on 14 days.
    const auto &alike = r["causes"][0]["alike"];
    EXPECT_NE(std::find(alike.begin(), alike.end(), "channel_bias"), alike.end()) << alike;
}

TEST(DiagnoseReal, RtofsGridIsReadAsMeasurementsAndShowsAnInertialOscillation) {
    // The forecast's surface fields off Washington, every unmasked cell of
    // every 3-hourly slice a measurement. What the vortex field misses
    // first is a clockwise near-inertial oscillation.
    const CurrentRecord rec =
        read_current_record(std::string(UNDERTOW_SHARED_DATA) + "/rtofs_global_wa_coast.nc");
    EXPECT_GT(rec.size(), 40000u);
    EXPECT_TRUE(rec.has_epoch && rec.has_latitude);
    EXPECT_NEAR(rec.lat_deg, 48.1, 0.1);
    nlohmann::json model;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) + "/examples/configs/vortex_default.json") >>
        model;
    const auto r = to_json(diagnose_currents(model, rec, DiagnoseOptions{}));
    ASSERT_FALSE(r["causes"].empty());
    const auto &c = r["causes"][0];
    EXPECT_EQ(c["effect"], "inertial_oscillation") << r["causes"].dump(1);
    EXPECT_EQ(c["parameters"]["rotation"], "clockwise");
    // The inertial period at 48.1 N is 16.1 h; the training span (5.6 days)
    // resolves the frequency to about a tenth.
    EXPECT_NEAR(c["parameters"]["implied_latitude_deg"].get<double>(), rec.lat_deg, 4.0);
    EXPECT_GT(r["gain"].get<double>(), 1.05);
}

TEST(DiagnoseBadInput, ErrorsNameTheFileRowAndColumn) {
    auto error_of = [](const std::string &text) {
        const std::string path =
            (std::filesystem::temp_directory_path() / "undertow_diag_bad.csv").string();
        std::ofstream(path) << text;
        try {
            read_current_record(path);
        } catch (const undertow::Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error_of("t_s,x_m,y_m,z_m,u_m_s\n0,0,0,0,1\n").find("missing column v_m_s"),
              std::string::npos);
    EXPECT_NE(error_of("t_s,x_m,y_m,z_m,u_m_s,speed\n").find("column 6: unknown column \"speed\""),
              std::string::npos);
    EXPECT_NE(error_of("t_s,x_m,y_m,z_m,u_cm_s,v_m_s\n").find("unit \"cm_s\" of u"),
              std::string::npos);
    const std::string nan =
        error_of("t_s,x_m,y_m,z_m,u_m_s,v_m_s\n0,0,0,0,0.1,0.2\n60,0,0,0,nan,0.2\n");
    EXPECT_NE(nan.find("undertow_diag_bad.csv: row 3, column 5"), std::string::npos) << nan;
    // Too few samples to fit and judge.
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_diag_short.csv").string();
    std::ofstream(path) << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n0,0,0,-1,0.1,0\n60,0,0,-1,0.1,0\n";
    EXPECT_THROW(diagnose_currents(kModel, read_current_record(path), DiagnoseOptions{}),
                 undertow::Error);
    // One hour of HF radar: read, but there is nothing later to hold out.
    const std::string radar =
        std::string(UNDERTOW_SHARED_DATA) + "/hfradar_maracoos_6km_20220221T1200.nc";
    const CurrentRecord one = read_current_record(radar);
    EXPECT_GT(one.size(), 1000u);
    try {
        to_json(diagnose_currents(kModel, one, DiagnoseOptions{}));
        ADD_FAILURE() << "answered on a record with one time";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("one time"), std::string::npos) << e.what();
    }
}

// Issue 18 item 6: diagnose kept every CSV cell of any size of file (a
// 10^7-row CSV took 400 s and 3.4 GB). It reads at most kRecordRowsMax rows,
// and says so at the first row past it.
TEST(DiagnoseRecords, ARecordPastTheRowLimitIsRefusedWhileItIsRead) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("undertow_rows_" + std::to_string(getpid()) + ".csv");
    {
        std::ofstream out(path);
        out << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n";
        for (size_t i = 0; i <= undertow::diagnose::kRecordRowsMax; ++i)
            out << i << ",0,0,-5,0.1,0.2\n";
    }
    try {
        read_current_record(path.string());
        FAIL() << "a record past the limit was read";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("more than 1000000 rows"), std::string::npos)
            << e.what();
    }
    std::filesystem::remove(path);
}

// Issue 25, items 5, 6 and 10: DOLfYN profiles. A range on a shorter
// dimension than vel's was read past the end of its block and the diagnosis
// exited 0 with nulls; 10^6 bins of 60 pings reached 3.5 GB; a pressure of
// 10^30 dbar, a velocity of 10^30 m/s and a time stepping back across a NaN
// were accepted. Each is refused naming the file and the variable.
namespace {

struct Profile {
    size_t bins = 4, pings = 6, range_length = 0; // range_length 0: range lies on "range"
    double pressure = 10.0, velocity = 0.1;
    std::vector<double> times;
};

std::string write_profile(const std::string &name, const Profile &p) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    int id = -1;
    EXPECT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id), NC_NOERR);
    int dir = 0, range = 0, time = 0, short_range = 0;
    nc_def_dim(id, "dir", 3, &dir);
    nc_def_dim(id, "range", p.bins, &range);
    nc_def_dim(id, "time", p.pings, &time);
    if (p.range_length) nc_def_dim(id, "range_short", p.range_length, &short_range);
    const int vel_dims[3] = {dir, range, time};
    int vel = 0, rv = 0, tv = 0, pv = 0;
    nc_def_var(id, "vel", NC_FLOAT, 3, vel_dims, &vel);
    nc_def_var(id, "range", NC_DOUBLE, 1, p.range_length ? &short_range : &range, &rv);
    nc_def_var(id, "time", NC_DOUBLE, 1, &time, &tv);
    nc_def_var(id, "pressure", NC_DOUBLE, 1, &time, &pv);
    const std::string tu = "seconds since 1970-01-01 00:00:00";
    nc_put_att_text(id, tv, "units", tu.size(), tu.c_str());
    nc_put_att_text(id, pv, "units", 4, "dbar");
    nc_put_att_text(id, NC_GLOBAL, "orientation", 2, "up");
    nc_put_att_text(id, NC_GLOBAL, "coord_sys", 5, "earth");
    nc_enddef(id);
    std::vector<float> v(3 * p.bins * p.pings, static_cast<float>(p.velocity));
    nc_put_var_float(id, vel, v.data());
    std::vector<double> r(p.range_length ? p.range_length : p.bins);
    for (size_t k = 0; k < r.size(); ++k)
        r[k] = 1.0 + 0.5 * static_cast<double>(k) * 8.0 / static_cast<double>(r.size());
    nc_put_var_double(id, rv, r.data());
    std::vector<double> t = p.times;
    if (t.empty())
        for (size_t i = 0; i < p.pings; ++i) t.push_back(1.7e9 + static_cast<double>(i));
    nc_put_var_double(id, tv, t.data());
    std::vector<double> pr(p.pings, p.pressure);
    nc_put_var_double(id, pv, pr.data());
    EXPECT_EQ(nc_close(id), NC_NOERR);
    return path;
}

std::string record_error(const std::string &path) {
    try {
        read_current_record(path);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(DiagnoseRecords, AProfileIsReadOnlyWhenEveryVariableIsWhatItClaims) {
    const std::string good = write_profile("undertow_profile_good.nc", Profile{});
    EXPECT_EQ(record_error(good), "");
    EXPECT_EQ(read_current_record(good).t.size(), 4u * 6u);
    struct Case {
        Profile p;
        const char *words;
    };
    Profile shorter;
    shorter.range_length = 2;
    Profile deep;
    deep.pressure = 1e30;
    Profile fast;
    fast.velocity = 1e30;
    Profile back;
    back.times = {1.7e9, 1.7e9 + 1, std::nan(""), 1.7e9 + 0.5, 1.7e9 + 2, 1.7e9 + 3};
    const Case cases[] = {
        {shorter, "variable range: has dimensions (range_short), expected (range)"},
        {deep, "variable pressure: value 1000000000000000019884624838656.000000 dbar"},
        {fast, "variable vel: a current of over 20 m/s"},
        {back, "variable time: times must increase (at index 3)"},
    };
    int n = 0;
    for (const Case &c : cases) {
        const std::string path =
            write_profile("undertow_profile_" + std::to_string(n++) + ".nc", c.p);
        const std::string e = record_error(path);
        EXPECT_NE(e.find(c.words), std::string::npos) << e;
        EXPECT_NE(e.find(path), std::string::npos) << e;
        std::filesystem::remove(path);
    }
    std::filesystem::remove(good);
}

TEST(DiagnoseRecords, AProfileStopsAtTheMeasurementLimitWithoutReadingItWhole) {
    Profile big;
    big.bins = 20000, big.pings = 60; // 1.2e6 measurements, the limit is 1e6
    const std::string path = write_profile("undertow_profile_big.nc", big);
    const std::string e = record_error(path);
    EXPECT_NE(e.find("holds more than 1000000 measurements"), std::string::npos) << e;
    std::filesystem::remove(path);
}

TEST(DiagnoseRecords, AMeasurementNoOceanCanHoldIsTheFilesMistake) {
    // A velocity of 1e30 became "config key 'sources[1].velocity' ... out of
    // range", the model's words; a depth above the surface was accepted.
    const struct {
        const char *row, *words;
    } cases[] = {
        {"0,0,0,-1,1e30,0", "a current of over 20 m/s is not a measurement of the ocean"},
        {"0,0,0,5,0.1,0", "a depth must lie between the surface (0) and -11500 m"},
        {"0,0,0,-1e30,0.1,0", "a depth must lie between the surface (0) and -11500 m"},
    };
    int n = 0;
    for (const auto &c : cases) {
        const std::string path = (std::filesystem::temp_directory_path() /
                                  ("undertow_bad_row_" + std::to_string(n++) + ".csv"))
                                     .string();
        std::ofstream(path) << "t_s,x_m,y_m,z_m,u_m_s,v_m_s\n0,0,0,-1,0.1,0\n" << c.row << "\n";
        const std::string e = record_error(path);
        EXPECT_NE(e.find(c.words), std::string::npos) << e;
        EXPECT_NE(e.find(path), std::string::npos) << e;
        std::filesystem::remove(path);
    }
}
