// undertow-figures: draws the project's figures offscreen into PNG files.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "undertow/sdk/plugin.hpp"
#include "vortex_figures.hpp"

namespace {

const char *kUsage = R"(usage: undertow-figures vortex [--config FILE] [--out DIR] [--json] [--quiet]

Draws the vortex field's figures as PNG files (OSMesa, offscreen):
  vortex_field_surface.png        speed, arrows and vortex centres at z = 0
  vortex_layers_depth.png         the "study" layers from 0 to 1000 m with centres
  vortex_speed_step_vs_smooth.png speed at a point over 20 minutes, both time modes
  vortex_drifter.png              drifter orbits, RK4 against the seed's Euler

Options:
  --config FILE   vortex plugin configuration (JSON or SDF); default: built-in
  --out DIR       output folder (default: figures), created if missing
  --json          print what was drawn and measured as JSON on stdout
  --quiet         no progress on stderr
  -h, --help      this help
Exit status: 0 success, 1 failure, 2 bad usage.
)";

} // namespace

int main(int argc, char **argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string what, config = "{}", out = "figures";
    bool json = false, quiet = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--quiet") {
            quiet = true;
        } else if ((a == "--config" || a == "--out") && i + 1 < args.size()) {
            if (a == "--out") {
                out = args[++i];
            } else {
                std::ifstream in(args[++i]);
                if (!in) {
                    std::cerr << "undertow-figures: cannot read " << args[i] << "\n";
                    return 1;
                }
                std::stringstream ss;
                ss << in.rdbuf();
                config = ss.str();
            }
        } else if (what.empty() && !a.empty() && a[0] != '-') {
            what = a;
        } else {
            std::cerr << "undertow-figures: unexpected argument " << a << "\n" << kUsage;
            return 2;
        }
    }
    if (what != "vortex") {
        std::cerr << kUsage;
        return 2;
    }
    try {
        std::filesystem::create_directories(out);
        nlohmann::json r = undertow::figures::vortex_figures(config, out, !quiet);
        if (json) std::cout << r.dump(2) << "\n";
    } catch (const std::exception &e) {
        std::cerr << "undertow-figures: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
