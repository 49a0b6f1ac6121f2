#include "currents/diagnose_currents.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "common/cause_selection.hpp"
#include "common/diagnosis_driver.hpp"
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

// The currents domain: a record of current vectors, the effects of
// current_effects.hpp, a currents plugin configuration.
class CurrentsDiagnosis final : public DiagnosisDomain {
  public:
    CurrentsDiagnosis(const nlohmann::json &model, const CurrentRecord &rec,
                      const DiagnoseOptions &o)
        : rec_(rec), o_(o), fitting_{o.robust_tide} {
        if (!model.contains("plugin") || !model["plugin"].is_string())
            throw Error(
                ENV_ERROR,
                "diagnose: the model file needs \"plugin\" (a name) and \"config\" (an object)");
        plugin_ = model["plugin"];
        config_ = model.value("config", nlohmann::json::object());
        if (!(o.holdout > 0 && o.holdout < 1))
            throw Error(ENV_ERROR, "diagnose: --holdout must be in (0, 1)");
        n_train_ =
            o.training_samples > 0 ? training_count_given(rec, o) : training_count(rec, o.holdout);
    }

    void simulate_baseline(Diagnosis &d) override {
        const size_t n = rec_.size();
        say("simulating " + std::to_string(n) + " samples with the baseline through the ABI");
        simulate(plugin_, config_, rec_, series_.base_u, series_.base_v);
        ru_.assign(n, 0), rv_.assign(n, 0);
        for (size_t i = 0; i < n; ++i)
            ru_[i] = rec_.u[i] - series_.base_u[i], rv_[i] = rec_.v[i] - series_.base_v[i];
        d.rms_unit = "m/s";
        d.data = {{"file", rec_.file},
                  {"samples", n},
                  {"training", n_train_},
                  {"heldout", n - n_train_},
                  {"heldout_from_t_s", rec_.t[n_train_]}};
        if (o_.training_samples > 0) {
            d.data["heldout_file"] = o_.heldout_file;
            d.data["split"] = "the held-out file";
        } else {
            d.data["split"] = "the last " + format_fraction(o_.holdout) + " of the samples in time";
        }
        d.baseline = to_json(residual_stats(ru_, rv_, 0, n));
        d.baseline["heldout"] = to_json(residual_stats(ru_, rv_, n_train_, n));
        d.details["residual_rotary_peaks"] = rotary_peaks(rec_, ru_, rv_, n_train_);
        d.details["residual_by_depth"] = residual_by_depth(rec_, ru_, rv_);
    }

    // Each effect is fitted on what the ones before it left, and after each
    // the named ones are refitted in turn on what the others leave
    // (backfitting), since a new one may explain what an earlier one
    // borrowed.
    CauseProblem cause_problem() override {
        const size_t n = rec_.size();
        CauseProblem p;
        p.effects = current_effect_names();
        p.residual = as_complex(ru_, rv_);
        p.heldout_mse = std::pow(residual_stats(ru_, rv_, n_train_, n).rms, 2);
        unit_.assign(n, 1.0);
        everywhere_ = current_sequences(rec_, 0, n);
        p.judging.weight = unit_;
        for (const auto &s : current_sequences(rec_, n_train_, n))
            p.judging.heldout.insert(p.judging.heldout.end(), s.begin(), s.end());
        p.search.trial = [this](const std::string &name) { return trial(name); };
        p.search.name = [this](const std::string &name) { return take(name); };
        return p;
    }

    nlohmann::json final_parameters(size_t k, const std::string &) const override {
        return chosen_.at(k).parameters;
    }

    nlohmann::json extended_model() const override {
        return diagnose::extended_model(plugin_, config_, chosen_, rec_);
    }

    void measure_extended(const nlohmann::json &extended, Diagnosis &d) override {
        const size_t n = rec_.size();
        simulate("currents", extended["config"], rec_, series_.ext_u, series_.ext_v);
        std::vector<double> xu(n), xv(n);
        for (size_t i = 0; i < n; ++i)
            xu[i] = rec_.u[i] - series_.ext_u[i], xv[i] = rec_.v[i] - series_.ext_v[i];
        const ResidualStats after = residual_stats(xu, xv, n_train_, n);
        d.heldout_rms_after = after.rms;
        d.details["heldout_after"] = to_json(after);
        d.unexplained = unexplained_of(rec_, xu, xv, n_train_);
        profile_ = mean_profile(rec_, series_);
        if (profile_) d.details["profile"] = *profile_;
        classical_ = classical_answer(rec_, n_train_, fitting_);
        d.details["classical_harmonic_analysis"] = classical_;
    }

