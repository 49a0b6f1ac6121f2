// undertow diagnose --config MODEL.json --data FILE [--holdout F | --heldout FILE] [--seed N]
// [--report DIR] [--robust]
// [--json] undertow synthesize-waves --config MODEL.json --out FILE [--noise F] [--seed N]
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/number_text.hpp"
#include "currents/diagnose_currents.hpp"
#include "model_file/model_file.hpp"
#include "output/output_files.hpp"
#include "records/current_record.hpp"
#include "records/database_record.hpp"
#include "records/heldout_join.hpp"
#include "records/wave_record.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "waves/diagnose_waves.hpp"
#include "waves/wave_synthesis.hpp"

namespace {

struct Args {
    std::string model_path, data, heldout, report, out;
    double holdout = 0.3, noise = 0.02;
    bool holdout_given = false;
    unsigned long long seed = 1;
    bool json = false, quiet = false, force = false, robust = false;
    std::vector<double> omegas, headings, speeds, submergences;
    double depth = 0; // 0: the default grid's
};

// "a,b,c" as numbers; false on anything else.
bool parse_list(const std::string &s, std::vector<double> &out) {
    out.clear();
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
        char *end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (cell.empty() || *end || !std::isfinite(v)) return false;
        out.push_back(v);
    }
    return !out.empty();
}

// Returns 0, or the exit status of a usage error (already reported).
int parse(const std::string &cmd, const std::vector<std::string> &args, Args &a) {
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string &o = args[i];
        auto value = [&](std::string &v) {
            if (i + 1 >= args.size()) {
                std::cerr << "undertow " << cmd << ": " << o << " needs a value\n";
                return false;
            }
            v = args[++i];
            return true;
        };
        // A number in (lo, hi), or [lo, hi) when lo is allowed.
        auto number = [&](double &x, double lo, double hi, bool lo_allowed, const char *what) {
            std::string v;
            if (!value(v)) return false;
            char *end = nullptr;
            x = std::strtod(v.c_str(), &end);
            if (v.empty() || *end || !((x > lo || (lo_allowed && x == lo)) && x < hi)) {
                std::cerr << "undertow " << cmd << ": " << o << " wants " << what << ", got " << v
                          << "\n";
                return false;
            }
            return true;
        };
        std::string v;
        if (o == "--config") {
            if (!value(a.model_path)) return 2;
        } else if (o == "--data" && cmd == "diagnose") {
            if (!value(a.data)) return 2;
        } else if (o == "--force") {
            a.force = true;
        } else if (o == "--report" && cmd == "diagnose") {
            if (!value(a.report)) return 2;
        } else if (o == "--out" && cmd == "synthesize-waves") {
            if (!value(a.out)) return 2;
        } else if (o == "--json" && cmd == "diagnose") {
            a.json = true;
        } else if (o == "--quiet" && cmd == "diagnose") {
            a.quiet = true;
        } else if (o == "--robust" && cmd == "diagnose") {
            a.robust = true;
        } else if (o == "--holdout" && cmd == "diagnose") {
            if (!number(a.holdout, 0, 1, false, "a fraction in (0, 1)")) return 2;
            a.holdout_given = true;
        } else if (o == "--heldout" && cmd == "diagnose") {
            if (!value(a.heldout)) return 2;
        } else if (o == "--noise" && cmd == "synthesize-waves") {
            if (!number(a.noise, 0, 10, true, "a fraction in [0, 10)")) return 2;
        } else if (cmd == "synthesize-waves" &&
                   (o == "--omegas" || o == "--headings" || o == "--headings-deg" ||
                    o == "--speeds" || o == "--submergences")) {
            if (!value(v)) return 2;
            auto &list = o == "--omegas"                              ? a.omegas
                         : o == "--headings" || o == "--headings-deg" ? a.headings
                         : o == "--speeds"                            ? a.speeds
                                                                      : a.submergences;
            if (!parse_list(v, list)) {
                std::cerr << "undertow synthesize-waves: " << o
                          << " wants numbers separated by commas, got " << v << "\n";
                return 2;
            }
        } else if (o == "--depth" && cmd == "synthesize-waves") {
            if (!number(a.depth, 0, 1e5, false, "a water depth in m")) return 2;
        } else if (o == "--seed") {
            if (!value(v)) return 2;
            char *end = nullptr;
            a.seed = std::strtoull(v.c_str(), &end, 10);
            if (v.empty() || *end || v[0] == '-') {
                std::cerr << "undertow " << cmd << ": --seed wants a whole number, got " << v
                          << "\n";
                return 2;
            }
        } else {
            std::cerr << "undertow " << cmd << ": unknown option " << o << "\n";
            return 2;
        }
    }
    return 0;
}

