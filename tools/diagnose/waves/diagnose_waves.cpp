#include "waves/diagnose_waves.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

#include "common/report_markdown.hpp"
#include "undertow/sdk/error.hpp"
#include "waves/wave_effects.hpp"
#include "waves/wave_model.hpp"
#ifdef UNDERTOW_DIAGNOSE_FIGURES
#include "render/figure.hpp"
#endif

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const char *kUnits[6] = {"N", "N", "N", "N m", "N m", "N m"};

// The held-out conditions of a frequency table: the distinct conditions in
// sorted order, shuffled by Fisher-Yates with mt19937_64 (the draw is
// specified to the bit, unlike std::shuffle's), the first share held out.
std::vector<char> split_rows(const WaveRecord &rec, double holdout, uint64_t seed) {
    std::vector<char> train(rec.rows.size(), 1);
    if (rec.time_series) {
        for (size_t r = 0; r < rec.rows.size(); ++r) train[r] = rec.rows[r].part == 0;
        return train;
    }
    std::vector<size_t> of;
    const size_t count = number_conditions(rec, of);
    std::vector<size_t> order(count);
    for (size_t i = 0; i < count; ++i) order[i] = i;
    std::mt19937_64 rng(seed);
    for (size_t i = count; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
    const size_t held = static_cast<size_t>(std::lround(holdout * static_cast<double>(count)));
    std::vector<char> out_of_fit(count, 0);
    for (size_t i = 0; i < held; ++i) out_of_fit[order[i]] = 1;
    for (size_t r = 0; r < rec.rows.size(); ++r) train[r] = !out_of_fit[of[r]];
    return train;
}

// Simulated against measured over a set of rows: the amplitude ratio as
// sqrt(Σ|sim|² / Σ|meas|²) and the phase error as arg Σ sim·conj(meas),
// so that rows where a mode carries next to nothing (yaw in head seas) do
// not decide either.
struct Agreement {
    double ss = 0, mm = 0;
    cplx cross = 0;
    void add(cplx sim, cplx meas) {
        ss += std::norm(sim), mm += std::norm(meas), cross += sim * std::conj(meas);
    }
    double ratio() const { return mm > 0 ? std::sqrt(ss / mm) : 0.0; }
    double phase_deg() const { return std::arg(cross) / kDeg; }
};

// Error of a prediction: relative RMS over every row (each mode's error over
// its RMS measured load), and per mode in its units.
nlohmann::json error_of(const WaveRecord &rec, const std::vector<cplx> &pred,
                        const std::vector<double> &weight, const std::vector<char> &train,
                        int part) {
    double total = 0;
    size_t n = 0;
    struct Mode {
        double se = 0, bias = 0;
        size_t count = 0;
        Agreement agree;
    };
    std::map<int, Mode> m;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        if (part >= 0 && (train[r] != 0) != (part == 0)) continue;
        if (weight[r] == 0) continue; // a channel left out
        const auto &row = rec.rows[r];
        const cplx e = row.load - pred[r];
        total += weight[r] * std::norm(e), ++n;
        Mode &x = m[row.mode];
        x.se += std::norm(e), x.bias += std::abs(pred[r]) - std::abs(row.load), ++x.count;
        x.agree.add(pred[r], row.load);
    }
    nlohmann::json by = nlohmann::json::object();
    for (const auto &[mode, x] : m) {
        const double c = static_cast<double>(x.count);
        by[kWaveModes[mode]] = {{"rms", std::sqrt(x.se / c)},
                                {"unit", kUnits[mode]},
                                {"bias", x.bias / c},
                                {"amplitude_ratio", x.agree.ratio()},
                                {"phase_error_deg", x.agree.phase_deg()}};
    }
    return {{"rms", n ? std::sqrt(total / static_cast<double>(n)) : 0.0}, {"by_channel", by}};
}

