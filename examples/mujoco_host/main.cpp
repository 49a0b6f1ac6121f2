// undertow-mujoco-host: a REMUS 100 in MuJoCo 2.2 driven by Undertow's
// currents and wave loads, headless. Runs the seed's trajectory tests and
// writes their figures. A demonstration and an integration test of the ABI
// inside a real physics engine, not a replacement for Gazebo.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "host/drifter.hpp"
#include "mujoco_host.hpp"
#include "render/figure.hpp"

namespace {

using namespace undertow::mujoco_host;
using namespace undertow::render;
namespace fs = std::filesystem;

const char *kUsage =
    R"(usage: undertow-mujoco-host --mesh STL [--out DIR] [--minutes M] [--json] [--quiet]

A REMUS 100 (MJCF generated from the mesh) in MuJoCo, with buoyancy and
Fossen-style damping on the velocity relative to Undertow's current, and
Undertow's wave wrench, applied through xfrc_applied each step. Runs:
  drift    the vehicle and a massless drifter from the same start at the surface
  rise     a buoyant vehicle released at -40 m rising through the vortex layers
  speed    current speed seen by a drifting vehicle, step against smooth evolution
  waves    heave and pitch held at 3 m under a regular wave, with and without radiation
  second   held at 1.5 m under a regular 0.5 m wave with the second-order load on and
           off: the depth controller's mean extra force against env_wave_mean_load,
           and with the controller off the vehicle rising
and writes a PNG for each into DIR (default mujoco-figures).
  --minutes M   length of the drift and speed runs, 1-600 (default 20)
  --json        results as one JSON object on stdout
Exit status: 0 all checks held, 1 a check failed or a run could not be made, 2 bad usage.
)";

const std::string kVortex =
    R"({"seed": 4, "vortices_per_layer": 80, "layers": 10, "layer_spacing_m": 10,
  "domain_m": [-1000, 1000, -1000, 1000], "velocity_scale": 2.0, "time_evolution": "EVOLUTION", "change_period_s": 60})";

std::string vortex(const std::string &evolution) {
    std::string s = kVortex;
    s.replace(s.find("EVOLUTION"), 9, evolution);
    return s;
}

