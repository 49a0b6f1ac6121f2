// undertow-figures: draws the project's figures offscreen into PNG files.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bem_figures.hpp"
#include "currents_figures.hpp"
#include "output/output_files.hpp"
#include "second_order_figures.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "vortex_figures.hpp"

namespace {

const char *kUsage =
    R"(usage: undertow-figures vortex   [--config FILE] [--out DIR] [--force] [--json] [--quiet]
       undertow-figures currents [--data-dir DIR] [--out DIR] [--force] [--json] [--quiet]
       undertow-figures bem      [--bem-dir DIR] [--out DIR] [--force] [--json] [--quiet]
       undertow-figures second-order [--bem-dir DIR] [--out DIR] [--force] [--json] [--quiet]

Draws the vortex field's figures as PNG files (OSMesa, offscreen):
  vortex_field_surface.png        speed, arrows and vortex centres at z = 0
  vortex_layers_depth.png         the "study" layers from 0 to 1000 m with centres
  vortex_speed_step_vs_smooth.png speed at a point over 20 minutes, both time modes
  vortex_drifter.png              drifter orbits, RK4 against the source report's Euler
Draws the data-driven currents' figures (files from --data-dir):
  currents_rtofs_vs_vortex.png    RTOFS surface field beside the calibrated vortex field
  currents_tide_vs_station.png    harmonic tide fitted to NOAA s08010 against later data
Draws the wave loads against the 3-D BEM (reference.json in --bem-dir):
  waves_against_bem_remus_d2.png  ratio and phase error of heave, sway, pitch
  waves_against_bem_spheroid_d1.png  and yaw against omega per heading, with
                                  the 3-D corrections and with strips alone
  waves_free_surface_sphere.png   the sphere 0.3 m under: A and B in heave and
                                  surge against omega, with the free surface,
                                  without it, and the BEM
  waves_finite_depth_remus.png    the REMUS hull 1 m down in 2.5 m of water:
                                  A33 and B33 with the surface and the floor,
                                  without them, and the BEM
Draws the mean second-order wave load (second-order):
  waves_mean_load.png             REMUS 100 mean heave and pitch against omega
                                  at 1, 2, 3 m; the sphere of the near-surface
                                  BEM file against the small-body limit

Options:
  --config FILE   vortex plugin configuration (JSON or SDF); default: built-in
  --out DIR       output folder (default: figures), created if missing; the
                  figures appear there together once all are drawn
  --force         replace figures already in the output folder
  --data-dir DIR  folder with the shared data files (default: ../shared/data)
  --bem-dir DIR   folder with the BEM reference (default: ../shared/bem)
  --json          print what was drawn and measured as JSON on stdout
  --quiet         no progress on stderr
  -h, --help      this help
Exit status: 0 success, 1 failure, 2 bad usage.
)";

} // namespace

int main(int argc, char **argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string what, config = "{}", out = "figures", data_dir = "../shared/data",
                      bem_dir = "../shared/bem";
    bool json = false, quiet = false, force = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--quiet") {
            quiet = true;
        } else if (a == "--force") {
            force = true;
        } else if ((a == "--config" || a == "--out" || a == "--data-dir" || a == "--bem-dir") &&
                   i + 1 < args.size()) {
            if (a == "--bem-dir") {
                bem_dir = args[++i];
            } else if (a == "--data-dir") {
                data_dir = args[++i];
            } else if (a == "--out") {
                out = args[++i];
            } else {
                try {
                    config = undertow::read_regular_file(args[++i], "configuration");
                } catch (const undertow::Error &e) {
                    std::cerr << "undertow-figures: " << e.what() << "\n";
                    return 1;
                }
            }
        } else if (what.empty() && !a.empty() && a[0] != '-') {
            what = a;
        } else {
            std::cerr << "undertow-figures: unexpected argument " << a << "\n" << kUsage;
            return 2;
        }
    }
    if (what != "vortex" && what != "currents" && what != "bem" && what != "second-order") {
        std::cerr << kUsage;
        return 2;
    }
    try {
        undertow::output::OutputFiles files(out, force);
        const std::string dir = files.staging();
        nlohmann::json r =
            what == "vortex"     ? undertow::figures::vortex_figures(config, dir, !quiet)
            : what == "currents" ? undertow::figures::currents_figures(data_dir, dir, !quiet)
            : what == "bem"      ? undertow::figures::bem_figures(bem_dir, dir, !quiet)
                                 : undertow::figures::second_order_figures(bem_dir, dir, !quiet);
        files.commit();
        for (auto &f : r)
            if (f.contains("file"))
                f["file"] = files.final_path(
                    std::filesystem::path(f["file"].get<std::string>()).filename().string());
        if (json)
            std::cout << r.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } catch (const std::exception &e) {
        std::cerr << "undertow-figures: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
