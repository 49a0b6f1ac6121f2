#include "common/report_markdown.hpp"

#include <ios>

namespace undertow::diagnose {

void write_rms_table(std::ostream &md, const std::string &what, const nlohmann::json &d,
                     int digits) {
    const auto old_precision = md.precision(digits);
    const auto old_flags = md.flags();
    md.setf(std::ios::fixed, std::ios::floatfield);
    md << "| | " << what << " |\n|---|---|\n| baseline | " << d["heldout_rms_before"].get<double>()
       << " |\n";
    for (const auto &c : d["causes"])
        md << "| + " << c["effect"].get<std::string>() << " | "
           << c["heldout_rms_after"].get<double>() << " |\n";
    md << "| extended model through the ABI | " << d["heldout_rms_after"].get<double>() << " |\n\n";
    md.flags(old_flags);
    md.precision(old_precision);
}

void write_causes_markdown(std::ostream &md, const nlohmann::json &causes,
                           const nlohmann::json &extended) {
    if (causes.empty()) md << "No cause paid on held-out data: none is named.\n\n";
    for (const auto &c : causes)
        md << "## " << c["effect"].get<std::string>() << "\n\n"
           << c["evidence"].get<std::string>() << "\n\n```json\n"
           << c["parameters"].dump(2) << "\n```\n\n";
    md << "## Extended configuration\n\n```json\n" << extended.dump(2) << "\n```\n";
}

} // namespace undertow::diagnose
