#include "currents/diagnose_currents.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "common/cause_selection.hpp"
#include "common/model_instance.hpp"
#include "currents/current_effects.hpp"
#include "currents/current_report.hpp"
#include "currents/current_residual.hpp"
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

// The held-out part is the last fraction of the record in time (not in
// samples: a record with gaps would otherwise hold out another share).
size_t training_count(const CurrentRecord &rec, double holdout) {
    const size_t n = rec.size();
    if (n > 0 && !(rec.t.back() > rec.t.front()))
        throw Error(ENV_ERROR, rec.file + ": every measurement is at one time: there is no later "
                                          "part to hold out");
    size_t n_train = 0;
    if (n > 0) {
        const double split = rec.t.front() + (1 - holdout) * (rec.t.back() - rec.t.front());
        while (n_train < n && rec.t[n_train] < split) ++n_train;
    }
    if (n_train < 20 || n - n_train < 10)
        throw Error(ENV_ERROR, rec.file + ": the " + std::to_string(n) +
                                   " samples split by time into " + std::to_string(n_train) +
                                   " to fit and " + std::to_string(n - n_train) +
                                   " held out (the last " + format_fraction(holdout) +
                                   " of the span); need at least 20 and 10");
    return n_train;
}

// The extended model: the baseline as it was plus the new terms, as one
// currents plugin configuration.
nlohmann::json extended_model(const std::string &plugin, const nlohmann::json &config,
                              const std::vector<FittedEffect> &chosen, const CurrentRecord &rec) {
    nlohmann::json ext = nlohmann::json::object();
    nlohmann::json sources = baseline_sources(plugin, config, ext);
    for (const auto &e : chosen) sources.push_back(e.source);
    ext["sources"] = sources;
    if (rec.has_epoch) ext["epoch"] = currents::format_iso8601_utc(rec.epoch_unix_s);
    return {{"plugin", "currents"}, {"config", ext}};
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
    const size_t n = rec.size(), n_train = training_count(rec, o.holdout);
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
    out["baseline"] = to_json(residual_stats(ru, rv, 0, n));
    out["baseline"]["heldout"] = to_json(residual_stats(ru, rv, n_train, n));
    out["residual_rotary_peaks"] = rotary_peaks(rec, ru, rv, n_train);
    out["residual_by_depth"] = residual_by_depth(rec, ru, rv);

    // 3. Name the causes while each pays on held-out data; each is fitted on
    // what the ones before it left.
    const double before = residual_stats(ru, rv, n_train, n).rms;
    std::map<std::string, FittedEffect> trials;
    std::vector<FittedEffect> chosen;
    CauseSearch search;
    search.trial = [&](const std::string &name) {
        EffectTrial t;
        auto e = fit_current_effect(name, rec, ru, rv, n_train, t.why);
        if (!e) return t;
        std::vector<double> au(n), av(n);
        for (size_t i = 0; i < n; ++i) au[i] = ru[i] - e->du[i], av[i] = rv[i] - e->dv[i];
        t.fitted = true;
        t.heldout_mse = std::pow(residual_stats(au, av, n_train, n).rms, 2);
        t.parameter_count = e->parameter_count;
        trials[name] = std::move(*e);
        return t;
    };
    search.name = [&](const std::string &name) {
        FittedEffect &e = trials.at(name);
        for (size_t i = 0; i < n; ++i) ru[i] -= e.du[i], rv[i] -= e.dv[i];
        NamedCause c;
        c.heldout_mse = std::pow(residual_stats(ru, rv, n_train, n).rms, 2);
        c.parameters = e.parameters;
        c.evidence = e.evidence;
        if (name == "tide") c.retire = {"mean_flow"}; // the tide carries its own mean
        chosen.push_back(std::move(e));
        return c;
    };
    const CauseSelection sel = select_causes(current_effect_names(), before * before, n - n_train,
                                             o.min_gain, search, say);
    out["causes"] = sel.causes;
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
    out["residual_noise_m_s"] = after.rms / std::sqrt(2.0); // per channel, what is left
    if (!o.report_dir.empty())
        out["report"] = write_current_report(o.report_dir, o.overwrite_report, rec, plugin, n_train,
                                             out, series);
    return out;
}

} // namespace undertow::diagnose
