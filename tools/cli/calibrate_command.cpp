// undertow calibrate: the vortex field's statistics fitted to a gridded
// current (a forecast, an HF radar's totals), written as a configuration the
// vortex plugin loads (analysis/vortex_calibration.hpp says what is fitted).
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/vortex_calibration.hpp"
#include "output/output_files.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/sdk/error.hpp"

namespace {

constexpr const char *kUsage =
    R"(usage: undertow calibrate --data GRID.nc --out VORTEX.json [--time-index I] [--force] [--json]

Fits the vortex field (one layer, no forecast noise) to the shallowest layer
of a CF NetCDF current grid at one time: the core radii (and with them the
vortex spacing) to the velocity's correlation length, the velocity scale to
its mean speed. Writes a vortex plugin configuration (domain_m in metres east
and north of the grid's centre, the frame the currents plugin gives the grid
without an origin) and prints the statistics before and after.

  --data GRID.nc     the grid (the currents plugin's NetCDF reader)
  --out FILE         the configuration to write; replaced only with --force
  --time-index I     the time slice to fit (default 0)
  --force            replace FILE
  --json             the statistics as JSON on stdout

Exit status: 0 success, 1 failure, 2 bad usage.
)";

nlohmann::json stats_json(const undertow::currents::FieldStats &s) {
    return {{"mean_speed_m_s", s.mean_speed},
            {"std_speed_m_s", s.std_speed},
            {"correlation_length_m", s.correlation_length_m},
            {"samples", s.samples}};
}

} // namespace

int cmd_calibrate(const std::vector<std::string> &args) {
    std::string data, out;
    size_t time_index = 0;
    bool force = false, json = false;
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&]() -> const std::string & {
            if (i + 1 >= args.size()) {
                std::cerr << "undertow calibrate: " << a << " needs a value\n" << kUsage;
                std::exit(2);
            }
            return args[++i];
        };
        if (a == "--data")
            data = value();
        else if (a == "--out")
            out = value();
        else if (a == "--time-index") {
            const std::string &v = value();
            if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos ||
                v.size() > 9) {
                std::cerr << "undertow calibrate: --time-index wants a whole number, got " << v
                          << "\n";
                return 2;
            }
            time_index = std::stoul(v);
        } else if (a == "--force")
            force = true;
        else if (a == "--json")
            json = true;
        else {
            std::cerr << "undertow calibrate: unknown argument " << a << "\n" << kUsage;
            return 2;
        }
    }
    if (data.empty() || out.empty()) {
        std::cerr << "undertow calibrate: needs --data GRID.nc and --out FILE\n" << kUsage;
        return 2;
    }
    try {
        using namespace undertow::currents;
        NetcdfGridOptions o;
        o.path = data;
        const NetcdfGridReader reader(o);
        const GridAxes &a = reader.axes();
        if (time_index >= std::max<size_t>(a.time_s.size(), 1))
            throw undertow::Error(ENV_ERROR, data + ": --time-index " + std::to_string(time_index) +
                                                 ", the grid has " +
                                                 std::to_string(a.time_s.size()) + " times");
        const GridSlice s = reader.read_slice(time_index);
        const size_t cells = a.x_m.size() * a.y_m.size(); // the shallowest layer comes first
        std::vector<double> u(cells), v(cells);
        std::vector<uint8_t> valid(cells);
        for (size_t i = 0; i < cells && i < s.u.size(); ++i) {
            valid[i] = !std::isnan(s.u[i]) && !std::isnan(s.v[i]);
            u[i] = valid[i] ? s.u[i] : 0.0;
            v[i] = valid[i] ? s.v[i] : 0.0;
        }
        const FieldStats target = grid_statistics(a.x_m, a.y_m, u, v, valid);
        if (target.samples < 16 || !(target.correlation_length_m > 0))
            throw undertow::Error(ENV_ERROR, data + ": " + std::to_string(target.samples) +
                                                 " water cells and no correlation length: "
                                                 "too little to fit a field to");
        const VortexCalibration cal =
            calibrate_vortex(a.x_m, a.y_m, valid, target, undertow::vortex::VortexFieldParams{});
        const auto &p = cal.params;
        const nlohmann::json config = {
            {"seed", p.seed},
            {"layers", 1},
            {"vortices_per_layer", p.vortices_max},
            {"domain_m", {p.domain_m[0], p.domain_m[1], p.domain_m[2], p.domain_m[3]}},
            {"core_radius_range", {p.core_radius_min, p.core_radius_max}},
            {"circulation_range", {p.circulation_min, p.circulation_max}},
            {"velocity_scale", p.velocity_scale},
            {"noise", {{"enabled", false}}}};
        undertow::output::OutputFiles files(std::filesystem::path(out).parent_path().empty()
                                                ? "."
                                                : std::filesystem::path(out).parent_path().string(),
                                            force);
        const std::string name = std::filesystem::path(out).filename().string();
        {
            const std::string temp = files.path_for(name);
            std::ofstream f(temp);
            f << config.dump(2) << "\n";
            undertow::output::close_checked(f, temp);
        }
        files.commit();
        const nlohmann::json report = {{"data", data},
                                       {"time_index", time_index},
                                       {"config", files.final_path(name)},
                                       {"target", stats_json(cal.target)},
                                       {"vortex_before", stats_json(cal.before)},
                                       {"vortex_after", stats_json(cal.after)},
                                       {"core_scale", cal.core_scale}};
        if (json) {
            std::cout << report.dump(2) << "\n";
        } else {
            std::printf("%s, time %zu: mean speed %.3f m/s, spread %.3f m/s, correlation length "
                        "%.2f km over %zu water cells\n",
                        data.c_str(), time_index, target.mean_speed, target.std_speed,
                        target.correlation_length_m / 1000, target.samples);
            std::printf("vortex field, default: %.3f m/s, %.3f m/s, %.2f km\n",
                        cal.before.mean_speed, cal.before.std_speed,
                        cal.before.correlation_length_m / 1000);
            std::printf("vortex field, fitted:  %.3f m/s, %.3f m/s, %.2f km (cores x %.3g, %d "
                        "vortices)\nwrote %s\n",
                        cal.after.mean_speed, cal.after.std_speed,
                        cal.after.correlation_length_m / 1000, cal.core_scale, p.vortices_max,
                        files.final_path(name).c_str());
        }
        return 0;
    } catch (const std::exception &e) {
        std::cerr << "undertow calibrate: " << e.what() << "\n";
        return 1;
    }
}
