// undertow: the command-line front of the SDK. Every number it prints comes
// through the loader and the plugins' own entry points.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2;

const char *kUsage = R"(usage: undertow COMMAND [options]

Commands:
  demo [--json]                 load each built-in plugin with its default
                                configuration and print what it computes
  info PLUGIN [--json]          handshake with a plugin (name or path) and
                                print its id, version and capabilities
  diagnose --config MODEL.json --data FILE [--holdout F | --heldout FILE2]
       [--report DIR] [--json] [--seed N] [--robust] [--quiet] [--force]
                                simulate measured currents or wave loads
                                with a model, name what it misses, extend
                                it, measure the gain on held-out data:
                                the last fraction F of the record (0.3),
                                or all of FILE2 with the fit on all of
                                FILE (docs/diagnose.md); FILE may be a BEM
                                database (Capytaine .nc, WAMIT .1/.3)
                                for a waves model; --robust fits a
                                current record's tide by reweighted
                                least squares; progress on stderr
                                unless --quiet; a report replaces files
                                in DIR only with --force
  synthesize-waves --config MODEL.json --out FILE [--noise F] [--seed N]
       [--omegas W,..] [--headings-deg DEG,..] [--speeds U,..]
       [--submergences S,..] [--depth H] [--force]
                                a wave-load table made by a waves model
                                (headings in degrees; --headings alike)
                                through the ABI, plus noise (default 0.02
                                of each mode's RMS load); replaces FILE
                                only with --force
  calibrate --data GRID.nc --out VORTEX.json [--time-index I] [--force]
       [--json]                 the vortex field's statistics fitted to a
                                current grid, written as a configuration
                                of the vortex plugin (docs/vortex.md)
  eval [PLUGIN] [--config FILE | --config-json TEXT] [--t SECONDS]
       --at X,Y,Z [--at ...] [--json]
                                current velocity (world ENU, m/s) at points
                                (world ENU, m) at time t (s since the epoch);
                                a model file {"plugin", "config"} (what
                                diagnose writes) names its own plugin

Options:
  -h, --help                    show this help and exit
  --version                     print the version and exit

Plugins are found by name in UNDERTOW_PLUGIN_PATH, then beside libundertow.
Exit status: 0 success, 1 a plugin or file failed, 2 bad usage.
)";

struct Env {
    undertow_env *env = nullptr;
    ~Env() { undertow_env_destroy(env); }
};

std::string capabilities(uint32_t c) {
    std::string s;
    if (c & ENV_CAP_CURRENTS) s += "currents ";
    if (c & ENV_CAP_CURRENT_GRADIENT) s += "current-gradient ";
    if (c & ENV_CAP_WAVES) s += "waves ";
    if (c & ENV_CAP_WAVE_KINEMATICS) s += "wave-kinematics ";
    if (c & ENV_CAP_WAVE_TRANSFER) s += "wave-transfer wave-radiation wave-impulse-response ";
    if (!s.empty()) s.pop_back();
    return s;
}

bool parse_point(const std::string &s, double p[3]) {
    char extra = 0;
    return std::sscanf(s.c_str(), "%lf,%lf,%lf%c", &p[0], &p[1], &p[2], &extra) == 3;
}

int cmd_info(const std::string &plugin, bool json) {
    undertow_plugin *p = nullptr;
    if (undertow_plugin_open(plugin.c_str(), &p) != ENV_OK) {
        std::cerr << "undertow: " << undertow_last_error(nullptr) << "\n";
        return kExitFailure;
    }
    const env_plugin_info *i = undertow_plugin_get_info(p);
    if (json) {
        nlohmann::json j = {{"id", i->plugin_id},
                            {"version", i->plugin_version},
                            {"description", i->description ? i->description : ""},
                            {"interface", std::to_string(ENV_VERSION_MAJOR(i->version)) + "." +
                                              std::to_string(ENV_VERSION_MINOR(i->version))},
                            {"capabilities", capabilities(i->capabilities)},
                            {"path", undertow_plugin_path(p)}};
        std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
        std::cout << i->plugin_id << " " << i->plugin_version << " (interface "
                  << ENV_VERSION_MAJOR(i->version) << "." << ENV_VERSION_MINOR(i->version)
                  << ")\n  " << (i->description ? i->description : "")
                  << "\n  capabilities: " << capabilities(i->capabilities)
                  << "\n  file: " << undertow_plugin_path(p) << "\n";
    }
    undertow_plugin_close(p);
    return kExitOk;
}

