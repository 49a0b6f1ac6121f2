#include "undertow/waves/waves_config.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "mesh/builtin_meshes.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/limits.hpp"

namespace undertow::waves {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// More parts than any vehicle has; each is loaded and sliced.
constexpr size_t kAppendagesMax = 64;

MeshFrame read_mesh_frame(const Config &f) {
    MeshFrame m;
    m.unit_scale = f.number("unit_scale", 1.0, 1e-9, 1e9);
    m.forward_axis = f.choice("forward_axis", "+x", {"+x", "-x", "+y", "-y", "+z", "-z"});
    m.up_axis = f.choice("up_axis", "+z", {"+x", "-x", "+y", "-y", "+z", "-z"});
    const auto o = f.numbers("origin_m", {0, 0, 0}, 3, -1e6, 1e6);
    m.origin_m = Eigen::Vector3d(o[0], o[1], o[2]);
    return m;
}

std::string relative_to(const std::string &path, const std::string &dir) {
    if (path.rfind("builtin:", 0) == 0 || path.empty() || path[0] == '/' || dir.empty())
        return path;
    return dir + "/" + path;
}

TriangleMesh hull_mesh(const WavesSetup &s) {
    if (s.mesh.rfind("builtin:", 0) == 0) return builtin_mesh(s.mesh.substr(8));
    return load_mesh(s.mesh, s.frame, limits::kMeshTrianglesMax);
}
} // namespace

