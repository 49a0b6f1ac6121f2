#include "waves/diagnose_waves.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "common/cause_selection.hpp"
#include "common/diagnosis_driver.hpp"
#include "common/number_text.hpp"
#include "common/significance.hpp"
#include "undertow/sdk/error.hpp"
#include "waves/wave_effects.hpp"
#include "waves/wave_error.hpp"
#include "waves/wave_model.hpp"
#include "waves/wave_report.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Why the data points at the effect, in a sentence of numbers.
std::string evidence_of(const std::string &name, const PhaseSplit &ph, double before,
                        double after) {
    return "held-out relative RMS " + fixed(before) + " -> " + fixed(after) +
           "; the load it adds is " + fixed(100 * ph.acceleration, 0) +
           " % in phase with the incident acceleration and " + fixed(100 * ph.velocity, 0) +
           " % with the velocity: " + wave_effect_signature(name);
}

// The fitted form must be the plugin: its prediction of the baseline
// against the plugin's own run.
void check_fitted_form(const WaveLoadPredictor &predictor, const WaveParameters &p0,
                       const std::vector<cplx> &base, const std::vector<double> &weight) {
    std::string why;
    if (!predictor.admissible(p0, &why)) throw Error(ENV_ERROR, "model waves: " + why);
    const auto check = predictor.predict(p0);
    double worst = 0;
    for (size_t r = 0; r < base.size(); ++r)
        worst = std::max(worst, std::sqrt(weight[r] * std::norm(check[r] - base[r])));
    if (worst > 1e-6)
        throw Error(ENV_ERROR, "diagnose: the fitted form of the waves model departs from the "
                               "plugin by " +
                                   std::to_string(worst) +
                                   " (relative); a configuration key it does not know?");
}

// The residual's structure: by each condition, and against the incident phase.
nlohmann::json describe_residual(const WaveRecord &rec, const std::vector<cplx> &base,
                                 const std::vector<double> &weight, const std::vector<cplx> &ref,
                                 const std::vector<double> &we) {
    std::vector<cplx> res(base.size());
    for (size_t r = 0; r < base.size(); ++r) res[r] = rec.rows[r].load - base[r];
    const PhaseSplit ph = phase_split(res, ref, we, weight);
    using M = WaveMeasurement;
    return {{"by_frequency_rad_s", by_condition(rec, base, weight, &M::omega, 1)},
            {"by_heading_deg", by_condition(rec, base, weight, &M::heading, kDeg)},
            {"by_speed_m_s", by_condition(rec, base, weight, &M::speed, 1)},
            {"by_submergence_m", by_condition(rec, base, weight, &M::submergence, 1)},
            {"by_water_depth_m", by_condition(rec, base, weight, &M::depth, 1)},
            {"phase_against_incident",
             {{"acceleration_fraction", ph.acceleration},
              {"velocity_fraction", ph.velocity},
              {"phase_from_acceleration_deg", ph.phase_deg}}}};
}

// The rows along which a model's error is smooth: each mode at one
// condition but the frequency, in order of frequency; only rows where
// keep(r) holds and the mode is weighed.
Sequences wave_sequences(const WaveRecord &rec, const std::vector<double> &weight,
                         const std::function<bool(size_t)> &keep) {
    std::map<std::tuple<int, double, double, double, double>, std::vector<size_t>> groups;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        const WaveMeasurement &m = rec.rows[r];
        if (weight[r] == 0 || !keep(r)) continue;
        groups[{m.mode, m.depth, m.heading, m.speed, m.submergence}].push_back(r);
    }
    Sequences out;
    for (auto &[key, rows] : groups) {
        std::sort(rows.begin(), rows.end(),
                  [&](size_t a, size_t b) { return rec.rows[a].omega < rec.rows[b].omega; });
        out.push_back(std::move(rows));
    }
    return out;
}

std::vector<cplx> residual_of(const WaveRecord &rec, const std::vector<cplx> &pred) {
    std::vector<cplx> e(pred.size());
    for (size_t r = 0; r < pred.size(); ++r) e[r] = rec.rows[r].load - pred[r];
    return e;
}