int evaluate(const std::string &plugin, const std::string &config, double t,
             const std::vector<double> &xyz, nlohmann::json &out, std::string &error) {
    Env e;
    env_status st = undertow_env_open(plugin.c_str(), config.c_str(), nullptr, &e.env);
    if (st >= ENV_ERROR) {
        error = undertow_last_error(nullptr);
        return kExitFailure;
    }
    size_t n = xyz.size() / 3;
    std::vector<double> uvw(xyz.size());
    st = undertow_env_current_eval(e.env, t, n, xyz.data(), uvw.data());
    if (st >= ENV_ERROR) {
        error = undertow_last_error(e.env);
        return kExitFailure;
    }
    const env_plugin_info *info = undertow_plugin_get_info(undertow_env_plugin(e.env));
    out = {{"plugin", info->plugin_id},
           {"t_s", t},
           {"status", std::string(env_status_string(st)).substr(4)},
           {"points", nlohmann::json::array()}};
    if (st != ENV_OK) out["message"] = undertow_last_error(e.env);
    for (size_t i = 0; i < n; ++i) {
        nlohmann::json pt = {{"xyz_m", {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}},
                             {"uvw_m_s", {uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2]}},
                             {"speed_m_s", std::hypot(uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2])}};
        out["points"].push_back(pt);
    }
    return kExitOk;
}

void print_table(const nlohmann::json &r) {
    std::printf("%s at t = %.1f s (%s)\n", r["plugin"].get<std::string>().c_str(),
                r["t_s"].get<double>(), r["status"].get<std::string>().c_str());
    std::printf("  %10s %10s %9s   %9s %9s %9s   %9s\n", "x [m]", "y [m]", "z [m]", "u [m/s]",
                "v [m/s]", "w [m/s]", "|V| [m/s]");
    for (const auto &p : r["points"]) {
        std::printf("  %10.1f %10.1f %9.1f   %9.4f %9.4f %9.4f   %9.4f\n",
                    p["xyz_m"][0].get<double>(), p["xyz_m"][1].get<double>(),
                    p["xyz_m"][2].get<double>(), p["uvw_m_s"][0].get<double>(),
                    p["uvw_m_s"][1].get<double>(), p["uvw_m_s"][2].get<double>(),
                    p["speed_m_s"].get<double>());
    }
    // A NaN above has its reason here, as in --json's "message".
    if (r.contains("message"))
        std::printf("  %s: %s\n", r["status"].get<std::string>().c_str(),
                    r["message"].get<std::string>().c_str());
}

int cmd_demo(bool json) {
    struct Demo {
        const char *plugin;
        const char *config;
    } demos[] = {
        {"uniform", R"({"velocity": [0.25, -0.1, 0.0]})"},
        {"vortex", "{}"},
        {"currents",
         R"({"sources": [{"type": "tide", "mean": [0.05, 0.0], "constituents": [{"name": "M2", "u": [0.4, 30], "v": [0.1, 120]}]}, {"type": "vortex", "weight": 0.5}]})"},
    };
    std::vector<double> xyz = {0, 0, 0, 150, -80, -5, -420, 310, -15, 900, 900, -60};
    nlohmann::json all = nlohmann::json::array();
    for (const Demo &d : demos) {
        nlohmann::json r;
        std::string err;
        if (evaluate(d.plugin, d.config, 0.0, xyz, r, err) != kExitOk) {
            std::cerr << "undertow demo: " << d.plugin << ": " << err << "\n";
            return kExitFailure;
        }
        r["config"] = nlohmann::json::parse(d.config);
        if (json)
            all.push_back(r);
        else {
            print_table(r);
            std::printf("\n");
        }
    }
    if (json)
        std::cout << all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return kExitOk;
}

} // namespace

int cmd_diagnose(const std::vector<std::string> &args);         // diagnose_command.cpp
int cmd_synthesize_waves(const std::vector<std::string> &args); // diagnose_command.cpp
int cmd_calibrate(const std::vector<std::string> &args);        // calibrate_command.cpp

