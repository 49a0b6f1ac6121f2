// The constituent table of a harmonic analysis: ellipses in UTide's
// conventions, intervals that cover the truth as often as they claim,
// robust fits that an outlier does not move, and the NOAA station's table
// against UTide's own (tests/oracles/utide, made by UTide itself).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "analysis/harmonic_fit.hpp"
#include "analysis/tidal_ellipse.hpp"
#include "undertow/currents/station_series.hpp"
#include "undertow/sdk/error.hpp"

using namespace undertow::currents;

namespace {

constexpr double kDeg = M_PI / 180;

// The velocity of an ellipse of the given parameters at argument a: along
// the major axis major·cos(a − g), across it minor·sin(a − g).
void velocity(const Ellipse &e, double a, double &u, double &v) {
    const double along = e.major * std::cos(a - e.phase_deg * kDeg),
                 across = e.minor * std::sin(a - e.phase_deg * kDeg);
    const double c = std::cos(e.inclination_deg * kDeg), s = std::sin(e.inclination_deg * kDeg);
    u = along * c - across * s;
    v = along * s + across * c;
}

double wrapped(double deg) { return std::remainder(deg, 360.0); }

struct Record {
    std::vector<double> t, u, v;
};

// 30 days every 30 min of M2 and K1 ellipses plus noise (white, or red:
// a first-order autoregression with a 6 h memory).
Record synthetic(const Ellipse &m2, const Ellipse &k1, double noise, unsigned seed, bool red) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01(0, 1);
    const double w_m2 = find_constituent("M2")->speed_deg_per_hour * kDeg / 3600,
                 w_k1 = find_constituent("K1")->speed_deg_per_hour * kDeg / 3600;
    const double rho = red ? std::exp(-0.5 / 6.0) : 0;
    double nu = 0, nv = 0;
    Record r;
    for (int i = 0; i < 30 * 48; ++i) {
        const double t = 1800.0 * i;
        double u1, v1, u2, v2;
        velocity(m2, w_m2 * t, u1, v1);
        velocity(k1, w_k1 * t, u2, v2);
        nu = rho * nu + std::sqrt(1 - rho * rho) * noise * n01(rng);
        nv = rho * nv + std::sqrt(1 - rho * rho) * noise * n01(rng);
        r.t.push_back(t);
        r.u.push_back(0.1 + u1 + u2 + nu);
        r.v.push_back(-0.05 + v1 + v2 + nv);
    }
    return r;
}

// The RMS vector error of a fitted tide on a record it was not fitted to.
double rms_against(const HarmonicFit &f, const Record &r) {
    const TidalCurrent model(f.params);
    double sum = 0;
    for (size_t i = 0; i < r.t.size(); ++i) {
        double u, v;
        model.at(r.t[i], u, v);
        sum += std::pow(u - r.u[i], 2) + std::pow(v - r.v[i], 2);
    }
    return std::sqrt(sum / static_cast<double>(r.t.size()));
}

const Ellipse kM2{0.6, 0.1, 30, 40};     // counter-clockwise
const Ellipse kK1{0.2, -0.05, 120, 300}; // clockwise

} // namespace

