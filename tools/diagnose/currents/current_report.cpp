#include "currents/current_report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/median_step.hpp"
#include "common/report_markdown.hpp"
#include "currents/constituent_table.hpp"
#include "output/output_files.hpp"
#ifdef UNDERTOW_DIAGNOSE_FIGURES
#include "common/report_figures.hpp"
#include "render/figure.hpp"
#endif

namespace undertow::diagnose {

namespace {

#ifdef UNDERTOW_DIAGNOSE_FIGURES
// Per channel: the whole record, and six days from the start of the held-out part.
void draw_channels(std::ostream &md, output::OutputFiles &files, const CurrentRecord &rec,
                   size_t n_train, const CurrentSeries &s) {
    using namespace undertow::render;
    const size_t n = rec.size();
    for (int ch = 0; ch < 2; ++ch) {
        // The whole record, and six days from the start of the held-out part.
        Canvas c(1200, 1000);
        c.clear(kWhite);
        // A grid record has many positions per time: its figure is the
        // mean over the positions at each time.
        std::vector<double> times, meas, base, extd;
        {
            const auto &m0 = ch == 0 ? rec.u : rec.v;
            const auto &b0 = ch == 0 ? s.base_u : s.base_v;
            const auto &e0 = ch == 0 ? s.ext_u : s.ext_v;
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
        // A profiler repeats one position at several heights; a grid spreads over cells.
        const bool one_position =
            std::all_of(rec.x.begin(), rec.x.end(), [&](double v) { return v == rec.x[0]; }) &&
            std::all_of(rec.y.begin(), rec.y.end(), [&](double v) { return v == rec.y[0]; });
        const size_t m = times.size();
        double lo = 1e9, hi = -1e9;
        for (size_t i = 0; i < m; ++i)
            lo = std::min({lo, meas[i], extd[i]}), hi = std::max({hi, meas[i], extd[i]});
        lo -= 0.05, hi += 0.05;
        // Time in the unit a reader of this record thinks in: seconds for a
        // burst, hours for a day or two, dates for a station with an epoch.
        const double span_s = rec.t.back() - rec.t.front();
        const bool dated = rec.has_epoch && span_s >= 2 * 86400;
        const double unit = span_s < 7200 ? 1 : span_s < 3 * 86400 ? 3600 : 86400;
        const std::string xlabel = dated ? "date (UTC)"
                                         : std::string("time since the first sample [") +
                                               (unit == 1      ? "s"
                                                : unit == 3600 ? "h"
                                                               : "days") +
                                               "]";
        const double split = (rec.t[n_train] - rec.t.front()) / unit;
        const double whole = span_s / unit;
        auto panel = [&](double py0, double py1, double d0, double d1, size_t stride,
                         const std::string &title) {
            Axes ax(c, 110, py0, 1160, py1, d0, d1, lo, hi);
            if (dated) ax.x_dates(rec.epoch_unix_s + rec.t.front(), unit);
            std::vector<double> td, mm, b, x;
            for (size_t i = 0; i < times.size(); i += stride) {
                const double d = (times[i] - rec.t.front()) / unit;
                if (d < d0 || d > d1) continue;
                td.push_back(d), mm.push_back(meas[i]), b.push_back(base[i]), x.push_back(extd[i]);
            }
            // A record's gaps (a mooring turned around, a month without data)
            // stay gaps: no line joins samples more than ten typical steps apart.
            if (td.size() > 2) break_at_gaps(td, {&mm, &b, &x}, 10 * median_step(td));
            ax.line(td, mm, kMeasuredColor, 1.4f);
            ax.line(td, b, kBaselineColor, 1.6f);
            ax.line(td, x, kExtendedColor, 1.6f);
            auto legend = measured_and_models_legend();
            if (split >= d0 && split <= d1) {
                ax.line({split, split}, {lo, hi}, kHeldOutColor, 2.0f);
                legend.push_back({"held-out from here", kHeldOutColor});
            }
            ax.frame(xlabel,
                     std::string(ch == 0 ? "u (east)" : "v (north)") +
                         (!averaged      ? " [m/s]"
                          : one_position ? ", mean over the profile's bins [m/s]"
                                         : ", mean over the grid's cells [m/s]"),
                     title);
            ax.legend(legend);
        };
        panel(60, 440, 0, whole, std::max<size_t>(1, m / 3000),
              "measured against simulated, the whole record");
        // Six days (a short record: all) of the held-out part from the start
        // of its longest stretch without a gap, so that a gap just after the
        // split does not leave the panel empty.
        const double window = std::min(6 * 86400.0, span_s) / unit;
        double start = split, best = -1;
        {
            std::vector<double> held;
            for (double t : times)
                if ((t - rec.t.front()) / unit >= split) held.push_back((t - rec.t.front()) / unit);
            if (held.size() > 2) {
                const double gap = 10 * median_step(held);
                size_t first = 0;
                for (size_t i = 1; i <= held.size(); ++i)
                    if (i == held.size() || held[i] - held[i - 1] > gap) {
                        if (held[i - 1] - held[first] > best)
                            best = held[i - 1] - held[first], start = held[first];
                        first = i;
                    }
            }
        }
        const bool six_days = window * unit >= 6 * 86400.0;
        panel(560, 940, start, std::min(whole, start + window), 1,
              !six_days       ? "the held-out part"
              : start > split ? "six days of the held-out part (its longest stretch without a gap)"
                              : "the held-out part (its first six days at most)");
        const std::string f = ch == 0 ? "diagnose_u.png" : "diagnose_v.png";
        c.save_png(files.path_for(f));
        md << "\n![" << (ch == 0 ? "u" : "v") << "](" << f << ")\n";
    }
}

// A profiler's mean profile: east and north against depth, measured (with
// ± one standard deviation over time) against the baseline and the
// extended model.
void draw_profile(std::ostream &md, output::OutputFiles &files, const nlohmann::json &profile) {
    using namespace undertow::render;
    Canvas c(1200, 700);
    c.clear(kWhite);
    const auto &d = profile["depths"];
    double zlo = 1e9, zhi = -1e9, lo = 1e9, hi = -1e9;
    for (const auto &p : d) {
        zlo = std::min(zlo, p["z_m"].get<double>()), zhi = std::max(zhi, p["z_m"].get<double>());
        for (int k = 0; k < 2; ++k) {
            const double m = p["measured_m_s"][k], sd = p["measured_std_m_s"][k];
            lo = std::min({lo, m - sd, p["extended_m_s"][k].get<double>(),
                           p["baseline_m_s"][k].get<double>()});
            hi = std::max({hi, m + sd, p["extended_m_s"][k].get<double>(),
                           p["baseline_m_s"][k].get<double>()});
        }
    }
    const double pad = 0.05 * (hi - lo) + 0.01, zpad = 0.05 * (zhi - zlo) + 0.1;
    for (int k = 0; k < 2; ++k) {
        const double px0 = k == 0 ? 110 : 700, px1 = k == 0 ? 560 : 1150;
        Axes ax(c, px0, 60, px1, 620, lo - pad, hi + pad, zlo - zpad, zhi + zpad);
        std::vector<double> z, m, b, x;
        for (const auto &p : d) {
            z.push_back(p["z_m"]), m.push_back(p["measured_m_s"][k]);
            b.push_back(p["baseline_m_s"][k]), x.push_back(p["extended_m_s"][k]);
            const double sd = p["measured_std_m_s"][k];
            ax.line({m.back() - sd, m.back() + sd}, {z.back(), z.back()}, kMeasuredColor, 1.0f);
        }
        ax.crosses(m, z, kMeasuredColor, 6.0);
        ax.line(b, z, kBaselineColor, 1.8f);
        ax.line(x, z, kExtendedColor, 1.8f);
        auto legend = measured_and_models_legend(Mark::CrossWithBar);
        legend[0].label = "measured mean, +/- 1 std over time";
        ax.frame(k == 0 ? "u (east) [m/s]" : "v (north) [m/s]", "z (up from the surface) [m]",
                 k == 0 ? "mean profile, east" : "mean profile, north");
        ax.legend(legend);
    }
    c.save_png(files.path_for("diagnose_profile.png"));
    md << "\n![mean profile](diagnose_profile.png)\n";
}
#endif

} // namespace

std::string write_current_report(const std::string &dir, bool overwrite, const Diagnosis &d,
                                 const CurrentReportInputs &in) {
    const CurrentRecord &rec = in.rec;
    output::OutputFiles files(dir, overwrite);
    const std::string path = files.path_for("report.md");
    std::ofstream md(path);
    const size_t n = rec.size();
    md << "# undertow diagnose: " << rec.file << "\n\n"
       << "Model: `" << in.plugin << "`; " << n << " samples, the last " << n - in.n_train
       << " held out (from t = " << rec.t[in.n_train] << " s).\n\n";
    write_rms_table(md, "held-out RMS vector error (m/s)", d, 4);
    write_causes_markdown(md, d.causes, d.extended_config,
                          [](std::ostream &m, const DiagnosedCause &cause) {
                              if (!cause.parameters.contains("ellipses")) return false;
                              write_constituent_table(m, "Constituents", cause.parameters);
                              return true;
                          });
    write_unexplained_markdown(md, d.unexplained, {{"by_channel", "channel"}});
    if (in.classical.value("fitted", false)) {
        md << "The classical answer beside it: a harmonic analysis of the record alone ("
           << in.classical["parameters"]["constituents"].size()
           << " constituents resolved on the training part, nodal corrections) leaves "
           << in.classical["heldout_rms"].get<double>() << " m/s held out; the extended model "
           << d.heldout_rms_after << " m/s.\n\n";
        write_constituent_table(md, "Constituents of the classical analysis",
                                in.classical["parameters"]);
    }
    write_extended_config(files, d.extended_config);
    md << "The extended configuration is also in `extended_config.json`: `undertow eval` and "
          "`undertow diagnose --config` load it as written.\n\n";
    if (in.profile) {
        const auto &p = *in.profile;
        md << "## Mean profile\n\n" << p["depths"].size() << " depths";
        if (p.contains("instrument"))
            md << ", from a " << p["instrument"]["looking"].get<std::string>()
               << "ward-looking instrument at " << p["instrument"]["depth_m"].get<double>() << " m";
        if (p.contains("measured_shear_1_s"))
            md << "; measured shear du/dz " << p["measured_shear_1_s"]["du_dz"].get<double>()
               << " 1/s, dv/dz " << p["measured_shear_1_s"]["dv_dz"].get<double>() << " 1/s";
        md << ".\n";
    }
#ifdef UNDERTOW_DIAGNOSE_FIGURES
    if (in.profile) draw_profile(md, files, *in.profile);
    draw_channels(md, files, rec, in.n_train, in.series);
#endif
    output::close_checked(md, files.final_path("report.md"));
    files.commit();
    return files.final_path("report.md");
}

} // namespace undertow::diagnose
