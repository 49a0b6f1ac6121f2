#include "currents_config.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "csv_grid.hpp"

#include "field_sources.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/currents/ocean_terms.hpp"
#include "undertow/currents/station_series.hpp"
#include "undertow/currents/tidal_current.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/vortex/vortex_config.hpp"

namespace undertow::currents {

namespace {

// Sources of one composed model: far more than any real composition (the
// largest example has six), few enough to build in milliseconds.
constexpr long long kSourcesMax = 1024;

std::string source_type(const Config &c) {
    return c.choice("type", "",
                    {"uniform", "vortex", "grid", "tide", "station", "noise", "inertial", "shear",
                     "boundary_layer"});
}

struct Context {
    std::string data_dir; // base of relative file paths; empty: the working folder
    double epoch_unix_s;
    std::optional<LocalTangentPlane> origin;
    std::vector<std::string> *notes;
};

DepthProfile read_profile(const Config &c) {
    DepthProfile p;
    const std::string kind = c.choice("type", "uniform", {"uniform", "log", "power"});
    p.kind = kind == "log"     ? DepthProfile::Kind::Log
             : kind == "power" ? DepthProfile::Kind::Power
                               : DepthProfile::Kind::Uniform;
    p.water_depth_m = c.number("water_depth_m", 20.0, 0.01, 12000.0);
    p.reference_depth_m = c.number("reference_depth_m", 0.0, 0.0, p.water_depth_m);
    p.roughness_m = c.number("roughness_m", 0.001, 1e-6, 10.0);
    p.exponent = c.number("exponent", 1.0 / 7.0, 0.0, 10.0);
    if (p.kind != DepthProfile::Kind::Uniform &&
        p.water_depth_m - p.reference_depth_m <= p.roughness_m)
        throw Error(ENV_ERROR, "config key '" + c.path_of("reference_depth_m") +
                                   "': the reference must lie above the sea floor");
    return p;
}

std::unique_ptr<CurrentSource> make_source(const Config &c, const Context &ctx);

std::string resolve(const Context &ctx, const std::string &file) {
    if (file.empty() || file[0] == '/' || ctx.data_dir.empty()) return file;
    return ctx.data_dir + "/" + file;
}

std::unique_ptr<CurrentSource> make_grid(const Config &c, const Context &ctx) {
    const std::string file = resolve(ctx, c.text("file", ""));
    if (file.empty())
        throw Error(ENV_ERROR,
                    "config key '" + c.path_of("file") + "': a grid source needs a file");
    std::string format = c.choice("format", "auto", {"auto", "netcdf", "csv"});
    if (format == "auto")
        format = file.size() > 4 && file.substr(file.size() - 4) == ".csv" ? "csv" : "netcdf";
    GridOptions o;
    auto outside = [&](const char *key, OutsidePolicy d) {
        const std::string s = c.choice(key, d == OutsidePolicy::Clamp ? "clamp" : "discard",
                                       {"discard", "clamp", "fallback"});
        return s == "clamp"      ? OutsidePolicy::Clamp
               : s == "fallback" ? OutsidePolicy::Fallback
                                 : OutsidePolicy::Discard;
    };
    o.outside = outside("outside", OutsidePolicy::Discard);
    o.outside_time = outside("outside_time", OutsidePolicy::Discard);
    const std::string masked = c.choice("masked", "discard", {"discard", "nearest", "fallback"});
    o.masked = masked == "nearest"    ? MaskedPolicy::Nearest
               : masked == "fallback" ? MaskedPolicy::Fallback
                                      : MaskedPolicy::Discard;
    o.time = c.choice("time_interpolation", "linear", {"linear", "cubic"}) == "cubic"
                 ? TimeInterpolation::Cubic
                 : TimeInterpolation::Linear;
    o.cache_slices = static_cast<size_t>(c.integer("cache_slices", 4, 2, 1024));
    std::unique_ptr<CurrentSource> fallback;
    if (c.has("fallback")) fallback = make_source(c.child("fallback"), ctx);
    std::unique_ptr<GridReader> reader;
    const Config vars = c.child("variables");
    if (format == "netcdf") {
        NetcdfGridOptions n;
        n.path = file;
        n.u = vars.text("u", "");
        n.v = vars.text("v", "");
        n.w = vars.text("w", "");
        n.lon = vars.text("lon", "");
        n.lat = vars.text("lat", "");
        n.depth = vars.text("depth", "");
        n.time = vars.text("time", "");
        n.origin = ctx.origin;
        n.epoch_unix_s = ctx.epoch_unix_s;
        auto r = std::make_unique<NetcdfGridReader>(n);
        if (!ctx.origin)
            ctx.notes->push_back(
                "grid '" + file +
                "': no 'origin' configured; the world origin is the grid centre, " +
                std::to_string(r->origin().lat0_deg) + " N, " +
                std::to_string(r->origin().lon0_deg) + " E");
        reader = std::move(r);
    } else {
        CsvColumns cols;
        cols.time = vars.text("time", "");
        cols.x = vars.text("x", "");
        cols.y = vars.text("y", "");
        cols.z = vars.text("z", "");
        cols.u = vars.text("u", "");
        cols.v = vars.text("v", "");
        cols.w = vars.text("w", "");
        // gz-sim's timestamps are seconds of simulation time: the model's own.
        reader = std::make_unique<CsvGridReader>(file, cols, 0.0);
    }
    ctx.notes->push_back(reader->describe());
    return std::make_unique<GriddedCurrent>(std::move(reader), o, std::move(fallback));
}

std::unique_ptr<CurrentSource> make_tide(const Config &c, const Context &ctx) {
    TideParams p;
    std::vector<double> mean = c.numbers("mean", {0.0, 0.0}, 2, -20, 20);
    p.mean_u = mean[0];
    p.mean_v = mean[1];
    p.utc_phases = c.choice("phases", "relative", {"relative", "utc"}) == "utc";
    p.epoch_unix_s = ctx.epoch_unix_s;
    for (const Config &k : c.list("constituents")) {
        const std::string name = k.text("name", "");
        const Constituent *con = find_constituent(name);
        if (!con) {
            std::string known;
            for (const auto &n : constituent_names()) known += n + " ";
            throw Error(ENV_ERROR, "config key '" + k.path_of("name") +
                                       "': unknown constituent \"" + name + "\" (known: " + known +
                                       ")");
        }
        if (k.has("ellipse")) {
            const Config e = k.child("ellipse");
            p.components.push_back(from_ellipse(
                con, e.number("major_m_s", 0, 0, 20), e.number("minor_m_s", 0, -20, 20),
                e.number("inclination_deg", 0, -360, 360), e.number("phase_deg", 0, -720, 720)));
        } else {
            std::vector<double> u = k.numbers("u", {0, 0}, 2, -720, 720),
                                v = k.numbers("v", {0, 0}, 2, -720, 720);
            if (std::fabs(u[0]) > 20 || std::fabs(v[0]) > 20 || u[0] < 0 || v[0] < 0)
                throw Error(ENV_ERROR, "config key '" + k.path_of("u") +
                                           "': amplitude must be in [0, 20] m/s");
            p.components.push_back({con, u[0], u[1], v[0], v[1]});
        }
    }
    p.profile = read_profile(c.child("depth_profile"));
    return std::make_unique<TidalCurrent>(p);
}

std::unique_ptr<CurrentSource> make_station(const Config &c, const Context &ctx) {
    const std::string file = resolve(ctx, c.text("file", ""));
    if (file.empty())
        throw Error(ENV_ERROR,
                    "config key '" + c.path_of("file") + "': a station source needs a file");
    StationOptions o;
    o.epoch_unix_s = ctx.epoch_unix_s;
    o.max_gap_s = c.number("max_gap_s", 7200, 1, 1e9);
    o.clamp_outside = c.choice("outside_time", "discard", {"discard", "clamp"}) == "clamp";
    o.profile = read_profile(c.child("depth_profile"));
    auto s = std::make_unique<StationCurrent>(read_noaa_station_json(file), o);
    ctx.notes->push_back(s->describe());
    return s;
}

std::unique_ptr<CurrentSource> make_source(const Config &c, const Context &ctx) {
    const std::string type = source_type(c);
    if (type == "uniform") {
        std::vector<double> v = c.numbers("velocity", {0, 0, 0}, 3, -100, 100);
        return std::make_unique<UniformSource>(std::array<double, 3>{v[0], v[1], v[2]});
    }
    if (type == "vortex")
        return std::make_unique<VortexSource>(vortex::read_vortex_config(c.child("config")));
    if (type == "grid") return make_grid(c, ctx);
    if (type == "tide") return make_tide(c, ctx);
    if (type == "station") return make_station(c, ctx);
    if (type == "inertial") {
        // Frequency from the latitude (f = 2Ω sin φ, clockwise in the north)
        // or from a period and a sense of rotation.
        if (c.has("latitude_deg") == c.has("period_s"))
            throw Error(ENV_ERROR,
                        "config key '" + c.path_of("latitude_deg") +
                            "': an inertial source needs latitude_deg or period_s, not both");
        double f;
        if (c.has("latitude_deg")) {
            f = 2 * kEarthRotation *
                std::sin(c.number("latitude_deg", 45, -90, 90) * std::numbers::pi / 180);
        } else {
            f = 2 * std::numbers::pi / c.number("period_s", 86400, 60, 1e8);
            if (c.choice("rotation", "clockwise", {"clockwise", "counter-clockwise"}) !=
                "clockwise")
                f = -f;
        }
        return std::make_unique<InertialOscillation>(c.number("amplitude_m_s", 0.1, 0, 20), f,
                                                     c.number("phase_deg", 0, -720, 720) *
                                                         std::numbers::pi / 180);
    }
    if (type == "shear")
        return std::make_unique<VerticalShear>(c.number("du_dz_1_s", 0, -10, 10),
                                               c.number("dv_dz_1_s", 0, -10, 10),
                                               c.number("z_ref_m", 0, -1e5, 0));
    if (type == "boundary_layer") {
        const DepthProfile p = read_profile(c.child("depth_profile"));
        if (p.kind == DepthProfile::Kind::Uniform)
            throw Error(ENV_ERROR, "config key '" + c.path_of("depth_profile") +
                                       "': a boundary layer needs a log or power profile "
                                       "(a uniform current is the uniform source)");
        const std::vector<double> v = c.numbers("velocity", {0, 0}, 2, -20, 20);
        return std::make_unique<BoundaryLayer>(v[0], v[1], p);
    }
    vortex::ForecastNoise shape;
    shape.enabled = true;
    shape.correlation_length_m = c.number("correlation_length_m", 250, 1e-3, 1e8);
    shape.correlation_depth_m = c.number("correlation_depth_m", 50, 1e-3, 1e8);
    shape.correlation_time_s = c.number("correlation_time_s", 1800, 1e-3, 1e12);
    shape.modes = static_cast<int>(c.integer("modes", 32, 1, 1024));
    return std::make_unique<NoiseSource>(shape,
                                         static_cast<uint64_t>(c.integer("seed", 1, 0, INT64_MAX)),
                                         c.number("sigma_m_s", 0.05, 0, 10));
}

// The earliest start among the data sources, for the default epoch.
std::optional<double> earliest_data(const Config &root) {
    std::optional<double> best;
    const auto &j = root.raw();
    const std::string dir =
        j.contains("data_dir") && j["data_dir"].is_string() ? j["data_dir"].get<std::string>() : "";
    if (!j.contains("sources") || !j["sources"].is_array()) return best;
    for (const auto &s : j["sources"]) {
        if (!s.is_object() || !s.contains("file") || !s["file"].is_string()) continue;
        const std::string type = s.value("type", "");
        std::string file = s["file"].get<std::string>();
        if (!file.empty() && file[0] != '/' && !dir.empty()) file = dir + "/" + file;
        std::optional<double> t;
        if (type == "grid" && !(file.size() > 4 && file.substr(file.size() - 4) == ".csv"))
            t = NetcdfGridReader::first_time(file);
        else if (type == "station")
            try {
                t = read_noaa_station_json(file).unix_s.front();
            } catch (...) {
            }
        if (t && (!best || *t < *best)) best = t;
    }
    return best;
}

} // namespace

BuiltModel build_currents(const Config &c) {
    BuiltModel m;
    Context ctx{c.text("data_dir", ""), 0.0, std::nullopt, &m.notes};
    const std::string epoch = c.text("epoch", "");
    if (!epoch.empty()) {
        auto t = parse_iso8601_utc(epoch);
        if (!t)
            throw Error(ENV_ERROR,
                        "config key 'epoch': \"" + epoch + "\" is not an ISO 8601 UTC instant");
        ctx.epoch_unix_s = *t;
    } else if (auto t = earliest_data(c)) {
        ctx.epoch_unix_s = *t;
        m.notes.push_back("no 'epoch' configured; t = 0 is the first data time, " +
                          format_iso8601_utc(*t));
    }
    if (c.has("sensor")) {
        const Config s = c.child("sensor");
        m.sensor.compass_offset =
            s.number("compass_offset_deg", 0, -180, 180) * std::numbers::pi / 180;
        m.sensor.speed_gain = s.number("speed_gain", 1, 0, 100);
        const std::vector<double> b = s.numbers("bias_m_s", {0, 0}, 2, -20, 20);
        m.sensor.bias_u = b[0], m.sensor.bias_v = b[1];
    }
    if (c.has("origin")) {
        const Config o = c.child("origin");
        ctx.origin =
            LocalTangentPlane(o.number("lat_deg", 0, -90, 90), o.number("lon_deg", 0, -360, 360));
    }
    // One budget for the whole model, counted before any source is built:
    // the vortex plugin's limit on vortex terms holds for the sum over all
    // vortex sources (500 sources of 2e6 each took 7.6 GB), and the number of
    // sources is bounded (10^6 uniform sources took 2 GB and 71 s).
    const std::vector<Config> sources = c.list("sources");
    if (sources.size() > static_cast<size_t>(kSourcesMax))
        throw Error(ENV_ERROR, "config key 'sources': " + std::to_string(sources.size()) +
                                   " sources, more than the limit of " +
                                   std::to_string(kSourcesMax));
    long long vortex_terms = 0, built = 0;
    // A grid's fallback is a source too, with its own fallback in turn.
    std::function<void(const Config &)> count = [&](const Config &s) {
        if (++built > kSourcesMax)
            throw Error(ENV_ERROR, "config key 'sources': more than " +
                                       std::to_string(kSourcesMax) +
                                       " sources with the grids' fallbacks, the limit");
        const std::string type = s.has("type") ? source_type(s) : "";
        if (type == "vortex") {
            const vortex::VortexFieldParams p = vortex::read_vortex_config(s.child("config"));
            vortex_terms += static_cast<long long>(p.vortices_max) * p.layers;
            if (vortex_terms > vortex::kMaxVortexTerms)
                throw Error(ENV_ERROR, "config key 'sources': the vortex sources hold " +
                                           std::to_string(vortex_terms) +
                                           " vortices (vortices_per_layer x layers) up to '" +
                                           s.path_of("config") + "', more than the limit of " +
                                           std::to_string(vortex::kMaxVortexTerms) +
                                           " for the whole model");
        }
        if (type == "grid" && s.has("fallback")) count(s.child("fallback"));
    };
    for (const Config &s : sources) count(s);
    std::vector<Term> terms;
    for (const Config &s : sources) {
        Term t;
        t.weight = s.number("weight", 1.0, -1e3, 1e3);
        const Config r = s.child("region");
        for (int k = 0; k < 3; ++k) {
            const char *key = k == 0 ? "x_m" : k == 1 ? "y_m" : "z_m";
            if (r.has(key)) {
                auto iv = r.interval(key, {0, 0}, -1e9, 1e9);
                t.region.lo[k] = iv.first;
                t.region.hi[k] = iv.second;
            } else {
                r.interval(key, {0, 0}, -1e9, 1e9);
            }
        }
        t.region.taper_m = r.number("taper_m", 0, 0, 1e9);
        if (s.has("time_window_s")) {
            auto w = s.interval("time_window_s", {0, 0}, -1e12, 1e12);
            t.window.start_s = w.first;
            t.window.end_s = w.second;
        } else {
            s.interval("time_window_s", {0, 0}, -1e12, 1e12);
        }
        t.window.ramp_s = s.number("ramp_s", 0, 0, 1e12);
        t.source = make_source(s, ctx);
        terms.push_back(std::move(t));
    }
    m.current = std::make_unique<ComposedCurrent>(std::move(terms));
    m.epoch_unix_s = ctx.epoch_unix_s;
    return m;
}

} // namespace undertow::currents
