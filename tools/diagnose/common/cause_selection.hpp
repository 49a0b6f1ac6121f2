// The search both diagnoses share. Each round fits every effect not yet
// named on what the model still gets wrong, scores it on the held-out part
// with a penalty per fitted parameter, and names the best one while it pays
// at least min_gain of the held-out mean square error. What an effect is and
// how it is fitted belongs to each diagnosis; the rule that names it lives here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

struct EffectTrial {
    bool fitted = false;
    std::string why;            // why it could not be fitted
    double heldout_mse = 0;     // on the held-out part, with the effect added
    double parameter_count = 1; // what the penalty counts
    nlohmann::json parameters;  // shown with the trial (null: not shown)
};

struct NamedCause {
    double heldout_mse = 0;          // after naming it (and any joint refit)
    nlohmann::json parameters;       // names with units
    std::string evidence;            // one sentence a reader can check
    std::vector<std::string> retire; // effects it makes moot (a tide carries its mean)
};

struct CauseSearch {
    // Fits the effect on what is left; called for every effect each round.
    std::function<EffectTrial(const std::string &effect)> trial;
    // Takes the chosen effect into the model; called once per named cause,
    // after the trials of its round.
    std::function<NamedCause(const std::string &effect)> name;
};

struct CauseSelection {
    nlohmann::json causes = nlohmann::json::array();     // in the order named
    nlohmann::json not_named = nlohmann::json::object(); // the last round's trials
};

CauseSelection select_causes(std::vector<std::string> effects, double baseline_heldout_mse,
                             size_t heldout_count, double min_gain, const CauseSearch &search,
                             const std::function<void(const std::string &)> &progress);

} // namespace undertow::diagnose