// What the library leaves unexplained: the remainder against the noise
// estimated from it, over every row and mode by mode, and where it sits.
nlohmann::json unexplained_of(const WaveRecord &rec, const std::vector<cplx> &pred,
                              const std::vector<double> &weight) {
    const std::vector<cplx> e = residual_of(rec, pred);
    // The table's own uncertainty where every row states it: E w|e|² of
    // noise with that standard deviation in each part.
    auto stated = [&](const Sequences &s) {
        double sum = 0;
        size_t n = 0;
        for (const auto &q : s)
            for (size_t r : q) {
                if (!std::isfinite(rec.rows[r].load_std)) return 0.0;
                sum += weight[r] * 2 * rec.rows[r].load_std * rec.rows[r].load_std, ++n;
            }
        return n ? sum / static_cast<double>(n) : 0.0;
    };
    const Sequences every = wave_sequences(rec, weight, [](size_t) { return true; });
    const StructureTest all = test_structure(e, weight, every, stated(every));
    nlohmann::json out = to_json(all);
    nlohmann::json modes = nlohmann::json::object();
    std::vector<std::string> structured;
    for (int j = 0; j < 6; ++j) {
        const Sequences s =
            wave_sequences(rec, weight, [&](size_t r) { return rec.rows[r].mode == j; });
        if (s.empty()) continue;
        const StructureTest t = test_structure(e, weight, s, stated(s));
        modes[kWaveModes[j]] = to_json(t);
        if (t.judged && t.significant) structured.push_back(kWaveModes[j]);
    }
    out["by_mode"] = modes;
    out["structured_modes"] = structured;
    // Where the weighted square sits, by each condition's values.
    auto share_by = [&](double WaveMeasurement::*field, double unit) {
        std::map<double, double> s;
        double total = 0;
        for (size_t r = 0; r < e.size(); ++r) {
            const double x = weight[r] * std::norm(e[r]);
            s[rec.rows[r].*field / unit] += x, total += x;
        }
        nlohmann::json j = nlohmann::json::array();
        for (const auto &[v, x] : s) j.push_back({v, total > 0 ? x / total : 0.0});
        return j;
    };
    out["share_by_frequency_rad_s"] = share_by(&WaveMeasurement::omega, 1);
    out["share_by_heading_deg"] = share_by(&WaveMeasurement::heading, kDeg);
    out["share_by_submergence_m"] = share_by(&WaveMeasurement::submergence, 1);
    out["share_by_speed_m_s"] = share_by(&WaveMeasurement::speed, 1);
    out["meaning"] =
        all.judged ? (all.significant
                          ? "what is left is more than the noise estimated from the data: a cause "
                            "the library does not hold, or a model error none of its effects "
                            "carries"
                          : "what is left is what noise of the estimated size leaves")
                   : "the noise cannot be estimated from these data (too few neighbouring "
                     "frequencies)";
    return out;
}

// The wave-load domain: a table or time series of loads per mode, the
// effects of wave_effects.hpp fitted through the plugin's own form
// (wave_model.hpp), a waves plugin configuration.
class WavesDiagnosis final : public DiagnosisDomain {
  public:
    WavesDiagnosis(const nlohmann::json &model, const WaveRecord &rec, const DiagnoseOptions &o,
                   uint64_t seed)
        : rec_(rec), o_(o), seed_(seed) {
        if (!model.contains("plugin") || model["plugin"] != "waves")
            throw Error(ENV_ERROR, "diagnose: wave-load data needs a waves plugin model "
                                   "({\"plugin\": \"waves\", \"config\": {...}})");
        config_ = model.value("config", nlohmann::json::object());
        if (!(o.holdout > 0 && o.holdout < 1))
            throw Error(ENV_ERROR, "diagnose: --holdout must be in (0, 1)");
        const size_t n = rec.rows.size();
        train_ = split_wave_rows(rec, o.holdout, seed);
        weight_ = weigh_channels(rec, train_, ignored_);
        for (size_t r = 0; r < n; ++r)
            if (weight_[r] > 0) ++(train_[r] ? n_train_ : n_held_);
        if (n_train_ < 12 || n_held_ < 6)
            throw Error(ENV_ERROR, rec.file + ": " + std::to_string(n_train_) + " and " +
                                       std::to_string(n_held_) +
                                       " measurements are too few to fit an effect on one part "
                                       "and judge it on the other (need 12 and 6)");
    }

