// undertow diagnose --config MODEL.json --data FILE [--holdout F] [--report DIR] [--json]
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "current_record.hpp"
#include "diagnose_currents.hpp"
#include "undertow/sdk/plugin.hpp"

int cmd_diagnose(const std::vector<std::string> &args) {
    std::string model_path, data, report;
    double holdout = 0.3;
    bool json = false;
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) {
                std::cerr << "undertow diagnose: " << a << " needs a value\n";
                std::exit(2);
            }
            return args[++i];
        };
        if (a == "--config")
            model_path = value();
        else if (a == "--data")
            data = value();
        else if (a == "--report")
            report = value();
        else if (a == "--json")
            json = true;
        else if (a == "--holdout") {
            const std::string v = value();
            char *end = nullptr;
            holdout = std::strtod(v.c_str(), &end);
            if (v.empty() || *end || !(holdout > 0 && holdout < 1)) {
                std::cerr << "undertow diagnose: --holdout wants a fraction in (0, 1), got " << v
                          << "\n";
                return 2;
            }
        } else {
            std::cerr << "undertow diagnose: unknown option " << a << "\n";
            return 2;
        }
    }
    if (model_path.empty() || data.empty()) {
        std::cerr << "undertow diagnose: needs --config MODEL.json and --data FILE\n";
        return 2;
    }
    try {
        std::ifstream in(model_path);
        if (!in) throw undertow::Error(ENV_ERROR, model_path + ": cannot read the model file");
        nlohmann::json model;
        try {
            model = nlohmann::json::parse(in);
        } catch (const std::exception &e) {
            throw undertow::Error(ENV_ERROR, model_path + ": " + e.what());
        }
        const undertow::diagnose::CurrentRecord rec = undertow::diagnose::read_current_record(data);
        undertow::diagnose::DiagnoseOptions o;
        o.holdout = holdout;
        o.report_dir = report;
        const nlohmann::json r = undertow::diagnose::diagnose_currents(model, rec, o);
        if (json) {
            std::cout << r.dump(2) << "\n";
        } else {
            std::cout << "baseline held-out RMS " << r["heldout_rms_before"].get<double>()
                      << " m/s\n";
            if (r["causes"].empty()) std::cout << "no cause pays on held-out data\n";
            for (const auto &c : r["causes"])
                std::cout << "cause: " << c["effect"].get<std::string>() << "  held-out RMS "
                          << c["heldout_rms_before"].get<double>() << " -> "
                          << c["heldout_rms_after"].get<double>() << " m/s  ("
                          << c["evidence"].get<std::string>() << ")\n";
            std::cout << "extended model through the ABI: held-out RMS "
                      << r["heldout_rms_after"].get<double>() << " m/s, gain x"
                      << r["gain"].get<double>() << "\n";
            if (r.contains("report"))
                std::cout << "report: " << r["report"].get<std::string>() << "\n";
        }
        return 0;
    } catch (const std::exception &e) {
        std::cerr << "undertow diagnose: " << e.what() << "\n";
        return 1;
    }
}
