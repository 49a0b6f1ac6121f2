#include "currents/current_effects.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <tuple>

#include "analysis/harmonic_fit.hpp"
#include "common/number_text.hpp"
#include "undertow/currents/ocean_terms.hpp"
#include "undertow/currents/tidal_constituents.hpp"
#include "undertow/currents/tidal_current.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kPi = std::numbers::pi;
using cplx = std::complex<double>;

// Each constituent's current ellipse with its 95 % intervals and SNR, in
// UTide's conventions (analysis/tidal_ellipse.hpp), for a table beside
// UTide's: the intervals by the linearised method with coloured noise.
nlohmann::json ellipse_table(const currents::HarmonicFit &fit) {
    nlohmann::json rows = nlohmann::json::array();
    for (const currents::ConstituentEstimate &c : fit.constituents) {
        const currents::Ellipse &e = c.ellipse, &w = c.half_width_95;
        rows.push_back({{"name", c.constituent->name},
                        {"period_h", 360.0 / c.constituent->speed_deg_per_hour},
                        {"major_m_s", e.major},
                        {"minor_m_s", e.minor},
                        {"inclination_deg", e.inclination_deg},
                        {"phase_deg", e.phase_deg},
                        {"ci95",
                         {{"major_m_s", w.major},
                          {"minor_m_s", w.minor},
                          {"inclination_deg", w.inclination_deg},
                          {"phase_deg", w.phase_deg}}},
                        {"snr", c.snr}});
        if (c.inferred_from) rows.back()["inferred_from"] = c.inferred_from->name;
    }
    return rows;
}

