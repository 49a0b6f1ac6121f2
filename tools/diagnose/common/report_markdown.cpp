#include "common/report_markdown.hpp"

namespace undertow::diagnose {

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