TEST(HarmonicAnalysis, EllipsesComeBackInUTidesConventions) {
    const Record r = synthetic(kM2, kK1, 0, 1, false);
    const HarmonicFit f = fit_harmonics(r.t, r.u, r.v, {"M2", "K1"});
    ASSERT_EQ(f.constituents.size(), 2u);
    const Ellipse &m2 = f.constituents[0].ellipse, &k1 = f.constituents[1].ellipse;
    EXPECT_NEAR(m2.major, 0.6, 1e-9);
    EXPECT_NEAR(m2.minor, 0.1, 1e-9);
    EXPECT_NEAR(m2.inclination_deg, 30, 1e-7);
    EXPECT_NEAR(m2.phase_deg, 40, 1e-7);
    EXPECT_NEAR(k1.major, 0.2, 1e-9);
    EXPECT_NEAR(k1.minor, -0.05, 1e-9); // clockwise: negative, as in UTide
    EXPECT_NEAR(k1.inclination_deg, 120, 1e-7);
    EXPECT_NEAR(k1.phase_deg, 300, 1e-7);
    EXPECT_NEAR(f.params.mean_u, 0.1, 1e-9);
    // An ellipse named by the opposite end of its axis is the same ellipse:
    // inclination in [0, 180), the phase moved by half a turn.
    Ellipse flipped = kM2;
    flipped.inclination_deg += 180;
    flipped.phase_deg += 180;
    const Record r2 = synthetic(flipped, kK1, 0, 1, false);
    const Ellipse back = fit_harmonics(r2.t, r2.u, r2.v, {"M2", "K1"}).constituents[0].ellipse;
    EXPECT_NEAR(back.inclination_deg, 30, 1e-7);
    EXPECT_NEAR(back.phase_deg, 40, 1e-7);
}

// Over 400 noisy records the 95 % intervals hold the true value in about
// 95 % of them: for white noise with either estimate, and for red noise
// with the coloured one, where the white one claims too much.
TEST(HarmonicAnalysis, NinetyFivePercentIntervalsCoverTheTruthNinetyFivePercentOfTheTime) {
    struct Case {
        bool red;
        ResidualNoise noise;
        double lo, hi;
    };
    const Case cases[] = {{false, ResidualNoise::White, 0.92, 0.975},
                          {false, ResidualNoise::Coloured, 0.90, 0.985},
                          {true, ResidualNoise::Coloured, 0.90, 0.99}};
    for (const Case &c : cases) {
        int draws = 0, major = 0, minor = 0, inclination = 0, phase = 0;
        for (unsigned seed = 1; seed <= 400; ++seed) {
            const Record r = synthetic(kM2, kK1, 0.15, seed, c.red);
            HarmonicOptions o;
            o.noise = c.noise;
            const ConstituentEstimate k1 =
                fit_harmonics(r.t, r.u, r.v, {"M2", "K1"}, nullptr, o).constituents[1];
            ++draws;
            major += std::fabs(k1.ellipse.major - kK1.major) <= k1.half_width_95.major;
            minor += std::fabs(k1.ellipse.minor - kK1.minor) <= k1.half_width_95.minor;
            inclination += std::fabs(k1.ellipse.inclination_deg - kK1.inclination_deg) <=
                           k1.half_width_95.inclination_deg;
            phase += std::fabs(wrapped(k1.ellipse.phase_deg - kK1.phase_deg)) <=
                     k1.half_width_95.phase_deg;
        }
        std::printf("%s noise, %s intervals: coverage of major %.3f, minor %.3f, inclination "
                    "%.3f, phase %.3f\n",
                    c.red ? "red" : "white",
                    c.noise == ResidualNoise::Coloured ? "coloured" : "white",
                    static_cast<double>(major) / draws, static_cast<double>(minor) / draws,
                    static_cast<double>(inclination) / draws, static_cast<double>(phase) / draws);
        for (int hits : {major, minor, inclination, phase}) {
            const double share = static_cast<double>(hits) / draws;
            EXPECT_GE(share, c.lo)
                << "red " << c.red << ", coloured " << (c.noise == ResidualNoise::Coloured);
            EXPECT_LE(share, c.hi)
                << "red " << c.red << ", coloured " << (c.noise == ResidualNoise::Coloured);
        }
    }
    // Red noise with the white estimate: its intervals are too narrow.
    int white_hits = 0;
    for (unsigned seed = 1; seed <= 400; ++seed) {
        const Record r = synthetic(kM2, kK1, 0.15, seed, true);
        HarmonicOptions o;
        o.noise = ResidualNoise::White;
        const ConstituentEstimate k1 =
            fit_harmonics(r.t, r.u, r.v, {"M2", "K1"}, nullptr, o).constituents[1];
        white_hits += std::fabs(k1.ellipse.major - kK1.major) <= k1.half_width_95.major;
    }
    std::printf("red noise, white intervals: coverage of major %.3f\n", white_hits / 400.0);
    EXPECT_LT(white_hits, 0.85 * 400);
}

