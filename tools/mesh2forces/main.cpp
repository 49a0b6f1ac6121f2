// mesh2forces: a vehicle mesh in, wave loads out. Slices the mesh into
// strips and prints, per mode, the amplitude and phase of each strip-theory
// term and of the total, for one frequency or a sweep; writes figures.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "against_database.hpp"
#include "output/output_files.hpp"
#include "sdf_export.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/limits.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/waves_config.hpp"
#ifdef UNDERTOW_WITH_FIGURES
#include "wave_figures.hpp"
#endif

namespace {

using namespace undertow::waves;
constexpr double kPi = std::numbers::pi;
const char *kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

const char *kUsage =
    R"(usage: mesh2forces MESH [--config FILE] [--omega W | --period T] [--amplitude A]
                   [--appendage PART@X,Y,Z[,ROLL,PITCH,YAW]]...
                   [--heading DEG] [--depth H] [--submergence S] [--speed U]
                   [--strips N] [--sweep W0:W1:N] [--coefficients MODEL]
                   [--corrections 3d|none] [--free-surface auto|on|off]
                   [--compare] [--radiation] [--second-order]
                   [--against DATABASE]
                   [--export gz-hydrodynamics|uuv-fossen --export-file FILE
                    [--export-omega W|inf] [--export-name NAME]]
                   [--figures DIR] [--json] [--quiet]

Wave loads on a submerged vehicle by strip theory on sections cut from its
mesh, corrected in 3-D by the body's potential flow on the same mesh:
Froude-Krylov, diffraction and fin lift, per mode, as amplitude and phase (the load is amplitude * cos(w_e t +
phase) when the elevation at the body origin is A cos(w_e t)).