    void simulate_baseline(Diagnosis &d) override {
        const size_t n = rec_.rows.size();
        say("simulating " + std::to_string(n) + " measurements with the baseline through the ABI");
        std::vector<std::string> warnings;
        base_ = simulate_wave_loads(config_, rec_, warnings, o_.threads);
        predictor_.emplace(config_, rec_, o_.threads);
        p0_ = wave_parameters_of(config_);
        check_fitted_form(*predictor_, p0_, base_, weight_);
        fit_.emplace(WaveFit{rec_, *predictor_, weight_, train_});
        d.rms_unit = "relative";
        d.data = {{"file", rec_.file},
                  {"kind", rec_.time_series ? "time_series" : "frequency_table"},
                  {"measurements", n},
                  {"training", n_train_},
                  {"heldout", n_held_},
                  {"split", !o_.heldout_file.empty() ? "the held-out file"
                            : rec_.time_series       ? "the last fraction of the record in time"
                                                     : "a seeded share of the conditions"},
                  {"split_seed", seed_}};
        if (!o_.heldout_file.empty()) d.data["heldout_file"] = o_.heldout_file;
        if (!warnings.empty()) d.details["model_warnings"] = warnings;
        if (!ignored_.empty()) d.details["ignored_channels"] = ignored_;
        d.baseline = error_of(rec_, base_, weight_, train_, -1);
        d.baseline["heldout"] = error_of(rec_, base_, weight_, train_, 1);
        d.baseline["against_frequency"] = against_frequency(rec_, base_, weight_);
        ref_ = predictor_->acceleration_reference(p0_);
        we0_ = predictor_->encounter(p0_);
        d.details["residual"] = describe_residual(rec_, base_, weight_, ref_, we0_);
        d.details["heldout_before"] = d.baseline["heldout"];
        d.details["rms_meaning"] =
            "relative: each mode's complex load error over its RMS measured training load";
        // On a solver's table a sensor effect can only stand in for
        // something else: the database's own mesh puts the REMUS hull's
        // surge excitation at 0.996 of the converged BEM (FORMATS.md), which
        // a surge load cell's gain would fit exactly.
        if (rec_.computed)
            d.details["not_tried"] =
                "sensor effects: the data are a solver's table, not an instrument's";
    }

    // After each cause is named, every named effect is refitted together,
    // since the new one may explain what an earlier one borrowed.
    CauseProblem cause_problem() override {
        CauseProblem c;
        for (const auto &e : wave_effect_names())
            if (!rec_.computed || wave_effect_kind(e) != "sensor") c.effects.push_back(e);
        p_ = p0_;
        pred_ = predictor_->predict(p_);
        c.residual = residual_of(rec_, pred_);
        c.heldout_mse = fit_->error(base_, true);
        c.judging.weight = weight_;
        for (const auto &s : wave_sequences(rec_, weight_, [&](size_t r) { return !train_[r]; }))
            c.judging.heldout.insert(c.judging.heldout.end(), s.begin(), s.end());
        c.search.trial = [this](const std::string &name) { return trial(name); };
        c.search.name = [this](const std::string &name) { return take(name); };
        return c;
    }

    nlohmann::json final_parameters(size_t, const std::string &effect) const override {
        return wave_effect_parameters(effect, p_, &*predictor_);
    }

    // The baseline with the fitted terms and calibration, in the record's
    // water depth when it has only one.
    nlohmann::json extended_model() const override {
        nlohmann::json ext = wave_config_with(config_, p_);
        std::vector<double> depths;
        for (const auto &m : rec_.rows)
            if (std::find(depths.begin(), depths.end(), m.depth) == depths.end())
                depths.push_back(m.depth);
        if (depths.size() == 1) ext = with_depth(ext, depths[0]);
        return {{"plugin", "waves"}, {"config", ext}};
    }

    void measure_extended(const nlohmann::json &extended, Diagnosis &d) override {
        std::vector<std::string> ext_warnings;
        after_ = simulate_wave_loads(extended["config"], rec_, ext_warnings, o_.threads);
        d.heldout_rms_after = std::sqrt(fit_->error(after_, true));
        d.details["heldout_after"] = error_of(rec_, after_, weight_, train_, 1);
        d.details["extended_against_frequency"] = against_frequency(rec_, after_, weight_);
        d.unexplained = unexplained_of(rec_, after_, weight_);
    }

    std::string write_report(const std::string &dir, bool overwrite,
                             const Diagnosis &d) const override {
        return write_wave_report(dir, overwrite, rec_, d, {base_, after_, weight_});
    }

  private:
    void say(const std::string &m) const {
        if (o_.progress) o_.progress(m);
    }