// Three percent of the samples replaced by spikes of 3 m/s (a fouled beam):
// the ordinary fit's K1 moves by several of its own intervals, the robust
// one stays within one, and says which samples it set aside.
TEST(HarmonicAnalysis, ARobustFitIsNotMovedByOutliers) {
    Record r = synthetic(kM2, kK1, 0.05, 7, false);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> pick(0, 1);
    int spikes = 0;
    for (size_t i = 0; i < r.t.size(); ++i)
        if (pick(rng) < 0.03) r.u[i] += 3 * (pick(rng) < 0.5 ? -1 : 1), ++spikes;
    ASSERT_GT(spikes, 20);
    const ConstituentEstimate plain = fit_harmonics(r.t, r.u, r.v, {"M2", "K1"}).constituents[1];
    HarmonicOptions o;
    o.robust = true;
    const HarmonicFit robust = fit_harmonics(r.t, r.u, r.v, {"M2", "K1"}, nullptr, o);
    const ConstituentEstimate &k1 = robust.constituents[1];
    const double plain_error =
                     std::hypot(plain.ellipse.major - kK1.major, plain.ellipse.minor - kK1.minor),
                 robust_error =
                     std::hypot(k1.ellipse.major - kK1.major, k1.ellipse.minor - kK1.minor);
    std::printf("K1 axes off by %.4f m/s (ordinary) and %.4f m/s (robust, %d iterations); "
                "robust half-width %.4f\n",
                plain_error, robust_error, robust.robust_iterations, k1.half_width_95.major);
    EXPECT_LT(robust_error, k1.half_width_95.major);
    EXPECT_GT(plain_error, 3 * robust_error);
    EXPECT_GT(robust.robust_iterations, 1);
    EXPECT_LT(robust.smallest_weight, 0.05);
}