  MESH              a mesh file assimp reads (STL, OBJ, PLY, Collada, glTF) in
                    body FLU metres, or builtin:remus100 (also remus100_hull,
                    cylinder, spheroid_4, spheroid_8, spheroid_16, sphere)
  --appendage P@POSE a part shipped as a file of its own (a fin, a sail) posed
                    onto the hull: its origin at X,Y,Z m in body FLU, turned
                    by ROLL, PITCH, YAW degrees about fixed x, y, z (URDF
                    order); repeat for each part; added to the configuration's
                    "appendages"
  --config FILE     a wave plugin configuration (JSON; docs/waves.md): mesh
                    frame, water, terms, fins; the options below override it
  --omega W         absolute wave frequency, rad/s (default 1)
  --period T        wave period, s (instead of --omega)
  --amplitude A     wave amplitude, m (default 1: loads per metre)
  --heading-deg DEG beta in degrees (--heading DEG alike): 0 following, 90
                    beam (waves travelling to the body's left), 180 head
                    seas (default 90); degrees here and in the CSV tables,
                    radians at the ABI and in Python
  --depth H         water depth, m (default: deep water)
  --submergence S   depth of the body origin below the mean surface, m, > 0
                    (default 2)
  --speed U         forward speed, m/s (default 0)
  --strips N        number of strips, 2-500 (default 40)
  --sweep W0:W1:N   N frequencies (2-10000) from W0 to W1 rad/s instead of one
  --coefficients M  section added mass and damping: infinite_fluid (default:
                    frequency-independent, Haskind damping) or
                    deep_free_surface (2-D radiation problem with the free
                    surface, per frequency and submergence; slower)
  --corrections C   3d (default: the zero-speed diffraction, added mass and
                    damping from a 3-D source-panel solution on the mesh;
                    Froude-Krylov moments from the whole mesh) or none
                    (strip theory alone)
  --free-surface F  the free surface (and in finite depth the floor) in the
                    3-D solution: auto (default: where the body's top or
                    bottom is less than two of its cross-section sizes from
                    the surface or the floor), on, or off (unbounded fluid)
  --compare         also print the loads with the other --corrections setting
  --radiation       also print the added mass A(w) and damping B(w) (6 x 6, at
                    each frequency, zero speed unless --speed) and A(inf)
  --second-order    also print the mean second-order load on the body at
                    --submergence, held or, with the configuration's
                    "body": {"motion": "free", ...}, free at the wave
                    frequency (N/m^2 and N m/m^2 per square metre of wave
                    amplitude, and at --amplitude), at each frequency, zero
                    speed; from the 3-D scattering solution with the free
                    surface's Green function in deep water
  --against DB      also hold the model against a BEM database at its own
                    frequencies, headings and depth, zero speed: a Capytaine
                    NetCDF (.nc) or WAMIT files (their stem or any of them;
                    ULEN 1, the manual's index order), per term and mode
  --export F        write the vehicle's added mass and wave damping from the
                    3-D solution as a simulator's <plugin> block in a small
                    SDF model: gz-hydrodynamics (Gazebo Sim's Hydrodynamics
                    system, Fossen's derivatives xDotU = -A11 ... xU = -B11)
                    or uuv-fossen (UUV Simulator's HMFossen: added_mass = A,
                    linear_damping = -diag(B)); diagonal terms where the
                    format has no others; viscous damping left at 0
  --export-file F   the SDF file to write (replaced only with --force)
  --export-omega W  take A(W), B(W) at W rad/s and --submergence; inf (the
                    default): A(inf), no wave damping
  --export-name N   the model name in the file and UUV's link (default
                    vehicle; link base_link)
  --figures DIR     write PNG figures into DIR (all or none; files already
                    there are replaced only with --force)
  --force           replace figures already in DIR; hold a mesh against a
                    database whose body's volume differs by over 5 %
  --json            one JSON object on stdout
  --quiet           no progress on stderr
  -h, --help        this help
Exit status: 0 success (warnings included), 1 failure, 2 bad usage.
)";

struct Args {
    std::string mesh, config, figures, coefficients, corrections, free_surface, against;
    std::string export_format, export_file, export_name = "vehicle";
    double export_omega = INFINITY;
    std::vector<AppendageSpec> appendages;
    bool compare = false, radiation = false, second_order = false;
    double omega = 1.0, amplitude = 1.0, heading_deg = 90, submergence = 2.0, speed = 0.0;
    double depth = INFINITY;
    bool depth_set = false, strips_set = false, json = false, quiet = false, force = false;
    int strips = 40;
    bool sweep = false;
    double w0 = 0, w1 = 0;
    int nw = 0;
};

// The added mass on the solve's panels and on half as many: the change
// and the Richardson estimate, per diagonal term.
nlohmann::json convergence_json(const PotentialFlow3d &f) {
    const FlowConvergence c = f.convergence();
    if (!c.solved) return nullptr;
    nlohmann::json diag = nlohmann::json::array(), coarse = nlohmann::json::array(),
                   rich = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) {
        diag.push_back(f.added_mass()(j, j));
        coarse.push_back(f.report().coarse_added_mass(j, j));
        rich.push_back(c.richardson(j, j));
    }
    return {{"coarse_panels", f.report().coarse_panels},
            {"added_mass_diagonal", diag},
            {"coarse_added_mass_diagonal", coarse},
            {"richardson_added_mass_diagonal", rich},
            {"largest_relative_change", c.largest_change}};
}

[[noreturn]] void usage_error(const std::string &msg) {
    std::cerr << "mesh2forces: " << msg << "\n(see mesh2forces --help)\n";
    std::exit(2);
}

// A sweep is for figures and tables: past this many frequencies it is a mistake.
constexpr long kMaxSweepPoints = 10000;

double number(const char *flag, const char *text) {
    char *end = nullptr;
    const double v = std::strtod(text, &end);
    if (!text[0] || *end || !std::isfinite(v))
        usage_error(std::string(flag) + ": not a number: " + text);
    return v;
}

// A whole number in [lo, hi], read whole: "2.9" and "4294967298" are refused,
// not truncated or wrapped.
long whole(const char *flag, const std::string &text, long lo, long hi) {
    char *end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || errno == ERANGE || v < lo || v > hi)
        usage_error(std::string(flag) + " wants a whole number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "], got " + text);
    return v;
}