std::string fmt(double v, const char *f = "%.3g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

struct Run {
    std::vector<double> t, x, y, z, speed, pitch;
};

// A depth hold for "at the surface": a vertical spring and damper on the
// body origin, nothing else held.
ExtraLoad depth_hold(double z0, double mass) {
    return [z0, mass](size_t, const BodyKinematics &k) {
        const double w = 2 * std::numbers::pi / 20.0; // 20 s period
        const Eigen::Vector3d v = k.orientation.toRotationMatrix() * k.velocity;
        return std::array<double, 6>{
            0, 0, -mass * w * w * (k.position.z() - z0) - 2 * mass * w * v.z(), 0, 0, 0};
    };
}

nlohmann::json drift(const std::string &mesh, const std::string &out, double minutes, bool &ok,
                     bool quiet) {
    HostOptions o;
    o.currents_plugin = "vortex";
    o.currents_config = vortex("smooth");
    o.starts = {{0, 0, -0.5}};
    o.mesh_path = mesh;
    o.mjcf_out = out + "/remus100.xml";
    MujocoHost h(o);
    const double M = h.params().mass + h.folded().translational;
    auto hold = depth_hold(-0.5, M);
    Run veh, drf;
    undertow::Vec3 p{0, 0, -0.5};
    auto V = [&](const undertow::Vec3 &x, double t) {
        const auto u = h.current(t, {Eigen::Vector3d(x[0], x[1], x[2])})[0];
        return undertow::Vec3{u.x(), u.y(), 0.0};
    };
    const int steps = static_cast<int>(minutes * 60 / h.dt());
    for (int s = 0; s <= steps; ++s) {
        if (s % 100 == 0) {
            const auto k = h.kinematics(0);
            veh.t.push_back(h.time()), veh.x.push_back(k.position.x()),
                veh.y.push_back(k.position.y());
            drf.x.push_back(p[0]), drf.y.push_back(p[1]);
            p = undertow::rk4_step(V, p, h.time(), 1.0); // the drifter steps 1 s
        }
        if (s < steps) h.step(hold);
        if (!quiet && s % (steps / 4) == 0)
            std::cerr << "undertow-mujoco-host: drift " << s * 100 / steps << " %\n";
    }
    double path = 0;
    for (size_t i = 1; i < drf.x.size(); ++i)
        path += std::hypot(drf.x[i] - drf.x[i - 1], drf.y[i] - drf.y[i - 1]);
    const double sep = std::hypot(veh.x.back() - drf.x.back(), veh.y.back() - drf.y.back());
    // The vehicle is carried by the water but is no particle: along its axis
    // its drag is a hundredth of its side drag (Prestero: X_u|u| 1.62 against
    // Y_v|v| 131 kg/m), so it slides as the flow turns. It must still go where
    // the water goes: separation under a third of the drifter's path.
    const bool held = path > 10 && sep < 0.33 * path;
    ok = ok && held;

    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (size_t i = 0; i < veh.x.size(); ++i) {
        x0 = std::min({x0, veh.x[i], drf.x[i]}), x1 = std::max({x1, veh.x[i], drf.x[i]});
        y0 = std::min({y0, veh.y[i], drf.y[i]}), y1 = std::max({y1, veh.y[i], drf.y[i]});
    }
    const double pad = 0.15 * std::max(x1 - x0, y1 - y0) + 5;
    const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2,
                 half = std::max(x1 - x0, y1 - y0) / 2 + pad;
    Canvas c(1000, 900);
    c.clear(kWhite);
    Axes ax(c, 110, 60, 830, 780, cx - half, cx + half, cy - half, cy + half);
    const int n = 120;
    std::vector<Eigen::Vector3d> pts;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            pts.push_back(
                {cx - half + (i + 0.5) * 2 * half / n, cy - half + (j + 0.5) * 2 * half / n, -0.5});
    const auto u = h.current(0.0, pts);
    std::vector<double> sp;
    double vmax = 0;
    for (const auto &v : u)
        sp.push_back(std::hypot(v.x(), v.y())), vmax = std::max(vmax, sp.back());
    ax.heatmap(n, n, sp, 0, vmax);
    ax.line(drf.x, drf.y, kWhite, 3.0f);
    ax.line(veh.x, veh.y, kRed, 2.0f);
    ax.legend({{"massless drifter (RK4)", kWhite}, {"REMUS 100 in MuJoCo", kRed}});
    ax.frame("x (east) [m]", "y (north) [m]",
             "drift at 0.5 m depth for " + fmt(minutes) + " min: separation " + fmt(sep) +
                 " m of " + fmt(path) + " m");
    colorbar(c, 860, 60, 890, 780, 0, vmax, "current speed at t = 0 [m/s]");
    c.save_png(out + "/mujoco_drift.png");
    return {{"drifter_path_m", path},
            {"final_separation_m", sep},
            {"check", held},
            {"figure", out + "/mujoco_drift.png"}};
}

nlohmann::json rise(const std::string &mesh, const std::string &out, bool &ok, bool quiet) {
    HostOptions o;
    o.currents_plugin = "vortex";
    o.currents_config = vortex("smooth");
    o.starts = {{100, -50, -40}};
    o.mesh_path = mesh;
    o.mjcf_out = out + "/remus100.xml";
    MujocoHost h(o);
    Run r;
    // A kink is a jump in horizontal acceleration where the path crosses a
    // layer (every 10 m): compare the largest within 1 m of a layer with the
    // largest elsewhere, after the first 10 s of spin-up.
    double near_layer = 0, elsewhere = 0;
    Eigen::Vector2d last_v(0, 0);
    bool surfaced = false;
    for (int s = 0; s < 60000 && !surfaced; ++s) {
        h.step();
        const auto k = h.kinematics(0);
        const Eigen::Vector3d vw = k.orientation.toRotationMatrix() * k.velocity;
        const Eigen::Vector2d vh(vw.x(), vw.y());
        const double acc = (vh - last_v).norm() / h.dt();
        last_v = vh;
        if (h.time() > 10) {
            const double to_layer =
                std::fabs(k.position.z() - 10 * std::round(k.position.z() / 10));
            (to_layer < 1.0 ? near_layer : elsewhere) =
                std::max(to_layer < 1.0 ? near_layer : elsewhere, acc);
        }
        if (s % 20 == 0)
            r.t.push_back(h.time()), r.x.push_back(k.position.x()), r.y.push_back(k.position.y()),
                r.z.push_back(k.position.z());
        surfaced = k.position.z() > -1.0;
    }
    if (!quiet) std::cerr << "undertow-mujoco-host: rise done at t = " << h.time() << " s\n";
    // Smooth blending between layers: the horizontal acceleration stays that of
    // the current changing along the path, far below a step's.
    const bool smooth = surfaced && near_layer < 1.5 * elsewhere;
    ok = ok && smooth;
    Canvas c(1000, 1000);
    c.clear(kWhite);
    double x0 = *std::min_element(r.x.begin(), r.x.end()),
           x1 = *std::max_element(r.x.begin(), r.x.end());
    double y0 = *std::min_element(r.y.begin(), r.y.end()),
           y1 = *std::max_element(r.y.begin(), r.y.end());
    const double px = 0.1 * (x1 - x0) + 1, py = 0.1 * (y1 - y0) + 1;
    Axes side(c, 110, 60, 940, 460, x0 - px, x1 + px, -42, 0);
    for (double zl : {-10.0, -20.0, -30.0, -40.0})
        side.line({x0 - px, x1 + px}, {zl, zl}, kGrey, 1.0f);
    side.line(r.x, r.z, kBlue, 2.2f);
    side.frame("x (east) [m]", "z [m]",
               "buoyant REMUS released at -40 m, side view (grey: vortex layers)");
    Axes top(c, 110, 540, 940, 940, x0 - px, x1 + px, y0 - py, y1 + py);
    top.line(r.x, r.y, kBlue, 2.2f);
    top.frame("x (east) [m]", "y (north) [m]",
              "top view; largest horizontal acceleration within 1 m of a layer " + fmt(near_layer) +
                  " m/s^2, elsewhere " + fmt(elsewhere) + " m/s^2");
    c.save_png(out + "/mujoco_rise.png");
    return {{"time_to_surface_s", h.time()},
            {"max_horizontal_acceleration_near_layers_m_s2", near_layer},
            {"max_horizontal_acceleration_elsewhere_m_s2", elsewhere},
            {"check", smooth},
            {"figure", out + "/mujoco_rise.png"}};
}

nlohmann::json speed(const std::string &mesh, const std::string &out, double minutes, bool &ok,
                     bool quiet) {
    Run runs[2];
    double jumps[2] = {0, 0};
    const char *modes[2] = {"step", "smooth"};
    for (int m = 0; m < 2; ++m) {
        HostOptions o;
        o.currents_plugin = "vortex";
        o.currents_config = vortex(modes[m]);
        o.starts = {{-200, 150, -5}};
        o.mesh_path = mesh;
        o.mjcf_out = out + "/remus100.xml";
        MujocoHost h(o);
        auto hold = depth_hold(-5, h.params().mass + h.folded().translational);
        double last = -1;
        const int steps = static_cast<int>(minutes * 60 / h.dt());
        for (int s = 0; s < steps; ++s) {
            h.step(hold);
            const double v = std::hypot(h.current_at(0).x(), h.current_at(0).y());
            if (last >= 0) jumps[m] = std::max(jumps[m], std::fabs(v - last));
            last = v;
            if (s % 50 == 0) runs[m].t.push_back(h.time() / 60), runs[m].speed.push_back(v);
        }
        if (!quiet) std::cerr << "undertow-mujoco-host: speed (" << modes[m] << ") done\n";
    }
    // Step evolution jumps at every change period; smooth does not.
    const bool check = jumps[0] > 5 * jumps[1];
    ok = ok && check;
    double vmax = 0;
    for (auto &r : runs)
        for (double v : r.speed) vmax = std::max(vmax, v);
    Canvas c(1100, 650);
    c.clear(kWhite);
    Axes ax(c, 110, 60, 1060, 560, 0, minutes, 0, vmax * 1.1);
    ax.line(runs[0].t, runs[0].speed, kOrange, 2.0f);
    ax.line(runs[1].t, runs[1].speed, kBlue, 2.0f);
    ax.legend(
        {{"time_evolution step (jumps every 60 s)", kOrange}, {"time_evolution smooth", kBlue}});
    ax.frame("time [min]", "current speed at the vehicle [m/s]",
             "current seen by a vehicle drifting at 5 m depth");
    c.save_png(out + "/mujoco_speed.png");
    return {{"largest_step_jump_m_s", jumps[0]},
            {"largest_smooth_jump_m_s", jumps[1]},
            {"check", check},
            {"figure", out + "/mujoco_speed.png"}};
}

nlohmann::json waves(const std::string &mesh, const std::string &out, bool &ok, bool quiet) {
    const std::string wave_cfg =
        R"({"sea": {"amplitude_m": 0.3, "omega_rad_s": 2.2, "direction_deg": 180},
        "nominal": {"submergence_m": 3.0}, "strips": 30})";
    // Runs: without radiation; with it, the memory as libundertow's
    // state-space model; with it, the memory as the kernel's convolution (the
    // reference the state-space model replaces).
    Run runs[3];
    double zmin[3] = {1e9, 1e9, 1e9}, zmax[3] = {-1e9, -1e9, -1e9}, pmin[3] = {1e9, 1e9, 1e9},
           pmax[3] = {-1e9, -1e9, -1e9};
    double held_depth[3] = {0, 0, 0}; // mean depth of the origin over the last two periods, m
    for (int r = 0; r < 3; ++r) {
        HostOptions o;
        o.waves_config = wave_cfg;
        o.radiation = r >= 1;
        o.radiation_convolution = r == 2;
        o.starts = {{0, 0, -3}};
        o.mesh_path = mesh;
        o.mjcf_out = out + "/remus100.xml";
        MujocoHost h(o);
        const double M = h.params().mass + h.folded().translational;
        // Held at 3 m: springs on the origin's position with integral action
        // in depth, the rotations free. The loads of second order that a
        // pitching body's body-frame damping makes (surge damping turned by
        // the pitch, a few newtons on the mean) would otherwise pull it down
        // by tens of centimetres on any spring soft enough not to stiffen the
        // heave response: the integral takes that mean, the spring's 15 s
        // period stays far from the wave's 2.9 s.
        const double W = 2 * std::numbers::pi / 15.0;
        const double wt =
            h.params().mass * h.params().g - h.params().rho * h.params().g * h.params().volume;
        double depth_integral = 0, last_t = 0; // m s
        auto moor = [&](size_t, const BodyKinematics &k) {
            const Eigen::Vector3d v = k.orientation.toRotationMatrix() * k.velocity;
            const Eigen::Vector3d d = k.position - Eigen::Vector3d(0, 0, -3);
            depth_integral += d.z() * (h.time() - last_t);
            last_t = h.time();
            const double Wi = W / 3; // the integral's rate, below the spring's
            return std::array<double, 6>{-M * W * W * d.x() - 2 * M * W * v.x(),
                                         -M * W * W * d.y() - 2 * M * W * v.y(),
                                         -M * W * W * d.z() - 2 * M * W * v.z() -
                                             M * W * W * Wi * depth_integral + wt,
                                         0,
                                         0,
                                         0};
        };
        double mean_z = 0;
        size_t mean_count = 0;
        for (int s = 0; s < 6000; ++s) {
            h.step(moor);
            const auto k = h.kinematics(0);
            const double pitch = std::asin(std::clamp(-2 * (k.orientation.x() * k.orientation.z() -
                                                            k.orientation.w() * k.orientation.y()),
                                                      -1.0, 1.0));
            if (s % 5 == 0)
                runs[r].t.push_back(h.time()), runs[r].z.push_back(k.position.z() + 3),
                    runs[r].pitch.push_back(pitch * 180 / std::numbers::pi);
            // Oscillation amplitudes over the last two wave periods: half the
            // peak to peak, so that the mooring's slow settling does not count.
            if (h.time() > 60 - 2 * 2 * std::numbers::pi / 2.2) {
                zmin[r] = std::min(zmin[r], k.position.z()),
                zmax[r] = std::max(zmax[r], k.position.z());
                mean_z += k.position.z(), ++mean_count;
                pmin[r] = std::min(pmin[r], pitch), pmax[r] = std::max(pmax[r], pitch);
            }
        }
        held_depth[r] = -mean_z / static_cast<double>(std::max<size_t>(mean_count, 1));
        if (!quiet)
            std::cerr << "undertow-mujoco-host: waves ("
                      << (r == 0   ? "without radiation"
                          : r == 1 ? "with radiation, state-space memory"
                                   : "with radiation, convolution memory")
                      << ") done\n";
    }
    double heave_amp[3], pitch_amp[3];
    for (int r = 0; r < 3; ++r)
        heave_amp[r] = (zmax[r] - zmin[r]) / 2, pitch_amp[r] = (pmax[r] - pmin[r]) / 2;
    // The state-space memory moves the body as the convolution does.
    const bool memories_agree = std::fabs(heave_amp[1] / heave_amp[2] - 1) < 0.01 &&
                                std::fabs(pitch_amp[1] / pitch_amp[2] - 1) < 0.01;
    // Added mass makes the same wave load move the body less; and held means
    // held: the mean depth within 3 cm of 3 m in both runs.
    const bool check = heave_amp[1] < heave_amp[0] && heave_amp[1] > 0 &&
                       std::fabs(held_depth[0] - 3) < 0.03 && std::fabs(held_depth[1] - 3) < 0.03 &&
                       memories_agree;
    ok = ok && check;
    Canvas c(1100, 900);
    c.clear(kWhite);
    auto span = [](const std::vector<double> &a, const std::vector<double> &b) {
        double m = 1e-9;
        for (double v : a) m = std::max(m, std::fabs(v));
        for (double v : b) m = std::max(m, std::fabs(v));
        return 1.1 * m;
    };
    const double hz = span(runs[0].z, runs[1].z), hp = span(runs[0].pitch, runs[1].pitch);
    Axes a(c, 110, 60, 1060, 400, 0, 60, -hz, hz);
    a.line(runs[0].t, runs[0].z, kOrange, 1.8f);
    a.line(runs[1].t, runs[1].z, kBlue, 1.8f);
    a.legend({{"captive wave load only", kOrange},
              {"with radiation (A(inf) + Cummins memory, state-space)", kBlue}});
    a.frame("time [s]", "heave about -3 m [m]",
            "REMUS held at 3 m by a soft mooring with integral action, regular head wave A 0.3 m, "
            "omega 2.2 rad/s");
    Axes b(c, 110, 500, 1060, 840, 0, 60, -hp, hp);
    b.line(runs[0].t, runs[0].pitch, kOrange, 1.8f);
    b.line(runs[1].t, runs[1].pitch, kBlue, 1.8f);
    b.frame("time [s]", "pitch [deg]", "");
    c.save_png(out + "/mujoco_waves.png");
    return {
        {"heave_amplitude_m",
         {{"without_radiation", heave_amp[0]},
          {"with_radiation", heave_amp[1]},
          {"with_radiation_convolution", heave_amp[2]}}},
        {"pitch_amplitude_rad",
         {{"without_radiation", pitch_amp[0]},
          {"with_radiation", pitch_amp[1]},
          {"with_radiation_convolution", pitch_amp[2]}}},
        {"mean_depth_m", {{"without_radiation", held_depth[0]}, {"with_radiation", held_depth[1]}}},
        {"check", check},
        {"figure", out + "/mujoco_waves.png"}};
}

