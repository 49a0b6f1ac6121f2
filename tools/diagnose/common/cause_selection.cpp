#include "common/cause_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace undertow::diagnose {

CauseSelection select_causes(std::vector<std::string> left, double current_mse,
                             size_t heldout_count, double min_gain, const CauseSearch &search,
                             const std::function<void(const std::string &)> &progress) {
    CauseSelection out;
    nlohmann::json tried = nlohmann::json::object();
    const double held = static_cast<double>(std::max<size_t>(heldout_count, 1));
    while (!left.empty()) {
        std::optional<std::string> best;
        double best_score = current_mse;
        for (const std::string &effect : left) {
            const EffectTrial t = search.trial(effect);
            if (!t.fitted) {
                tried[effect] = {{"fitted", false}, {"why", t.why}};
                continue;
            }
            // Each parameter must pay for itself on held-out data (an
            // Akaike-like penalty on the held-out mean square).
            const double score = t.heldout_mse * (1 + 2.0 * t.parameter_count / held);
            tried[effect] = {{"fitted", true},
                             {"heldout_rms_after", std::sqrt(t.heldout_mse)},
                             {"penalised_score", score}};
            if (!t.parameters.is_null()) tried[effect]["parameters"] = t.parameters;
            if (progress) {
                char line[160];
                std::snprintf(line, sizeof line, "round %zu: %s fitted, held-out RMS %.4g",
                              out.causes.size() + 1, effect.c_str(), std::sqrt(t.heldout_mse));
                progress(line);
            }
            if (score < best_score) best_score = score, best = effect;
        }
        if (!best || best_score > (1 - min_gain) * current_mse) break;
        const NamedCause c = search.name(*best);
        out.causes.push_back({{"effect", *best},
                              {"parameters", c.parameters},
                              {"evidence", c.evidence},
                              {"heldout_rms_before", std::sqrt(current_mse)},
                              {"heldout_rms_after", std::sqrt(c.heldout_mse)},
                              {"tried", tried}});
        if (progress) progress("named " + *best);
        tried = nlohmann::json::object();
        std::erase(left, *best);
        for (const std::string &r : c.retire) std::erase(left, r);
        current_mse = c.heldout_mse;
    }
    out.not_named = tried;
    return out;
}

} // namespace undertow::diagnose