WavesSetup read_waves_config(const Config &c) {
    WavesSetup s;
    const std::string dir = c.text("data_dir", "");
    s.mesh = relative_to(c.text("mesh", s.mesh), dir);
    s.use_database = c.choice("model", "strips", {"strips", "database"}) == "database";
    const Config db = c.child("database");
    if (s.use_database) {
        s.database.format = db.choice("format", "capytaine", {"capytaine", "wamit"});
        s.database.path = db.text("path", "");
        if (s.database.path.empty())
            throw Error(ENV_ERROR, db.path_of("path") + ": the database file is needed");
        if (s.database.path[0] != '/' && !dir.empty())
            s.database.path = dir + "/" + s.database.path;
        s.database.ulen = db.number("ulen_m", 1.0, 1e-6, 1e6);
        s.database.motion_first = db.choice("wamit_indices", "force_motion",
                                            {"force_motion", "motion_force"}) == "motion_force";
    } else if (c.has("database"))
        throw Error(ENV_ERROR,
                    db.path_of("format") + ": a database block needs \"model\": \"database\"");
    s.frame = read_mesh_frame(c.child("mesh_frame"));
    const auto parts = c.list("appendages");
    if (parts.size() > kAppendagesMax)
        throw Error(ENV_ERROR, c.path_of("appendages") + ": " + std::to_string(parts.size()) +
                                   " parts, more than the " + std::to_string(kAppendagesMax) +
                                   " allowed");
    for (const Config &e : parts) {
        AppendageSpec a;
        a.mesh = relative_to(e.text("mesh", ""), dir);
        if (a.mesh.empty())
            throw Error(ENV_ERROR, e.path_of("mesh") + ": the part's mesh file is needed");
        a.frame = read_mesh_frame(e.child("mesh_frame"));
        const auto p = e.numbers("position_m", {0, 0, 0}, 3, -1e4, 1e4);
        const auto r = e.numbers("rpy_deg", {0, 0, 0}, 3, -360, 360);
        a.pose.position_m = Eigen::Vector3d(p[0], p[1], p[2]);
        a.pose.rpy_rad = Eigen::Vector3d(r[0], r[1], r[2]) * kDeg;
        s.appendages.push_back(std::move(a));
    }
    // Each strip is one panel solve (about 10 ms): 500 keeps a model build
    // within seconds.
    s.strips = static_cast<int>(c.integer("strips", 40, 2, 500));
    s.options.max_panels = static_cast<size_t>(c.integer("max_panels", 256, 16, 4096));

    const Config w = c.child("water");
    s.water_given = w.has("density_kg_m3") || w.has("gravity_m_s2") || w.has("depth_m");
    s.water.density = w.number("density_kg_m3", 1025.0, 1.0, 1e5);
    s.water.gravity = w.number("gravity_m_s2", 9.81, 0.1, 100.0);
    if (w.has("depth_m")) s.water.depth = w.number("depth_m", 0.0, 0.01, 1e5);

    const Config t = c.child("terms");
    s.options.froude_krylov = t.boolean("froude_krylov", true);
    s.options.diffraction = t.boolean("diffraction", true);
    s.options.fins = t.boolean("fins", true);
    s.options.forward_speed_terms = t.boolean("forward_speed_terms", true);
    s.first_order = t.boolean("first_order", true);
    s.options.deep_free_surface =
        c.choice("section_coefficients", "infinite_fluid",
                 {"infinite_fluid", "deep_free_surface"}) == "deep_free_surface";
    s.options.corrections_3d = c.choice("corrections", "3d", {"3d", "none"}) == "3d";
    // The 3-D solve is dense: 4000 panels take about 1.3 s and 250 MB.
    s.options.flow_panels = static_cast<size_t>(c.integer("flow_panels", 3000, 100, 4000));
    // The free-surface solve is dense and complex at each of 23 wave numbers:
    // 1200 patches take a few seconds at a model's first use of a depth.
    const std::string free_surface = c.choice("free_surface_3d", "auto", {"auto", "on", "off"});
    s.options.free_surface_3d = free_surface == "on"    ? StripOptions::FreeSurface3d::on
                                : free_surface == "off" ? StripOptions::FreeSurface3d::off
                                                        : StripOptions::FreeSurface3d::automatic;
    s.options.free_surface_panels =
        static_cast<size_t>(c.integer("free_surface_panels", 1200, 100, 4000));
    s.second_order = c.boolean("second_order", false);
    // The body of the mean second-order load: held still, or free at the
    // wave frequency (mean_wave_load.hpp).
    const Config body = c.child("body");
    if (body.choice("motion", "held", {"held", "free"}) == "free") {
        if (s.second_order)
            throw Error(ENV_ERROR,
                        body.path_of("motion") +
                            ": \"free\" is the frequency-domain answer (env_wave_mean_load, "
                            "mesh2forces --second-order); a host that steps the body in time "
                            "makes the motion's part of the mean load itself, taking the "
                            "first-order load at the body's pose, so \"second_order\": true "
                            "takes \"held\"");
        if (!body.has("inertia_kg_m2"))
            throw Error(ENV_ERROR, body.path_of("inertia_kg_m2") +
                                       ": a free body needs its inertia about its centre of "
                                       "gravity, [Ixx, Iyy, Izz] kg m² in body axes");
        RigidBody b;
        b.mass = body.number("mass_kg", 0, 0, 1e9);
        b.centre_of_gravity.setConstant(std::numeric_limits<double>::quiet_NaN());
        if (body.has("centre_of_gravity_m")) {
            const auto g = body.numbers("centre_of_gravity_m", {0, 0, 0}, 3, -1e4, 1e4);
            b.centre_of_gravity = Eigen::Vector3d(g[0], g[1], g[2]);
        }
        const auto i = body.numbers("inertia_kg_m2", {0, 0, 0}, 3, 1e-9, 1e12);
        b.inertia = Eigen::Vector3d(i[0], i[1], i[2]).asDiagonal();
        s.options.free_body = b;
    }
    if (!s.first_order && !s.second_order)
        throw Error(ENV_ERROR, t.path_of("first_order") +
                                   ": false leaves env_wave_eval nothing; it is for "
                                   "\"second_order\": true, to have that load alone");

    const Config fins = c.child("fins");
    s.fins.from_mesh = fins.boolean("from_mesh", true);
    s.fins.area = fins.number("area_m2", 6.65e-3, 0.0, 1e3);
    s.fins.lift_slope = fins.number("lift_slope_per_rad", 3.12, 0.0, 20.0);
    for (const Config &e : fins.list("extra")) {
        Fin fin;
        const auto p = e.numbers("position_m", {0, 0, 0}, 3, -1e4, 1e4);
        const auto n = e.numbers("normal", {0, 0, 1}, 3, -1, 1);
        fin.position = Eigen::Vector3d(p[0], p[1], p[2]);
        fin.normal = Eigen::Vector3d(n[0], n[1], n[2]);
        if (fin.normal.norm() < 1e-6)
            throw Error(ENV_ERROR, e.path_of("normal") + ": must not be zero");
        fin.normal.normalize();
        fin.area = e.number("area_m2", s.fins.area, 0.0, 1e3);
        fin.lift_slope = e.number("lift_slope_per_rad", s.fins.lift_slope, 0.0, 20.0);
        s.fins.extra.push_back(fin);
    }

    const Config sea = c.child("sea");
    const std::string kind =
        sea.choice("spectrum", "regular", {"regular", "pierson_moskowitz", "jonswap"});
    s.sea.direction = sea.number("direction_deg", 0.0, -3600, 3600) * kDeg;
    if (kind == "regular") {
        s.sea.spectrum = SeaSpec::Spectrum::Regular;
        s.sea.amplitude = sea.number("amplitude_m", 0.1, 0.0, 100.0);
        if (sea.has("period_s") && sea.has("omega_rad_s"))
            throw Error(ENV_ERROR,
                        sea.path_of("period_s") + ": give omega_rad_s or period_s, not both");
        s.sea.omega = sea.has("period_s")
                          ? 2 * std::numbers::pi / sea.number("period_s", 6.0, 0.1, 1000.0)
                          : sea.number("omega_rad_s", 1.0, 0.01, 100.0);
        s.sea.phase = sea.number("phase_deg", 0.0, -3600, 3600) * kDeg;
    } else {
        s.sea.spectrum =
            kind == "jonswap" ? SeaSpec::Spectrum::Jonswap : SeaSpec::Spectrum::PiersonMoskowitz;
        s.sea.hs = sea.number("hs_m", 1.0, 0.01, 30.0);
        s.sea.tp = sea.number("tp_s", 8.0, 1.0, 30.0);
        s.sea.gamma = kind == "jonswap" ? sea.number("gamma", 3.3, 0.0, 20.0) : 1.0;
        s.sea.spreading_s = sea.number("spreading_s", 10.0, 0.0, 1000.0);
        s.sea.frequencies =
            static_cast<int>(sea.integer("frequencies", 64, 1, limits::kSeaComponentsMax));
        s.sea.directions = static_cast<int>(sea.integer("directions", 1, 1, 256));
        s.sea.omega_min = sea.number("omega_min_rad_s", 0.0, 0.0, 100.0);
        s.sea.omega_max = sea.number("omega_max_rad_s", 0.0, 0.0, 100.0);
        s.sea.seed = static_cast<uint64_t>(sea.integer("seed", 1, 0, INT64_MAX));
        if (static_cast<long long>(s.sea.frequencies) * s.sea.directions >
            limits::kSeaComponentsMax)
            throw Error(ENV_ERROR, sea.path_of("frequencies") + ": frequencies x directions = " +
                                       std::to_string(s.sea.frequencies * s.sea.directions) +
                                       " exceeds the limit of " +
                                       std::to_string(limits::kSeaComponentsMax) +
                                       " sea components");
    }

    const Config nom = c.child("nominal");
    s.submergence_given = nom.has("submergence_m");
    s.submergence = nom.number("submergence_m", 2.0, 1e-3, 1e5);
    s.speed = nom.number("speed_m_s", 0.0, -100.0, 100.0);

    // What measurements say the model gets wrong (undertow diagnose writes it).
    const Config cal = c.child("calibration");
    s.options.added_mass_scale = cal.number("added_mass_scale", 1.0, 0.0, 100.0);
    s.options.wave_damping_scale = cal.number("wave_damping_scale", 1.0, 0.0, 1000.0);
    s.options.fin_lift_scale = cal.number("fin_lift_scale", 1.0, 0.0, 100.0);
    s.calibration.sensor_delay = cal.number("sensor_delay_s", 0.0, -10.0, 10.0);
    s.calibration.amplitude_scale = cal.number("wave_amplitude_scale", 1.0, 0.0, 100.0);
    s.calibration.heading_offset = cal.number("heading_offset_deg", 0.0, -180.0, 180.0) * kDeg;
    s.calibration.current_along_waves = cal.number("current_along_waves_m_s", 0.0, -10.0, 10.0);
    const auto gain = cal.numbers("channel_gain", {1, 1, 1, 1, 1, 1}, 6, 0.0, 100.0);
    const auto phase = cal.numbers("channel_phase_deg", {0, 0, 0, 0, 0, 0}, 6, -180.0, 180.0);
    for (size_t j = 0; j < 6; ++j)
        s.calibration.channel_gain[j] = gain[j], s.calibration.channel_phase[j] = phase[j] * kDeg;

    const Config v = c.child("validity");
    s.limits.slender_ratio = v.number("slender_ratio", 3.0, 0.0, 1e3);
    s.limits.clearance_radii = v.number("clearance_radii", 2.0, 0.0, 1e3);
    s.limits.kr_max = v.number("kr_max", 0.5, 0.0, 1e3);
    s.limits.cross_check = v.number("cross_check", 0.02, 0.0, 1.0);
    return s;
}