std::optional<FittedEffect> fit_tide(const CurrentRecord &rec, const std::vector<double> &ru,
                                     const std::vector<double> &rv, size_t n, std::string &why,
                                     bool robust) {
    const double span = rec.t[n - 1] - rec.t[0];
    // Rayleigh: keep a constituent only if the training span separates it
    // from every one kept before it (ordered by usual size).
    // Every constituent the plugin knows, roughly by usual size, as a
    // harmonic analysis (UTide, T_TIDE) would offer them.
    const char *order[] = {"M2",   "K1",  "S2",   "O1",  "N2",  "M4",  "K2",   "P1",   "Q1", "MS4",
                           "M6",   "MN4", "S4",   "2N2", "MU2", "NU2", "L2",   "T2",   "J1", "OO1",
                           "M3",   "MK3", "2MK3", "SN4", "MK4", "S6",  "2MS6", "2MN6", "M8", "LDA2",
                           "EPS2", "R2",  "MSN2", "MM",  "MF",  "MSF", "SSA",  "SA"};
    std::vector<std::string> names;
    std::vector<double> speeds;
    for (const char *name : order) {
        const currents::Constituent *c = currents::find_constituent(name);
        const double w = c->speed_deg_per_hour * kPi / 180 / 3600;
        bool resolved = span * w / (2 * kPi) >= 1.0;
        for (double s : speeds) resolved = resolved && std::fabs(w - s) * span >= 2 * kPi;
        if (resolved) names.push_back(name), speeds.push_back(w);
    }
    if (names.empty()) {
        why =
            "the training span (" + significant(span / 3600) + " h) resolves no tidal constituent";
        return std::nullopt;
    }
    // A short record keeps its largest constituents: four samples each.
    while (!names.empty() && n < 4 * names.size() + 12) names.pop_back();
    if (names.empty()) {
        why = "too few samples (" + std::to_string(n) + ") to fit a mean and a constituent";
        return std::nullopt;
    }
    const std::vector<double> t(rec.t.begin(), rec.t.begin() + n), u(ru.begin(), ru.begin() + n),
        v(rv.begin(), rv.begin() + n);
    // A record too short to part K2 from S2 (183 days) or P1 from K1 (182)
    // still holds them, each more than a quarter of its neighbour: with the
    // record's epoch they are inferred at the equilibrium tide's ratios
    // (Cartwright and Tayler's amplitudes: K2/S2 0.272, P1/K1 0.331) and
    // the same Greenwich phase, as an analyst does without a nearby station.
    currents::HarmonicOptions options;
    options.robust = robust;
    nlohmann::json inferred = nlohmann::json::array();
    if (rec.has_epoch)
        for (const auto &[name, reference, ratio] :
             {std::tuple{"K2", "S2", 0.272}, std::tuple{"P1", "K1", 0.331}}) {
            const bool has_reference =
                std::find(names.begin(), names.end(), reference) != names.end();
            if (!has_reference || std::find(names.begin(), names.end(), name) != names.end())
                continue;
            options.inferred.push_back({name, reference, ratio, 0.0});
            inferred.push_back({{"name", name},
                                {"from", reference},
                                {"amplitude_ratio", ratio},
                                {"phase_offset_deg", 0.0},
                                {"source", "equilibrium tide"}});
        }
    // With the record's UTC epoch, nodal corrections and Greenwich phases.
    const currents::HarmonicFit fit = currents::fit_harmonics(
        t, u, v, names, rec.has_epoch ? &rec.epoch_unix_s : nullptr, options);
    const currents::TidalCurrent tide(fit.params);
    FittedEffect e;
    e.effect = "tide";
    e.parameter_count = 2 + 4 * static_cast<int>(names.size());
    nlohmann::json cons = nlohmann::json::array();
    for (const auto &c : fit.params.components)
        cons.push_back({{"name", c.constituent->name},
                        {"u", {c.amp_u, c.phase_u_deg}},
                        {"v", {c.amp_v, c.phase_v_deg}}});
    e.parameters = {{"mean_m_s", {fit.params.mean_u, fit.params.mean_v}},
                    {"constituents", cons},
                    {"ellipses", ellipse_table(fit)},
                    {"phases", fit.params.utc_phases ? "utc" : "relative"},
                    {"inferred", inferred},
                    {"fit", robust ? nlohmann::json{{"method", "robust (IRLS, Cauchy weights)"},
                                                    {"iterations", fit.robust_iterations},
                                                    {"smallest_weight", fit.smallest_weight}}
                                   : nlohmann::json{{"method", "least squares"}}},
                    {"units", fit.params.utc_phases
                                  ? "amplitudes m/s (before the nodal factor), phases deg: "
                                    "Greenwich lags (V + u)"
                                  : "amplitudes m/s, phases deg relative to the epoch"}};
    e.source = {
        {"type", "tide"}, {"mean", {fit.params.mean_u, fit.params.mean_v}}, {"constituents", cons}};
    if (fit.params.utc_phases) e.source["phases"] = "utc";
    for (double ti : rec.t) {
        double a, b;
        tide.at(ti, a, b);
        e.du.push_back(a), e.dv.push_back(b);
    }
    double big = 0;
    std::string biggest;
    for (const auto &c : fit.params.components)
        if (std::hypot(c.amp_u, c.amp_v) > big)
            big = std::hypot(c.amp_u, c.amp_v), biggest = c.constituent->name;
    e.evidence = std::to_string(names.size()) + " constituents resolved by the training span" +
                 (inferred.empty() ? std::string()
                                   : " (" + std::to_string(inferred.size()) +
                                         " more inferred from a neighbour)") +
                 "; largest " + biggest + " at " + significant(big) + " m/s";
    return e;
}

std::optional<FittedEffect> fit_mean(const CurrentRecord &rec, const std::vector<double> &ru,
                                     const std::vector<double> &rv, size_t n, std::string &why) {
    if (n < 3) {
        why = "too few samples to fit a mean";
        return std::nullopt;
    }
    double mu = 0, mv = 0;
    for (size_t i = 0; i < n; ++i) mu += ru[i], mv += rv[i];
    mu /= static_cast<double>(n), mv /= static_cast<double>(n);
    FittedEffect e;
    e.effect = "mean_flow";
    e.parameter_count = 2;
    e.parameters = {{"u_m_s", mu}, {"v_m_s", mv}};
    e.source = {{"type", "uniform"}, {"velocity", {mu, mv, 0.0}}};
    e.du.assign(rec.size(), mu);
    e.dv.assign(rec.size(), mv);
    e.evidence = "residual mean " + significant(std::hypot(mu, mv)) + " m/s";
    return e;
}

