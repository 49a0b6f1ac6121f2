#include "common/report_markdown.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <ios>

#include "common/number_text.hpp"

namespace undertow::diagnose {

void write_rms_table(std::ostream &md, const std::string &what, const Diagnosis &d, int digits) {
    const auto old_precision = md.precision(digits);
    const auto old_flags = md.flags();
    md.setf(std::ios::fixed, std::ios::floatfield);
    md << "| | " << what << " |\n|---|---|\n| baseline | " << d.heldout_rms_before << " |\n";
    for (const auto &c : d.causes)
        md << "| + " << c.effect << " | " << c.heldout_rms_after << " |\n";
    md << "| extended model through the ABI | " << d.heldout_rms_after << " |\n\n";
    md.flags(old_flags);
    md.precision(old_precision);
}

void write_causes_markdown(std::ostream &md, const std::vector<DiagnosedCause> &causes,
                           const nlohmann::json &extended,
                           const ParametersWriter &parameters_writer) {
    if (causes.empty())
        md << "No effect of the library paid significantly on held-out data: none is named.\n\n";
    for (const auto &c : causes) {
        md << "## " << c.effect << (c.certain() ? "" : " (a candidate)") << "\n\n"
           << c.evidence << "\n\n";
        if (!(parameters_writer && parameters_writer(md, c)))
            md << "```json\n" << rounded(c.parameters, 4).dump(2) << "\n```\n\n";
    }
    // A configuration of hundreds of lines (a tide's constituents) is read
    // from its file, not scrolled past.
    const std::string text = extended.dump(2);
    constexpr long kInlineLines = 60;
    md << "## Extended configuration\n\n";
    if (std::count(text.begin(), text.end(), '\n') < kInlineLines)
        md << "```json\n" << text << "\n```\n";
    else
        md << "In `extended_config.json` (" << std::count(text.begin(), text.end(), '\n') + 1
           << " lines).\n";
}

void write_extended_config(output::OutputFiles &files, const nlohmann::json &extended) {
    std::ofstream out(files.path_for("extended_config.json"));
    out << extended.dump(2) << "\n";
    output::close_checked(out, files.final_path("extended_config.json"));
}

void write_unexplained_markdown(std::ostream &md, const nlohmann::json &u,
                                const std::vector<std::pair<std::string, std::string>> &parts) {
    md << "## What the library does not explain\n\n";
    auto row = [&](const std::string &what, const nlohmann::json &t) {
        md << "| " << what << " | " << t.value("rms", 0.0) << " | ";
        if (!t.value("judged", false)) {
            md << "- | - | not judged |\n";
            return;
        }
        md << t["noise_rms"].get<double>() << " | " << t["statistic"].get<double>() << " (> "
           << t["threshold"].get<double>() << ") | "
           << (t["significant"].get<bool>() ? "**more than noise**" : "noise") << " |\n";
    };
    md << "| part | RMS left | noise RMS (estimated) | mean square / noise (99 % for noise) "
          "| verdict |\n|---|---|---|---|---|\n";
    row("all", u);
    for (const auto &[key, heading] : parts)
        if (u.contains(key))
            for (const auto &[name, t] : u[key].items()) row(heading + " " + name, t);
    std::string meaning = u.value("meaning", "");
    if (!meaning.empty()) meaning[0] = static_cast<char>(std::toupper(meaning[0]));
    md << "\n"
       << meaning << ". The noise is estimated from the data themselves ("
       << u.value("noise_from", "second differences")
       << " along frequency or time, where a model's error is smooth and noise is not).\n\n";
}

} // namespace undertow::diagnose