// The NOAA station's training part (the first 70 % of its samples), the 38
// constituents the tool fits there: UTide's table (white and coloured
// intervals) stored by tests/oracles/utide/run_utide_noaa.py. Every
// constituent UTide finds above the noise (SNR >= 2) agrees within UTide's
// own 95 % intervals; with UTide's method (coefficients uncorrelated) the
// intervals are UTide's. Where the two differ by convention, not by estimate
// (docs/diagnose.md, "Side by side with UTide"):
// - UTide applies no nodal factor to MM and MF (its FUV gives f = 1; the
//   tool's are Schureman's, f(MF) 0.67 over 2016-17), so their amplitudes
//   differ by the factor and are not compared;
// - UTide names the constituent at 2 M2 - K1 MO3 (M2 + O1) and gives it
//   f(M2) f(O1) where the tool's 2MK3 has f(M2)² f(K1): amplitude not compared;
// - UTide's SA carries Doodson's -p1 in its argument, NOAA's and the tool's
//   do not: its phase is compared after adding p1 (283.2 deg);
// - an amplitude's interval scales as 1 / f, so where the nodal factors
//   differ (OO1 0.55 against 0.49, J1) so do the intervals;
// - Python UTide (8fabe12) scales only v's coefficients to the coloured
//   noise in two dimensions (confidence.py; MATLAB UTide scales both), so
//   the minor axis's and the inclination's coloured intervals are not
//   compared; the white ones are.
TEST(HarmonicAnalysis, NoaaStationTableAgreesWithUTideWithinItsIntervals) {
    const StationRecord s =
        read_noaa_station_json(std::string(UNDERTOW_DATA_DIR) + "/noaa_s08010_adcp.json");
    nlohmann::json ref;
    std::ifstream(std::string(UNDERTOW_SOURCE_DIR) +
                  "/tests/oracles/utide/noaa_s08010_training.json") >>
        ref;
    const auto n = static_cast<size_t>(ref["samples"].get<int>());
    ASSERT_EQ(static_cast<size_t>(std::llround(0.7 * static_cast<double>(s.unix_s.size()))), n);
    ASSERT_DOUBLE_EQ(s.unix_s.front(), ref["first_unix_s"].get<double>());
    ASSERT_DOUBLE_EQ(s.unix_s[n - 1], ref["last_unix_s"].get<double>());
    const double epoch = s.unix_s.front();
    std::vector<double> t, u(s.east_m_s.begin(), s.east_m_s.begin() + static_cast<long>(n)),
        v(s.north_m_s.begin(), s.north_m_s.begin() + static_cast<long>(n));
    for (size_t i = 0; i < n; ++i) t.push_back(s.unix_s[i] - epoch);
    const std::vector<std::string> names = ref["options"]["constit"];
    constexpr double kSolarPerigee = 283.2; // p1 over 2016-17, deg
    for (const char *noise : {"coloured", "white"}) {
        const bool white = std::string(noise) == "white";
        HarmonicOptions o;
        o.noise = white ? ResidualNoise::White : ResidualNoise::Coloured;
        o.uncorrelated_intervals = true;
        const HarmonicFit fit = fit_harmonics(t, u, v, names, &epoch, o);
        const auto &table = ref[noise]["constituents"];
        int compared = 0, intervals = 0, intervals_within_5 = 0;
        double worst_share = 0;
        std::string worst;
        for (const ConstituentEstimate &c : fit.constituents) {
            const std::string &name = c.constituent->name;
            const auto &r = table[name];
            if (r["SNR"].get<double>() < 2) continue;
            ++compared;
            const Ellipse &e = c.ellipse, &w = c.half_width_95;
            const bool amplitude = name != "MM" && name != "MF" && name != "2MK3";
            const double g_ref = r["g"].get<double>() + (name == "SA" ? kSolarPerigee : 0);
            // Each difference as a share of UTide's interval.
            std::vector<double> shares = {
                std::fabs(wrapped(e.phase_deg - g_ref)) / r["g_ci"].get<double>(),
                std::fabs(std::remainder(e.inclination_deg - r["theta"].get<double>(), 180.0)) /
                    r["theta_ci"].get<double>()};
            // Each interval as a ratio of UTide's, the coloured ones after
            // UTide's halving of the band power (tools/analysis/harmonic_fit.cpp).
            const double utide_scale = white ? 1 : M_SQRT1_2;
            std::vector<double> ratios = {utide_scale * w.phase_deg / r["g_ci"].get<double>()};
            if (white) ratios.push_back(w.inclination_deg / r["theta_ci"].get<double>());
            if (amplitude) {
                shares.push_back(std::fabs(e.major - r["Lsmaj"].get<double>()) /
                                 r["Lsmaj_ci"].get<double>());
                shares.push_back(std::fabs(e.minor - r["Lsmin"].get<double>()) /
                                 r["Lsmin_ci"].get<double>());
                ratios.push_back(utide_scale * w.major / r["Lsmaj_ci"].get<double>());
                if (white) ratios.push_back(w.minor / r["Lsmin_ci"].get<double>());
            }
            for (double share : shares) {
                if (share > worst_share) worst_share = share, worst = name;
                EXPECT_LE(share, 1.0) << noise << " " << name << ": " << r.dump();
            }
            for (double ratio : ratios) {
                ++intervals;
                intervals_within_5 += std::fabs(ratio - 1) <= 0.05;
                EXPECT_GT(ratio, white ? 0.8 : 0.7) << noise << " " << name;
                EXPECT_LT(ratio, white ? 1.3 : 1.8) << noise << " " << name;
            }
        }
        std::printf("%s: %d constituents above UTide's noise; largest difference %.2f of UTide's "
                    "interval (%s); %d of %d intervals within 5 %% of UTide's\n",
                    noise, compared, worst_share, worst.c_str(), intervals_within_5, intervals);
        EXPECT_GE(compared, 30);
        EXPECT_GE(intervals_within_5, intervals * (white ? 85 : 80) / 100);
    }
}