std::optional<FittedEffect> fit_inertial(const CurrentRecord &rec, const std::vector<double> &ru,
                                         const std::vector<double> &rv, size_t n,
                                         std::string &why) {
    const double span = rec.t[n - 1] - rec.t[0];
    // Periods from 12.7 h (just above the semidiurnal tides, latitude 70°)
    // to 69 h (latitude 10°); a record must hold two of the longest it tries.
    double p_lo = 12.7 * 3600, p_hi = std::min(69.0 * 3600, span / 2);
    std::vector<double> senses = {1.0, -1.0}; // clockwise, counter-clockwise
    // Where the record says where it is, only what an inertial oscillation
    // can be there: near the local f (0.9 f to 1.3 f, as the flow's vorticity
    // and the waves' dispersion shift it), turning clockwise in the north.
    // Elsewhere a diurnal residual turning either way would be named inertial
    // at a latitude the record is not at.
    double local_period_h = NAN;
    if (rec.has_latitude && std::fabs(rec.lat_deg) >= 1) {
        const double f_local =
            2 * currents::kEarthRotation * std::sin(std::fabs(rec.lat_deg) * kPi / 180);
        local_period_h = 2 * kPi / f_local / 3600;
        p_lo = std::max(p_lo, 2 * kPi / (1.3 * f_local));
        p_hi = std::min(p_hi, 2 * kPi / (0.9 * f_local));
        senses = {rec.lat_deg > 0 ? 1.0 : -1.0};
    }
    if (n < 20 || p_hi <= p_lo) {
        why = "the training span (" + significant(span / 3600) +
              " h) is too short for an inertial period" +
              (std::isnan(local_period_h)
                   ? std::string()
                   : " (at the record's latitude, " + significant(local_period_h) + " h)");
        return std::nullopt;
    }
    double mu = 0, mv = 0;
    for (size_t i = 0; i < n; ++i) mu += ru[i], mv += rv[i];
    mu /= static_cast<double>(n), mv /= static_cast<double>(n);
    // Power of the rotating component at f: |mean((r - r̄) e^{i s f t})|², s = +1
    // clockwise, -1 counter-clockwise.
    auto power = [&](double f, double sense) {
        cplx c = 0;
        for (size_t i = 0; i < n; ++i)
            c += cplx(ru[i] - mu, rv[i] - mv) * std::polar(1.0, sense * f * rec.t[i]);
        return c / static_cast<double>(n);
    };
    const double f0 = 2 * kPi / p_hi, f1 = 2 * kPi / p_lo, df = 2 * kPi / (8 * span);
    double best_f = f0, best_p = -1, best_s = 1;
    for (double f = f0; f <= f1; f += df)
        for (double s : senses) {
            const double p = std::norm(power(f, s));
            if (p > best_p) best_p = p, best_f = f, best_s = s;
        }
    // Golden-section refinement within one grid step, inside the band.
    double a = std::max(best_f - df, f0), b = std::min(best_f + df, f1);
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 40; ++it) {
        const double c1 = b - g * (b - a), c2 = a + g * (b - a);
        if (std::norm(power(c1, best_s)) > std::norm(power(c2, best_s)))
            b = c2;
        else
            a = c1;
    }
    const double f = 0.5 * (a + b);
    const cplx c = power(f, best_s);
    const double A = std::abs(c), phase = std::arg(c);
    FittedEffect e;
    e.effect = "inertial_oscillation";
    e.parameter_count = 3;
    const double signed_f = best_s * f; // clockwise: f > 0
    const double ratio = signed_f / (2 * currents::kEarthRotation);
    const double lat = std::fabs(ratio) <= 1 ? std::asin(ratio) * 180 / kPi : NAN;
    e.parameters = {{"amplitude_m_s", A},
                    {"period_h", 2 * kPi / f / 3600},
                    {"phase_deg", phase * 180 / kPi},
                    {"rotation", best_s > 0 ? "clockwise" : "counter-clockwise"},
                    {"implied_latitude_deg", lat}};
    if (rec.has_latitude) e.parameters["record_latitude_deg"] = rec.lat_deg;
    e.source = {{"type", "inertial"},
                {"amplitude_m_s", A},
                {"period_s", 2 * kPi / f},
                {"phase_deg", phase * 180 / kPi},
                {"rotation", best_s > 0 ? "clockwise" : "counter-clockwise"}};
    for (double t : rec.t) {
        const cplx r = A * std::polar(1.0, -best_s * (f * t - phase));
        e.du.push_back(r.real()), e.dv.push_back(r.imag());
    }
    e.evidence = std::string(best_s > 0 ? "clockwise" : "counter-clockwise") +
                 " rotation at period " + significant(2 * kPi / f / 3600) +
                 " h holds the most rotary power";
    return e;
}

