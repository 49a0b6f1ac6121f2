// The part of a diagnosis report both halves write alike: the causes, each
// with its evidence and parameters, what is left unexplained, and the
// extended configuration (in the report and as its own file).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnosis.hpp"
#include "output/output_files.hpp"

namespace undertow::diagnose {

// The held-out error from the baseline through each named cause to the
// extended model measured through the ABI.
void write_rms_table(std::ostream &md, const std::string &what, const Diagnosis &d, int digits);

// A cause's parameters as a reader wants them (a table), where the domain
// knows how; false leaves them to the JSON block.
using ParametersWriter = std::function<bool(std::ostream &, const DiagnosedCause &)>;

// Each cause with its evidence and parameters, then the extended
// configuration: inline where it is short, else only its file's name.
void write_causes_markdown(std::ostream &md, const std::vector<DiagnosedCause> &causes,
                           const nlohmann::json &extended,
                           const ParametersWriter &parameters_writer = {});

// extended_config.json beside report.md: {"plugin", "config"}, which
// `undertow eval --config` and `undertow diagnose --config` load as written.
void write_extended_config(output::OutputFiles &files, const nlohmann::json &extended);

// "What the library does not explain": the diagnosis' `unexplained` block
// (the remainder against the noise estimated from the data), and each of
// its parts named in `parts` (key -> heading) as a table row.
void write_unexplained_markdown(std::ostream &md, const nlohmann::json &unexplained,
                                const std::vector<std::pair<std::string, std::string>> &parts);

} // namespace undertow::diagnose