// PART@X,Y,Z[,ROLL,PITCH,YAW]: metres and degrees.
AppendageSpec appendage(const std::string &text) {
    const size_t at = text.rfind('@');
    if (at == std::string::npos || at == 0)
        usage_error("--appendage wants PART@X,Y,Z[,ROLL,PITCH,YAW], got " + text);
    std::vector<double> v;
    std::string rest = text.substr(at + 1);
    for (size_t start = 0;;) {
        const size_t comma = rest.find(',', start);
        v.push_back(number("--appendage", rest.substr(start, comma - start).c_str()));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (v.size() != 3 && v.size() != 6)
        usage_error("--appendage wants 3 or 6 numbers after @, got " + std::to_string(v.size()));
    AppendageSpec p;
    p.mesh = text.substr(0, at);
    p.pose.position_m = Eigen::Vector3d(v[0], v[1], v[2]);
    if (v.size() == 6) p.pose.rpy_rad = Eigen::Vector3d(v[3], v[4], v[5]) * kPi / 180;
    for (int i = 0; i < 3; ++i)
        if (std::abs(p.pose.position_m[i]) > 1e4 || (v.size() == 6 && std::abs(v[3 + i]) > 360))
            usage_error("--appendage: position beyond 1e4 m or angle beyond 360 degrees: " + text);
    return p;
}

Args parse(int argc, char **argv) {
    Args a;
    bool have_omega = false, have_period = false;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        auto value = [&]() -> const char * {
            if (i + 1 >= argc) usage_error(s + " needs a value");
            return argv[++i];
        };
        if (s == "-h" || s == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (s == "--config")
            a.config = value();
        else if (s == "--omega")
            a.omega = number("--omega", value()), have_omega = true;
        else if (s == "--period") {
            const double t = number("--period", value());
            if (!(t > 0)) usage_error("--period must be > 0");
            a.omega = 2 * kPi / t;
            have_period = true;
        } else if (s == "--amplitude")
            a.amplitude = number("--amplitude", value());
        else if (s == "--heading" || s == "--heading-deg")
            a.heading_deg = number(s.c_str(), value());
        else if (s == "--depth")
            a.depth = number("--depth", value()), a.depth_set = true;
        else if (s == "--submergence")
            a.submergence = number("--submergence", value());
        else if (s == "--speed")
            a.speed = number("--speed", value());
        else if (s == "--strips") {
            a.strips = static_cast<int>(whole("--strips", value(), 2, 500));
            a.strips_set = true;
        } else if (s == "--sweep") {
            const std::string v = value();
            const size_t c0 = v.find(':'), c1 = c0 == std::string::npos ? c0 : v.find(':', c0 + 1);
            if (c1 == std::string::npos)
                usage_error("--sweep wants W0:W1:N with 0 < W0 < W1 and N >= 2, got " + v);
            const double x0 = number("--sweep W0", v.substr(0, c0).c_str());
            const double x1 = number("--sweep W1", v.substr(c0 + 1, c1 - c0 - 1).c_str());
            const long n = whole("--sweep N", v.substr(c1 + 1), 2, kMaxSweepPoints);
            if (!(x0 > 0) || !(x1 > x0))
                usage_error("--sweep wants W0:W1:N with 0 < W0 < W1 and N >= 2, got " + v);
            a.sweep = true, a.w0 = x0, a.w1 = x1, a.nw = static_cast<int>(n);
        } else if (s == "--coefficients") {
            a.coefficients = value();
            if (a.coefficients != "infinite_fluid" && a.coefficients != "deep_free_surface")
                usage_error("--coefficients is infinite_fluid or deep_free_surface, not " +
                            a.coefficients);
        } else if (s == "--free-surface") {
            a.free_surface = value();
            if (a.free_surface != "auto" && a.free_surface != "on" && a.free_surface != "off")
                usage_error("--free-surface is auto, on or off, not " + a.free_surface);
        } else if (s == "--corrections") {
            a.corrections = value();
            if (a.corrections != "3d" && a.corrections != "none")
                usage_error("--corrections is 3d or none, not " + a.corrections);
        } else if (s == "--appendage")
            a.appendages.push_back(appendage(value()));
        else if (s == "--against")
            a.against = value();
        else if (s == "--export")
            a.export_format = value();
        else if (s == "--export-file")
            a.export_file = value();
        else if (s == "--export-name")
            a.export_name = value();
        else if (s == "--export-omega") {
            const std::string w = value();
            a.export_omega = w == "inf" ? INFINITY : number("--export-omega", w.c_str());
        } else if (s == "--compare")
            a.compare = true;
        else if (s == "--radiation")
            a.radiation = true;
        else if (s == "--second-order")
            a.second_order = true;
        else if (s == "--figures")
            a.figures = value();
        else if (s == "--json")
            a.json = true;
        else if (s == "--force")
            a.force = true;
        else if (s == "--quiet")
            a.quiet = true;
        else if (!s.empty() && s[0] == '-')
            usage_error("unknown option " + s);
        else if (a.mesh.empty())
            a.mesh = s;
        else
            usage_error("one mesh only (got " + a.mesh + " and " + s + ")");
    }
    if (have_omega && have_period) usage_error("give --omega or --period, not both");
    // The same ranges as the ABI's frequency-domain entry points, since this
    // tool builds the model without passing through them.
    for (const double w :
         a.sweep ? std::vector<double>{a.w0, a.w1} : std::vector<double>{a.omega}) {
        const std::string problem = undertow::limits::wave_condition_problem(
            w, a.heading_deg * kPi / 180, a.speed, a.submergence);
        if (!problem.empty()) usage_error(problem);
    }
    if (!(a.amplitude > 0) || a.amplitude > undertow::limits::kWaveAmplitudeMax)
        usage_error("--amplitude must be in (0, 100] m");
    if (a.depth_set && !(a.depth >= undertow::limits::kWaterDepthMin &&
                         a.depth <= undertow::limits::kWaterDepthMax))
        usage_error("--depth must be in [0.01, 1e5] m");
    if (a.strips < 2 || a.strips > 500) usage_error("--strips must be in [2, 500]");
    if (a.mesh.empty() && a.config.empty()) usage_error("no MESH given");
    if (!a.export_format.empty() && a.export_format != "gz-hydrodynamics" &&
        a.export_format != "uuv-fossen")
        usage_error("--export takes gz-hydrodynamics or uuv-fossen, not " + a.export_format);
    if (a.export_format.empty() != a.export_file.empty())
        usage_error("--export and --export-file go together");
    if (std::isfinite(a.export_omega)) {
        const std::string problem = undertow::limits::wave_condition_problem(
            a.export_omega, a.heading_deg * kPi / 180, 0.0, a.submergence);
        if (!problem.empty()) usage_error("--export-omega: " + problem);
    }
    if (a.export_name.empty() || a.export_name.find_first_of("<>&\"'") != std::string::npos)
        usage_error("--export-name: a model name without < > & \" '");
    return a;
}

nlohmann::json term_json(cplx z, double amplitude) {
    return {{"amplitude", amplitude * std::abs(z)},
            {"phase_deg", std::abs(z) > 0 ? std::arg(z) * 180 / kPi : 0.0}};
}

nlohmann::json modes_json(const TransferTerms &t, double amplitude) {
    nlohmann::json modes = nlohmann::json::array();
    for (int j = 0; j < 6; ++j)
        modes.push_back({{"mode", kModes[j]},
                         {"unit", j < 3 ? "N" : "N m"},
                         {"froude_krylov", term_json(t.froude_krylov[j], amplitude)},
                         {"diffraction", term_json(t.diffraction[j], amplitude)},
                         {"fins", term_json(t.fins[j], amplitude)},
                         {"total", term_json(t.total[j], amplitude)}});
    return modes;
}

void print_table(const TransferTerms &t, double omega, double amplitude) {
    std::printf("omega %.4g rad/s  k %.4g 1/m  omega_e %.4g rad/s  (amplitude, phase deg)\n", omega,
                t.k, t.omega_e);
    std::printf("%-6s %-5s %22s %22s %22s %22s\n", "mode", "unit", "froude_krylov", "diffraction",
                "fins", "total");
    for (int j = 0; j < 6; ++j) {
        std::printf("%-6s %-5s", kModes[j], j < 3 ? "N" : "N m");
        for (const ModeVector *v : {&t.froude_krylov, &t.diffraction, &t.fins, &t.total}) {
            const cplx z = (*v)[j];
            std::printf(" %12.5g %8.2f", amplitude * std::abs(z),
                        std::abs(z) > 0 ? std::arg(z) * 180 / kPi : 0.0);
        }
        std::printf("\n");
    }
}

nlohmann::json matrix_json(const Matrix6d &m) {
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < 6; ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
        rows.push_back(row);
    }
    return rows;
}