// A month cannot tell K2 from S2 (they part by one cycle in 183 days). With
// K2 in the water at the equilibrium tide's 0.27 of S2 and 10 degrees behind
// it, fitting S2 alone gives a beat of the two as S2; inferring K2 from S2 at
// that ratio and offset gives both ellipses back, and predicts the next
// month better.
TEST(HarmonicAnalysis, AnInferredConstituentIsCarriedByItsReference) {
    const double epoch = 1.6e9; // 2020-09-13 UTC
    TideParams truth;
    truth.utc_phases = true;
    truth.epoch_unix_s = epoch;
    truth.components = {from_ellipse(find_constituent("M2"), 0.6, 0.1, 30, 40),
                        from_ellipse(find_constituent("S2"), 0.3, 0.05, 35, 80),
                        from_ellipse(find_constituent("K2"), 0.081, 0.0135, 35, 90)};
    const TidalCurrent tide(truth);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0, 0.02);
    Record fit_part, next_month;
    for (int i = 0; i < 2 * 30 * 24; ++i) {
        const double t = 3600.0 * i;
        double u, v;
        tide.at(t, u, v);
        Record &r = i < 30 * 24 ? fit_part : next_month;
        r.t.push_back(t), r.u.push_back(u + noise(rng)), r.v.push_back(v + noise(rng));
    }
    const HarmonicFit alone =
        fit_harmonics(fit_part.t, fit_part.u, fit_part.v, {"M2", "S2"}, &epoch);
    HarmonicOptions o;
    o.inferred = {{"K2", "S2", 0.27, 10}};
    const HarmonicFit with_k2 =
        fit_harmonics(fit_part.t, fit_part.u, fit_part.v, {"M2", "S2"}, &epoch, o);
    ASSERT_EQ(with_k2.constituents.size(), 3u);
    const ConstituentEstimate &s2 = with_k2.constituents[1], &k2 = with_k2.constituents[2];
    EXPECT_EQ(std::string(k2.constituent->name), "K2");
    ASSERT_NE(k2.inferred_from, nullptr);
    EXPECT_EQ(std::string(k2.inferred_from->name), "S2");
    const double s2_alone_error = std::fabs(alone.constituents[1].ellipse.major - 0.3);
    std::printf("S2 major: %.4f alone, %.4f with K2 inferred (+- %.4f), truth 0.3; K2 %.4f "
                "(truth 0.081), phase %.1f (truth 90); next month's RMS %.4f against %.4f\n",
                alone.constituents[1].ellipse.major, s2.ellipse.major, s2.half_width_95.major,
                k2.ellipse.major, k2.ellipse.phase_deg, rms_against(with_k2, next_month),
                rms_against(alone, next_month));
    EXPECT_LT(std::fabs(s2.ellipse.major - 0.3), s2.half_width_95.major);
    EXPECT_LT(std::fabs(wrapped(s2.ellipse.phase_deg - 80)), s2.half_width_95.phase_deg);
    EXPECT_GT(s2_alone_error, 3 * s2.half_width_95.major);
    EXPECT_NEAR(k2.ellipse.major, 0.27 * s2.ellipse.major, 1e-12);
    EXPECT_NEAR(wrapped(k2.ellipse.phase_deg - s2.ellipse.phase_deg), 10, 1e-9);
    EXPECT_NEAR(k2.half_width_95.major, 0.27 * s2.half_width_95.major, 1e-12);
    EXPECT_LT(rms_against(with_k2, next_month), 0.6 * rms_against(alone, next_month));
    // What cannot be inferred is refused, with the reason.
    for (const InferredConstituent &bad :
         {InferredConstituent{"K2", "N2", 0.27, 0}, InferredConstituent{"S2", "M2", 0.5, 0},
          InferredConstituent{"K2", "S2", -1, 0}, InferredConstituent{"XX", "S2", 0.2, 0}}) {
        HarmonicOptions b;
        b.inferred = {bad};
        EXPECT_THROW(fit_harmonics(fit_part.t, fit_part.u, fit_part.v, {"M2", "S2"}, &epoch, b),
                     undertow::Error)
            << bad.name << " from " << bad.reference;
    }
    EXPECT_THROW(fit_harmonics(fit_part.t, fit_part.u, fit_part.v, {"M2", "S2"}, nullptr, o),
                 undertow::Error);
}

