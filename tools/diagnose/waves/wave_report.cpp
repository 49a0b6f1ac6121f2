#include "waves/wave_report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/number_text.hpp"
#include "common/report_markdown.hpp"
#include "output/output_files.hpp"
#include "waves/wave_error.hpp"
#ifdef UNDERTOW_DIAGNOSE_FIGURES
#include "common/report_figures.hpp"
#include "render/figure.hpp"
#endif

namespace undertow::diagnose {

namespace {

#ifdef UNDERTOW_DIAGNOSE_FIGURES
// Amplitude ratio and phase error against ω per mode, and for the mode the
// baseline gets most wrong (and heave, the seed's) measured against simulated.
void draw_wave_figures(std::ostream &md, output::OutputFiles &files, const WaveRecord &rec,
                       const Diagnosis &d, const WaveSeries &s) {
    using namespace undertow::render;
    const size_t n = rec.rows.size();
    const auto &fb = d.baseline.at("against_frequency");
    const auto &fa = d.details.at("extended_against_frequency");
    const Color mode_colors[6] = {kGrey, viridis(0.75), kBlue, viridis(0.0), kOrange, kRed};
    double wmin = 1e9, wmax = 0;
    for (const auto &m : rec.rows) wmin = std::min(wmin, m.omega), wmax = std::max(wmax, m.omega);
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
            Axes ax(c, 120, 60 + panel * 480, 1260, 440 + panel * 480, wmin - pad, wmax + pad, lo,
                    hi);
            // Phases of a wide spread read best on quarter turns.
            if (panel == 1 && hi - lo > 180) ax.y_tick_step(90);
            std::vector<LegendEntry> legend;
            std::vector<double> nodes;
            for (const auto &[mode, list] : fb.items()) {
                int j = 0;
                while (kWaveModes[j] != mode) ++j;
                std::vector<double> xs, yb, ya;
                for (const auto &e : list) xs.push_back(e["omega_rad_s"]), yb.push_back(e[key]);
                nodes.insert(nodes.end(), xs.begin(), xs.end());
                for (const auto &e : fa[mode]) ya.push_back(e[key]);
                ax.crosses(xs, yb, mode_colors[j], 5);
                if (ya.size() == xs.size()) ax.line(xs, ya, mode_colors[j], 2.0f);
                legend.push_back({mode, mode_colors[j]});
            }
            const double ideal = panel == 0 ? 1.0 : 0.0;
            ax.line({wmin - pad, wmax + pad}, {ideal, ideal}, kBlack, 1.0f);
            legend.push_back({"baseline", kBlack, Mark::Cross});
            legend.push_back({"extended", kBlack, Mark::Line});
            std::sort(nodes.begin(), nodes.end());
            nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
            ax.x_ticks_at(nodes);
            ax.legend(legend);
            ax.frame("wave frequency omega [rad/s]",
                     panel == 0 ? "simulated / measured amplitude"
                                : "phase error, simulated - measured [deg]",
                     panel == 0 ? "amplitude ratio per mode against frequency"
                                : "phase error per mode against frequency");
        }
        c.save_png(files.path_for("diagnose_waves_ratio_phase.png"));
        md << "\n![amplitude ratio and phase error](diagnose_waves_ratio_phase.png)\n";
    }
    // Per mode, measured against simulated and the residual: the mode
    // the baseline gets most wrong, and heave, the seed's.
    std::vector<int> shown;
    {
        double worst = -1;
        int worst_mode = -1;
        for (const auto &[name, b] : d.baseline.at("by_channel").items()) {
            int j = 0;
            while (kWaveModes[j] != name) ++j;
            double se = 0, mm = 0;
            for (size_t r = 0; r < n; ++r)
                if (rec.rows[r].mode == j && s.weight[r] > 0)
                    se += std::norm(rec.rows[r].load - s.base[r]),
                        mm += std::norm(rec.rows[r].load);
            if (mm > 0 && se / mm > worst) worst = se / mm, worst_mode = j;
        }
        if (worst_mode >= 0) shown.push_back(worst_mode);
        if (worst_mode != 2 && d.baseline.at("by_channel").contains("heave")) shown.push_back(2);
    }
    for (const int mode : shown) {
        std::vector<double> xs, meas, sb, sa, rb, ra;
        double hi = 0, rhi = 0;
        for (size_t r = 0; r < n; ++r) {
            if (rec.rows[r].mode != mode) continue;
            const double a = rec.rows[r].wave_amplitude;
            xs.push_back(rec.rows[r].omega);
            meas.push_back(std::abs(rec.rows[r].load) / a);
            sb.push_back(std::abs(s.base[r]) / a), sa.push_back(std::abs(s.after[r]) / a);
            rb.push_back(std::abs(rec.rows[r].load - s.base[r]) / a);
            ra.push_back(std::abs(rec.rows[r].load - s.after[r]) / a);
            hi = std::max({hi, meas.back(), sb.back(), sa.back()});
            rhi = std::max({rhi, rb.back(), ra.back()});
        }
        Canvas c(1300, 1000);
        c.clear(kWhite);
        const std::string unit = std::string(kWaveUnits[mode]) + "/m";
        Axes top(c, 120, 60, 1260, 440, wmin - pad, wmax + pad, 0, 1.1 * std::max(hi, 1e-12));
        top.crosses(xs, meas, kMeasuredColor, 8);
        top.crosses(xs, sb, kBaselineColor, 4);
        top.crosses(xs, sa, kExtendedColor, 4);
        std::vector<double> nodes(xs);
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        top.x_ticks_at(nodes);
        top.legend(measured_and_models_legend(Mark::Cross, Mark::Cross));
        top.frame("wave frequency omega [rad/s]",
                  std::string(kWaveModes[mode]) + " load per wave amplitude [" + unit + "]",
                  "measured against simulated, every condition");
        Axes bottom(c, 120, 540, 1260, 920, wmin - pad, wmax + pad, 0, 1.1 * std::max(rhi, 1e-12));
        bottom.crosses(xs, rb, kBaselineColor, 5);
        bottom.crosses(xs, ra, kExtendedColor, 5);
        bottom.x_ticks_at(nodes);
        bottom.legend({{"residual of the baseline", kBaselineColor, Mark::Cross},
                       {"residual of the extended model", kExtendedColor, Mark::Cross}});
        bottom.frame("wave frequency omega [rad/s]", "|measured - simulated| [" + unit + "]",
                     "the residual, before and after");
        const std::string f = std::string("diagnose_waves_") + kWaveModes[mode] + ".png";
        c.save_png(files.path_for(f));
        md << "\n![" << kWaveModes[mode] << "](" << f << ")\n";
    }
}
#endif

} // namespace