// Per mode against ω, over the conditions at that ω.
nlohmann::json against_frequency(const WaveRecord &rec, const std::vector<cplx> &pred,
                                 const std::vector<double> &weight) {
    std::map<int, std::map<double, Agreement>> agree;
    for (size_t r = 0; r < rec.rows.size(); ++r)
        if (weight[r] > 0)
            agree[rec.rows[r].mode][rec.rows[r].omega].add(pred[r], rec.rows[r].load);
    nlohmann::json out = nlohmann::json::object();
    for (const auto &[mode, byw] : agree) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto &[w, a] : byw)
            list.push_back({{"omega_rad_s", w},
                            {"amplitude_ratio", a.ratio()},
                            {"phase_error_deg", a.phase_deg()}});
        out[kWaveModes[mode]] = list;
    }
    return out;
}

// The share of a (weighted) complex difference in phase with the incident
// acceleration and with the velocity: the Froude-Krylov load is the
// acceleration's phase for a slender body, and v = a / (i ω_e).
struct PhaseSplit {
    double acceleration = 0, velocity = 0, phase_deg = 0;
};
PhaseSplit phase_split(const std::vector<cplx> &d, const std::vector<cplx> &ref,
                       const std::vector<double> &we, const std::vector<double> &w) {
    double sa = 0, sv = 0, s = 0;
    cplx mean = 0;
    for (size_t r = 0; r < d.size(); ++r) {
        if (!(std::abs(ref[r]) > 0) || !(std::fabs(we[r]) > 0)) continue;
        const cplx a = ref[r] / std::abs(ref[r]);
        const cplx v = a / cplx(0, we[r] > 0 ? 1 : -1);
        const double pa = std::real(d[r] * std::conj(a)), pv = std::real(d[r] * std::conj(v));
        sa += w[r] * pa * pa, sv += w[r] * pv * pv, s += w[r] * std::norm(d[r]);
        mean += w[r] * d[r] * std::conj(a);
    }
    if (!(s > 0)) return {};
    return {sa / s, sv / s, std::arg(mean) / kDeg};
}

// The relative residual grouped by a condition: its RMS per distinct value.
nlohmann::json by_condition(const WaveRecord &rec, const std::vector<cplx> &pred,
                            const std::vector<double> &weight, double WaveMeasurement::*field,
                            double unit) {
    std::map<double, std::pair<double, size_t>> g;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        if (weight[r] == 0) continue;
        auto &[s, n] = g[rec.rows[r].*field / unit];
        s += weight[r] * std::norm(rec.rows[r].load - pred[r]), ++n;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const auto &[v, sn] : g)
        out.push_back({{"value", std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("inf")},
                       {"relative_rms", std::sqrt(sn.first / static_cast<double>(sn.second))}});
    return out;
}

std::string fixed(double v, int digits = 3) {
    std::ostringstream s;
    s.precision(digits);
    s << std::fixed << v;
    return s.str();
}