// The NOAA station's longest stretch without a gap (days 268 to 374 of its
// record): 60 days fitted, the 45 after them judged. The span resolves S2
// and K1 but parts neither K2 from S2 nor P1 from K1. Inferred at
// the equilibrium tide's ratios (what the diagnosis does without a nearby
// station), both bring the prediction closer than leaving them out; against
// the whole record's own K2 and P1, the equilibrium ratios are low (this
// station's are about 0.4 for both), which the inferred amplitudes show.
TEST(HarmonicAnalysis, InferringK2AndP1HelpsAShortRealRecord) {
    const StationRecord s =
        read_noaa_station_json(std::string(UNDERTOW_DATA_DIR) + "/noaa_s08010_adcp.json");
    const double start = s.unix_s.front() + 268.5 * 86400.0;
    const auto first = std::lower_bound(s.unix_s.begin(), s.unix_s.end(), start);
    const double epoch = *first;
    Record fit_part, next;
    for (auto i = static_cast<size_t>(first - s.unix_s.begin()); i < s.unix_s.size(); ++i) {
        const double t = s.unix_s[i] - epoch;
        if (t > 105 * 86400.0) break;
        Record &r = t < 60 * 86400.0 ? fit_part : next;
        r.t.push_back(t), r.u.push_back(s.east_m_s[i]), r.v.push_back(s.north_m_s[i]);
    }
    ASSERT_GT(next.t.size(), 1000u);
    const std::vector<std::string> names = {"M2", "K1", "S2", "O1", "N2", "M4", "Q1", "MS4"};
    const HarmonicFit without = fit_harmonics(fit_part.t, fit_part.u, fit_part.v, names, &epoch);
    HarmonicOptions o;
    o.inferred = {{"K2", "S2", 0.272, 0}, {"P1", "K1", 0.331, 0}};
    const HarmonicFit with = fit_harmonics(fit_part.t, fit_part.u, fit_part.v, names, &epoch, o);
    const double rms_without = rms_against(without, next), rms_with = rms_against(with, next);
    // The whole record (509 days) resolves K2 and P1 itself.
    std::vector<double> t_all;
    for (double ti : s.unix_s) t_all.push_back(ti - epoch);
    std::vector<std::string> all_names = names;
    all_names.insert(all_names.end(), {"K2", "P1"});
    const HarmonicFit whole = fit_harmonics(t_all, s.east_m_s, s.north_m_s, all_names, &epoch);
    const Ellipse &k2 = with.constituents[names.size()].ellipse,
                  &p1 = with.constituents[names.size() + 1].ellipse,
                  &k2_whole = whole.constituents[names.size()].ellipse,
                  &p1_whole = whole.constituents[names.size() + 1].ellipse;
    std::printf("NOAA, 60 days fitted, 45 judged: held-out RMS %.4f m/s without K2 and P1, %.4f "
                "with them inferred; K2 %.4f m/s at %.0f deg, P1 %.4f at %.0f (the whole "
                "record's %.4f at %.0f, %.4f at %.0f)\n",
                rms_without, rms_with, k2.major, k2.phase_deg, p1.major, p1.phase_deg,
                k2_whole.major, k2_whole.phase_deg, p1_whole.major, p1_whole.phase_deg);
    EXPECT_LT(rms_with, 0.9 * rms_without);
    // Equilibrium ratios are a prior, not this station's: within a factor 2.
    EXPECT_GT(k2.major, 0.5 * k2_whole.major);
    EXPECT_LT(k2.major, 2 * k2_whole.major);
    EXPECT_GT(p1.major, 0.5 * p1_whole.major);
    EXPECT_LT(p1.major, 2 * p1_whole.major);
}