void print_matrix(const char *name, const char *unit, const Matrix6d &m) {
    std::printf("%s (%s; row: load mode, column: motion mode)\n", name, unit);
    for (int i = 0; i < 6; ++i) {
        std::printf("  %-6s", kModes[i]);
        for (int j = 0; j < 6; ++j) std::printf(" %12.5g", m(i, j));
        std::printf("\n");
    }
}

int run(const Args &a) {
    std::string config = "{}";
    if (!a.config.empty()) {
        config = undertow::read_regular_file(a.config, "configuration");
    }
    undertow::Config cfg = undertow::Config::parse(config);
    WavesSetup s = read_waves_config(cfg);
    cfg.check_all_keys_used();
    // A database model is a table, not a mesh: its strips would be the
    // default mesh's, silently.
    if (s.use_database)
        throw undertow::Error(ENV_ERROR,
                              a.config +
                                  ": a database model (\"model\": \"database\"); mesh2forces "
                                  "computes a mesh's strips. Evaluate the database with `undertow "
                                  "eval waves --config " +
                                  a.config +
                                  "`, or hold a mesh against it with `mesh2forces MESH "
                                  "--against " +
                                  s.database.path + "`");
    if (!a.mesh.empty()) s.mesh = a.mesh;
    s.appendages.insert(s.appendages.end(), a.appendages.begin(), a.appendages.end());
    if (a.depth_set) s.water.depth = a.depth;
    if (a.strips_set || a.config.empty()) s.strips = a.strips;
    if (!a.coefficients.empty())
        s.options.deep_free_surface = a.coefficients == "deep_free_surface";
    if (!a.corrections.empty()) s.options.corrections_3d = a.corrections == "3d";
    if (!a.free_surface.empty()) {
        s.options.free_surface_3d = a.free_surface == "on" ? StripOptions::FreeSurface3d::on
                                    : a.free_surface == "off"
                                        ? StripOptions::FreeSurface3d::off
                                        : StripOptions::FreeSurface3d::automatic;
    }
    const bool talk = !a.quiet && !a.json;
    if (!a.quiet)
        std::cerr << "mesh2forces: loading and slicing " << s.mesh << " into " << s.strips
                  << " strips\n";
    VehicleBody v = build_vehicle(s);
    if (talk)
        for (const auto &m : v.messages) std::cerr << "mesh2forces: " << m << "\n";
    if (talk && v.model->flow()) {
        const FlowSolveReport &r = v.model->flow()->report();
        const FlowConvergence c = v.model->flow()->convergence();
        std::cerr << "mesh2forces: 3-D solution on " << r.panels << " panels of " << r.faces_solved
                  << " faces";
        if (r.refinement_levels > 0)
            std::cerr << " (the mesh's " << r.faces << " split " << r.refinement_levels
                      << " times)";
        std::cerr << ", " << r.iterations << " iterations";
        if (c.solved)
            std::cerr << "; added mass within " << 100 * c.largest_change << " % of its value on "
                      << r.coarse_panels << " panels";
        std::cerr << "\n";
    }
    // The free-surface solution at this depth, solved now so that its time
    // is reported apart from the loads'.
    const auto free_surface = v.model->free_surface(a.submergence);
    if (talk && free_surface)
        std::cerr << "mesh2forces: free-surface solution on " << free_surface->report().panels
                  << " patches at " << free_surface->report().wave_numbers << " wave numbers ("
                  << free_surface->report().seconds << " s"
                  << (free_surface->report().from_cache ? ", read from the disk cache" : "")
                  << ")\n";
    // The other setting, for --compare: the same mesh and sections.
    std::unique_ptr<StripModel> other;
    if (a.compare) {
        StripOptions o = s.options;
        o.corrections_3d = !o.corrections_3d;
        other = std::make_unique<StripModel>(v.sliced, v.mesh, v.model->fins(), s.water, o,
                                             v.solid.get());
    }
    const char *this_setting = s.options.corrections_3d ? "3d" : "none";
    const char *other_setting = s.options.corrections_3d ? "none" : "3d";

    const double heading = a.heading_deg * kPi / 180;
    std::vector<double> omegas;
    if (a.sweep)
        for (int i = 0; i < a.nw; ++i) omegas.push_back(a.w0 + (a.w1 - a.w0) * i / (a.nw - 1));
    else
        omegas.push_back(a.omega);
    std::vector<std::pair<double, TransferTerms>> results, compared;
    const bool tty = isatty(2);
    for (size_t i = 0; i < omegas.size(); ++i) {
        const WaveCondition c{omegas[i], heading, a.speed, a.submergence};
        results.push_back({omegas[i], v.model->transfer(c)});
        if (other) compared.push_back({omegas[i], other->transfer(c)});
        if (!a.quiet && omegas.size() > 1) {
            const size_t step = std::max<size_t>(1, omegas.size() / 10);
            if (tty)
                std::cerr << "\rmesh2forces: sweep " << i + 1 << "/" << omegas.size() << std::flush;
            else if ((i + 1) % step == 0 || i + 1 == omegas.size())
                std::cerr << "mesh2forces: sweep " << i + 1 << "/" << omegas.size() << "\n";
        }
    }
    if (tty && !a.quiet && omegas.size() > 1) std::cerr << "\n";
    double kmax = 0;
    for (auto &r : results) kmax = std::max(kmax, r.second.k);
    // The mean second-order load at each frequency, one solve each.
    std::vector<Vector6d> mean_loads;
    std::shared_ptr<const MeanWaveLoad> mean_solver;
    if (a.second_order) {
        mean_solver = v.model->mean_wave_load(a.submergence);
        for (size_t i = 0; i < omegas.size(); ++i) {
            mean_loads.push_back(v.model->mean_load(omegas[i], {heading}, a.submergence).front());
            if (!a.quiet && omegas.size() > 1 &&
                (i + 1) % std::max<size_t>(1, omegas.size() / 4) == 0)
                std::cerr << "mesh2forces: mean load " << i + 1 << "/" << omegas.size() << "\n";
        }
    }
    std::vector<std::string> warnings = body_warnings(*v.model, s.limits);
    if (mean_solver)
        for (auto &w : mean_load_warnings(mean_solver->report(), s.water, a.speed))
            warnings.push_back(w);
    for (auto &w : coefficient_warnings(*v.model, s.options.deep_free_surface))
        warnings.push_back(w);
    for (auto &w : condition_warnings(*v.model, s.limits, a.submergence, kmax))
        warnings.push_back(w);
    // Once per kind over a sweep: the first frequency where it holds.
    bool said_negative = false, said_low = false;
    for (auto &r : results)
        for (auto &w : encounter_warnings(r.first, r.second.k, a.speed, heading)) {
            bool &said = w.find("negative") != std::string::npos ? said_negative : said_low;
            if (!said) warnings.push_back(w), said = true;
        }

    nlohmann::json against, against_compared;
    if (!a.against.empty()) {
        if (!a.quiet) std::cerr << "mesh2forces: holding the model against " << a.against << "\n";
        const HydroDatabase db =
            undertow::mesh2forces::load_against(a.against, s.water, a.submergence);
        // Another body's table gives ratios that look like a verdict on the
        // strips (a sphere against the REMUS: heave 0.102, said nothing).
        if (db.displaced_volume) {
            const double mesh = v.mesh_report.volume_m3, file = *db.displaced_volume;
            const double ratio = mesh / file;
            if (std::fabs(ratio - 1) > 0.05 && !a.force)
                throw undertow::Error(
                    ENV_ERROR, s.mesh + " encloses " + std::to_string(mesh) + " m^3 and " +
                                   a.against + "'s body displaces " + std::to_string(file) +
                                   " m^3 (ratio " + std::to_string(ratio) +
                                   "): not the database's body; give --force to compare them "
                                   "anyway");
            if (std::fabs(ratio - 1) > 0.05)
                warnings.push_back("--against: the mesh's volume is " + std::to_string(ratio) +
                                   " x the database body's (--force)");
        } else {
            warnings.push_back("--against: " + a.against +
                               " holds no displaced volume: that it is this mesh's body is "
                               "not checked");
        }
        against = undertow::mesh2forces::against_database(*v.model, db);
        if (other) against_compared = undertow::mesh2forces::against_database(*other, db);
    }

    std::string exported;
    if (!a.export_format.empty()) {
        undertow::mesh2forces::HydrodynamicCoefficients c;
        c.model_name = a.export_name;
        c.omega_rad_s = a.export_omega;
        c.submergence_m = a.submergence;
        c.density_kg_m3 = s.water.density;
        c.volume_m3 = v.mesh_report.volume_m3;
        c.centre_of_buoyancy = v.mesh_report.centre_of_buoyancy;
        c.source = "mesh2forces on " + s.mesh + " (corrections " + this_setting + ")";
        if (std::isfinite(a.export_omega)) {
            const Radiation r = v.model->radiation({a.export_omega, heading, 0.0, a.submergence});
            c.added_mass = r.added_mass;
            c.damping = r.damping;
        } else {
            c.added_mass = v.model->added_mass_infinite(a.submergence);
            c.damping.setZero();
        }
        const std::filesystem::path target(a.export_file);
        undertow::output::OutputFiles files(
            target.has_parent_path() ? target.parent_path().string() : ".", a.force);
        const std::string tmp = files.path_for(target.filename().string());
        std::ofstream out(tmp);
        out << undertow::mesh2forces::hydrodynamics_sdf(a.export_format, c);
        undertow::output::close_checked(out, tmp);
        files.commit();
        exported = files.final_path(target.filename().string());
    }

    std::vector<std::string> figures;
#ifdef UNDERTOW_WITH_FIGURES
    if (!a.figures.empty()) {
        undertow::output::OutputFiles files(a.figures, a.force);
        const std::string dir = files.staging();
        std::vector<undertow::mesh2forces::SweepPoint> sweep;
        for (auto &r : results) sweep.push_back({r.first, r.second});
        const std::string name = std::filesystem::path(s.mesh).filename().string();
        for (auto &f : undertow::mesh2forces::transfer_figures(
                 sweep, a.amplitude,
                 name + ", heading " + std::to_string(static_cast<int>(a.heading_deg)) + " deg",
                 dir))
            figures.push_back(f);
        figures.push_back(undertow::mesh2forces::strips_figure(v, name, dir));
        figures.push_back(undertow::mesh2forces::section_figure(v, dir));
        figures.push_back(undertow::mesh2forces::pressure_figure(s.water, a.amplitude, dir));
        if (!against.is_null())
            figures.push_back(undertow::mesh2forces::against_figure(
                against, against_compared, this_setting, other_setting, dir));
        files.commit();
        for (auto &f : figures) f = files.final_path(std::filesystem::path(f).filename().string());
    }
#else
    if (!a.figures.empty())
        throw undertow::Error(ENV_ERROR, "built without figures (UNDERTOW_BUILD_FIGURES=OFF)");
#endif

    if (a.json) {
        nlohmann::json j;
        j["mesh"] = s.mesh;
        j["condition"] = {{"amplitude_m", a.amplitude},
                          {"heading_deg", a.heading_deg},
                          {"water_depth_m", std::isfinite(s.water.depth)
                                                ? nlohmann::json(s.water.depth)
                                                : nlohmann::json("deep")},
                          {"submergence_m", a.submergence},
                          {"speed_m_s", a.speed},
                          {"strips", s.strips}};
        j["mesh_report"] = {
            {"volume_m3", v.mesh_report.volume_m3},
            {"wetted_area_m2", v.mesh_report.wetted_area_m2},
            {"centre_of_buoyancy_m",
             {v.mesh_report.centre_of_buoyancy.x(), v.mesh_report.centre_of_buoyancy.y(),
              v.mesh_report.centre_of_buoyancy.z()}},
            {"fins", v.model->fins().size()},
            {"messages", v.messages}};
        j["warnings"] = warnings;
        if (a.sweep) {
            j["sweep"] = nlohmann::json::array();
            for (auto &r : results)
                j["sweep"].push_back({{"omega_rad_s", r.first},
                                      {"omega_e_rad_s", r.second.omega_e},
                                      {"k_1_m", r.second.k},
                                      {"modes", modes_json(r.second, a.amplitude)}});
        } else {
            j["omega_rad_s"] = results[0].first;
            j["omega_e_rad_s"] = results[0].second.omega_e;
            j["k_1_m"] = results[0].second.k;
            j["modes"] = modes_json(results[0].second, a.amplitude);
        }
        j["corrections"] = this_setting;
        if (const PotentialFlow3d *f = v.model->flow())
            j["flow_3d"] = {{"panels", f->report().panels},
                            {"faces", f->report().faces},
                            {"faces_inside_the_solid", f->report().faces_inside},
                            {"iterations", f->report().iterations},
                            {"relative_residual", f->report().residual},
                            {"port_starboard_symmetric", f->report().port_starboard},
                            {"faces_solved", f->report().faces_solved},
                            {"refinement_levels", f->report().refinement_levels},
                            {"convergence", convergence_json(*f)}};
        if (free_surface) {
            const FreeSurfaceReport &r = free_surface->report();
            j["free_surface_3d"] = {{"panels", r.panels},
                                    {"wave_numbers", r.wave_numbers},
                                    {"top_depth_m", r.top_depth},
                                    {"iterations", r.iterations},
                                    {"relative_residual", r.residual}};
        } else {
            j["free_surface_3d"] = nullptr;
        }
        if (other) {
            nlohmann::json cmp = nlohmann::json::array();
            for (auto &r : compared)
                cmp.push_back(
                    {{"omega_rad_s", r.first}, {"modes", modes_json(r.second, a.amplitude)}});
            j["compare"] = {{"corrections", other_setting}, {"points", cmp}};
        }
        if (a.radiation) {
            nlohmann::json rad = nlohmann::json::array();
            for (double w : omegas) {
                const Radiation r = v.model->radiation({w, heading, a.speed, a.submergence});
                rad.push_back({{"omega_rad_s", w},
                               {"added_mass", matrix_json(r.added_mass)},
                               {"damping", matrix_json(r.damping)}});
            }
            j["radiation"] = {
                {"units", "added mass kg, kg m, kg m^2; damping kg/s, kg m/s, kg m^2/s; "
                          "[i][j]: load in mode i per motion of mode j"},
                {"points", rad},
                {"added_mass_infinite", matrix_json(v.model->added_mass_infinite(a.submergence))}};
        }
        if (a.second_order) {
            nlohmann::json points = nlohmann::json::array();
            for (size_t i = 0; i < omegas.size(); ++i) {
                nlohmann::json modes;
                for (int m = 0; m < 6; ++m) modes[kModes[m]] = mean_loads[i][m];
                points.push_back({{"omega_rad_s", omegas[i]}, {"per_m2", modes}});
            }
            const MeanLoadReport r = mean_solver->report();
            j["mean_load"] = {
                {"units", "force N/m^2, moment N m/m^2 per square metre of wave amplitude, body "
                          "FLU about the body origin; zero speed"},
                {"body", s.options.free_body ? "free" : "held"},
                {"points", points},
                {"panels", r.panels},
                {"free_surface", r.free_surface},
                {"relative_residual", r.residual}};
        }
        if (!against.is_null()) j["against"] = against;
        if (!against_compared.is_null()) j["against_compared"] = against_compared;
        if (!exported.empty()) j["exported"] = {{"format", a.export_format}, {"file", exported}};
        j["figures"] = figures;
        std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
        std::printf("%s: volume %.5g m^3, %zu strips, %zu fin(s); amplitude %g m, heading %g deg, "
                    "submergence %g m, speed %g m/s, %s\n",
                    s.mesh.c_str(), v.mesh_report.volume_m3, v.sliced.sections.size(),
                    v.model->fins().size(), a.amplitude, a.heading_deg, a.submergence, a.speed,
                    std::isfinite(s.water.depth)
                        ? ("depth " + std::to_string(s.water.depth) + " m").c_str()
                        : "deep water");
        std::printf("corrections: %s\n", this_setting);
        for (auto &r : results) print_table(r.second, r.first, a.amplitude);
        if (other) {
            std::printf("\ncorrections: %s (--compare)\n", other_setting);
            for (auto &r : compared) print_table(r.second, r.first, a.amplitude);
        }
        if (a.radiation) {
            for (double w : omegas) {
                const Radiation r = v.model->radiation({w, heading, a.speed, a.submergence});
                std::printf("\nradiation at omega %.4g rad/s, speed %g m/s\n", w, a.speed);
                print_matrix("added mass A", "kg, kg m, kg m^2", r.added_mass);
                print_matrix("damping B", "kg/s, kg m/s, kg m^2/s", r.damping);
            }
            std::printf("\n");
            print_matrix("added mass A(inf)", "kg, kg m, kg m^2",
                         v.model->added_mass_infinite(a.submergence));
        }
        if (a.second_order) {
            std::printf("\nmean second-order load, body %s, zero speed: per m^2 of amplitude "
                        "(N/m^2, N m/m^2) and at amplitude %g m (N, N m)\n",
                        s.options.free_body ? "free" : "held", a.amplitude);
            std::printf("%10s", "omega");
            for (int m = 0; m < 6; ++m) std::printf(" %11s", kModes[m]);
            std::printf("\n");
            for (size_t i = 0; i < omegas.size(); ++i) {
                std::printf("%10.4g", omegas[i]);
                for (int m = 0; m < 6; ++m) std::printf(" %11.4g", mean_loads[i][m]);
                std::printf("  per m^2\n%10s", "");
                for (int m = 0; m < 6; ++m)
                    std::printf(" %11.4g", mean_loads[i][m] * a.amplitude * a.amplitude);
                std::printf("  at %g m\n", a.amplitude);
            }
        }
        if (!against.is_null()) undertow::mesh2forces::print_against(against);
        if (!against_compared.is_null()) {
            std::printf("\ncorrections: %s (--compare)", other_setting);
            undertow::mesh2forces::print_against(against_compared);
        }
        for (auto &w : warnings) std::printf("warning: %s\n", w.c_str());
        for (auto &f : figures) std::printf("figure: %s\n", f.c_str());
        if (!exported.empty())
            std::printf("exported (%s): %s\n", a.export_format.c_str(), exported.c_str());
    }
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    const Args a = parse(argc, argv);
    try {
        return run(a);
    } catch (const std::exception &e) {
        std::cerr << "mesh2forces: " << e.what() << "\n";
        return 1;
    }
}