std::optional<FittedEffect> fit_shear(const CurrentRecord &rec, const std::vector<double> &ru,
                                      const std::vector<double> &rv, size_t n, std::string &why) {
    // A mean and a shear about the record's own mid-depth, fitted together:
    // over one profile's depths a shear about the surface is nearly the same
    // column as a mean, and fitted apart the two trade (a tide's mean took
    // half a shear of 0.003 1/s). About the mid-depth the shear's column is
    // orthogonal to every function of time alone, a tide's among them.
    double zmin = 1e300, zmax = -1e300, zbar = 0, mu = 0, mv = 0;
    for (size_t i = 0; i < n; ++i) {
        const double z = std::min(rec.z[i], 0.0);
        zmin = std::min(zmin, z), zmax = std::max(zmax, z);
        zbar += z, mu += ru[i], mv += rv[i];
    }
    const double dn = static_cast<double>(n);
    zbar /= dn, mu /= dn, mv /= dn;
    double zz = 0, zu = 0, zv = 0;
    for (size_t i = 0; i < n; ++i) {
        const double dz = std::min(rec.z[i], 0.0) - zbar;
        zz += dz * dz, zu += dz * (ru[i] - mu), zv += dz * (rv[i] - mv);
    }
    if (n < 4 || zmax - zmin < 1.0 || zz <= 0) {
        why = "the record spans " + significant(zmax - zmin) +
              " m of depth: a shear needs at least 1 m";
        return std::nullopt;
    }
    const double a = zu / zz, b = zv / zz;
    FittedEffect e;
    e.effect = "vertical_shear";
    e.parameter_count = 4;
    e.parameters = {
        {"du_dz_1_s", a}, {"dv_dz_1_s", b}, {"z_ref_m", zbar}, {"velocity_at_z_ref_m_s", {mu, mv}}};
    e.source = nlohmann::json::array(
        {{{"type", "shear"}, {"du_dz_1_s", a}, {"dv_dz_1_s", b}, {"z_ref_m", zbar}},
         {{"type", "uniform"}, {"velocity", {mu, mv, 0.0}}}});
    for (double z : rec.z) {
        const double dz = std::min(z, 0.0) - zbar;
        e.du.push_back(mu + a * dz), e.dv.push_back(mv + b * dz);
    }
    e.evidence = "residual varies linearly with depth over " + significant(zmax - zmin) + " m";
    return e;
}