    EffectTrial trial(const std::string &name) {
        const WaveLoadPredictor &predictor = *predictor_;
        const WaveFit &fit = *fit_;
        EffectTrial t;
        auto q = fit_wave_effect(name, fit, p_, t.why);
        if (!q) return t;
        // With the linear parts of the causes named before it refitted
        // beside it, and it fitted once more after them: a lag left out of
        // an earlier fit is then not held against the lag itself. (The
        // full joint refit, with new sweeps of the plugin, waits until it
        // is named.)
        if (!chosen_.empty()) {
            std::vector<std::string> with_it = chosen_;
            with_it.push_back(name);
            WaveParameters joint = refit_wave_effects(with_it, fit, *q, true);
            std::string why_not;
            // A heading or a current is a new sweep of the plugin per value:
            // those are fitted once here.
            const bool sweeps = name == "heading_offset" || name == "doppler_current";
            if (auto again = sweeps ? std::nullopt : fit_wave_effect(name, fit, joint, why_not))
                joint = refit_wave_effects(with_it, fit, *again, true);
            if (fit.error(predictor.predict(joint), false) <
                fit.error(predictor.predict(*q), false))
                q = joint;
        }
        t.fitted = true;
        const std::vector<cplx> with = predictor.predict(*q);
        t.heldout_mse = fit.error(with, true);
        t.parameters = wave_effect_parameters(name, *q, &predictor);
        t.residual = residual_of(rec_, with);
        t.parameter_count = wave_effect_parameter_count(name);
        // A sensor's or the sea's effect is exact in form: the rows it acts
        // on are tested (cause_selection.hpp holds what it leaves against
        // what the freer effects leave).
        const int j = wave_effect_mode(name);
        t.exact_form = wave_effect_kind(name) != "model_term";
        t.left = test_structure(t.residual, weight_, wave_sequences(rec_, weight_, [&](size_t r) {
                                    return j < 0 || rec_.rows[r].mode == j;
                                }));
        if (j >= 0) t.form_scope = std::string(" in ") + kWaveModes[j];
        trials_[name] = *q;
        return t;
    }

    NamedCause take(const std::string &name) {
        const WaveLoadPredictor &predictor = *predictor_;
        const WaveFit &fit = *fit_;
        const size_t n = rec_.rows.size();
        const WaveParameters best = trials_.at(name);
        const double best_mse = fit.error(predictor.predict(best), true);
        chosen_.push_back(name);
        WaveParameters q = chosen_.size() > 1 ? refit_wave_effects(chosen_, fit, best) : best;
        double mse = fit.error(predictor.predict(q), true);
        if (!(mse < best_mse)) q = best, mse = best_mse;
        const auto next = predictor.predict(q);
        std::vector<cplx> added(n);
        for (size_t r = 0; r < n; ++r) added[r] = next[r] - pred_[r];
        const double rms_before = std::sqrt(fit.error(pred_, true));
        NamedCause c;
        c.heldout_mse = mse;
        c.residual = residual_of(rec_, next);
        c.parameters = wave_effect_parameters(name, q, &predictor);
        c.evidence =
            evidence_of(name, phase_split(added, ref_, we0_, weight_), rms_before, std::sqrt(mse));
        p_ = q, pred_ = next;
        return c;
    }

    const WaveRecord &rec_;
    const DiagnoseOptions &o_;
    const uint64_t seed_;
    nlohmann::json config_;
    std::vector<char> train_;    // per row: in the fitted part
    std::vector<double> weight_; // per row: 0 for a channel left out
    nlohmann::json ignored_;
    size_t n_train_ = 0, n_held_ = 0;
    std::vector<cplx> base_, after_; // the baseline's and the extended model's loads, per row
    std::optional<WaveLoadPredictor> predictor_;
    std::optional<WaveFit> fit_;
    WaveParameters p0_, p_;   // the configured parameters, and with the causes named so far
    std::vector<cplx> pred_;  // the loads p_ predicts
    std::vector<cplx> ref_;   // the incident acceleration's phase, per row
    std::vector<double> we0_; // the encounter frequency, per row
    std::map<std::string, WaveParameters> trials_; // this round's fits
    std::vector<std::string> chosen_;              // the named causes
};

} // namespace

Diagnosis diagnose_waves(const nlohmann::json &model, const WaveRecord &rec,
                         const DiagnoseOptions &o, uint64_t seed) {
    WavesDiagnosis domain(model, rec, o, seed);
    return run_diagnosis(domain, o);
}

} // namespace undertow::diagnose
