// What a diagnosis finds, typed: the held-out error from the baseline
// through each named cause to the extended model measured through the ABI,
// the causes with their evidence, and what is left unexplained. The CLI and
// the report writers read it as it is; to_json writes it at the edge
// (`undertow diagnose --json`, docs/diagnose.md's keys). What only one
// domain shows (a tide's classical answer, a wave record's error against
// frequency) is that domain's blocks in `details`, written and read by it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

struct DiagnosedCause {
    std::string effect;
    nlohmann::json parameters;      // names with units, as they ended after the refits
    std::string evidence;           // one sentence a reader can check
    double heldout_rms_before = 0;  // the held-out RMS error before it was named
    double heldout_rms_after = 0;   // and after
    std::vector<std::string> alike; // effects the held-out data cannot tell it from
    nlohmann::json tried;           // its round's trials, named or not, with their verdicts

    bool certain() const { return alike.empty(); } // else a candidate, not a certain cause
};

struct Diagnosis {
    std::string rms_unit;               // of every RMS below: "m/s", or "relative" (a wave load's)
    nlohmann::json data;                // the record and its split
    nlohmann::json baseline;            // what the configured model gets wrong
    std::vector<DiagnosedCause> causes; // in the order named
    nlohmann::json not_named;           // the last round's trials
    nlohmann::json extended_config;     // {"plugin", "config"}: the plugins load it as written
    double heldout_rms_before = 0;      // the baseline's, on the held-out part
    double heldout_rms_after = 0;       // the extended model's, measured through the ABI
    nlohmann::json unexplained;         // the remainder against the noise estimated from the data
    nlohmann::json details = nlohmann::json::object(); // the domain's own blocks, by key
    std::string report;                                // report.md's path; empty: none written

    double gain() const { return heldout_rms_before / heldout_rms_after; }
};

nlohmann::json to_json(const DiagnosedCause &c);
// Every field under its own key, and the details' keys beside them.
nlohmann::json to_json(const Diagnosis &d);

} // namespace undertow::diagnose
