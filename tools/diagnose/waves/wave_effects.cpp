#include "waves/wave_effects.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "common/bracketed_minimum.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Effect {
    const char *name;
    double WaveParameters::*field;
    bool linear;
    double lo, hi, step; // the search of a nonlinear one
    const char *key;     // the plugin's calibration key it becomes
    double unit;         // field = key's value × unit
    const char *signature;
};

const Effect kEffects[] = {
    {"diffraction_inertia", &WaveParameters::added_mass, true, 0, 0, 0, "added_mass_scale", 1,
     "an added-mass force moves with the acceleration"},
    {"radiation_damping", &WaveParameters::wave_damping, true, 0, 0, 0, "wave_damping_scale", 1,
     "a wave-damping force moves with the velocity"},
    {"fin_lift", &WaveParameters::fin_lift, true, 0, 0, 0, "fin_lift_scale", 1,
     "fin lift is there only at forward speed, and grows with it"},
    {"time_delay", &WaveParameters::sensor_delay, false, -1.5, 1.5, 0.01, "sensor_delay_s", 1,
     "every mode's phase falls in proportion to the encounter frequency, as a lag of the sensor "
     "makes it"},
    {"amplitude_scale", &WaveParameters::amplitude_scale, true, 0, 0, 0, "wave_amplitude_scale", 1,
     "every mode's amplitude is off by one factor at every frequency and heading"},
    // Each point of these two is a sweep of the plugin over every condition.
    {"heading_offset", &WaveParameters::heading_offset, false, -40 * kDeg, 40 * kDeg, 8 * kDeg,
     "heading_offset_deg", kDeg,
     "the error follows the heading, as waves from elsewhere than stated make it"},
    {"doppler_current", &WaveParameters::current, false, -1.0, 1.0, 0.2, "current_along_waves_m_s",
     1,
     "the loads follow a wavenumber shifted from the still-water one, as a current along the "
     "waves makes it"},
};

const Effect *find(const std::string &name) {
    for (const Effect &e : kEffects)
        if (name == e.name) return &e;
    return nullptr;
}

const char *const kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const std::string kChannelPrefix = "channel_gain_";
const std::string kCorrections = "corrections_3d";

// The mode of a channel effect's name, or -1.
int channel_of(const std::string &name) {
    if (name.rfind(kChannelPrefix, 0) != 0) return -1;
    for (int j = 0; j < 6; ++j)
        if (name.substr(kChannelPrefix.size()) == kModes[j]) return j;
    return -1;
}

// One load channel's complex factor, by weighted least squares on its
// training rows: the prediction is linear in it.
std::optional<WaveParameters> fit_channel(int mode, const WaveFit &fit, WaveParameters p,
                                          std::string &why) {
    const size_t j = static_cast<size_t>(mode);
    WaveParameters unit = p;
    unit.channel[j] = 1;
    const auto q = fit.model.predict(unit);
    cplx num = 0;
    double den = 0;
    for (size_t r = 0; r < fit.rec.rows.size(); ++r) {
        if (!fit.train[r] || fit.rec.rows[r].mode != mode || fit.weight[r] == 0) continue;
        num += fit.weight[r] * std::conj(q[r]) * fit.rec.rows[r].load;
        den += fit.weight[r] * std::norm(q[r]);
    }
    if (!(den > 0)) {
        why = std::string("the ") + kModes[j] + " channel is not measured or left out";
        return std::nullopt;
    }
    p.channel[j] = num / den;
    return p;
}

} // namespace

std::vector<std::string> wave_effect_names() {
    std::vector<std::string> out;
    for (const Effect &e : kEffects) out.emplace_back(e.name);
    for (const char *m : kModes) out.push_back(kChannelPrefix + m);
    out.push_back(kCorrections);
    return out;
}

int wave_effect_mode(const std::string &name) { return channel_of(name); }

int wave_effect_parameter_count(const std::string &name) {
    if (name == kCorrections) return 0; // derived from the mesh, not fitted
    return channel_of(name) >= 0 ? 2 : 1;
}

std::string wave_effect_kind(const std::string &name) {
    if (channel_of(name) >= 0 || name == "time_delay") return "sensor";
    if (name == "amplitude_scale" || name == "heading_offset" || name == "doppler_current")
        return "sea_state";
    return "model_term";
}

double WaveFit::error(const std::vector<cplx> &pred, bool heldout) const {
    double s = 0;
    size_t n = 0;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        if ((train[r] != 0) == heldout || weight[r] == 0) continue;
        s += weight[r] * std::norm(rec.rows[r].load - pred[r]);
        ++n;
    }
    return n ? s / static_cast<double>(n) : 0.0;
}

