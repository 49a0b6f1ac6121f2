#include "currents_figures.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "analysis/harmonic_fit.hpp"
#include "analysis/vortex_calibration.hpp"
#include "render/figure.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/currents/station_series.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/vortex/vortex_field.hpp"

namespace undertow::figures {

namespace {

using namespace undertow::render;
using namespace undertow::currents;

void say(bool on, const std::string &s) {
    if (on) std::cerr << "undertow-figures: " << s << std::endl;
}

nlohmann::json stats_json(const FieldStats &s) {
    return {{"mean_speed_m_s", s.mean_speed},
            {"std_speed_m_s", s.std_speed},
            {"correlation_length_m", s.correlation_length_m},
            {"samples", s.samples}};
}

void panel(Canvas &c, double px0, double py0, double size, const std::vector<double> &x,
           const std::vector<double> &y, const std::vector<double> &u, const std::vector<double> &v,
           const std::vector<uint8_t> &valid, double vmax, const std::string &title) {
    const size_t nx = x.size(), ny = y.size();
    const double dx = (x.back() - x.front()) / static_cast<double>(nx - 1),
                 dy = (y.back() - y.front()) / static_cast<double>(ny - 1);
    const double x0 = (x.front() - dx / 2) / 1000, x1 = (x.back() + dx / 2) / 1000;
    const double y0 = (y.front() - dy / 2) / 1000, y1 = (y.back() + dy / 2) / 1000;
    const double h = size * (y1 - y0) / (x1 - x0);
    Axes ax(c, px0, py0, px0 + size, py0 + h, x0, x1, y0, y1);
    std::vector<double> speed(nx * ny);
    for (size_t i = 0; i < speed.size(); ++i) speed[i] = valid[i] ? std::hypot(u[i], v[i]) : NAN;
    ax.heatmap(static_cast<int>(nx), static_cast<int>(ny), speed, 0.0, vmax);
    std::vector<double> ax_, ay_, au, av;
    for (size_t j = 0; j < ny; j += 2)
        for (size_t i = 0; i < nx; i += 2)
            if (valid[j * nx + i]) {
                ax_.push_back(x[i] / 1000), ay_.push_back(y[j] / 1000);
                au.push_back(u[j * nx + i]), av.push_back(v[j * nx + i]);
            }
    ax.arrows(ax_, ay_, au, av, 4.0 * dx / 1000 / vmax, kWhite);
    const auto ref = nice_ticks(0, vmax, 3);
    const double ref_speed = ref.size() > 1 ? ref[1] : vmax;
    ax.reference_arrow(ref_speed, 4.0 * dx / 1000 / vmax,
                       tick_label(ref_speed, ref_speed / 10) + " m/s", kBlack);
    ax.frame("x (east) [km]", "y (north) [km]", title);
}

} // namespace

nlohmann::json currents_figures(const std::string &data_dir, const std::string &out_dir,
                                bool show) {
    nlohmann::json out = nlohmann::json::array();
    say(show, "1/2 RTOFS surface field and the vortex field calibrated to it");
    NetcdfGridOptions n;
    n.path = data_dir + "/rtofs_global_wa_coast.nc";
    NetcdfGridReader reader(n);
    const GridAxes &a = reader.axes();
    const GridSlice s = reader.read_slice(0);
    std::vector<double> u, v;
    std::vector<uint8_t> valid;
    for (size_t i = 0; i < s.u.size(); ++i) {
        valid.push_back(!std::isnan(s.u[i]) && !std::isnan(s.v[i]));
        u.push_back(valid.back() ? s.u[i] : 0.0);
        v.push_back(valid.back() ? s.v[i] : 0.0);
    }
    const FieldStats target = grid_statistics(a.x_m, a.y_m, u, v, valid);
    VortexCalibration cal =
        calibrate_vortex(a.x_m, a.y_m, valid, target, vortex::VortexFieldParams{});
    vortex::VortexField field(cal.params);
    std::vector<double> xyz, mu, mv;
    for (double yy : a.y_m)
        for (double xx : a.x_m) xyz.insert(xyz.end(), {xx, yy, 0.0});
    std::vector<double> uvw(xyz.size());
    field.velocity(0.0, xyz, uvw);
    for (size_t i = 0; i < uvw.size() / 3; ++i)
        mu.push_back(uvw[3 * i]), mv.push_back(uvw[3 * i + 1]);
    double vmax = 0;
    for (size_t i = 0; i < u.size(); ++i)
        if (valid[i])
            vmax = std::max(vmax, std::max(std::hypot(u[i], v[i]), std::hypot(mu[i], mv[i])));
    vmax = std::ceil(vmax * 10) / 10;
    {
        Canvas c(1500, 1000);
        c.clear(kWhite);
        c.text(700, 32,
               "RTOFS surface current, " + std::string("2024-10-28T03:00Z") +
                   ", against the vortex field calibrated to it",
               18, kBlack, Anchor::Center);
        panel(c, 110, 80, 450, a.x_m, a.y_m, u, v, valid, vmax, "RTOFS forecast (grey: land)");
        panel(c, 760, 80, 450, a.x_m, a.y_m, mu, mv, valid, vmax, "calibrated vortex field");
        colorbar(c, 1260, 80, 1285,
                 80 + 450 * (a.y_m.back() - a.y_m.front()) / (a.x_m.back() - a.x_m.front()), 0,
                 vmax, "current speed |V| [m/s]");
        char note[400];
        std::snprintf(
            note, sizeof note,
            "mean speed %.3f / %.3f m/s, spread %.3f / %.3f m/s, correlation length %.1f / %.1f km "
            "(RTOFS / vortex); default field before calibration: %.3f m/s, %.2f km",
            target.mean_speed, cal.after.mean_speed, target.std_speed, cal.after.std_speed,
            target.correlation_length_m / 1000, cal.after.correlation_length_m / 1000,
            cal.before.mean_speed, cal.before.correlation_length_m / 1000);
        c.text(110, 975, note, 13, kGrey);
        c.save_png(out_dir + "/currents_rtofs_vs_vortex.png");
    }
    out.push_back({{"file", out_dir + "/currents_rtofs_vs_vortex.png"},
                   {"rtofs", stats_json(target)},
                   {"vortex_before", stats_json(cal.before)},
                   {"vortex_after", stats_json(cal.after)},
                   {"core_scale", cal.core_scale},
                   {"vortices", cal.params.vortices_max},
                   {"velocity_scale", cal.params.velocity_scale}});

    say(show, "2/2 harmonic tide fitted to station s08010, against its later measurements");
    StationRecord r = read_noaa_station_json(data_dir + "/noaa_s08010_adcp.json");
    // Fit on the first 70 % of the record in time, judge on the last 30 %.
    const double t0 = r.unix_s.front(), split = t0 + 0.7 * (r.unix_s.back() - t0), show_days = 4;
    std::vector<double> ft, fu, fv;
    for (size_t i = 0; i < r.unix_s.size() && r.unix_s[i] < split; ++i)
        ft.push_back(r.unix_s[i] - t0), fu.push_back(r.east_m_s[i]), fv.push_back(r.north_m_s[i]);
    const std::vector<std::string> names = {"M2", "S2", "N2",  "K2", "K1", "O1", "P1",
                                            "Q1", "M4", "MS4", "M6", "MF", "MM"};
    HarmonicFit fit = fit_harmonics(ft, fu, fv, names);
    TidalCurrent tide(fit.params);
    double se = 0;
    size_t ne = 0;
    std::vector<double> held;
    for (size_t i = 0; i < r.unix_s.size(); ++i) {
        if (r.unix_s[i] < split) continue;
        double uu, vv;
        tide.at(r.unix_s[i] - t0, uu, vv);
        se += (vv - r.north_m_s[i]) * (vv - r.north_m_s[i]);
        ++ne;
        held.push_back(r.unix_s[i]);
    }
    // Show the 4 held-out days with the most samples.
    double w0 = held.empty() ? split : held.front();
    size_t best = 0;
    for (size_t i = 0, j = 0; i < held.size(); ++i) {
        while (j < held.size() && held[j] < held[i] + show_days * 86400) ++j;
        if (j - i > best) best = j - i, w0 = held[i];
    }
    std::vector<double> mt, mvv, pt, pv;
    for (size_t i = 0; i < r.unix_s.size(); ++i)
        if (r.unix_s[i] >= w0 && r.unix_s[i] <= w0 + show_days * 86400)
            mt.push_back((r.unix_s[i] - w0) / 86400), mvv.push_back(r.north_m_s[i]);
    for (double tt = w0; tt <= w0 + show_days * 86400; tt += 600) {
        double uu, vv;
        tide.at(tt - t0, uu, vv);
        pt.push_back((tt - w0) / 86400);
        pv.push_back(vv);
    }
    const double rms_held = std::sqrt(se / static_cast<double>(std::max<size_t>(ne, 1)));
    {
        Canvas c(1200, 620);
        c.clear(kWhite);
        Axes ax(c, 110, 60, 1160, 520, 0, show_days, -1.6, 1.6);
        ax.line(pt, pv, kBlue, 2.0f);
        ax.crosses(mt, mvv, kOrange, 3.0);
        ax.frame(
            "days from " + format_iso8601_utc(w0).substr(0, 16) +
                " UTC (held-out part of the record)",
            "northward current v [m/s]",
            "NOAA s08010, Southampton Shoal Channel: harmonic tide against later measurements");
        ax.legend({{"13 constituents fitted to the first 70 % of the record", kBlue},
                   {"measured (not used in the fit)", kOrange}});
        char note[200];
        std::snprintf(
            note, sizeof note,
            "RMS error of v on all held-out samples: %.3f m/s; on the fitted samples: %.3f m/s.",
            rms_held, fit.rms_v);
        c.text(110, 600, note, 13, kGrey);
        c.save_png(out_dir + "/currents_tide_vs_station.png");
    }
    out.push_back({{"file", out_dir + "/currents_tide_vs_station.png"},
                   {"fit_rms_v_m_s", fit.rms_v},
                   {"heldout_rms_v_m_s", rms_held},
                   {"heldout_samples", ne}});
    return out;
}

} // namespace undertow::figures
