#include "currents/diagnose_currents.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "common/model_instance.hpp"
#include "common/report_markdown.hpp"
#include "currents/current_effects.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"
#ifdef UNDERTOW_DIAGNOSE_FIGURES
#include "render/figure.hpp"
#endif

namespace undertow::diagnose {

namespace {

constexpr double kPi = std::numbers::pi;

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

struct Stats {
    double rms = 0, rms_u = 0, rms_v = 0, bias_u = 0, bias_v = 0;
};
Stats stats(const std::vector<double> &ru, const std::vector<double> &rv, size_t b, size_t e) {
    Stats s;
    const double n = static_cast<double>(e - b);
    for (size_t i = b; i < e; ++i) {
        s.rms_u += ru[i] * ru[i], s.rms_v += rv[i] * rv[i];
        s.bias_u += ru[i], s.bias_v += rv[i];
    }
    s.rms = std::sqrt((s.rms_u + s.rms_v) / n);
    s.rms_u = std::sqrt(s.rms_u / n), s.rms_v = std::sqrt(s.rms_v / n);
    s.bias_u /= n, s.bias_v /= n;
    return s;
}
nlohmann::json stats_json(const Stats &s) {
    return {{"rms", s.rms},
            {"by_channel",
             {{"u", {{"rms", s.rms_u}, {"bias", s.bias_u}}},
              {"v", {{"rms", s.rms_v}, {"bias", s.bias_v}}}}}};
}

// The rotary spectrum of the residual: the strongest clockwise and
// counter-clockwise components over periods from 2 h to a third of the record.
nlohmann::json rotary_peaks(const CurrentRecord &r, const std::vector<double> &ru,
                            const std::vector<double> &rv, size_t n) {
    const double span = r.t[n - 1] - r.t[0];
    nlohmann::json out = nlohmann::json::array();
    if (span < 6 * 3600) return out;
    struct Peak {
        double period_h, amp;
        const char *sense;
    };
    std::vector<Peak> peaks;
    for (double sense : {1.0, -1.0}) {
        double last = 0, before = 0;
        const double f_hi = 2 * kPi / 7200, f_lo = 2 * kPi / (span / 3), df = 2 * kPi / (4 * span);
        for (double f = f_lo; f <= f_hi; f += df) {
            std::complex<double> c = 0;
            const size_t step = std::max<size_t>(1, n / 4000);
            size_t m = 0;
            for (size_t i = 0; i < n; i += step, ++m)
                c += std::complex<double>(ru[i], rv[i]) * std::polar(1.0, sense * f * r.t[i]);
            const double a = std::abs(c) / static_cast<double>(m);
            if (last > before && last > a)
                peaks.push_back({2 * kPi / (f - df) / 3600, last,
                                 sense > 0 ? "clockwise" : "counter-clockwise"});
            before = last, last = a;
        }
    }
    std::sort(peaks.begin(), peaks.end(),
              [](const Peak &a, const Peak &b) { return a.amp > b.amp; });
    for (size_t i = 0; i < peaks.size() && i < 6; ++i)
        out.push_back({{"period_h", peaks[i].period_h},
                       {"amplitude_m_s", peaks[i].amp},
                       {"rotation", peaks[i].sense}});
    return out;
}

// The residual's RMS vector error against depth: per distinct depth, or in
// eight equal bins when there are more.
nlohmann::json by_depth(const CurrentRecord &r, const std::vector<double> &ru,
                        const std::vector<double> &rv) {
    std::vector<double> z = r.z;
    std::sort(z.begin(), z.end());
    z.erase(std::unique(z.begin(), z.end()), z.end());
    const bool binned = z.size() > 8;
    const double lo = z.front(), hi = z.back(), w = binned ? (hi - lo) / 8 : 1.0;
    std::map<double, std::pair<double, size_t>> g;
    for (size_t i = 0; i < r.size(); ++i) {
        const double key =
            binned ? lo + w * (std::min(7.0, std::floor((r.z[i] - lo) / w)) + 0.5) : r.z[i];
        auto &[s, n] = g[key];
        s += ru[i] * ru[i] + rv[i] * rv[i], ++n;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const auto &[key, sn] : g)
        out.push_back({{binned ? "z_bin_centre_m" : "z_m", key},
                       {"samples", sn.second},
                       {"rms_m_s", std::sqrt(sn.first / static_cast<double>(sn.second))}});
    return out;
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
    // The held-out part is the last fraction of the record in time (not in
    // samples: a record with gaps would otherwise hold out another share).
    const size_t n = rec.size();
    if (n > 0 && !(rec.t.back() > rec.t.front()))
        throw Error(ENV_ERROR, rec.file + ": every measurement is at one time: there is no later "
                                          "part to hold out");
    size_t n_train = 0;
    if (n > 0) {
        const double split = rec.t.front() + (1 - o.holdout) * (rec.t.back() - rec.t.front());
        while (n_train < n && rec.t[n_train] < split) ++n_train;
    }
    if (n_train < 20 || n - n_train < 10)
        throw Error(ENV_ERROR,
                    rec.file + ": " + std::to_string(n) +
                        " samples are too few to fit on one part and judge on the other (need 30)");

    std::vector<double> su, sv;
    simulate(plugin, config, rec, su, sv);
    std::vector<double> ru(n), rv(n);
    for (size_t i = 0; i < n; ++i) ru[i] = rec.u[i] - su[i], rv[i] = rec.v[i] - sv[i];

    nlohmann::json out;
    out["data"] = {{"file", rec.file},
                   {"samples", n},
                   {"training", n_train},
                   {"heldout", n - n_train},
                   {"heldout_from_t_s", rec.t[n_train]}};
    out["baseline"] = stats_json(stats(ru, rv, 0, n));
    out["baseline"]["heldout"] = stats_json(stats(ru, rv, n_train, n));
    out["residual_rotary_peaks"] = rotary_peaks(rec, ru, rv, n_train);
    out["residual_by_depth"] = by_depth(rec, ru, rv);

    const double before = stats(ru, rv, n_train, n).rms;
    double current_mse = before * before;
    nlohmann::json causes = nlohmann::json::array(), tried = nlohmann::json::object();
    std::vector<FittedEffect> chosen;
    std::vector<std::string> left = current_effect_names();
    while (!left.empty()) {
        std::optional<FittedEffect> best;
        double best_score = current_mse, best_rms = 0;
        for (const auto &name : left) {
            std::string why;
            auto e = fit_current_effect(name, rec, ru, rv, n_train, why);
            if (!e) {
                tried[name] = {{"fitted", false}, {"why", why}};
                continue;
            }
            std::vector<double> au(n), av(n);
            for (size_t i = 0; i < n; ++i) au[i] = ru[i] - e->du[i], av[i] = rv[i] - e->dv[i];
            const double rms = stats(au, av, n_train, n).rms;
            // A parameter must pay for itself on held-out data.
            const double score =
                rms * rms * (1 + 2.0 * e->parameter_count / static_cast<double>(n - n_train));
            tried[name] = {
                {"fitted", true}, {"heldout_rms_after", rms}, {"penalised_score", score}};
            if (score < best_score) best_score = score, best = std::move(*e), best_rms = rms;
        }
        if (!best || best_score > (1 - o.min_gain) * current_mse) break;
        const double rms_before = std::sqrt(current_mse);
        for (size_t i = 0; i < n; ++i) ru[i] -= best->du[i], rv[i] -= best->dv[i];
        current_mse = best_rms * best_rms;
        causes.push_back({{"effect", best->effect},
                          {"parameters", best->parameters},
                          {"evidence", best->evidence},
                          {"heldout_rms_before", rms_before},
                          {"heldout_rms_after", best_rms},
                          {"tried", tried}});
        tried = nlohmann::json::object();
        std::erase(left, best->effect);
        if (best->effect == "tide") std::erase(left, "mean_flow"); // the tide carries its own mean
        chosen.push_back(std::move(*best));
    }
    out["causes"] = causes;
    out["not_named"] = tried;

    // The extended model: the baseline as it was plus the new terms, as one
    // currents plugin configuration, measured through the ABI.
    nlohmann::json ext = nlohmann::json::object();
    nlohmann::json sources = baseline_sources(plugin, config, ext);
    for (const auto &e : chosen) sources.push_back(e.source);
    ext["sources"] = sources;
    if (rec.has_epoch) ext["epoch"] = currents::format_iso8601_utc(rec.epoch_unix_s);
    const nlohmann::json extended = {{"plugin", "currents"}, {"config", ext}};
    std::vector<double> eu, ev;
    simulate("currents", ext, rec, eu, ev);
    std::vector<double> xu(n), xv(n);
    for (size_t i = 0; i < n; ++i) xu[i] = rec.u[i] - eu[i], xv[i] = rec.v[i] - ev[i];
    const Stats after = stats(xu, xv, n_train, n);
    out["extended_config"] = extended;
    out["heldout_rms_before"] = before;
    out["heldout_rms_after"] = after.rms;
    out["heldout_after"] = stats_json(after);
    out["gain"] = before / after.rms;
    out["residual_noise_m_s"] = after.rms / std::sqrt(2.0); // per channel, what is left
    if (!o.report_dir.empty()) {
        std::filesystem::create_directories(o.report_dir);
        std::ofstream md(o.report_dir + "/report.md");
        md << "# undertow diagnose: " << rec.file << "\n\n"
           << "Model: `" << plugin << "`; " << n << " samples, the last " << n - n_train
           << " held out (from t = " << rec.t[n_train] << " s).\n\n"
           << "| | held-out RMS vector error (m/s) |\n|---|---|\n| baseline | " << before << " |\n";
        for (const auto &c : causes)
            md << "| + " << c["effect"].get<std::string>() << " | "
               << c["heldout_rms_after"].get<double>() << " |\n";
        md << "| extended model through the ABI | " << after.rms << " |\n\n";
        write_causes_markdown(md, causes, extended);
#ifdef UNDERTOW_DIAGNOSE_FIGURES
        using namespace undertow::render;
        for (int ch = 0; ch < 2; ++ch) {
            // The whole record, and six days from the start of the held-out part.
            Canvas c(1200, 1000);
            c.clear(kWhite);
            // A grid record has many positions per time: its figure is the
            // mean over the positions at each time.
            std::vector<double> times, meas, base, extd;
            {
                const auto &m0 = ch == 0 ? rec.u : rec.v;
                const auto &b0 = ch == 0 ? su : sv;
                const auto &e0 = ch == 0 ? eu : ev;
                size_t count = 0;
                for (size_t i = 0; i < n; ++i) {
                    if (i == 0 || rec.t[i] != rec.t[i - 1]) {
                        if (count > 1) {
                            const double k = static_cast<double>(count);
                            meas.back() /= k, base.back() /= k, extd.back() /= k;
                        }
                        times.push_back(rec.t[i]), meas.push_back(0), base.push_back(0),
                            extd.push_back(0), count = 0;
                    }
                    meas.back() += m0[i], base.back() += b0[i], extd.back() += e0[i], ++count;
                }
                if (count > 1) {
                    const double k = static_cast<double>(count);
                    meas.back() /= k, base.back() /= k, extd.back() /= k;
                }
            }
            const bool averaged = times.size() < n;
            const size_t m = times.size();
            double lo = 1e9, hi = -1e9;
            for (size_t i = 0; i < m; ++i)
                lo = std::min({lo, meas[i], extd[i]}), hi = std::max({hi, meas[i], extd[i]});
            lo -= 0.05, hi += 0.05;
            const double split = (rec.t[n_train] - rec.t.front()) / 86400;
            const double days = (rec.t.back() - rec.t.front()) / 86400;
            auto panel = [&](double py0, double py1, double d0, double d1, size_t stride,
                             const std::string &title) {
                Axes ax(c, 110, py0, 1160, py1, d0, d1, lo, hi);
                std::vector<double> td, mm, b, x;
                for (size_t i = 0; i < times.size(); i += stride) {
                    const double d = (times[i] - rec.t.front()) / 86400;
                    if (d < d0 || d > d1) continue;
                    td.push_back(d), mm.push_back(meas[i]), b.push_back(base[i]),
                        x.push_back(extd[i]);
                }
                ax.line(td, mm, kGrey, 1.4f);
                ax.line(td, b, kOrange, 1.6f);
                ax.line(td, x, kBlue, 1.6f);
                if (split >= d0 && split <= d1) ax.line({split, split}, {lo, hi}, kRed, 2.0f);
                ax.legend({{"measured", kGrey},
                           {"baseline model", kOrange},
                           {"extended model", kBlue},
                           {"held-out from here", kRed}});
                ax.frame("time since the first sample [days]",
                         std::string(ch == 0 ? "u (east)" : "v (north)") +
                             (averaged ? ", mean over the grid's cells [m/s]" : " [m/s]"),
                         title);
            };
            panel(60, 440, 0, days, std::max<size_t>(1, m / 3000),
                  "measured against simulated, the whole record");
            panel(560, 940, split, std::min(days, split + 6), 1,
                  "the held-out part (its first six days at most)");
            const std::string f = o.report_dir + (ch == 0 ? "/diagnose_u.png" : "/diagnose_v.png");
            c.save_png(f);
            md << "\n![" << (ch == 0 ? "u" : "v") << "]("
               << std::filesystem::path(f).filename().string() << ")\n";
        }
#endif
        out["report"] = o.report_dir + "/report.md";
    }
    return out;
}

} // namespace undertow::diagnose