    std::string write_report(const std::string &dir, bool overwrite,
                             const Diagnosis &d) const override {
        return write_current_report(dir, overwrite, d,
                                    {rec_, plugin_, n_train_, series_, classical_, profile_});
    }

  private:
    void say(const std::string &m) const {
        if (o_.progress) o_.progress(m);
    }

    EffectTrial trial(const std::string &name) {
        const size_t n = rec_.size();
        EffectTrial t;
        auto e = fit_current_effect(name, rec_, ru_, rv_, n_train_, t.why, series_.base_u,
                                    series_.base_v, fitting_);
        if (!e) return t;
        std::vector<double> au(n), av(n);
        for (size_t i = 0; i < n; ++i) au[i] = ru_[i] - e->du[i], av[i] = rv_[i] - e->dv[i];
        t.fitted = true;
        t.heldout_mse = std::pow(residual_stats(au, av, n_train_, n).rms, 2);
        t.parameter_count = e->parameter_count;
        t.parameters = e->parameters;
        t.residual = as_complex(au, av);
        // A sensor's effect is exact in form (cause_selection.hpp holds what
        // it leaves against what the freer effects leave).
        t.exact_form = current_effect_kind(name) == "sensor";
        t.left = test_structure(t.residual, unit_, everywhere_);
        trials_[name] = std::move(*e);
        return t;
    }

    NamedCause take(const std::string &name) {
        const size_t n = rec_.size();
        FittedEffect &e = trials_.at(name);
        for (size_t i = 0; i < n; ++i) ru_[i] -= e.du[i], rv_[i] -= e.dv[i];
        chosen_.push_back(std::move(e));
        for (int round = 0; round < 2 && chosen_.size() > 1; ++round)
            for (FittedEffect &k : chosen_) {
                for (size_t i = 0; i < n; ++i) ru_[i] += k.du[i], rv_[i] += k.dv[i];
                std::string why;
                if (auto again = fit_current_effect(k.effect, rec_, ru_, rv_, n_train_, why,
                                                    series_.base_u, series_.base_v, fitting_))
                    k = std::move(*again);
                for (size_t i = 0; i < n; ++i) ru_[i] -= k.du[i], rv_[i] -= k.dv[i];
            }
        NamedCause c;
        c.heldout_mse = std::pow(residual_stats(ru_, rv_, n_train_, n).rms, 2);
        c.parameters = chosen_.back().parameters;
        c.evidence = chosen_.back().evidence;
        c.residual = as_complex(ru_, rv_);
        // The tide and the depth profile carry their means.
        if (name == "tide" || name == "vertical_shear") c.retire = {"mean_flow", "channel_bias"};
        if (name == "mean_flow") c.retire = {"channel_bias"};
        if (name == "channel_bias") c.retire = {"mean_flow"};
        return c;
    }

    const CurrentRecord &rec_;
    const DiagnoseOptions &o_;
    const EffectFitOptions fitting_;
    std::string plugin_;
    nlohmann::json config_;
    size_t n_train_ = 0;
    CurrentSeries series_;
    std::vector<double> ru_, rv_; // what the model with the causes named so far leaves, m/s
    std::vector<double> unit_;
    Sequences everywhere_;
    std::map<std::string, FittedEffect> trials_; // this round's fits
    std::vector<FittedEffect> chosen_;           // the named causes, refitted
    std::optional<nlohmann::json> profile_;
    nlohmann::json classical_;
};

} // namespace

Diagnosis diagnose_currents(const nlohmann::json &model, const CurrentRecord &rec,
                            const DiagnoseOptions &o) {
    CurrentsDiagnosis domain(model, rec, o);
    return run_diagnosis(domain, o);
}

} // namespace undertow::diagnose
