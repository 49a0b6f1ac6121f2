#include "vortex_figures.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "host/drifter.hpp"
#include "render/figure.hpp"
#include "undertow/vortex/vortex_config.hpp"
#include "undertow/vortex/vortex_field.hpp"

namespace undertow::figures {

namespace {

using namespace undertow::render;
using undertow::vortex::VortexField;
using undertow::vortex::VortexFieldParams;

VortexFieldParams params_from(const std::string &json) {
    Config c = Config::parse(json);
    VortexFieldParams p = vortex::read_vortex_config(c);
    c.check_all_keys_used();
    return p;
}

void progress(bool on, const std::string &s) {
    if (on) std::cerr << "undertow-figures: " << s << std::endl;
}

struct Grid {
    int n;
    std::vector<double> speed, u, v;
};

Grid sample(const VortexField &f, double t, double z, double x0, double x1, double y0, double y1,
            int n) {
    std::vector<double> xyz;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            xyz.push_back(x0 + (x1 - x0) * (i + 0.5) / n);
            xyz.push_back(y0 + (y1 - y0) * (j + 0.5) / n);
            xyz.push_back(z);
        }
    std::vector<double> uvw(xyz.size());
    f.velocity(t, xyz, uvw);
    Grid g{n, {}, {}, {}};
    for (size_t k = 0; k < uvw.size() / 3; ++k) {
        g.u.push_back(uvw[3 * k]);
        g.v.push_back(uvw[3 * k + 1]);
        g.speed.push_back(std::hypot(uvw[3 * k], uvw[3 * k + 1]));
    }
    return g;
}

double max_of(const std::vector<double> &v) {
    double m = 0;
    for (double x : v) m = std::max(m, x);
    return m;
}

void centres(Axes &ax, const VortexField &f, int layer, double t) {
    std::vector<double> xs, ys;
    for (const auto &v : f.vortices_at(layer, t)) {
        xs.push_back(v.x);
        ys.push_back(v.y);
    }
    ax.crosses(xs, ys, kRed, 4.5);
}

nlohmann::json field_surface(const VortexFieldParams &p, const std::string &path) {
    VortexField f(p);
    const auto [x0, x1, y0, y1] = p.domain_m;
    Grid g = sample(f, 0.0, 0.0, x0, x1, y0, y1, 200);
    Grid a = sample(f, 0.0, 0.0, x0, x1, y0, y1, 28);
    const double vmax = std::ceil(max_of(g.speed) * 20) / 20;
    Canvas c(1000, 880);
    c.clear(kWhite);
    Axes ax(c, 120, 60, 820, 760, x0, x1, y0, y1);
    ax.heatmap(200, 200, g.speed, 0.0, vmax);
    std::vector<double> ax_x, ax_y;
    for (int j = 0; j < 28; ++j)
        for (int i = 0; i < 28; ++i) {
            ax_x.push_back(x0 + (x1 - x0) * (i + 0.5) / 28);
            ax_y.push_back(y0 + (y1 - y0) * (j + 0.5) / 28);
        }
    const double arrow_scale = 0.8 * (x1 - x0) / 28 / std::max(1e-9, max_of(a.speed));
    ax.arrows(ax_x, ax_y, a.u, a.v, arrow_scale, kWhite);
    const auto ref = nice_ticks(0, max_of(a.speed), 3);
    const double ref_speed = ref.size() > 1 ? ref[1] : max_of(a.speed);
    ax.reference_arrow(ref_speed, arrow_scale, tick_label(ref_speed, ref_speed / 10) + " m/s",
                       kBlack);
    centres(ax, f, 0, 0.0);
    ax.frame("x (east) [m]", "y (north) [m]",
             "Current at the surface, t = 0 s, seed " + std::to_string(p.seed) + ", " +
                 std::to_string(f.vortex_count()) + " vortices (red crosses)");
    colorbar(c, 850, 60, 875, 760, 0.0, vmax, "current speed |V| [m/s]");
    c.text(120, 845,
           "Arrows: direction and relative speed. Lamb-Oseen vortices, random sense of rotation.",
           13, kGrey);
    c.save_png(path);
    double mean = 0;
    for (double s : g.speed) mean += s;
    return {{"file", path},
            {"mean_speed_m_s", mean / static_cast<double>(g.speed.size())},
            {"max_speed_m_s", max_of(g.speed)}};
}

nlohmann::json layers_depth(VortexFieldParams p, const std::string &path) {
    VortexField f(p);
    const auto [x0, x1, y0, y1] = p.domain_m;
    const double spacing = p.layer_spacing_m;
    const double max_depth = spacing * (p.layers - 1);
    std::vector<double> depths;
    for (int k = 0; k < 6; ++k) depths.push_back(std::round(max_depth * k / 5 / spacing) * spacing);
    std::vector<Grid> grids;
    double vmax = 0;
    for (double d : depths) {
        grids.push_back(sample(f, 0.0, -d, x0, x1, y0, y1, 120));
        vmax = std::max(vmax, max_of(grids.back().speed));
    }
    vmax = std::ceil(vmax * 20) / 20;
    Canvas c(1560, 1060);
    c.clear(kWhite);
    c.text(730, 34,
           "Layers with depth: each is the one above plus random offsets, small above " +
               std::to_string(static_cast<int>(p.depth.transition_depth_m)) + " m, larger below",
           18, kBlack, Anchor::Center);
    for (int k = 0; k < 6; ++k) {
        const double px0 = 110 + (k % 3) * 460.0, py0 = 90 + (k / 3) * 480.0;
        Axes ax(c, px0, py0, px0 + 360, py0 + 360, x0, x1, y0, y1);
        ax.heatmap(120, 120, grids[static_cast<size_t>(k)].speed, 0.0, vmax);
        centres(ax, f, static_cast<int>(std::lround(depths[static_cast<size_t>(k)] / spacing)),
                0.0);
        ax.frame("x (east) [m]", "y (north) [m]",
                 "depth " + std::to_string(static_cast<int>(depths[static_cast<size_t>(k)])) +
                     " m");
    }
    colorbar(c, 1440, 90, 1465, 930, 0.0, vmax, "current speed |V| [m/s]");
    c.text(110, 1040,
           "Red crosses: vortex centres of that layer. Profile \"study\": 1000 m square, velocity "
           "x 2.",
           13, kGrey);
    c.save_png(path);
    return {{"file", path}, {"depths_m", depths}};
}

nlohmann::json speed_modes(VortexFieldParams p, const std::string &path) {
    p.time.mode = vortex::TimeMode::Step;
    VortexField step(p);
    p.time.mode = vortex::TimeMode::Smooth;
    VortexField smooth(p);
    const double pt[3] = {100.0, 50.0, -5.0};
    std::vector<double> ts, s_step, s_smooth;
    double biggest_jump = 0, prev = NAN;
    for (int i = 0; i <= 1200; ++i) {
        const double t = i;
        double u[3];
        step.velocity(t, pt, u);
        s_step.push_back(std::hypot(u[0], u[1]));
        smooth.velocity(t, pt, u);
        s_smooth.push_back(std::hypot(u[0], u[1]));
        ts.push_back(t);
        if (std::isfinite(prev))
            biggest_jump = std::max(biggest_jump, std::fabs(s_step.back() - prev));
        prev = s_step.back();
    }
    double lo = 1e9, hi = 0;
    for (double s : s_step) lo = std::min(lo, s), hi = std::max(hi, s);
    for (double s : s_smooth) lo = std::min(lo, s), hi = std::max(hi, s);
    const double pad = 0.1 * (hi - lo) + 1e-3;
    Canvas c(1100, 620);
    c.clear(kWhite);
    Axes ax(c, 110, 60, 1060, 520, 0, 1200, std::max(0.0, lo - pad), hi + pad);
    ax.line(ts, s_step, kOrange, 2.0f);
    ax.line(ts, s_smooth, kBlue, 2.0f);
    ax.frame("time t [s]", "current speed |V| [m/s]",
             "Speed at (100 m, 50 m, -5 m) over 20 minutes, change period " +
                 std::to_string(static_cast<int>(p.time.change_period_s)) + " s");
    ax.legend({{"step (the source report's nudges)", kOrange}, {"smooth (default)", kBlue}});
    char note[160];
    std::snprintf(note, sizeof note, "Largest jump in step mode: %.4f m/s. Smooth mode: no jumps.",
                  biggest_jump);
    c.text(110, 600, note, 13, kGrey);
    c.save_png(path);
    return {{"file", path}, {"step_largest_jump_m_s", biggest_jump}};
}

nlohmann::json drifter(VortexFieldParams p, const std::string &path) {
    p.layers = 1;
    VortexField f(p);
    const auto vs = f.vortices_at(0, 0.0);
    VelocityFn V = [&](const Vec3 &x, double) {
        double u[3];
        f.velocity(0.0, std::span<const double>(x.data(), 3), u);
        return Vec3{u[0], u[1], u[2]};
    };
    // The vortex least disturbed by its neighbours: its own peak speed
    // against the speed the others induce at its centre.
    const vortex::Vortex *best = &vs[0];
    double best_score = 0;
    for (const auto &v : vs) {
        const Vec3 at = V({v.x, v.y, 0.0}, 0.0);
        const double score =
            0.64 * v.strength / (2 * M_PI * v.core) / (1e-6 + std::hypot(at[0], at[1]));
        if (score > best_score) best_score = score, best = &v;
    }
    const double dt = 5.0,
                 T = 3 * 2 * M_PI * 0.5 * best->core /
                     std::max(1e-6, std::hypot(V({best->x + 0.5 * best->core, best->y, 0}, 0)[0],
                                               V({best->x + 0.5 * best->core, best->y, 0}, 0)[1]));
    Vec3 a{best->x + 0.5 * best->core, best->y, 0.0}, b = a;
    std::vector<double> ax_, ay_, bx_, by_;
    for (double t = 0; t <= T; t += dt) {
        ax_.push_back(a[0]);
        ay_.push_back(a[1]);
        bx_.push_back(b[0]);
        by_.push_back(b[1]);
        a = rk4_step(V, a, t, dt);
        b = euler_step(V, b, t, dt);
    }
    const double half = 2.2 * best->core;
    Grid g =
        sample(f, 0.0, 0.0, best->x - half, best->x + half, best->y - half, best->y + half, 160);
    const double vmax = std::ceil(max_of(g.speed) * 20) / 20;
    Canvas c(1000, 880);
    c.clear(kWhite);
    Axes ax(c, 120, 60, 820, 760, best->x - half, best->x + half, best->y - half, best->y + half);
    ax.heatmap(160, 160, g.speed, 0.0, vmax);
    ax.line(bx_, by_, kOrange, 2.2f);
    ax.line(ax_, ay_, kWhite, 2.6f);
    ax.crosses({best->x}, {best->y}, kRed, 6);
    ax.frame("x (east) [m]", "y (north) [m]",
             "Massless drifter, frozen field of seed " + std::to_string(p.seed) +
                 ", dt = 5 s, three orbits");
    ax.legend({{"RK4", kWhite}, {"forward Euler (the source report's)", kOrange}});
    colorbar(c, 850, 60, 875, 760, 0.0, vmax, "current speed |V| [m/s]");
    // Drift per orbit: successive crossings of the starting ray y = y0, x > x_centre.
    auto drift = [&](const std::vector<double> &xs, const std::vector<double> &ys) {
        std::vector<double> hits;
        for (size_t i = 1; i < xs.size(); ++i)
            if (xs[i] > best->x && (ys[i - 1] - best->y) * (ys[i] - best->y) < 0 &&
                (ys[i] - ys[i - 1]) * best->sign > 0) {
                const double frac = (best->y - ys[i - 1]) / (ys[i] - ys[i - 1]);
                hits.push_back(xs[i - 1] + frac * (xs[i] - xs[i - 1]));
            }
        hits.insert(hits.begin(), xs.front());
        return hits.size() > 1 ? (hits.back() - hits.front()) / static_cast<double>(hits.size() - 1)
                               : NAN;
    };
    const double d_rk4 = drift(ax_, ay_), d_eu = drift(bx_, by_);
    char note[200];
    std::snprintf(note, sizeof note,
                  "Outward drift per orbit on the starting ray: RK4 %.2g m, Euler %.2f m. Red "
                  "cross: vortex centre.",
                  d_rk4, d_eu);
    c.text(120, 845, note, 13, kGrey);
    c.save_png(path);
    return {{"file", path},
            {"start_radius_m", 0.5 * best->core},
            {"rk4_drift_per_orbit_m", d_rk4},
            {"euler_drift_per_orbit_m", d_eu}};
}

} // namespace

nlohmann::json vortex_figures(const std::string &config_json, const std::string &out_dir,
                              bool show) {
    VortexFieldParams p = params_from(config_json);
    nlohmann::json out = nlohmann::json::array();
    progress(show, "1/4 surface field");
    out.push_back(field_surface(p, out_dir + "/vortex_field_surface.png"));
    progress(show, "2/4 layers to 1000 m (profile \"study\")");
    VortexFieldParams study = params_from(R"({"profile": "study"})");
    study.seed = p.seed;
    out.push_back(layers_depth(study, out_dir + "/vortex_layers_depth.png"));
    progress(show, "3/4 speed over 20 minutes, step against smooth");
    out.push_back(speed_modes(p, out_dir + "/vortex_speed_step_vs_smooth.png"));
    progress(show, "4/4 drifter, RK4 against Euler");
    out.push_back(drifter(p, out_dir + "/vortex_drifter.png"));
    return out;
}

} // namespace undertow::figures
