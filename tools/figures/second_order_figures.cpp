#include "second_order_figures.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "render/figure.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/vehicle_body.hpp"
#include "undertow/waves/waves_config.hpp"

namespace undertow::figures {

using namespace undertow::render;

namespace {

constexpr double kPi = std::numbers::pi;

waves::VehicleBody vehicle(const std::string &config) {
    return waves::build_vehicle(waves::read_waves_config(Config::parse(config)));
}

double largest(const std::vector<std::vector<double>> &series) {
    double m = 0;
    for (const auto &s : series)
        for (double v : s) m = std::max(m, std::fabs(v));
    return m > 0 ? m : 1.0;
}

} // namespace

nlohmann::json second_order_figures(const std::string &bem_dir, const std::string &out_dir,
                                    bool progress) {
    Canvas canvas(1600, 1300);
    canvas.clear(kWhite);
    const Color depth_colour[3] = {kBlue, kOrange, kRed};

    // The REMUS 100, head seas, held at 1, 2 and 3 m.
    if (progress) std::cerr << "undertow-figures: REMUS 100 mean load at 1, 2 and 3 m\n";
    const waves::VehicleBody remus = vehicle("{}");
    std::vector<double> w;
    for (double om = 0.4; om <= 6.0 + 1e-9; om += 0.1) w.push_back(om);
    std::vector<std::vector<double>> heave(3), pitch(3);
    nlohmann::json remus_json = nlohmann::json::array();
    for (int d = 0; d < 3; ++d) {
        const auto solver = remus.model->mean_wave_load(d + 1.0);
        for (double om : w) {
            const waves::Vector6d m = solver->held(om, {kPi}).front();
            heave[static_cast<size_t>(d)].push_back(m[2]);
            pitch[static_cast<size_t>(d)].push_back(m[4]);
        }
        const auto &h = heave[static_cast<size_t>(d)];
        const size_t peak = static_cast<size_t>(std::max_element(h.begin(), h.end()) - h.begin());
        remus_json.push_back(
            {{"submergence_m", d + 1.0}, {"peak_heave_N_m2", h[peak]}, {"at_omega", w[peak]}});
    }
    const double hmax = 1.1 * largest(heave), pmax = 1.1 * largest(pitch);
    Axes h_axes(canvas, 110, 110, 760, 560, 0, 6, 0, hmax);
    Axes p_axes(canvas, 900, 110, 1550, 560, 0, 6, -pmax, pmax);
    for (int d = 0; d < 3; ++d) {
        h_axes.line(w, heave[static_cast<size_t>(d)], depth_colour[d], 2.5f);
        p_axes.line(w, pitch[static_cast<size_t>(d)], depth_colour[d], 2.5f);
    }
    h_axes.frame("wave frequency omega [rad/s]", "mean heave force [N per m^2 of amplitude]",
                 "REMUS 100 held in head seas: mean heave force (up)");
    p_axes.frame("wave frequency omega [rad/s]", "mean pitch moment [N m per m^2]",
                 "REMUS 100 held in head seas: mean pitch moment (nose down +)");
    h_axes.legend({{"origin 1 m down", depth_colour[0], Mark::Line},
                   {"2 m", depth_colour[1], Mark::Line},
                   {"3 m", depth_colour[2], Mark::Line}});

    // The sphere of the near-surface BEM file, against the small-body limit.
    const nlohmann::json ref = nlohmann::json::parse(
        read_regular_file(bem_dir + "/reference_near_surface.json", "BEM reference"));
    const nlohmann::json &c = ref["cases"]["sphere_d0.8"];
    const std::string mesh = bem_dir + "/" + c["undertow_mesh"].get<std::string>();
    if (progress) std::cerr << "undertow-figures: the sphere 5 m and 0.8 m down\n";
    const waves::VehicleBody sphere = vehicle(R"({"mesh": ")" + mesh + R"("})");
    const waves::VehicleBody unbounded =
        vehicle(R"({"mesh": ")" + mesh + R"(", "free_surface_3d": "off"})");
    const double a = 0.5, g = 9.81, rho = 1025;
    auto limit = [&](double k, double f) {
        return 2 * kPi * rho * g * a * a * a * k * k * std::exp(-2 * k * f);
    };
    std::vector<double> ka, deep_lagally, deep_pressure, near_fs, near_unbounded;
    for (double x = 0.05; x <= 2.0 + 1e-9; x += 0.05) ka.push_back(x);
    const auto deep = sphere.model->mean_wave_load(5.0), near = sphere.model->mean_wave_load(0.8),
               near_u = unbounded.model->mean_wave_load(0.8);
    double worst_deep = 0;
    for (double x : ka) {
        const double k = x / a, om = std::sqrt(g * k);
        deep_lagally.push_back(deep->held(om, {0.0}).front()[2] / limit(k, 5.0));
        deep_pressure.push_back(deep->held_by_pressure(om, {0.0}).front()[2] / limit(k, 5.0));
        near_fs.push_back(near->held(om, {0.0}).front()[2] / limit(k, 0.8));
        near_unbounded.push_back(near_u->held(om, {0.0}).front()[2] / limit(k, 0.8));
        if (x <= 0.1 + 1e-9) worst_deep = std::max(worst_deep, std::fabs(deep_lagally.back() - 1));
    }
    const double top = 1.1 * largest({deep_lagally, deep_pressure, near_fs, near_unbounded});
    Axes s_axes(canvas, 110, 700, 1550, 1180, 0, 2, 0, top);
    s_axes.line(ka, std::vector<double>(ka.size(), 1.0), kGrey, 1.5f);
    s_axes.line(ka, deep_lagally, kBlue, 2.5f);
    s_axes.crosses(ka, deep_pressure, kBlue, 6.0);
    s_axes.line(ka, near_fs, kRed, 2.5f);
    s_axes.line(ka, near_unbounded, kOrange, 2.0f);
    s_axes.frame("ka (wave number times the sphere's radius 0.5 m)",
                 "mean heave force / 2 pi rho g a^3 k^2 e^(-2kf)",
                 "sphere r 0.5 m held: mean heave force over the small-body limit");
    s_axes.legend({{"centre 5 m down (Lagally)", kBlue, Mark::Line},
                   {"centre 5 m down, pressure on the hull", kBlue, Mark::Cross},
                   {"centre 0.8 m down, free surface in the scattered flow", kRed, Mark::Line},
                   {"centre 0.8 m down, unbounded scattered flow", kOrange, Mark::Line},
                   {"the limit", kGrey, Mark::Line}});
    canvas.text(110, 1260,
                "Per square metre of wave amplitude, the body held still, zero speed; the sphere "
                "is the BEM file's sphere_r05.stl.",
                14, kGrey);
    const std::string file = out_dir + "/waves_mean_load.png";
    canvas.save_png(file);
    return nlohmann::json::array(
        {{{"file", file},
          {"remus", remus_json},
          {"sphere_5m_worst_error_ka_to_0.1", worst_deep},
          {"sphere_0.8m_over_limit_at_ka_0.2", near_fs[3]},
          {"sphere_0.8m_unbounded_over_limit_at_ka_0.2", near_unbounded[3]}}});
}

} // namespace undertow::figures
