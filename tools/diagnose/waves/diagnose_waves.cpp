#include "waves/diagnose_waves.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <tuple>

#include "common/cause_selection.hpp"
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

// The extended configuration: the baseline with the fitted terms and
// calibration, in the record's water depth when it has only one.
nlohmann::json extended_config(const nlohmann::json &config, const WaveRecord &rec,
                               const WaveParameters &p) {
    nlohmann::json ext = wave_config_with(config, p);
    std::vector<double> depths;
    for (const auto &m : rec.rows)
        if (std::find(depths.begin(), depths.end(), m.depth) == depths.end())
            depths.push_back(m.depth);
    if (depths.size() == 1) ext = with_depth(ext, depths[0]);
    return {{"plugin", "waves"}, {"config", ext}};
}

} // namespace

nlohmann::json diagnose_waves(const nlohmann::json &model, const WaveRecord &rec,
                              const DiagnoseOptions &o, uint64_t seed) {
    if (!model.contains("plugin") || model["plugin"] != "waves")
        throw Error(ENV_ERROR, "diagnose: wave-load data needs a waves plugin model "
                               "({\"plugin\": \"waves\", \"config\": {...}})");
    const nlohmann::json config = model.value("config", nlohmann::json::object());
    if (!(o.holdout > 0 && o.holdout < 1))
        throw Error(ENV_ERROR, "diagnose: --holdout must be in (0, 1)");
    const size_t n = rec.rows.size();
    const std::vector<char> train = split_wave_rows(rec, o.holdout, seed);
    nlohmann::json ignored;
    const std::vector<double> weight = weigh_channels(rec, train, ignored);
    size_t n_train = 0, n_held = 0;
    for (size_t r = 0; r < n; ++r)
        if (weight[r] > 0) ++(train[r] ? n_train : n_held);
    if (n_train < 12 || n_held < 6)
        throw Error(ENV_ERROR, rec.file + ": " + std::to_string(n_train) + " and " +
                                   std::to_string(n_held) +
                                   " measurements are too few to fit an effect on one part and "
                                   "judge it on the other (need 12 and 6)");
    auto say = [&](const std::string &m) {
        if (o.progress) o.progress(m);
    };

    // 1-2. Simulate through the ABI and show what the model gets wrong.
    say("simulating " + std::to_string(n) + " measurements with the baseline through the ABI");
    std::vector<std::string> warnings;
    const std::vector<cplx> base = simulate_wave_loads(config, rec, warnings, o.threads);
    const WaveLoadPredictor predictor(config, rec, o.threads);
    const WaveParameters p0 = wave_parameters_of(config);
    check_fitted_form(predictor, p0, base, weight);
    const WaveFit fit{rec, predictor, weight, train};
    nlohmann::json out;
    out["data"] = {{"file", rec.file},
                   {"kind", rec.time_series ? "time_series" : "frequency_table"},
                   {"measurements", n},
                   {"training", n_train},
                   {"heldout", n_held},
                   {"split", !o.heldout_file.empty() ? "the held-out file"
                             : rec.time_series       ? "the last fraction of the record in time"
                                                     : "a seeded share of the conditions"},
                   {"split_seed", seed}};
    if (!o.heldout_file.empty()) out["data"]["heldout_file"] = o.heldout_file;
    if (!warnings.empty()) out["model_warnings"] = warnings;
    if (!ignored.empty()) out["ignored_channels"] = ignored;
    out["baseline"] = error_of(rec, base, weight, train, -1);
    out["baseline"]["heldout"] = error_of(rec, base, weight, train, 1);
    out["baseline"]["against_frequency"] = against_frequency(rec, base, weight);
    const auto ref = predictor.acceleration_reference(p0);
    const auto we0 = predictor.encounter(p0);
    out["residual"] = describe_residual(rec, base, weight, ref, we0);

    // 3. Name the causes while each pays on held-out data; after each, every
    // named effect is refitted together, since the new one may explain what
    // an earlier one borrowed.
    const double before = std::sqrt(fit.error(base, true));
    WaveParameters p = p0;
    std::vector<cplx> pred = predictor.predict(p);
    std::map<std::string, WaveParameters> trials;
    std::vector<std::string> chosen;
    CauseSearch search;
    search.trial = [&](const std::string &name) {
        EffectTrial t;
        auto q = fit_wave_effect(name, fit, p, t.why);
        if (!q) return t;
        // With the linear parts of the causes named before it refitted
        // beside it, and it fitted once more after them: a lag left out of
        // an earlier fit is then not held against the lag itself. (The
        // full joint refit, with new sweeps of the plugin, waits until it
        // is named.)
        if (!chosen.empty()) {
            std::vector<std::string> with_it = chosen;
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
        t.residual = residual_of(rec, with);
        t.parameter_count = wave_effect_parameter_count(name);
        // A sensor's or the sea's effect is exact in form: the rows it acts
        // on are tested (cause_selection.hpp holds what it leaves against
        // what the freer effects leave).
        const int j = wave_effect_mode(name);
        t.exact_form = wave_effect_kind(name) != "model_term";
        t.left = test_structure(t.residual, weight, wave_sequences(rec, weight, [&](size_t r) {
                                    return j < 0 || rec.rows[r].mode == j;
                                }));
        if (j >= 0) t.form_scope = std::string(" in ") + kWaveModes[j];
        trials[name] = *q;
        return t;
    };
    search.name = [&](const std::string &name) {
        const WaveParameters best = trials.at(name);
        const double best_mse = fit.error(predictor.predict(best), true);
        chosen.push_back(name);
        WaveParameters q = chosen.size() > 1 ? refit_wave_effects(chosen, fit, best) : best;
        double mse = fit.error(predictor.predict(q), true);
        if (!(mse < best_mse)) q = best, mse = best_mse;
        const auto next = predictor.predict(q);
        std::vector<cplx> added(n);
        for (size_t r = 0; r < n; ++r) added[r] = next[r] - pred[r];
        const double rms_before = std::sqrt(fit.error(pred, true));
        NamedCause c;
        c.heldout_mse = mse;
        c.residual = residual_of(rec, next);
        c.parameters = wave_effect_parameters(name, q, &predictor);
        c.evidence =
            evidence_of(name, phase_split(added, ref, we0, weight), rms_before, std::sqrt(mse));
        p = q, pred = next;
        return c;
    };
    CauseJudging judge;
    judge.weight = weight;
    judge.min_gain = o.min_gain;
    for (const auto &s : wave_sequences(rec, weight, [&](size_t r) { return !train[r]; }))
        judge.heldout.insert(judge.heldout.end(), s.begin(), s.end());
    // On a solver's table a sensor effect can only stand in for something
    // else: the database's own mesh puts the REMUS hull's surge excitation
    // at 0.996 of the converged BEM (FORMATS.md), which a surge load cell's
    // gain would fit exactly.
    std::vector<std::string> candidates;
    for (const auto &e : wave_effect_names())
        if (!rec.computed || wave_effect_kind(e) != "sensor") candidates.push_back(e);
    if (rec.computed)
        out["not_tried"] = "sensor effects: the data are a solver's table, not an instrument's";
    const CauseSelection sel =
        select_causes(candidates, residual_of(rec, pred), before * before, judge, search, say);
    out["causes"] = sel.causes;
    // The parameters of every cause as they ended after the joint refits.
    for (auto &c : out["causes"])
        c["parameters"] = wave_effect_parameters(c["effect"], p, &predictor);
    out["not_named"] = sel.not_named;

    // 4-5. The extended model, loaded and measured through the ABI.
    say("measuring the extended model through the ABI");
    const nlohmann::json extended = extended_config(config, rec, p);
    std::vector<std::string> ext_warnings;
    const std::vector<cplx> after =
        simulate_wave_loads(extended["config"], rec, ext_warnings, o.threads);
    const double after_rms = std::sqrt(fit.error(after, true));
    out["extended_config"] = extended;
    out["heldout_rms_before"] = before;
    out["heldout_rms_after"] = after_rms;
    out["heldout_before"] = error_of(rec, base, weight, train, 1);
    out["heldout_after"] = error_of(rec, after, weight, train, 1);
    out["extended_against_frequency"] = against_frequency(rec, after, weight);
    out["gain"] = before / after_rms;
    out["unexplained"] = unexplained_of(rec, after, weight);
    out["rms_meaning"] =
        "relative: each mode's complex load error over its RMS measured training load";
    if (!o.report_dir.empty())
        out["report"] =
            write_wave_report(o.report_dir, o.overwrite_report, rec, out, {base, after, weight});
    return out;
}

} // namespace undertow::diagnose
