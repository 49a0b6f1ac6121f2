#include "common/diagnosis.hpp"

namespace undertow::diagnose {

nlohmann::json to_json(const DiagnosedCause &c) {
    nlohmann::json j = {{"effect", c.effect},
                        {"parameters", c.parameters},
                        {"evidence", c.evidence},
                        {"heldout_rms_before", c.heldout_rms_before},
                        {"heldout_rms_after", c.heldout_rms_after},
                        {"certain", c.certain()},
                        {"tried", c.tried}};
    if (!c.alike.empty()) j["alike"] = c.alike;
    return j;
}

nlohmann::json to_json(const Diagnosis &d) {
    nlohmann::json j = d.details;
    nlohmann::json causes = nlohmann::json::array();
    for (const auto &c : d.causes) causes.push_back(to_json(c));
    j["rms_unit"] = d.rms_unit;
    j["data"] = d.data;
    j["baseline"] = d.baseline;
    j["causes"] = causes;
    j["not_named"] = d.not_named;
    j["extended_config"] = d.extended_config;
    j["heldout_rms_before"] = d.heldout_rms_before;
    j["heldout_rms_after"] = d.heldout_rms_after;
    j["gain"] = d.gain();
    j["unexplained"] = d.unexplained;
    if (!d.report.empty()) j["report"] = d.report;
    return j;
}

} // namespace undertow::diagnose