// What (x, y) the residual asks of a prediction (pu, pv) as a complex
// factor c, u + i v -> c (u + i v), by least squares on the training part.
std::optional<cplx> factor_of(const std::vector<double> &pu, const std::vector<double> &pv,
                              const CurrentRecord &rec, size_t n, std::string &why) {
    cplx num = 0;
    double den = 0;
    for (size_t i = 0; i < n; ++i) {
        const cplx p(pu[i], pv[i]);
        num += std::conj(p) * cplx(rec.u[i], rec.v[i]);
        den += std::norm(p);
    }
    if (!(den > 1e-12 * static_cast<double>(n))) {
        why = "the model predicts no current to scale or turn";
        return std::nullopt;
    }
    return num / den;
}

std::optional<FittedEffect>
fit_baseline_scale(const CurrentRecord &rec, const std::vector<double> &ru,
                   const std::vector<double> &rv, const std::vector<double> &bu,
                   const std::vector<double> &bv, size_t n, std::string &why) {
    if (bu.size() != rec.size()) {
        why = "no baseline prediction";
        return std::nullopt;
    }
    // The scale is judged on the variation about the training means: a
    // constant part of the baseline is the same as a mean flow, which a tide
    // or mean_flow carries, and left in it the scale could not move.
    double mbu = 0, mbv = 0, mru = 0, mrv = 0;
    for (size_t i = 0; i < n; ++i) mbu += bu[i], mbv += bv[i], mru += ru[i], mrv += rv[i];
    const double dn = static_cast<double>(n);
    mbu /= dn, mbv /= dn, mru /= dn, mrv /= dn;
    double num = 0, den = 0;
    for (size_t i = 0; i < n; ++i) {
        const double a = bu[i] - mbu, b = bv[i] - mbv;
        num += a * (ru[i] - mru) + b * (rv[i] - mrv), den += a * a + b * b;
    }
    if (!(den > 1e-12 * dn)) {
        why = "the baseline's current does not vary here (a constant is a mean flow)";
        return std::nullopt;
    }
    // The residual is measured - s0 B - others: it asks for (s - 1) more B.
    const double s = std::max(0.0, 1 + num / den);
    FittedEffect e;
    e.effect = "baseline_scale";
    e.parameter_count = 1;
    e.baseline_scale = s;
    // The baseline's mean stays as it was: a uniform source keeps what the
    // scale takes of it.
    e.parameters = {{"scale", s}, {"mean_kept_m_s", {(1 - s) * mbu, (1 - s) * mbv}}};
    e.source = {{"type", "uniform"}, {"velocity", {(1 - s) * mbu, (1 - s) * mbv, 0.0}}};
    for (size_t i = 0; i < rec.size(); ++i)
        e.du.push_back((s - 1) * (bu[i] - mbu)), e.dv.push_back((s - 1) * (bv[i] - mbv));
    e.evidence =
        s < 0.05 ? "the baseline's own current is uncorrelated with the record: it only "
                   "adds error (scale " +
                       significant(s) + ")"
                 : "the baseline's own current fits best at " + significant(s) + " times its size";
    return e;
}

std::optional<FittedEffect> fit_sensor(const std::string &name, const CurrentRecord &rec,
                                       const std::vector<double> &ru, const std::vector<double> &rv,
                                       size_t n, std::string &why) {
    // The prediction without this effect is the measurement less the
    // residual.
    std::vector<double> pu(rec.size()), pv(rec.size());
    for (size_t i = 0; i < rec.size(); ++i) pu[i] = rec.u[i] - ru[i], pv[i] = rec.v[i] - rv[i];
    FittedEffect e;
    e.effect = name;
    cplx c = 1;
    double bu = 0, bv = 0;
    if (name == "channel_bias") {
        if (n < 3) {
            why = "too few samples to fit a bias";
            return std::nullopt;
        }
        for (size_t i = 0; i < n; ++i) bu += ru[i], bv += rv[i];
        bu /= static_cast<double>(n), bv /= static_cast<double>(n);
        e.parameter_count = 2;
        e.parameters = {{"bias_m_s", {bu, bv}}};
        e.sensor = {{"bias_m_s", {bu, bv}}};
        e.evidence = "a constant offset of " + significant(std::hypot(bu, bv)) +
                     " m/s in the instrument's channels";
    } else {
        const auto f = factor_of(pu, pv, rec, n, why);
        if (!f) return std::nullopt;
        e.parameter_count = 1;
        if (name == "compass_offset") {
            c = std::polar(1.0, std::arg(*f));
            const double deg = std::arg(*f) * 180 / kPi;
            e.parameters = {{"compass_offset_deg", deg}};
            e.sensor = {{"compass_offset_deg", deg}};
            e.evidence = "the record is the model turned " + significant(deg) +
                         " degrees counter-clockwise, as a compass offset makes it";
        } else {
            c = std::max(0.0, f->real());
            e.parameters = {{"speed_gain", c.real()}};
            e.sensor = {{"speed_gain", c.real()}};
            e.evidence = "the record is " + significant(c.real()) +
                         " times the model's current in the model's direction, as a speed gain "
                         "makes it";
        }
    }
    for (size_t i = 0; i < rec.size(); ++i) {
        const cplx d = (c - 1.0) * cplx(pu[i], pv[i]) + cplx(bu, bv);
        e.du.push_back(d.real()), e.dv.push_back(d.imag());
    }
    return e;
}

