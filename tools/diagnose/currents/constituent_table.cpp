#include "currents/constituent_table.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace undertow::diagnose {

void write_constituent_table(std::ostream &md, const std::string &heading,
                             const nlohmann::json &parameters) {
    if (!parameters.contains("ellipses")) return;
    std::vector<nlohmann::json> rows(parameters["ellipses"].begin(), parameters["ellipses"].end());
    std::stable_sort(rows.begin(), rows.end(), [](const auto &a, const auto &b) {
        return a["major_m_s"].template get<double>() > b["major_m_s"].template get<double>();
    });
    const bool utc = parameters.value("phases", "") == "utc";
    char line[256];
    md << "### " << heading << "\n\n";
    if (parameters.contains("mean_m_s")) {
        std::snprintf(line, sizeof line, "Mean (u, v): (%.2f, %.2f) cm/s. ",
                      100 * parameters["mean_m_s"][0].get<double>(),
                      100 * parameters["mean_m_s"][1].get<double>());
        md << line;
    }
    md << "Current ellipses with 95 % intervals (linearised, coloured noise): minor < 0 turns "
          "clockwise, inclination counter-clockwise from east, phase "
       << (utc ? "the Greenwich lag" : "the lag behind the record's first sample")
       << ". Below SNR 2 a constituent is not told from the noise. An inferred constituent is "
          "its neighbour's ellipse at a ratio, not a measurement.\n\n"
       << "| name | period (h) | major (cm/s) | minor (cm/s) | inclination (deg) | phase (deg) "
          "| SNR |\n|---|---:|---:|---:|---:|---:|---:|\n";
    // An angle's interval past half a turn says only that the angle is not
    // known: it is printed as 180.
    for (const auto &r : rows) {
        const auto &w = r["ci95"];
        const std::string name =
            r["name"].get<std::string>() +
            (r.contains("inferred_from")
                 ? " (inferred from " + r["inferred_from"].get<std::string>() + ")"
                 : "");
        std::snprintf(
            line, sizeof line,
            "| %s | %.2f | %.2f ± %.2f | %.2f ± %.2f | %.0f ± %.0f | %.0f ± %.0f | %.3g |\n",
            name.c_str(), r["period_h"].get<double>(), 100 * r["major_m_s"].get<double>(),
            100 * w["major_m_s"].get<double>(), 100 * r["minor_m_s"].get<double>(),
            100 * w["minor_m_s"].get<double>(), r["inclination_deg"].get<double>(),
            std::min(180.0, w["inclination_deg"].get<double>()), r["phase_deg"].get<double>(),
            std::min(180.0, w["phase_deg"].get<double>()), r["snr"].get<double>());
        md << line;
    }
    md << "\n";
}

} // namespace undertow::diagnose
