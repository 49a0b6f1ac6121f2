#include "currents/current_effects.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/harmonic_fit.hpp"
#include "undertow/currents/ocean_terms.hpp"
#include "undertow/currents/tidal_constituents.hpp"
#include "undertow/currents/tidal_current.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kPi = std::numbers::pi;
using cplx = std::complex<double>;

std::optional<FittedEffect> fit_tide(const CurrentRecord &rec, const std::vector<double> &ru,
                                     const std::vector<double> &rv, size_t n, std::string &why) {
    const double span = rec.t[n - 1] - rec.t[0];
    // Rayleigh: keep a constituent only if the training span separates it
    // from every one kept before it (ordered by usual size).
    const char *order[] = {"M2", "K1", "S2", "O1", "N2", "M4", "K2", "P1", "Q1", "MS4", "M6"};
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
        why = "the training span (" + std::to_string(span / 3600) +
              " h) resolves no tidal constituent";
        return std::nullopt;
    }
    if (n < 4 * names.size() + 12) {
        why = "too few samples (" + std::to_string(n) + ") to fit a mean and " +
              std::to_string(names.size()) + " constituents";
        return std::nullopt;
    }
    const std::vector<double> t(rec.t.begin(), rec.t.begin() + n), u(ru.begin(), ru.begin() + n),
        v(rv.begin(), rv.begin() + n);
    const currents::HarmonicFit fit = currents::fit_harmonics(t, u, v, names);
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
                    {"units", "amplitudes m/s, phases deg relative to the epoch"}};
    e.source = {
        {"type", "tide"}, {"mean", {fit.params.mean_u, fit.params.mean_v}}, {"constituents", cons}};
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
    e.evidence = std::to_string(names.size()) +
                 " constituents resolved by the training span; largest " + biggest + " at " +
                 std::to_string(big) + " m/s";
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
    e.evidence = "residual mean " + std::to_string(std::hypot(mu, mv)) + " m/s";
    return e;
}

std::optional<FittedEffect> fit_inertial(const CurrentRecord &rec, const std::vector<double> &ru,
                                         const std::vector<double> &rv, size_t n,
                                         std::string &why) {
    const double span = rec.t[n - 1] - rec.t[0];
    // Periods from 12.7 h (just above the semidiurnal tides, latitude 70°)
    // to 69 h (latitude 10°); a record must hold two of the longest it tries.
    const double p_lo = 12.7 * 3600, p_hi = std::min(69.0 * 3600, span / 2);
    if (n < 20 || p_hi <= p_lo) {
        why = "the training span (" + std::to_string(span / 3600) +
              " h) is too short for an inertial period";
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
        for (double s : {1.0, -1.0}) {
            const double p = std::norm(power(f, s));
            if (p > best_p) best_p = p, best_f = f, best_s = s;
        }
    // Golden-section refinement within one grid step.
    double a = best_f - df, b = best_f + df;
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
                 " rotation at period " + std::to_string(2 * kPi / f / 3600) +
                 " h holds the most rotary power";
    return e;
}

std::optional<FittedEffect> fit_shear(const CurrentRecord &rec, const std::vector<double> &ru,
                                      const std::vector<double> &rv, size_t n, std::string &why) {
    double zmin = 1e300, zmax = -1e300, zz = 0, zu = 0, zv = 0;
    for (size_t i = 0; i < n; ++i) {
        const double z = std::min(rec.z[i], 0.0);
        zmin = std::min(zmin, z), zmax = std::max(zmax, z);
        zz += z * z, zu += z * ru[i], zv += z * rv[i];
    }
    if (n < 3 || zmax - zmin < 1.0 || zz <= 0) {
        why = "the record spans " + std::to_string(zmax - zmin) +
              " m of depth: a shear needs at least 1 m";
        return std::nullopt;
    }
    const double a = zu / zz, b = zv / zz;
    FittedEffect e;
    e.effect = "vertical_shear";
    e.parameter_count = 2;
    e.parameters = {{"du_dz_1_s", a}, {"dv_dz_1_s", b}, {"z_ref_m", 0.0}};
    e.source = {{"type", "shear"}, {"du_dz_1_s", a}, {"dv_dz_1_s", b}, {"z_ref_m", 0.0}};
    for (double z : rec.z)
        e.du.push_back(a * std::min(z, 0.0)), e.dv.push_back(b * std::min(z, 0.0));
    e.evidence = "residual grows linearly with depth over " + std::to_string(zmax - zmin) + " m";
    return e;
}

} // namespace

std::vector<std::string> current_effect_names() {
    return {"tide", "mean_flow", "inertial_oscillation", "vertical_shear"};
}

std::optional<FittedEffect> fit_current_effect(const std::string &name, const CurrentRecord &rec,
                                               const std::vector<double> &ru,
                                               const std::vector<double> &rv, size_t n_train,
                                               std::string &why) {
    if (name == "tide") return fit_tide(rec, ru, rv, n_train, why);
    if (name == "mean_flow") return fit_mean(rec, ru, rv, n_train, why);
    if (name == "inertial_oscillation") return fit_inertial(rec, ru, rv, n_train, why);
    if (name == "vertical_shear") return fit_shear(rec, ru, rv, n_train, why);
    why = "unknown effect " + name;
    return std::nullopt;
}

} // namespace undertow::diagnose