// A mean flow that grows with height h above the sea floor as a bottom
// boundary layer makes it: a power law (h / h_ref)^α (1/7 the classical
// exponent), or the log layer ln(h / z0) / ln(h_ref / z0) with a roughness
// length z0; h_ref is the shallowest sample's height. Both shapes have one
// parameter besides the mean; the one the training part fits better is
// named, and the other's fit is reported beside it.
std::optional<FittedEffect> fit_depth_profile(const CurrentRecord &rec,
                                              const std::vector<double> &ru,
                                              const std::vector<double> &rv, size_t n,
                                              std::string &why) {
    if (!std::isfinite(rec.seabed_depth_m)) {
        why = "the sea floor's depth is not known (a bottom-mounted profiler gives it)";
        return std::nullopt;
    }
    const double D = rec.seabed_depth_m;
    double h_ref = 0, h_min = INFINITY;
    for (size_t i = 0; i < n; ++i) {
        const double h = D + rec.z[i];
        h_ref = std::max(h_ref, h), h_min = std::min(h_min, h);
    }
    if (n < 10 || !(h_min > 0) || h_ref - h_min < 1.0) {
        why = "the record does not span 1 m of height above the sea floor";
        return std::nullopt;
    }
    struct Shape {
        const char *type, *key;
        double value = 0, sse = INFINITY;
        cplx mean;
    };
    auto power = [&](double alpha, double h) { return std::pow(std::max(h, 0.0) / h_ref, alpha); };
    auto log_layer = [&](double z0, double h) {
        return std::log(std::max(h, z0) / z0) / std::log(h_ref / z0);
    };
    auto fit_at = [&](auto f, double q, cplx &a) {
        cplx num = 0;
        double den = 0;
        for (size_t i = 0; i < n; ++i) {
            const double w = f(q, D + rec.z[i]);
            num += w * cplx(ru[i], rv[i]), den += w * w;
        }
        a = num / den;
        double sse = 0;
        for (size_t i = 0; i < n; ++i)
            sse += std::norm(cplx(ru[i], rv[i]) - a * f(q, D + rec.z[i]));
        return sse;
    };
    Shape p{"power", "exponent", 0, INFINITY, {}}, l{"log", "roughness_m", 0, INFINITY, {}};
    for (int k = 0; k <= 200; ++k) { // α 0 to 1 by 0.005
        cplx a;
        if (const double e = fit_at(power, 0.005 * k, a); e < p.sse)
            p.sse = e, p.value = 0.005 * k, p.mean = a;
    }
    // z0 from 10 µm up to a tenth of the lowest sample's height, 20 per decade.
    for (double z0 = 1e-5; z0 < 0.1 * h_min; z0 *= std::pow(10.0, 0.05)) {
        cplx a;
        if (const double e = fit_at(log_layer, z0, a); e < l.sse)
            l.sse = e, l.value = z0, l.mean = a;
    }
    const bool use_log = l.sse < p.sse;
    const Shape &best = use_log ? l : p, &other = use_log ? p : l;
    FittedEffect e;
    e.effect = "depth_profile";
    e.parameter_count = 3;
    const double ref_depth = D - h_ref;
    e.parameters = {{"shape", best.type},
                    {"mean_at_reference_m_s", {best.mean.real(), best.mean.imag()}},
                    {best.key, best.value},
                    {"reference_depth_m", ref_depth},
                    {"water_depth_m", D},
                    {"training_rms_m_s", std::sqrt(best.sse / static_cast<double>(n))},
                    {"other_shape",
                     {{"shape", other.type},
                      {other.key, other.value},
                      {"training_rms_m_s", std::sqrt(other.sse / static_cast<double>(n))}}}};
    nlohmann::json profile = {{"type", best.type},
                              {"water_depth_m", D},
                              {"reference_depth_m", ref_depth},
                              {best.key, best.value}};
    e.source = {{"type", "boundary_layer"},
                {"velocity", {best.mean.real(), best.mean.imag()}},
                {"depth_profile", profile}};
    for (size_t i = 0; i < rec.size(); ++i) {
        const double h = D + rec.z[i];
        const double f = use_log ? log_layer(best.value, std::max(h, 0.0)) : power(best.value, h);
        e.du.push_back(f * best.mean.real()), e.dv.push_back(f * best.mean.imag());
    }
    e.evidence = use_log ? "the residual's mean grows with height above the sea floor as a log "
                           "layer of roughness length " +
                               significant(best.value) + " m"
                         : "the residual's mean grows with height above the sea floor as h^" +
                               significant(best.value) + " (1/7 is a turbulent boundary layer's)";
    // Two shapes the data cannot tell apart are said to be alike.
    const double rms_best = std::sqrt(best.sse / static_cast<double>(n)),
                 rms_other = std::sqrt(other.sse / static_cast<double>(n));
    if (rms_other < 1.02 * rms_best)
        e.evidence += "; the " + std::string(other.type) + " shape (" + other.key + " " +
                      significant(other.value) + ") fits the training part alike (RMS " +
                      significant(rms_other) + " against " + significant(rms_best) +
                      " m/s): the data do not tell the two apart";
    return e;
}

} // namespace