// The second-order mean load inside the host: a REMUS held at 1.5 m by a
// depth controller (a spring and damper with integral action, the weight
// trimmed out) under a regular head wave of 0.5 m, with "second_order" on and
// off. The controller's mean vertical force differs between the two by minus
// the mean load, A² times env_wave_mean_load; with the controller off (the
// trim kept) the vehicle rises with the load on and stays near its depth
// with it off.
nlohmann::json second_order(const std::string &mesh, const std::string &out, bool &ok, bool quiet) {
    const double amplitude = 0.5, omega = 2.0, depth = 1.5;
    auto config = [&](bool on) {
        return std::string(
                   R"({"sea": {"amplitude_m": 0.5, "omega_rad_s": 2.0, "direction_deg": 180},
        "nominal": {"submergence_m": 1.5}, "strips": 30, "second_order": )") +
               (on ? "true" : "false") + "}";
    };
    // The mean load the plugin states, per m² of amplitude, at the held depth.
    undertow_env *probe = nullptr;
    if (undertow_env_open("waves", config(true).c_str(), nullptr, &probe) != ENV_OK)
        throw std::runtime_error(std::string("waves: ") + undertow_last_error(nullptr));
    const env_wave_condition c{sizeof(env_wave_condition), 0, omega, std::numbers::pi, 0.0, depth};
    double mean[6];
    const env_status st = undertow_env_wave_mean_load(probe, &c, mean);
    const std::string why = undertow_last_error(probe);
    undertow_env_destroy(probe);
    if (st >= ENV_ERROR) throw std::runtime_error("env_wave_mean_load: " + why);
    const double expected = amplitude * amplitude * mean[2]; // N, up

    Run runs[4]; // held off, held on, free off, free on
    double controller_mean[2] = {0, 0};
    const double held_s = 90, window_s = 40, free_s = 30;
    for (int r = 0; r < 4; ++r) {
        const bool on = r % 2 == 1, held = r < 2;
        HostOptions o;
        o.waves_config = config(on);
        o.starts = {{0, 0, -depth}};
        o.mesh_path = mesh;
        o.mjcf_out = out + "/remus100.xml";
        MujocoHost h(o);
        const double M = h.params().mass + h.folded().translational;
        // The depth controller: 2 s, critically damped, with integral action
        // at a tenth of its rate; the attitude held level by a 2 s spring in
        // every run (the mean load is that of a level body, and a free pitch
        // turns the body-frame damping into a mean force of its own).
        const double W = std::numbers::pi, Wi = W / 10;
        const Eigen::Vector3d I = h.params().inertia + h.folded().rotational;
        const double wt =
            h.params().mass * h.params().g - h.params().rho * h.params().g * h.params().volume;
        double integral = 0, last_t = 0, force_sum = 0;
        size_t force_n = 0;
        auto control = [&](size_t, const BodyKinematics &k) {
            const Eigen::Matrix3d R = k.orientation.toRotationMatrix();
            const Eigen::Vector3d v = R * k.velocity, w = R * k.angular;
            const Eigen::AngleAxisd turn(k.orientation);
            const Eigen::Vector3d angle = turn.angle() * turn.axis();
            const Eigen::Vector3d d = k.position - Eigen::Vector3d(0, 0, -depth);
            std::array<double, 6> f{0, 0, wt, 0, 0, 0};
            for (int j = 0; j < 3; ++j)
                f[3 + static_cast<size_t>(j)] = -I[j] * W * W * angle[j] - 2 * I[j] * W * w[j];
            if (!held) return f;
            integral += d.z() * (h.time() - last_t);
            last_t = h.time();
            f[0] = -M * W * W * d.x() - 2 * M * W * v.x();
            f[1] = -M * W * W * d.y() - 2 * M * W * v.y();
            const double fz = -M * W * W * d.z() - 2 * M * W * v.z() - M * W * W * Wi * integral;
            f[2] += fz;
            if (h.time() > held_s - window_s) force_sum += fz, ++force_n;
            return f;
        };
        const double length = held ? held_s : free_s;
        while (h.time() < length) {
            h.step(control);
            const auto k = h.kinematics(0);
            if (runs[r].t.empty() || h.time() - runs[r].t.back() >= 0.05)
                runs[r].t.push_back(h.time()), runs[r].z.push_back(k.position.z());
            if (!held && k.position.z() > -0.4) break; // the top near the surface
        }
        if (held)
            controller_mean[r] = force_sum / static_cast<double>(std::max<size_t>(force_n, 1));
        if (!quiet)
            std::cerr << "undertow-mujoco-host: second order " << (on ? "on" : "off") << ", "
                      << (held ? "held" : "controller off") << " done\n";
    }
    // The controller pushes down by what the second-order load pulls up.
    const double extra = controller_mean[0] - controller_mean[1];
    // Released, the depth over the last two wave periods of the shorter run:
    // with the load on above the run without it. (Both drift down as well:
    // the first-order load taken at the moving body, a product of its motion
    // with the pressure gradient, is a mean force of the free body's that the
    // held body's mean load does not hold.)
    const double period = 2 * std::numbers::pi / omega;
    const double until = std::min(runs[2].t.back(), runs[3].t.back());
    auto late_mean = [&](const Run &run) {
        double sum = 0;
        size_t n = 0;
        for (size_t i = 0; i < run.t.size(); ++i)
            if (run.t[i] > until - 2 * period && run.t[i] <= until) sum += run.z[i], ++n;
        return sum / static_cast<double>(std::max<size_t>(n, 1));
    };
    const double rise = late_mean(runs[3]) - late_mean(runs[2]);
    const bool check = std::fabs(extra / expected - 1) < 0.05 && rise > 0.3 && expected > 0;
    ok = ok && check;

    Canvas canvas(1100, 940);
    canvas.clear(kWhite);
    Axes a(canvas, 110, 60, 1060, 400, 0, held_s, -depth - 0.4, -depth + 0.4);
    a.line(runs[0].t, runs[0].z, kOrange, 1.8f);
    a.line(runs[1].t, runs[1].z, kBlue, 1.8f);
    a.legend({{"second order off", kOrange}, {"second order on", kBlue}});
    a.frame("time [s]", "body origin z [m]",
            "REMUS held at 1.5 m by a depth controller, regular head wave A 0.5 m, omega 2 rad/s");
    Axes b(canvas, 110, 500, 1060, 840, 0, free_s, -depth - 2.5, 0.0);
    b.line(runs[2].t, runs[2].z, kOrange, 1.8f);
    b.line(runs[3].t, runs[3].z, kBlue, 1.8f);
    b.legend({{"second order off", kOrange}, {"second order on", kBlue}});
    b.frame("time [s]", "body origin z [m]",
            "the same wave, the depth controller off (weight trimmed, attitude held): released");
    canvas.text(110, 920,
                "controller's mean extra force " + fmt(extra, "%.2f") +
                    " N down; A^2 x env_wave_mean_load " + fmt(expected, "%.2f") + " N up",
                14, kGrey);
    canvas.save_png(out + "/mujoco_second_order.png");
    return {{"mean_load_N", expected},
            {"controller_mean_extra_N", extra},
            {"released_rise_over_without_m", rise},
            {"released_seconds", until},
            {"check", check},
            {"figure", out + "/mujoco_second_order.png"}};
}

} // namespace