VehicleBody build_vehicle(const WavesSetup &s) {
    // Here as well as in the configuration: mesh2forces adds --appendage parts.
    if (s.appendages.size() > kAppendagesMax)
        throw Error(ENV_ERROR, std::to_string(s.appendages.size()) +
                                   " appendage parts, more than the " +
                                   std::to_string(kAppendagesMax) + " allowed");
    // Every file's own count first, so that a model over the limit is
    // refused before any of its files is parsed.
    unsigned long long declared = 0;
    for (const std::string &file : [&] {
             std::vector<std::string> f{s.mesh};
             for (const AppendageSpec &a : s.appendages) f.push_back(a.mesh);
             return f;
         }())
        if (file.rfind("builtin:", 0) != 0) declared += declared_triangles(file);
    if (declared > static_cast<unsigned long long>(limits::kMeshTrianglesMax))
        throw Error(ENV_ERROR, "mesh '" + s.mesh + "' and its " +
                                   std::to_string(s.appendages.size()) +
                                   " appendage part(s) declare " + std::to_string(declared) +
                                   " triangles together, more than the limit of " +
                                   std::to_string(limits::kMeshTrianglesMax) + " for one model");
    TriangleMesh body = hull_mesh(s);
    std::string name = s.mesh;
    // One triangle budget for the hull and all its parts.
    for (const AppendageSpec &a : s.appendages) {
        const long long left =
            limits::kMeshTrianglesMax - static_cast<long long>(body.faces.size());
        TriangleMesh part = a.mesh.rfind("builtin:", 0) == 0 ? builtin_mesh(a.mesh.substr(8))
                                                             : load_mesh(a.mesh, a.frame, left);
        if (static_cast<long long>(part.faces.size()) > left)
            throw Error(ENV_ERROR, "appendage '" + a.mesh + "': the hull and its parts hold over " +
                                       std::to_string(limits::kMeshTrianglesMax) +
                                       " triangles, the limit for one model");
        append_posed(body, part, a.pose);
    }
    if (!s.appendages.empty())
        name += " with " + std::to_string(s.appendages.size()) + " part file(s)";
    return build_vehicle(std::move(body), name, s.strips, s.fins, s.water, s.options);
}