std::vector<std::string> current_effect_names() {
    return {"tide",           "mean_flow",     "inertial_oscillation",
            "vertical_shear", "depth_profile", "baseline_scale",
            "compass_offset", "speed_gain",    "channel_bias"};
}

std::string current_effect_kind(const std::string &name) {
    return name == "compass_offset" || name == "speed_gain" || name == "channel_bias"
               ? "sensor"
               : "model_term";
}

std::optional<FittedEffect> fit_current_effect(const std::string &name, const CurrentRecord &rec,
                                               const std::vector<double> &ru,
                                               const std::vector<double> &rv, size_t n_train,
                                               std::string &why, const std::vector<double> &bu,
                                               const std::vector<double> &bv,
                                               const EffectFitOptions &options) {
    if (name == "baseline_scale") return fit_baseline_scale(rec, ru, rv, bu, bv, n_train, why);
    if (current_effect_kind(name) == "sensor") return fit_sensor(name, rec, ru, rv, n_train, why);
    if (name == "tide") return fit_tide(rec, ru, rv, n_train, why, options.robust_tide);
    if (name == "mean_flow") return fit_mean(rec, ru, rv, n_train, why);
    if (name == "inertial_oscillation") return fit_inertial(rec, ru, rv, n_train, why);
    if (name == "vertical_shear") return fit_shear(rec, ru, rv, n_train, why);
    if (name == "depth_profile") return fit_depth_profile(rec, ru, rv, n_train, why);
    why = "unknown effect " + name;
    return std::nullopt;
}

} // namespace undertow::diagnose