int main(int argc, char **argv) {
    std::string mesh, out = "mujoco-figures";
    double minutes = 20;
    bool json = false, quiet = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "undertow-mujoco-host: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--mesh")
            mesh = value();
        else if (a == "--out")
            out = value();
        else if (a == "--minutes") {
            // Read whole: atof took "1e6" (a run of two years, whose step
            // count overflowed an int) and "0.0001" (no step, then a division
            // by zero). One to 600 minutes is what the runs are for.
            const std::string v = value();
            char *end = nullptr;
            minutes = std::strtod(v.c_str(), &end);
            if (v.empty() || *end || !(minutes >= 1 && minutes <= 600)) {
                std::cerr << "undertow-mujoco-host: --minutes must be in [1, 600], got " << v
                          << "\n";
                return 2;
            }
        } else if (a == "--json")
            json = true;
        else if (a == "--quiet")
            quiet = true;
        else {
            std::cerr << "undertow-mujoco-host: unknown argument " << a << "\n" << kUsage;
            return 2;
        }
    }
    if (mesh.empty()) {
        std::cerr << "undertow-mujoco-host: --mesh is required\n";
        return 2;
    }
    // A FIFO or a device named as the mesh would block the loader for ever.
    if (std::error_code ec; !fs::is_regular_file(mesh, ec)) {
        std::cerr << "undertow-mujoco-host: --mesh " << mesh << ": "
                  << (fs::exists(mesh, ec) ? "not a regular file" : "no such file") << "\n";
        return 1;
    }
    try {
        fs::create_directories(out);
        mesh = fs::absolute(mesh).string();
        bool ok = true;
        nlohmann::json r;
        r["mujoco_version"] = mj_version();
        r["drift"] = drift(mesh, out, minutes, ok, quiet);
        r["rise"] = rise(mesh, out, ok, quiet);
        r["speed"] = speed(mesh, out, minutes, ok, quiet);
        r["waves"] = waves(mesh, out, ok, quiet);
        r["second_order"] = second_order(mesh, out, ok, quiet);
        r["all_checks_held"] = ok;
        if (json)
            std::cout << r.dump(2) << "\n";
        else
            std::cout << r.dump(2) << "\n";
        return ok ? 0 : 1;
    } catch (const std::exception &e) {
        std::cerr << "undertow-mujoco-host: " << e.what() << "\n";
        return 1;
    }
}
