#include "bem_figures.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <iostream>
#include <numbers>

#include "render/figure.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/vehicle_body.hpp"
#include "undertow/waves/waves_config.hpp"

namespace undertow::figures {

using namespace undertow::render;

namespace {

using cplx = std::complex<double>;
constexpr double kDeg = std::numbers::pi / 180;
const char *kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

cplx z(const nlohmann::json &v) { return {v[0].get<double>(), v[1].get<double>()}; }

waves::VehicleBody body_for(const nlohmann::json &c, const std::string &bem_dir, bool corrected,
                            const char *free_surface = "auto") {
    Config cfg = Config::parse(std::string(R"({"free_surface_3d": ")") + free_surface + "\"}");
    waves::WavesSetup s = waves::read_waves_config(cfg);
    const std::string mesh = c["undertow_mesh"].get<std::string>();
    s.mesh = mesh.rfind("builtin:", 0) == 0 ? mesh : bem_dir + "/" + mesh;
    s.water.density = c["rho"].get<double>();
    s.water.gravity = c["g"].get<double>();
    if (c.contains("water_depth_m") && c["water_depth_m"].is_number())
        s.water.depth = c["water_depth_m"].get<double>();
    s.options.corrections_3d = corrected;
    return waves::build_vehicle(s);
}

// One near-surface case's figure: the added mass and damping of the modes
// drawn against ω, the free-surface solution and the unbounded one against
// the BEM.
struct NearSurfacePlot {
    const char *name, *file, *added_title, *damping_title;
    std::vector<int> modes; // 0 surge, 2 heave
    double a_low, a_high, b_high;
};

nlohmann::json near_surface_figure(const nlohmann::json &ref, const NearSurfacePlot &plot,
                                   const std::string &bem_dir, const std::string &out_dir,
                                   bool progress) {
    const nlohmann::json &c = ref["cases"][plot.name];
    if (progress)
        std::cerr << "undertow-figures: " << plot.name << ": with and without the free surface\n";
    const waves::VehicleBody fs = body_for(c, bem_dir, true, "on"),
                             unbounded = body_for(c, bem_dir, true, "off");
    const double sub = c["submergence_m"].get<double>();
    const size_t n_modes = plot.modes.size();
    std::vector<double> w;
    std::vector<std::vector<double>> a(n_modes), b(n_modes), au(n_modes), bu(n_modes);
    for (double om = 0.3; om <= 7.0 + 1e-9; om += 0.05) {
        const waves::WaveCondition cond{om, 0.0, 0.0, sub};
        const waves::Radiation r = fs.model->radiation(cond), u = unbounded.model->radiation(cond);
        w.push_back(om);
        for (size_t m = 0; m < n_modes; ++m) {
            const int j = plot.modes[m];
            a[m].push_back(r.added_mass(j, j)), b[m].push_back(r.damping(j, j));
            au[m].push_back(u.added_mass(j, j)), bu[m].push_back(u.damping(j, j));
        }
    }
    std::vector<double> wb;
    std::vector<std::vector<double>> ab(n_modes), bb(n_modes);
    double worst_a = 0;
    for (const auto &r : c["radiation"]) {
        const double om = r["omega"].get<double>();
        wb.push_back(om);
        const waves::Radiation ours = fs.model->radiation({om, 0.0, 0.0, sub});
        for (size_t m = 0; m < n_modes; ++m) {
            const int j = plot.modes[m];
            ab[m].push_back(r["added_mass"][j][j].get<double>());
            bb[m].push_back(r["damping"][j][j].get<double>());
            worst_a = std::max(worst_a, std::fabs(ours.added_mass(j, j) / ab[m].back() - 1));
        }
    }
    Canvas canvas(1600, 760);
    canvas.clear(kWhite);
    Axes added(canvas, 110, 110, 760, 650, 0, 7, plot.a_low, plot.a_high);
    Axes damping(canvas, 900, 110, 1550, 650, 0, 7, 0, plot.b_high);
    added.x_ticks_at(wb);
    damping.x_ticks_at(wb);
    const Color colours[2] = {kBlue, kOrange};
    std::vector<LegendEntry> legend;
    for (size_t m = 0; m < n_modes; ++m) {
        const int j = plot.modes[m];
        added.line(w, a[m], colours[m], 2.5f), added.line(w, au[m], kGrey, 1.5f);
        added.crosses(wb, ab[m], colours[m], 7.0);
        damping.line(w, b[m], colours[m], 2.5f), damping.line(w, bu[m], kGrey, 1.5f);
        damping.crosses(wb, bb[m], colours[m], 7.0);
        const std::string id = std::to_string(j + 1) + std::to_string(j + 1);
        legend.push_back({std::string(kModes[j]) + " A" + id + ", B" + id, colours[m], Mark::Line});
    }
    legend.push_back({"BEM (Capytaine)", kBlack, Mark::Cross});
    legend.push_back({"no free surface (unbounded potentials)", kGrey, Mark::Line});
    added.frame("wave frequency omega [rad/s]", "added mass [kg]", plot.added_title);
    damping.frame("wave frequency omega [rad/s]", "wave damping [kg/s]", plot.damping_title);
    added.legend(legend);
    canvas.text(110, 735,
                "lines: Undertow's 3-D solution with the free surface, and in finite depth the "
                "floor (free_surface_3d on); grey: the same without them; crosses: the BEM.",
                14, kGrey);
    const std::string file = out_dir + "/" + plot.file;
    canvas.save_png(file);
    return {{"file", file}, {"case", plot.name}, {"worst_added_mass_error_at_bem_points", worst_a}};
}

} // namespace

nlohmann::json bem_figures(const std::string &bem_dir, const std::string &out_dir, bool progress) {
    const nlohmann::json ref =
        nlohmann::json::parse(read_regular_file(bem_dir + "/reference.json", "BEM reference"));
    const std::vector<double> headings = ref["about"]["headings_deg"].get<std::vector<double>>();
    const Color colours[5] = {kBlue, kOrange, kRed, {0.2f, 0.6f, 0.3f, 1}, {0.5f, 0.3f, 0.7f, 1}};
    nlohmann::json out = nlohmann::json::array();
    for (const char *name : {"remus_d2", "spheroid_d1"}) {
        const nlohmann::json &c = ref["cases"][name];
        if (progress) std::cerr << "undertow-figures: " << name << ": 3-D and strips-only models\n";
        const waves::VehicleBody v3 = body_for(c, bem_dir, true), v2 = body_for(c, bem_dir, false);
        const double sub = c["submergence_m"].get<double>();
        Canvas canvas(1600, 1540);
        canvas.clear(kWhite);
        const int modes[4] = {2, 1, 4, 5};
        double worst = 0;
        for (int m = 0; m < 4; ++m) {
            const int j = modes[m];
            double largest = 0;
            for (const auto &p : c["points"])
                largest =
                    std::max(largest, std::abs(z(p["froude_krylov"][j]) + z(p["diffraction"][j])));
            const double top = 100 + 360 * m; // room above for the legend's rows
            Axes ratio(canvas, 110, top, 760, top + 270, 0, 6.5, 0.8, 1.2);
            Axes phase(canvas, 900, top, 1550, top + 270, 0, 6.5, -12, 12);
            std::vector<double> nodes;
            for (const auto &p : c["points"]) nodes.push_back(p["omega"].get<double>());
            std::sort(nodes.begin(), nodes.end());
            nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
            ratio.x_ticks_at(nodes);
            phase.x_ticks_at(nodes);
            for (size_t h = 0; h < headings.size(); ++h) {
                std::vector<double> w, r3, p3, r2, p2;
                for (const auto &p : c["points"]) {
                    if (p["heading_deg"].get<double>() != headings[h]) continue;
                    const cplx bem = z(p["froude_krylov"][j]) + z(p["diffraction"][j]);
                    // Loads under a thousandth of the largest are zero by
                    // symmetry (sway in head seas): no ratio to draw.
                    if (std::abs(bem) < 1e-3 * largest) continue;
                    const double om = p["omega"].get<double>();
                    const waves::WaveCondition cond{om, headings[h] * kDeg, 0.0, sub};
                    const cplx a = v3.model->transfer(cond).total[j];
                    const cplx b = v2.model->transfer(cond).total[j];
                    w.push_back(om);
                    r3.push_back(std::abs(a) / std::abs(bem));
                    p3.push_back(std::arg(a / bem) / kDeg);
                    r2.push_back(std::abs(b) / std::abs(bem));
                    p2.push_back(std::arg(b / bem) / kDeg);
                    if (std::abs(bem) >= 0.2 * largest)
                        worst = std::max(worst, std::fabs(r3.back() - 1));
                }
                ratio.line(w, r3, colours[h], 2.0f);
                ratio.crosses(w, r2, colours[h], 5.0);
                phase.line(w, p3, colours[h], 2.0f);
                phase.crosses(w, p2, colours[h], 5.0);
            }
            ratio.frame("wave frequency omega [rad/s]",
                        std::string("|Undertow| / |BEM|, ") + kModes[j],
                        std::string(name) + ": total " + kModes[j] + " load");
            phase.frame("wave frequency omega [rad/s]",
                        std::string("phase error [deg], ") + kModes[j],
                        std::string(name) + ": total " + kModes[j] + " phase, Undertow - BEM");
            if (m == 0) {
                std::vector<LegendEntry> legend;
                for (size_t h = 0; h < headings.size(); ++h)
                    legend.push_back(
                        {"heading " + std::to_string(static_cast<int>(headings[h])) + " deg",
                         colours[h]});
                legend.push_back({"with the 3-D corrections", kBlack, Mark::Line});
                legend.push_back({"strips alone", kBlack, Mark::Cross});
                ratio.legend(legend);
            }
        }
        canvas.text(110, 1515,
                    "lines: strip theory with the 3-D corrections (default); crosses: strip theory "
                    "alone (corrections none). Values off the plot are clipped.",
                    14, kGrey);
        const std::string file = out_dir + "/waves_against_bem_" + name + ".png";
        canvas.save_png(file);
        out.push_back({{"file", file}, {"case", name}, {"worst_ratio_error_large_loads", worst}});
    }
    const nlohmann::json near = nlohmann::json::parse(
        read_regular_file(bem_dir + "/reference_near_surface.json", "BEM reference"));
    out.push_back(near_surface_figure(near,
                                      {"sphere_d0.8",
                                       "waves_free_surface_sphere.png",
                                       "sphere r 0.5 m, top 0.3 m under: added mass",
                                       "the same sphere: wave damping",
                                       {2, 0},
                                       150,
                                       350,
                                       500},
                                      bem_dir, out_dir, progress));
    // In finite depth the floor is in the solution too: heave alone, whose
    // added mass moves by a percent over ω.
    out.push_back(near_surface_figure(near,
                                      {"remus_d1_h2.5",
                                       "waves_finite_depth_remus.png",
                                       "REMUS hull 1 m down in 2.5 m of water: heave added mass",
                                       "the same hull: heave wave damping",
                                       {2},
                                       29.5,
                                       30.3,
                                       1.3},
                                      bem_dir, out_dir, progress));
    return out;
}

} // namespace undertow::figures