// A cause's parameters for a reader: four significant figures, and a
// tide's per-constituent lists left to --json and the report's table.
nlohmann::json shown_parameters(const nlohmann::json &p) {
    nlohmann::json out = p;
    if (p.is_object() && p.contains("ellipses"))
        for (const char *key : {"constituents", "ellipses", "inferred", "units"}) out.erase(key);
    return undertow::diagnose::rounded(out, 4);
}

void print_summary(const undertow::diagnose::Diagnosis &r) {
    const auto rms = [](double v) { return undertow::diagnose::significant(v, 4); };
    const std::string unit = r.rms_unit == "relative" ? " (relative)" : " " + r.rms_unit;
    std::cout << "baseline held-out RMS " << rms(r.heldout_rms_before) << unit << "\n";
    if (r.causes.empty()) std::cout << "no cause pays on held-out data\n";
    for (const auto &c : r.causes) {
        // The 3-D solution a cause carries goes on a line of its own.
        nlohmann::json shown = c.parameters, solution;
        if (shown.is_object() && shown.contains("solution")) {
            solution = shown["solution"];
            shown.erase("solution");
        }
        std::cout << "cause: " << c.effect << " " << shown_parameters(shown).dump()
                  << "  held-out RMS " << rms(c.heldout_rms_before) << " -> "
                  << rms(c.heldout_rms_after) << unit << "\n  (" << c.evidence << ")\n";
        if (solution.is_object() && solution.contains("strips")) {
            std::cout << "  3-D solution at " << solution["omega_rad_s"].get<double>() << " rad/s, "
                      << solution["submergence_m"].get<double>() << " m down (strips -> 3-D):";
            for (const auto &[key, v] : solution["strips"].items())
                std::cout << " " << key << " " << v.get<double>() << " -> "
                          << solution["corrected_3d"][key].get<double>() << ";";
            std::cout << "\n";
        }
    }
    std::cout << "extended model through the ABI: held-out RMS " << rms(r.heldout_rms_after) << unit
              << ", gain x" << undertow::diagnose::significant(r.gain(), 3) << "\n";
    if (!r.report.empty()) std::cout << "report: " << r.report << "\n";
}

} // namespace