// Why the data points at the effect, in a sentence of numbers.
std::string evidence_of(const std::string &name, const PhaseSplit &ph, double before,
                        double after) {
    std::string s = "held-out relative RMS " + fixed(before) + " -> " + fixed(after) +
                    "; the load it adds is " + fixed(100 * ph.acceleration, 0) +
                    " % in phase with the incident acceleration and " +
                    fixed(100 * ph.velocity, 0) + " % with the velocity";
    s += ": " + wave_effect_signature(name);
    return s;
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
    const std::vector<char> train = split_rows(rec, o.holdout, seed);
    // Each mode's error is judged against its RMS measured load on the
    // training part, so that forces and moments weigh alike. A mode that
    // carries almost nothing (surge in beam seas) would weigh its rounding
    // noise as much as the others' loads: below 1e-3 of the largest of its
    // kind (forces, moments) it is left out, and said so.
    std::vector<double> weight(n, 0);
    nlohmann::json ignored = nlohmann::json::object();
    {
        std::map<int, std::pair<double, size_t>> s;
        for (size_t r = 0; r < n; ++r)
            if (train[r])
                s[rec.rows[r].mode].first += std::norm(rec.rows[r].load),
                    ++s[rec.rows[r].mode].second;
        double largest[2] = {0, 0};
        for (const auto &[mode, v] : s)
            largest[mode / 3] =
                std::max(largest[mode / 3], std::sqrt(v.first / static_cast<double>(v.second)));
        for (size_t r = 0; r < n; ++r) {
            const int mode = rec.rows[r].mode;
            auto it = s.find(mode);
            if (it == s.end() || !(it->second.first > 0))
                throw Error(ENV_ERROR, rec.file + ": row " + std::to_string(rec.rows[r].line) +
                                           ": the " + kWaveModes[mode] +
                                           " load has no measured training data to judge it by");
            const double rms = std::sqrt(it->second.first / static_cast<double>(it->second.second));
            if (rms < 1e-3 * largest[mode / 3]) {
                ignored[kWaveModes[mode]] = "its RMS measured load, " + std::to_string(rms) + " " +
                                            kUnits[mode] + ", is below 1e-3 of the largest " +
                                            (mode < 3 ? "force" : "moment");
                continue;
            }
            weight[r] = 1.0 / (rms * rms);
        }
    }

    // What is fitted and judged: the measurements of the channels kept.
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
    // 1. Simulate through the ABI.
    say("simulating " + std::to_string(n) + " measurements with the baseline through the ABI");
    std::vector<std::string> warnings;
    const std::vector<cplx> base = simulate_wave_loads(config, rec, warnings, o.threads);
    const WaveLoadPredictor predictor(config, rec, o.threads);
    const WaveParameters p0 = wave_parameters_of(config);
    std::string why;
    if (!predictor.admissible(p0, &why)) throw Error(ENV_ERROR, "model waves: " + why);
    const WaveFit fit{rec, predictor, weight, train};
    {
        // The fitted model must be the plugin: its prediction of the
        // baseline against the plugin's own.
        const auto check = predictor.predict(p0);
        double worst = 0;
        for (size_t r = 0; r < n; ++r)
            worst = std::max(worst, std::sqrt(weight[r] * std::norm(check[r] - base[r])));
        if (worst > 1e-6)
            throw Error(ENV_ERROR, "diagnose: the fitted form of the waves model departs from the "
                                   "plugin by " +
                                       std::to_string(worst) +
                                       " (relative); a configuration key it does not know?");
    }

    nlohmann::json out;
    out["data"] = {{"file", rec.file},
                   {"kind", rec.time_series ? "time_series" : "frequency_table"},
                   {"measurements", n},
                   {"training", n_train},
                   {"heldout", n_held},
                   {"split", rec.time_series ? "the last fraction of the record in time"
                                             : "a seeded share of the conditions"},
                   {"split_seed", seed}};
    if (!warnings.empty()) out["model_warnings"] = warnings;
    if (!ignored.empty()) out["ignored_channels"] = ignored;
    out["baseline"] = error_of(rec, base, weight, train, -1);
    out["baseline"]["heldout"] = error_of(rec, base, weight, train, 1);
    out["baseline"]["against_frequency"] = against_frequency(rec, base, weight);
    const auto ref = predictor.acceleration_reference(p0);
    const auto we0 = predictor.encounter(p0);
    {
        std::vector<cplx> res(n);
        for (size_t r = 0; r < n; ++r) res[r] = rec.rows[r].load - base[r];
        const PhaseSplit ph = phase_split(res, ref, we0, weight);
        out["residual"] = {
            {"by_frequency_rad_s", by_condition(rec, base, weight, &WaveMeasurement::omega, 1)},
            {"by_heading_deg", by_condition(rec, base, weight, &WaveMeasurement::heading, kDeg)},
            {"by_speed_m_s", by_condition(rec, base, weight, &WaveMeasurement::speed, 1)},
            {"by_submergence_m", by_condition(rec, base, weight, &WaveMeasurement::submergence, 1)},
            {"by_water_depth_m", by_condition(rec, base, weight, &WaveMeasurement::depth, 1)},
            {"phase_against_incident",
             {{"acceleration_fraction", ph.acceleration},
              {"velocity_fraction", ph.velocity},
              {"phase_from_acceleration_deg", ph.phase_deg}}}};
    }

    // 3. Name the causes, one at a time while each pays on held-out data.
    const double before = std::sqrt(fit.error(base, true));
    double current_mse = before * before;
    WaveParameters p = p0;
    std::vector<cplx> pred = predictor.predict(p);
    nlohmann::json causes = nlohmann::json::array(), tried = nlohmann::json::object();
    std::vector<std::string> left = wave_effect_names(), chosen;
    while (!left.empty()) {
        std::optional<WaveParameters> best;
        std::string best_name;
        double best_score = current_mse, best_mse = 0;
        for (const auto &name : left) {
            std::string reason;
            auto q = fit_wave_effect(name, fit, p, reason);
            if (!q) {
                tried[name] = {{"fitted", false}, {"why", reason}};
                continue;
            }
            const double mse = fit.error(predictor.predict(*q), true);
            say("round " + std::to_string(causes.size() + 1) + ": " + name + " fitted, held-out " +
                fixed(std::sqrt(mse), 4));
            // One parameter each; it must pay for itself on held-out data.
            const double score = mse * (1 + 2.0 / static_cast<double>(n_held));
            tried[name] = {{"fitted", true},
                           {"parameters", wave_effect_parameters(name, *q)},
                           {"heldout_rms_after", std::sqrt(mse)},
                           {"penalised_score", score}};
            if (score < best_score) best_score = score, best = q, best_name = name, best_mse = mse;
        }
        if (!best || best_score > (1 - o.min_gain) * current_mse) break;
        // Refit every named effect together: what the new one explains may
        // have been borrowed by an earlier one.
        chosen.push_back(best_name);
        WaveParameters q = chosen.size() > 1 ? refit_wave_effects(chosen, fit, *best) : *best;
        const double mse = fit.error(predictor.predict(q), true);
        if (mse < best_mse)
            best_mse = mse;
        else
            q = *best;
        const auto next = predictor.predict(q);
        std::vector<cplx> added(n);
        for (size_t r = 0; r < n; ++r) added[r] = next[r] - pred[r];
        const PhaseSplit ph = phase_split(added, ref, we0, weight);
        const double rms_before = std::sqrt(current_mse);
        causes.push_back({{"effect", best_name},
                          {"parameters", wave_effect_parameters(best_name, q)},
                          {"evidence", evidence_of(best_name, ph, rms_before, std::sqrt(best_mse))},
                          {"heldout_rms_before", rms_before},
                          {"heldout_rms_after", std::sqrt(best_mse)},
                          {"tried", tried}});
        tried = nlohmann::json::object();
        std::erase(left, best_name);
        p = q, pred = next, current_mse = best_mse;
    }
    // The parameters of every cause as they ended after the joint refits.
    for (auto &c : causes) c["parameters"] = wave_effect_parameters(c["effect"], p);
    out["causes"] = causes;
    out["not_named"] = tried;

    // 4-5. The extended model, loaded and measured through the ABI.
    say("measuring the extended model through the ABI");
    nlohmann::json ext = wave_config_with(config, p);
    {
        std::vector<double> depths;
        for (const auto &m : rec.rows)
            if (std::find(depths.begin(), depths.end(), m.depth) == depths.end())
                depths.push_back(m.depth);
        if (depths.size() == 1) ext = with_depth(ext, depths[0]);
    }
    const nlohmann::json extended = {{"plugin", "waves"}, {"config", ext}};
    std::vector<std::string> ext_warnings;
    const std::vector<cplx> after = simulate_wave_loads(ext, rec, ext_warnings, o.threads);
    const double after_rms = std::sqrt(fit.error(after, true));
    out["extended_config"] = extended;
    out["heldout_rms_before"] = before;
    out["heldout_rms_after"] = after_rms;
    out["heldout_before"] = error_of(rec, base, weight, train, 1);
    out["heldout_after"] = error_of(rec, after, weight, train, 1);
    out["extended_against_frequency"] = against_frequency(rec, after, weight);
    out["gain"] = before / after_rms;
    out["rms_meaning"] =
        "relative: each mode's complex load error over its RMS measured training load";

    if (!o.report_dir.empty()) {
        std::filesystem::create_directories(o.report_dir);
        std::ofstream md(o.report_dir + "/report.md");
        md << "# undertow diagnose: " << rec.file << "\n\n"
           << "Model: `waves`; " << n << " measurements ("
           << (rec.time_series ? "fitted from a time series" : "a frequency table") << "), "
           << n_held << " held out (" << out["data"]["split"].get<std::string>() << ").\n"
           << "Errors are relative: each mode's complex error over its RMS measured load.\n\n"
           << "| | held-out relative RMS |\n|---|---|\n| baseline | " << fixed(before, 4) << " |\n";
        for (const auto &c : causes)
            md << "| + " << c["effect"].get<std::string>() << " | "
               << fixed(c["heldout_rms_after"].get<double>(), 4) << " |\n";
        md << "| extended model through the ABI | " << fixed(after_rms, 4) << " |\n\n";
        md << "## Per mode, held out\n\n| mode | baseline RMS | amplitude ratio | phase error "
              "(deg) | extended RMS | amplitude ratio | phase error (deg) "
              "|\n|---|---|---|---|---|---|---|\n";
        for (const auto &[mode, b] : out["heldout_before"]["by_channel"].items()) {
            const auto &a = out["heldout_after"]["by_channel"][mode];
            md << "| " << mode << " | " << b["rms"].get<double>() << " "
               << b["unit"].get<std::string>() << " | " << fixed(b["amplitude_ratio"]) << " | "
               << fixed(b["phase_error_deg"], 1) << " | " << a["rms"].get<double>() << " "
               << a["unit"].get<std::string>() << " | " << fixed(a["amplitude_ratio"]) << " | "
               << fixed(a["phase_error_deg"], 1) << " |\n";
        }
        const auto &ph = out["residual"]["phase_against_incident"];
        md << "\nThe baseline's residual is "
           << fixed(100 * ph["acceleration_fraction"].get<double>(), 0)
           << " % in phase with the incident acceleration and "
           << fixed(100 * ph["velocity_fraction"].get<double>(), 0) << " % with the velocity.\n\n";
        write_causes_markdown(md, causes, extended);
#ifdef UNDERTOW_DIAGNOSE_FIGURES
        using namespace undertow::render;
        const auto &fb = out["baseline"]["against_frequency"];
        const auto &fa = out["extended_against_frequency"];
        const Color mode_colors[6] = {kGrey, viridis(0.75), kBlue, viridis(0.0), kOrange, kRed};
        double wmin = 1e9, wmax = 0;
        for (const auto &m : rec.rows)
            wmin = std::min(wmin, m.omega), wmax = std::max(wmax, m.omega);
        const double pad = 0.05 * std::max(wmax - wmin, 0.1);
        {
            // Amplitude ratio and phase error against ω, baseline and extended.
            Canvas c(1300, 1000);
            c.clear(kWhite);
            for (int panel = 0; panel < 2; ++panel) {
                const char *key = panel == 0 ? "amplitude_ratio" : "phase_error_deg";
                double lo = panel == 0 ? 1.0 : 0.0, hi = lo;
                for (const auto *f : {&fb, &fa})
                    for (const auto &[mode, list] : f->items())
                        for (const auto &e : list)
                            lo = std::min(lo, e[key].get<double>()),
                            hi = std::max(hi, e[key].get<double>());
                const double span = std::max(hi - lo, panel == 0 ? 0.1 : 5.0);
                lo -= 0.08 * span, hi += 0.08 * span;
                Axes ax(c, 120, 60 + panel * 480, 1260, 440 + panel * 480, wmin - pad, wmax + pad,
                        lo, hi);
                std::vector<std::pair<std::string, Color>> legend;
                for (const auto &[mode, list] : fb.items()) {
                    int j = 0;
                    while (kWaveModes[j] != mode) ++j;
                    std::vector<double> xs, yb, ya;
                    for (const auto &e : list) xs.push_back(e["omega_rad_s"]), yb.push_back(e[key]);
                    for (const auto &e : fa[mode]) ya.push_back(e[key]);
                    ax.crosses(xs, yb, mode_colors[j], 5);
                    if (ya.size() == xs.size()) ax.line(xs, ya, mode_colors[j], 2.0f);
                    legend.push_back({mode, mode_colors[j]});
                }
                const double ideal = panel == 0 ? 1.0 : 0.0;
                ax.line({wmin - pad, wmax + pad}, {ideal, ideal}, kBlack, 1.0f);
                legend.push_back({"crosses: baseline, lines: extended", kBlack});
                ax.legend(legend);
                ax.frame("wave frequency omega [rad/s]",
                         panel == 0 ? "simulated / measured amplitude"
                                    : "phase error, simulated - measured [deg]",
                         panel == 0 ? "amplitude ratio per mode against frequency"
                                    : "phase error per mode against frequency");
            }
            c.save_png(o.report_dir + "/diagnose_waves_ratio_phase.png");
            md << "\n![amplitude ratio and phase error](diagnose_waves_ratio_phase.png)\n";
        }
        // Per mode, measured against simulated and the residual: the mode
        // the baseline gets most wrong, and heave, the seed's.
        std::vector<int> shown;
        {
            double worst = -1;
            int worst_mode = -1;
            for (const auto &[name, b] : out["baseline"]["by_channel"].items()) {
                int j = 0;
                while (kWaveModes[j] != name) ++j;
                double se = 0, mm = 0;
                for (size_t r = 0; r < n; ++r)
                    if (rec.rows[r].mode == j && weight[r] > 0)
                        se += std::norm(rec.rows[r].load - base[r]),
                            mm += std::norm(rec.rows[r].load);
                if (mm > 0 && se / mm > worst) worst = se / mm, worst_mode = j;
            }
            if (worst_mode >= 0) shown.push_back(worst_mode);
            if (worst_mode != 2 && out["baseline"]["by_channel"].contains("heave"))
                shown.push_back(2);
        }
        for (const int mode : shown) {
            std::vector<double> xs, meas, sb, sa, rb, ra;
            double hi = 0, rhi = 0;
            for (size_t r = 0; r < n; ++r) {
                if (rec.rows[r].mode != mode) continue;
                const double a = rec.rows[r].wave_amplitude;
                xs.push_back(rec.rows[r].omega);
                meas.push_back(std::abs(rec.rows[r].load) / a);
                sb.push_back(std::abs(base[r]) / a), sa.push_back(std::abs(after[r]) / a);
                rb.push_back(std::abs(rec.rows[r].load - base[r]) / a);
                ra.push_back(std::abs(rec.rows[r].load - after[r]) / a);
                hi = std::max({hi, meas.back(), sb.back(), sa.back()});
                rhi = std::max({rhi, rb.back(), ra.back()});
            }
            Canvas c(1300, 1000);
            c.clear(kWhite);
            const std::string unit = std::string(kUnits[mode]) + "/m";
            Axes top(c, 120, 60, 1260, 440, wmin - pad, wmax + pad, 0, 1.1 * std::max(hi, 1e-12));
            top.crosses(xs, meas, kGrey, 8);
            top.crosses(xs, sb, kOrange, 4);
            top.crosses(xs, sa, kBlue, 4);
            top.legend(
                {{"measured", kGrey}, {"baseline model", kOrange}, {"extended model", kBlue}});
            top.frame("wave frequency omega [rad/s]",
                      std::string(kWaveModes[mode]) + " load per wave amplitude [" + unit + "]",
                      "measured against simulated, every condition");
            Axes bottom(c, 120, 540, 1260, 920, wmin - pad, wmax + pad, 0,
                        1.1 * std::max(rhi, 1e-12));
            bottom.crosses(xs, rb, kOrange, 5);
            bottom.crosses(xs, ra, kBlue, 5);
            bottom.legend(
                {{"residual of the baseline", kOrange}, {"residual of the extended model", kBlue}});
            bottom.frame("wave frequency omega [rad/s]", "|measured - simulated| [" + unit + "]",
                         "the residual, before and after");
            const std::string f = std::string("diagnose_waves_") + kWaveModes[mode] + ".png";
            c.save_png(o.report_dir + "/" + f);
            md << "\n![" << kWaveModes[mode] << "](" << f << ")\n";
        }
#endif
        out["report"] = o.report_dir + "/report.md";
    }
    return out;
}

} // namespace undertow::diagnose