HydroDatabase load_database(WavesSetup &s) {
    const DatabaseSpec &d = s.database;
    if (d.format == "wamit") {
        WamitSettings w;
        w.ulen = d.ulen;
        w.water = s.water;
        w.submergence = s.submergence;
        w.motion_first = d.motion_first;
        return read_wamit(d.path, w);
    }
    HydroDatabase db = read_capytaine(d.path);
    if (s.water_given) {
        auto differ = [](double a, double b) {
            return std::isinf(a) != std::isinf(b) ||
                   (!std::isinf(a) && std::fabs(a - b) > 1e-9 * std::fabs(b));
        };
        if (differ(s.water.density, db.water.density) ||
            differ(s.water.gravity, db.water.gravity) || differ(s.water.depth, db.water.depth))
            throw Error(ENV_ERROR,
                        "water: the configuration's water (" + std::to_string(s.water.density) +
                            " kg/m3, " + std::to_string(s.water.gravity) + " m/s2, depth " +
                            std::to_string(s.water.depth) + " m) is not the database's (" +
                            std::to_string(db.water.density) + ", " +
                            std::to_string(db.water.gravity) + ", " +
                            std::to_string(db.water.depth) + ") in " + db.source);
    }
    s.water = db.water;
    if (!s.submergence_given) s.submergence = db.submergence;
    return db;
}

} // namespace undertow::waves