std::string write_wave_report(const std::string &dir, bool overwrite, const WaveRecord &rec,
                              const Diagnosis &d, const WaveSeries &series) {
    output::OutputFiles files(dir, overwrite);
    const std::string path = files.path_for("report.md");
    std::ofstream md(path);
    const size_t n = rec.rows.size();
    const size_t n_held = d.data.at("heldout").get<size_t>();
    md << "# undertow diagnose: " << rec.file << "\n\n"
       << "Model: `waves`; " << n << " measurements ("
       << (rec.time_series ? "fitted from a time series" : "a frequency table") << "), " << n_held
       << " held out (" << d.data.at("split").get<std::string>() << ").\n"
       << "Errors are relative: each mode's complex error over its RMS measured load.\n\n";
    write_rms_table(md, "held-out relative RMS", d, 4);
    // Each mode's error as the load itself (N, N m) beside the mode's
    // measured RMS, so that a reader can set it against the relative
    // numbers above and against the figures' per-amplitude axes.
    md << "## Per mode, held out\n\nRMS of the complex load error over the held-out "
          "measurements, in the load's units and as a share of the mode's RMS measured load.\n\n"
          "| mode | measured RMS load | baseline error | share | amplitude ratio | phase error "
          "(deg) | extended error | share | amplitude ratio | phase error (deg) |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto &[mode, b] : d.details.at("heldout_before").at("by_channel").items()) {
        const auto &a = d.details.at("heldout_after").at("by_channel").at(mode);
        const std::string unit = " " + b["unit"].get<std::string>();
        md << "| " << mode << " | " << significant(b["measured_rms"], 3) << unit << " | "
           << significant(b["rms"], 3) << unit << " | "
           << fixed(100 * b["relative_rms"].get<double>(), 1) << " % | "
           << fixed(b["amplitude_ratio"]) << " | " << fixed(b["phase_error_deg"], 1) << " | "
           << significant(a["rms"], 3) << unit << " | "
           << fixed(100 * a["relative_rms"].get<double>(), 1) << " % | "
           << fixed(a["amplitude_ratio"]) << " | " << fixed(a["phase_error_deg"], 1) << " |\n";
    }
    const auto &ph = d.details.at("residual").at("phase_against_incident");
    md << "\nThe baseline's residual is "
       << fixed(100 * ph["acceleration_fraction"].get<double>(), 0)
       << " % in phase with the incident acceleration and "
       << fixed(100 * ph["velocity_fraction"].get<double>(), 0) << " % with the velocity.\n\n";
    write_causes_markdown(md, d.causes, d.extended_config);
    write_unexplained_markdown(md, d.unexplained, {{"by_mode", "mode"}});
    write_extended_config(files, d.extended_config);
    md << "The extended configuration is also in `extended_config.json`: `undertow eval` and "
          "`undertow diagnose --config` load it as written.\n\n";
#ifdef UNDERTOW_DIAGNOSE_FIGURES
    draw_wave_figures(md, files, rec, d, series);
#else
    (void)series;
#endif
    output::close_checked(md, files.final_path("report.md"));
    files.commit();
    return files.final_path("report.md");
}

} // namespace undertow::diagnose
