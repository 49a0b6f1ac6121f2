#include "currents/diagnose_currents.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <sstream>
#include <tuple>

#include "common/cause_selection.hpp"
#include "common/median_step.hpp"
#include "common/model_instance.hpp"
#include "common/significance.hpp"
#include "currents/current_effects.hpp"
#include "currents/current_report.hpp"
#include "currents/current_residual.hpp"
#include "currents/mean_profile.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"

namespace undertow::diagnose {

namespace {

// 1e-09, not std::to_string's 0.000000.
std::string format_fraction(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// The model's current at every sample, through env_current_eval, in
// batches that share a time.
void simulate(const std::string &plugin, const nlohmann::json &config, const CurrentRecord &r,
              std::vector<double> &u, std::vector<double> &v) {
    const ModelInstance env(plugin, config.dump());
    u.assign(r.size(), 0), v.assign(r.size(), 0);
    for (size_t i = 0; i < r.size(); ++i) {
        const double xyz[3] = {r.x[i], r.y[i], r.z[i]};
        double uvw[3];
        if (undertow_env_current_eval(env.e, r.t[i], 1, xyz, uvw) >= ENV_ERROR)
            throw Error(ENV_ERROR, "model " + plugin + " at sample " + std::to_string(i) + ": " +
                                       undertow_last_error(env.e));
        u[i] = uvw[0], v[i] = uvw[1];
    }
}

// The baseline as a source of the currents plugin, so that the extension is
// one configuration the plugins load.
nlohmann::json baseline_sources(const std::string &plugin, const nlohmann::json &config,
                                nlohmann::json &root) {
    if (plugin == "vortex")
        return nlohmann::json::array({{{"type", "vortex"}, {"config", config}}});
    if (plugin == "uniform")
        return nlohmann::json::array(
            {{{"type", "uniform"},
              {"velocity", config.value("velocity", std::vector<double>{0, 0, 0})}}});
    if (plugin == "currents") {
        for (auto it = config.begin(); it != config.end(); ++it)
            if (it.key() != "sources") root[it.key()] = it.value();
        return config.value("sources", nlohmann::json::array());
    }
    throw Error(ENV_ERROR,
                "diagnose: a current model must be the vortex, uniform or currents plugin, not " +
                    plugin);
}

// The held-out part is the last `holdout` fraction of the measurements in
// time order: a record with month-long gaps still holds out that share of
// its data (a split of the time span would hold out another share), and
// the measurements of one time (a profile's bins) stay on one side.
size_t training_count(const CurrentRecord &rec, double holdout) {
    const size_t n = rec.size();
    if (n > 0 && !(rec.t.back() > rec.t.front()))
        throw Error(ENV_ERROR, rec.file + ": every measurement is at one time: there is no later "
                                          "part to hold out");
    size_t n_train = 0;
    if (n > 0) {
        n_train = static_cast<size_t>(std::llround((1 - holdout) * static_cast<double>(n)));
        while (n_train > 0 && n_train < n && rec.t[n_train] == rec.t[n_train - 1]) ++n_train;
    }
    if (n_train < 20 || n - n_train < 10)
        throw Error(ENV_ERROR, rec.file + ": the " + std::to_string(n) +
                                   " samples split in time order into " + std::to_string(n_train) +
                                   " to fit and " + std::to_string(n - n_train) +
                                   " held out (the last " + format_fraction(holdout) +
                                   " of them); need at least 20 and 10");
    return n_train;
}

// A split the user made: the fitted file's samples first, then the held-out
// file's, with the same least counts as a fraction held out.
size_t training_count_given(const CurrentRecord &rec, const DiagnoseOptions &o) {
    const size_t n = rec.size(), n_train = o.training_samples;
    if (n_train > n || n_train < 20 || n - n_train < 10)
        throw Error(ENV_ERROR, rec.file + " and " + o.heldout_file + ": " +
                                   std::to_string(std::min(n_train, n)) + " samples to fit and " +
                                   std::to_string(n - std::min(n_train, n)) +
                                   " held out; need at least 20 and 10");
    return n_train;
}

// The extended model: the baseline as it was (its weights scaled when
// baseline_scale is named) plus the new terms and the sensor block, as one
// currents plugin configuration.
nlohmann::json extended_model(const std::string &plugin, const nlohmann::json &config,
                              const std::vector<FittedEffect> &chosen, const CurrentRecord &rec) {
    nlohmann::json ext = nlohmann::json::object();
    nlohmann::json sources = baseline_sources(plugin, config, ext);
    for (const auto &e : chosen)
        if (e.baseline_scale != 1)
            for (auto &s : sources) s["weight"] = s.value("weight", 1.0) * e.baseline_scale;
    for (const auto &e : chosen)
        if (e.source.is_array())
            sources.insert(sources.end(), e.source.begin(), e.source.end());
        else if (!e.source.is_null())
            sources.push_back(e.source);
    ext["sources"] = sources;
    for (const auto &e : chosen)
        if (!e.sensor.is_null())
            for (auto it = e.sensor.begin(); it != e.sensor.end(); ++it)
                ext["sensor"][it.key()] = it.value();
    if (rec.has_epoch) ext["epoch"] = currents::format_iso8601_utc(rec.epoch_unix_s);
    return {{"plugin", "currents"}, {"config", ext}};
}

// The orders in which a current is smooth: each fixed position's samples
// in time (a mooring, a grid cell, a profiler's bin), or, for an
// instrument that moves (most positions seen once), the whole record in
// time; split at gaps of over three times the record's usual step.
Sequences current_sequences(const CurrentRecord &rec, size_t from, size_t to) {
    std::map<std::tuple<double, double, double>, std::vector<size_t>> at;
    for (size_t i = from; i < to; ++i) at[{rec.x[i], rec.y[i], rec.z[i]}].push_back(i);
    if (2 * at.size() > to - from) {
        std::vector<size_t> all(to - from);
        for (size_t i = from; i < to; ++i) all[i - from] = i;
        std::stable_sort(all.begin(), all.end(),
                         [&](size_t a, size_t b) { return rec.t[a] < rec.t[b]; });
        at.clear();
        at[{0.0, 0.0, 0.0}] = std::move(all);
    }
    std::vector<double> steps;
    for (const auto &[p, rows] : at)
        for (size_t k = 1; k < rows.size(); ++k)
            steps.push_back(rec.t[rows[k]] - rec.t[rows[k - 1]]);
    const double usual = median_of_steps(std::move(steps));
    Sequences out;
    for (const auto &[p, rows] : at) {
        std::vector<size_t> run;
        for (size_t r : rows) {
            if (!run.empty() && rec.t[r] - rec.t[run.back()] > 3 * usual)
                out.push_back(std::move(run)), run.clear();
            run.push_back(r);
        }
        if (!run.empty()) out.push_back(std::move(run));
    }
    return out;
}

std::vector<std::complex<double>> as_complex(const std::vector<double> &u,
                                             const std::vector<double> &v) {
    std::vector<std::complex<double>> z(u.size());
    for (size_t i = 0; i < u.size(); ++i) z[i] = {u[i], v[i]};
    return z;
}

// What the library leaves unexplained, over the record and by part.
nlohmann::json unexplained_of(const CurrentRecord &rec, const std::vector<double> &xu,
                              const std::vector<double> &xv, size_t n_train) {
    const auto e = as_complex(xu, xv);
    const std::vector<double> w(e.size(), 1.0);
    const size_t n = rec.size();
    // The file's own uncertainty, where it states one, instead of the
    // noise estimated from the residual.
    auto stated = [&](size_t from, size_t to, int channel) {
        double s = 0;
        if (rec.u_std.empty() || to <= from) return 0.0;
        for (size_t i = from; i < to; ++i)
            s += (channel != 1 ? rec.u_std[i] * rec.u_std[i] : 0.0) +
                 (channel != 0 ? rec.v_std[i] * rec.v_std[i] : 0.0);
        return s / static_cast<double>(to - from); // E|e|², e = u + i v or one channel
    };
    const StructureTest all = test_structure(e, w, current_sequences(rec, 0, n), stated(0, n, -1));
    nlohmann::json out = to_json(all);
    out["units"] = "rms and noise_rms: m/s, vector (u and v together)";
    out["training"] =
        to_json(test_structure(e, w, current_sequences(rec, 0, n_train), stated(0, n_train, -1)));
    out["heldout"] =
        to_json(test_structure(e, w, current_sequences(rec, n_train, n), stated(n_train, n, -1)));
    // By channel: u and v alone.
    std::vector<std::complex<double>> eu(n), ev(n);
    for (size_t i = 0; i < n; ++i) eu[i] = xu[i], ev[i] = xv[i];
    out["by_channel"] = {
        {"u", to_json(test_structure(eu, w, current_sequences(rec, 0, n), stated(0, n, 0)))},
        {"v", to_json(test_structure(ev, w, current_sequences(rec, 0, n), stated(0, n, 1)))}};
    out["meaning"] =
        all.judged ? (all.significant
                          ? "what is left is more than the noise estimated from the record (second "
                            "differences in time): a cause the library does not hold"
                          : "what is left is what noise of the estimated size leaves")
                   : "the noise cannot be estimated from this record";
    return out;
}

// Classical harmonic analysis of the record alone, as UTide or T_TIDE give
// it: a mean and the constituents the training span resolves (Rayleigh),
// least squares on the measured training part, nodal corrections; judged on
// the held-out part like the model.
nlohmann::json classical_answer(const CurrentRecord &rec, size_t n_train,
                                const EffectFitOptions &fitting) {
    std::string why;
    const auto tide = fit_current_effect("tide", rec, rec.u, rec.v, n_train, why, {}, {}, fitting);
    if (!tide) return {{"fitted", false}, {"why", why}};
    double s = 0;
    for (size_t i = n_train; i < rec.size(); ++i)
        s += std::pow(rec.u[i] - tide->du[i], 2) + std::pow(rec.v[i] - tide->dv[i], 2);
    return {{"fitted", true},
            {"method", "least-squares harmonic analysis of the record alone: mean + the "
                       "constituents the training span resolves (Rayleigh), nodal corrections"},
            {"heldout_rms", std::sqrt(s / static_cast<double>(rec.size() - n_train))},
            {"parameters", tide->parameters}};
}

} // namespace

nlohmann::json diagnose_currents(const nlohmann::json &model, const CurrentRecord &rec,
                                 const DiagnoseOptions &o) {
    if (!model.contains("plugin") || !model["plugin"].is_string())
        throw Error(
            ENV_ERROR,
            "diagnose: the model file needs \"plugin\" (a name) and \"config\" (an object)");
    const std::string plugin = model["plugin"];
    const nlohmann::json config = model.value("config", nlohmann::json::object());
    if (!(o.holdout > 0 && o.holdout < 1))
        throw Error(ENV_ERROR, "diagnose: --holdout must be in (0, 1)");
    const size_t n = rec.size(), n_train = o.training_samples > 0 ? training_count_given(rec, o)
                                                                  : training_count(rec, o.holdout);
    const EffectFitOptions fitting{o.robust_tide};
    auto say = [&](const std::string &m) {
        if (o.progress) o.progress(m);
    };

    // 1-2. Simulate through the ABI and show what the model gets wrong.
    say("simulating " + std::to_string(n) + " samples with the baseline through the ABI");
    CurrentSeries series;
    simulate(plugin, config, rec, series.base_u, series.base_v);
    std::vector<double> ru(n), rv(n);
    for (size_t i = 0; i < n; ++i)
        ru[i] = rec.u[i] - series.base_u[i], rv[i] = rec.v[i] - series.base_v[i];
    nlohmann::json out;
    out["data"] = {{"file", rec.file},
                   {"samples", n},
                   {"training", n_train},
                   {"heldout", n - n_train},
                   {"heldout_from_t_s", rec.t[n_train]}};
    if (o.training_samples > 0) {
        out["data"]["heldout_file"] = o.heldout_file;
        out["data"]["split"] = "the held-out file";
    } else {
        out["data"]["split"] = "the last " + format_fraction(o.holdout) + " of the samples in time";
    }
    out["baseline"] = to_json(residual_stats(ru, rv, 0, n));
    out["baseline"]["heldout"] = to_json(residual_stats(ru, rv, n_train, n));
    out["residual_rotary_peaks"] = rotary_peaks(rec, ru, rv, n_train);
    out["residual_by_depth"] = residual_by_depth(rec, ru, rv);

    // 3. Name the causes while each pays significantly on held-out data;
    // each is fitted on what the ones before it left, and after each the
    // named ones are refitted in turn on what the others leave (backfitting),
    // since a new one may explain what an earlier one borrowed.
    const double before = residual_stats(ru, rv, n_train, n).rms;
    const std::vector<double> unit(n, 1.0);
    const Sequences everywhere = current_sequences(rec, 0, n);
    std::map<std::string, FittedEffect> trials;
    std::vector<FittedEffect> chosen;
    CauseSearch search;
    search.trial = [&](const std::string &name) {
        EffectTrial t;
        auto e = fit_current_effect(name, rec, ru, rv, n_train, t.why, series.base_u, series.base_v,
                                    fitting);
        if (!e) return t;
        std::vector<double> au(n), av(n);
        for (size_t i = 0; i < n; ++i) au[i] = ru[i] - e->du[i], av[i] = rv[i] - e->dv[i];
        t.fitted = true;
        t.heldout_mse = std::pow(residual_stats(au, av, n_train, n).rms, 2);
        t.parameter_count = e->parameter_count;
        t.parameters = e->parameters;
        t.residual = as_complex(au, av);
        // A sensor's effect is exact in form (cause_selection.hpp holds what
        // it leaves against what the freer effects leave).
        t.exact_form = current_effect_kind(name) == "sensor";
        t.left = test_structure(t.residual, unit, everywhere);
        trials[name] = std::move(*e);
        return t;
    };
    search.name = [&](const std::string &name) {
        FittedEffect &e = trials.at(name);
        for (size_t i = 0; i < n; ++i) ru[i] -= e.du[i], rv[i] -= e.dv[i];
        chosen.push_back(std::move(e));
        for (int round = 0; round < 2 && chosen.size() > 1; ++round)
            for (FittedEffect &k : chosen) {
                for (size_t i = 0; i < n; ++i) ru[i] += k.du[i], rv[i] += k.dv[i];
                std::string why;
                if (auto again = fit_current_effect(k.effect, rec, ru, rv, n_train, why,
                                                    series.base_u, series.base_v, fitting))
                    k = std::move(*again);
                for (size_t i = 0; i < n; ++i) ru[i] -= k.du[i], rv[i] -= k.dv[i];
            }
        NamedCause c;
        c.heldout_mse = std::pow(residual_stats(ru, rv, n_train, n).rms, 2);
        c.parameters = chosen.back().parameters;
        c.evidence = chosen.back().evidence;
        c.residual = as_complex(ru, rv);
        // The tide and the depth profile carry their means.
        if (name == "tide" || name == "vertical_shear") c.retire = {"mean_flow", "channel_bias"};
        if (name == "mean_flow") c.retire = {"channel_bias"};
        if (name == "channel_bias") c.retire = {"mean_flow"};
        return c;
    };
    CauseJudging judge;
    judge.weight = unit;
    judge.min_gain = o.min_gain;
    for (const auto &s : current_sequences(rec, n_train, n))
        judge.heldout.insert(judge.heldout.end(), s.begin(), s.end());
    const CauseSelection sel = select_causes(current_effect_names(), as_complex(ru, rv),
                                             before * before, judge, search, say);
    out["causes"] = sel.causes;
    // The parameters of every cause as they ended after the backfitting.
    for (size_t k = 0; k < chosen.size(); ++k)
        out["causes"][k]["parameters"] = chosen[k].parameters;
    out["not_named"] = sel.not_named;

    // 4-5. The extended model, loaded and measured through the ABI.
    say("measuring the extended model through the ABI");
    const nlohmann::json extended = extended_model(plugin, config, chosen, rec);
    simulate("currents", extended["config"], rec, series.ext_u, series.ext_v);
    std::vector<double> xu(n), xv(n);
    for (size_t i = 0; i < n; ++i)
        xu[i] = rec.u[i] - series.ext_u[i], xv[i] = rec.v[i] - series.ext_v[i];
    const ResidualStats after = residual_stats(xu, xv, n_train, n);
    out["extended_config"] = extended;
    out["heldout_rms_before"] = before;
    out["heldout_rms_after"] = after.rms;
    out["heldout_after"] = to_json(after);
    out["gain"] = before / after.rms;
    out["unexplained"] = unexplained_of(rec, xu, xv, n_train);
    if (auto p = mean_profile(rec, series)) out["profile"] = *p;
    out["classical_harmonic_analysis"] = classical_answer(rec, n_train, fitting);
    if (!o.report_dir.empty())
        out["report"] = write_current_report(o.report_dir, o.overwrite_report, rec, plugin, n_train,
                                             out, series);
    return out;
}

} // namespace undertow::diagnose