int cmd_diagnose(const std::vector<std::string> &args) {
    Args a;
    if (int s = parse("diagnose", args, a)) return s;
    if (a.model_path.empty() || a.data.empty()) {
        std::cerr << "undertow diagnose: needs --config MODEL.json and --data FILE\n";
        return 2;
    }
    if (a.holdout_given && !a.heldout.empty()) {
        std::cerr << "undertow diagnose: --holdout F and --heldout FILE are two ways to choose "
                     "the held-out part; give one\n";
        return 2;
    }
    try {
        const nlohmann::json model = undertow::tools::read_model_file(a.model_path);
        undertow::diagnose::DiagnoseOptions o;
        o.holdout = a.holdout;
        o.heldout_file = a.heldout;
        o.report_dir = a.report;
        o.overwrite_report = a.force;
        o.robust_tide = a.robust;
        if (!a.quiet)
            o.progress = [](const std::string &m) { std::cerr << "diagnose: " << m << std::endl; };
        const bool waves = model.is_object() && model.value("plugin", "") == "waves";
        if (o.progress) o.progress("reading " + a.data);
        undertow::diagnose::Diagnosis r;
        if (waves) {
            namespace d = undertow::diagnose;
            // A BEM database is measurements too: the 3-D answer held against the model.
            const bool database = d::looks_like_database(a.data);
            if (database && !a.heldout.empty())
                throw undertow::Error(ENV_ERROR, a.data + ": a solver's database is the answer "
                                                          "held against the model; --heldout "
                                                          "takes measurements");
            // With a held-out file, each file is read whole (a time series
            // as one part) and the two joined.
            const auto rec =
                database
                    ? d::read_database_record(
                          a.data, d::database_settings_of(model.value("config", nlohmann::json())))
                : a.heldout.empty() ? d::read_wave_record(a.data, a.holdout)
                                    : d::join_heldout(d::read_wave_record(a.data, 0),
                                                      d::read_wave_record(a.heldout, 0));
            r = d::diagnose_waves(model, rec, o, a.seed);
        } else {
            if (undertow::diagnose::looks_like_wave_record(a.data))
                throw undertow::Error(ENV_ERROR, a.data +
                                                     ": wave-load data needs a waves plugin "
                                                     "model, and " +
                                                     a.model_path + " is not one");
            namespace d = undertow::diagnose;
            if (a.heldout.empty()) {
                r = d::diagnose_currents(model, d::read_current_record(a.data), o);
            } else {
                if (o.progress) o.progress("reading " + a.heldout);
                const auto joined = d::join_heldout(d::read_current_record(a.data),
                                                    d::read_current_record(a.heldout));
                o.training_samples = joined.training;
                r = d::diagnose_currents(model, joined.rec, o);
            }
        }
        if (a.json)
            std::cout << undertow::diagnose::to_json(r).dump(
                             2, ' ', false, nlohmann::json::error_handler_t::replace)
                      << "\n";
        else
            print_summary(r);
        return 0;
    } catch (const std::exception &e) {
        std::cerr << "undertow diagnose: " << e.what() << "\n";
        return 1;
    }
}

int cmd_synthesize_waves(const std::vector<std::string> &args) {
    Args a;
    if (int s = parse("synthesize-waves", args, a)) return s;
    if (a.model_path.empty() || a.out.empty()) {
        std::cerr << "undertow synthesize-waves: needs --config MODEL.json and --out FILE\n";
        return 2;
    }
    try {
        const nlohmann::json model = undertow::tools::read_model_file(a.model_path);
        if (!model.is_object() || model.value("plugin", "") != "waves")
            throw undertow::Error(ENV_ERROR, a.model_path + ": needs {\"plugin\": \"waves\", ...}");
        auto grid = undertow::diagnose::default_wave_grid();
        if (!a.omegas.empty()) grid.omegas = a.omegas;
        if (!a.headings.empty()) grid.headings_deg = a.headings;
        if (!a.speeds.empty()) grid.speeds = a.speeds;
        if (!a.submergences.empty()) grid.submergences = a.submergences;
        if (a.depth > 0) grid.depth = a.depth;
        const auto rec = undertow::diagnose::synthesize_wave_table(
            model.value("config", nlohmann::json::object()), grid, a.noise, a.seed);
        const std::filesystem::path out(a.out);
        undertow::output::OutputFiles files(
            out.has_parent_path() ? out.parent_path().string() : ".", a.force);
        undertow::diagnose::write_wave_table(
            rec, files.path_for(out.filename().string()),
            {"made by undertow synthesize-waves from " + a.model_path,
             "noise " + std::to_string(a.noise) + " of each mode's RMS load, seed " +
                 std::to_string(a.seed)});
        files.commit();
        std::cerr << "wrote " << rec.rows.size() << " measurements to " << a.out << "\n";
        return 0;
    } catch (const std::exception &e) {
        std::cerr << "undertow synthesize-waves: " << e.what() << "\n";
        return 1;
    }
}