std::optional<WaveParameters> fit_wave_effect(const std::string &name, const WaveFit &fit,
                                              WaveParameters p, std::string &why) {
    if (const int mode = channel_of(name); mode >= 0) return fit_channel(mode, fit, p, why);
    if (name == kCorrections) {
        if (!fit.model.can_correct_3d() || p.corrections_3d > 0) {
            why = "the baseline has the 3-D corrections already, or is a database";
            return std::nullopt;
        }
        p.corrections_3d = 1;
        return p;
    }
    const Effect *e = find(name);
    if (!e) {
        why = "unknown effect";
        return std::nullopt;
    }
    if (e->linear) {
        // The load is linear in the number: col = pred(1) - pred(0).
        WaveParameters p0 = p, p1 = p;
        p0.*(e->field) = 0;
        p1.*(e->field) = 1;
        const auto b = fit.model.predict(p0), c = fit.model.predict(p1);
        double num = 0, den = 0, scale = 0;
        for (size_t r = 0; r < fit.rec.rows.size(); ++r) {
            const cplx col = c[r] - b[r];
            scale += fit.weight[r] * std::norm(c[r]);
            if (!fit.train[r]) continue;
            num += fit.weight[r] * std::real(std::conj(col) * (fit.rec.rows[r].load - b[r]));
            den += fit.weight[r] * std::norm(col);
        }
        if (!(den > 1e-12 * std::max(scale, 1e-300))) {
            why = name == "fin_lift" ? "the fins carry no load here (no forward speed in the data)"
                                     : "the term carries no load at these conditions";
            return std::nullopt;
        }
        p.*(e->field) = std::max(0.0, num / den);
        return p;
    }
    // A grid over the range, then Brent's search around the best point.
    auto cost = [&](double v) {
        WaveParameters q = p;
        q.*(e->field) = v;
        if (!fit.model.admissible(q)) return std::numeric_limits<double>::infinity();
        return fit.error(fit.model.predict(q), false);
    };
    double best = p.*(e->field), best_cost = cost(best);
    const int n = static_cast<int>(std::lround((e->hi - e->lo) / e->step));
    for (int i = 0; i <= n; ++i) {
        const double v = e->lo + i * e->step, c = cost(v);
        if (c < best_cost) best = v, best_cost = c;
    }
    if (!std::isfinite(best_cost)) {
        why = "no value in the search range is admissible";
        return std::nullopt;
    }
    // Within one grid step of the best point, to a 400th of the step (0.02°
    // of heading, 0.5 mm/s of current, 25 µs of delay).
    const BracketedMinimum m =
        bracketed_minimum(cost, best - e->step, best + e->step, best, best_cost, e->step / 400);
    if (m.f < best_cost) best = m.x;
    p.*(e->field) = best;
    return p;
}

WaveParameters refit_wave_effects(const std::vector<std::string> &names, const WaveFit &fit,
                                  WaveParameters p, bool linear_only) {
    std::vector<const Effect *> scales, others;
    std::vector<int> channels;
    for (const auto &n : names) {
        if (const int mode = channel_of(n); mode >= 0) channels.push_back(mode);
        if (const Effect *e = find(n))
            (e->linear && e->field != &WaveParameters::amplitude_scale ? scales : others)
                .push_back(e);
    }
    if (linear_only) std::erase_if(others, [](const Effect *e) { return !e->linear; });
    const size_t rows = fit.rec.rows.size();
    for (int round = 0; round < (linear_only ? 1 : 3); ++round) {
        if (!scales.empty()) {
            WaveParameters zero = p;
            for (const Effect *e : scales) zero.*(e->field) = 0;
            const auto b = fit.model.predict(zero);
            std::vector<std::vector<cplx>> col;
            for (const Effect *e : scales) {
                WaveParameters one = zero;
                one.*(e->field) = 1;
                auto c = fit.model.predict(one);
                for (size_t r = 0; r < rows; ++r) c[r] -= b[r];
                col.push_back(std::move(c));
            }
            const size_t m = scales.size();
            Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
            Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
            for (size_t r = 0; r < rows; ++r) {
                if (!fit.train[r]) continue;
                const cplx d = fit.rec.rows[r].load - b[r];
                for (size_t i = 0; i < m; ++i) {
                    y[i] += fit.weight[r] * std::real(std::conj(col[i][r]) * d);
                    for (size_t j = 0; j < m; ++j)
                        A(i, j) += fit.weight[r] * std::real(std::conj(col[i][r]) * col[j][r]);
                }
            }
            const Eigen::VectorXd x = A.colPivHouseholderQr().solve(y);
            if (x.allFinite())
                for (size_t i = 0; i < m; ++i) p.*(scales[i]->field) = std::max(0.0, x[i]);
        }
        for (const Effect *e : others) {
            std::string why;
            if (auto q = fit_wave_effect(e->name, fit, p, why)) p = *q;
        }
        for (int mode : channels) {
            std::string why;
            if (auto q = fit_channel(mode, fit, p, why)) p = *q;
        }
    }
    return p;
}

nlohmann::json wave_effect_parameters(const std::string &name, const WaveParameters &p,
                                      const WaveLoadPredictor *model) {
    if (name == kCorrections) {
        nlohmann::json j = {{"corrections", p.corrections_3d > 0 ? "3d" : "none"}};
        if (model) j["solution"] = model->corrections_3d_solution();
        return j;
    }
    if (const int mode = channel_of(name); mode >= 0) {
        const cplx f = p.channel[static_cast<size_t>(mode)];
        return {{"mode", kModes[mode]},
                {"channel_gain", std::abs(f)},
                {"channel_phase_deg", std::arg(f) / kDeg}};
    }
    const Effect *e = find(name);
    if (!e) return nlohmann::json::object();
    return {{e->key, p.*(e->field) / e->unit}};
}

std::string wave_effect_signature(const std::string &name) {
    if (name == kCorrections)
        return "the loads differ from the strips' as the 3-D flow around the ends makes them: "
               "the 3-D solution on the mesh, switched on, removes it";
    if (channel_of(name) >= 0)
        return "one mode's load is off by one complex factor at every condition and the others "
               "are not, as a load cell's gain or phase makes it";
    const Effect *e = find(name);
    return e ? e->signature : "";
}

} // namespace undertow::diagnose