int run(int argc, char **argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    for (const auto &a : args) {
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return kExitOk;
        }
        if (a == "--version") {
            std::cout << "undertow 0.1.0 (interface " << ENV_INTERFACE_VERSION_MAJOR << "."
                      << ENV_INTERFACE_VERSION_MINOR << ")\n";
            return kExitOk;
        }
    }
    if (args.empty()) {
        std::cerr << kUsage;
        return kExitUsage;
    }
    const std::string cmd = args[0];
    if (cmd == "diagnose") return cmd_diagnose(args);
    if (cmd == "synthesize-waves") return cmd_synthesize_waves(args);
    if (cmd == "calibrate") return cmd_calibrate(args);
    bool json = false;
    std::string config = "{}", plugin;
    double t = 0.0;
    std::vector<double> xyz;
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](const char *flag) -> std::string {
            if (i + 1 >= args.size()) {
                std::cerr << "undertow: " << flag << " needs a value\n";
                std::exit(kExitUsage);
            }
            return args[++i];
        };
        if (a == "--json") {
            json = true;
        } else if (a == "--config") {
            // A file that is no configuration throws: main's guard exits 1 with why.
            config = undertow::read_regular_file(value("--config"), "configuration");
        } else if (a == "--config-json") {
            config = value("--config-json");
        } else if (a == "--t") {
            char *end = nullptr;
            std::string v = value("--t");
            t = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end) {
                std::cerr << "undertow: --t expects seconds, got '" << v << "'\n";
                return kExitUsage;
            }
        } else if (a == "--at") {
            double p[3];
            std::string v = value("--at");
            if (!parse_point(v, p)) {
                std::cerr << "undertow: --at expects X,Y,Z in metres, got '" << v << "'\n";
                return kExitUsage;
            }
            xyz.insert(xyz.end(), p, p + 3);
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "undertow: unknown option " << a << "\n";
            return kExitUsage;
        } else if (plugin.empty()) {
            plugin = a;
        } else {
            std::cerr << "undertow: unexpected argument " << a << "\n";
            return kExitUsage;
        }
    }
    if (cmd == "demo") return cmd_demo(json);
    if (cmd == "info") {
        if (plugin.empty()) {
            std::cerr << "undertow info: which plugin?\n";
            return kExitUsage;
        }
        return cmd_info(plugin, json);
    }
    if (cmd == "eval") {
        // A model file as undertow diagnose reads and writes it,
        // {"plugin": NAME, "config": {...}} (extended_config.json), names its
        // own plugin.
        const nlohmann::json model = nlohmann::json::parse(config, nullptr, false);
        if (model.is_object() && model.size() == 2 && model.contains("plugin") &&
            model["plugin"].is_string() && model.contains("config") &&
            model["config"].is_object()) {
            if (!plugin.empty() && plugin != model["plugin"]) {
                std::cerr << "undertow eval: the model file is for plugin "
                          << model["plugin"].get<std::string>() << ", not " << plugin << "\n";
                return kExitUsage;
            }
            plugin = model["plugin"];
            config = model["config"].dump();
        }
        if (plugin.empty() || xyz.empty()) {
            std::cerr << "undertow eval: needs PLUGIN (or a model file naming it) and at least one "
                         "--at X,Y,Z\n";
            return kExitUsage;
        }
        nlohmann::json r;
        std::string err;
        if (evaluate(plugin, config, t, xyz, r, err) != kExitOk) {
            std::cerr << "undertow eval: " << err << "\n";
            return kExitFailure;
        }
        if (json)
            std::cout << r.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        else
            print_table(r);
        return kExitOk;
    }
    std::cerr << "undertow: unknown command '" << cmd << "'\n" << kUsage;
    return kExitUsage;
}

// No exception leaves as an abort: exit 1 with the message. JSON output
// replaces bytes that are not UTF-8 (a Latin-1 path) rather than throwing.
int main(int argc, char **argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception &e) {
        std::cerr << "undertow: " << e.what() << "\n";
    } catch (...) {
        std::cerr << "undertow: unexpected failure\n";
    }
    return kExitFailure;
}
