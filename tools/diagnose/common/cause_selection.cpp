#include "common/cause_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "common/significance.hpp"

namespace undertow::diagnose {

CauseSelection select_causes(std::vector<std::string> left, std::vector<cplx> residual,
                             double current_mse, const CauseJudging &judge,
                             const CauseSearch &search,
                             const std::function<void(const std::string &)> &progress) {
    CauseSelection out;
    nlohmann::json tried = nlohmann::json::object();
    const double held = static_cast<double>(std::max<size_t>(judge.heldout.size(), 1));
    while (!left.empty()) {
        const double z_star = critical_z(left.size(), judge.alpha);
        std::map<std::string, EffectTrial> eligible;
        std::vector<std::string> order; // the round's eligible effects, as tried
        std::map<std::string, double> score_of;
        for (const std::string &effect : left) {
            EffectTrial t = search.trial(effect);
            if (!t.fitted) {
                tried[effect] = {{"fitted", false}, {"why", t.why}};
                continue;
            }
            const PaymentTest pay = test_payment(residual, t.residual, judge.weight, judge.heldout);
            // Each parameter must also pay for itself (an Akaike-like
            // penalty on the held-out mean square): a significant but tiny
            // correction is not a cause.
            const double score = t.heldout_mse * (1 + 2.0 * t.parameter_count / held);
            nlohmann::json &j = tried[effect];
            j = {{"fitted", true},
                 {"heldout_rms_after", std::sqrt(t.heldout_mse)},
                 {"penalised_score", score},
                 {"payment_z", pay.z},
                 {"critical_z", z_star}};
            if (!t.parameters.is_null()) j["parameters"] = t.parameters;
            std::string verdict;
            if (!(pay.gain > 0))
                verdict = "does not lower the held-out error";
            else if (!(pay.z > z_star))
                verdict = "pays no more than what is left pays by chance (z below critical)";
            else if (!(score < current_mse))
                verdict = "its parameters do not pay for themselves (the held-out mean square "
                          "with a penalty of 2 per parameter over the held-out count)";
            else if (!(t.heldout_mse < (1 - judge.min_gain) * current_mse))
                verdict = "below the minimum gain";
            if (!verdict.empty()) j["not_named_because"] = verdict;
            if (progress) {
                char line[200];
                std::snprintf(line, sizeof line,
                              "round %zu: %s fitted, held-out RMS %.4g, z %.3g (critical %.3g)",
                              out.causes.size() + 1, effect.c_str(), std::sqrt(t.heldout_mse),
                              pay.z, z_star);
                progress(line);
            }
            if (!verdict.empty()) continue;
            order.push_back(effect);
            score_of[effect] = score;
            eligible.emplace(effect, std::move(t));
        }
        // An exact form that leaves structure is held against the freer
        // effect that pays and leaves least on the same rows: leaving more
        // than it (a tenth of slack for its own noise) says the data show
        // something else; as little says what is left is what no
        // candidate's form explains.
        for (auto it = order.begin(); it != order.end();) {
            const EffectTrial &t = eligible.at(*it);
            if (!t.exact_form || !t.left.judged || !t.left.significant) {
                ++it;
                continue;
            }
            double least = INFINITY;
            std::string least_name;
            for (const auto &[name, f] : eligible)
                if (!f.exact_form && f.left.judged && f.form_scope == t.form_scope &&
                    f.left.statistic < least)
                    least = f.left.statistic, least_name = name;
            char numbers[160], other[160] = "";
            std::snprintf(numbers, sizeof numbers, "%.3g against %.3g for noise%s",
                          t.left.statistic, t.left.threshold, t.form_scope.c_str());
            if (!least_name.empty())
                std::snprintf(other, sizeof other, "; %s leaves %.3g", least_name.c_str(), least);
            nlohmann::json &j = tried[*it];
            if (t.left.statistic <= least / 0.9) {
                j["form_leaves"] = std::string("structure that no candidate's form explains (") +
                                   numbers + other + ")";
                ++it;
                continue;
            }
            j["not_named_because"] = std::string("an effect exact in form that leaves structure "
                                                 "noise does not explain (") +
                                     numbers + other + "): the data show something else";
            eligible.erase(*it);
            it = order.erase(it);
        }
        std::optional<std::string> best;
        double best_score = INFINITY;
        for (const std::string &effect : order)
            if (score_of.at(effect) < best_score) best_score = score_of.at(effect), best = effect;
        if (!best) break;
        // Effects the held-out data cannot tell from the best one.
        std::vector<std::string> alike;
        for (const auto &[name, t] : eligible) {
            if (name == *best) continue;
            const PaymentTest diff =
                test_payment(t.residual, eligible.at(*best).residual, judge.weight, judge.heldout);
            if (!(diff.z > z_star)) alike.push_back(name);
        }
        NamedCause c = search.name(*best);
        DiagnosedCause cause;
        cause.effect = *best;
        cause.parameters = c.parameters;
        cause.evidence = c.evidence;
        cause.heldout_rms_before = std::sqrt(current_mse);
        cause.heldout_rms_after = std::sqrt(c.heldout_mse);
        cause.alike = alike;
        cause.tried = tried;
        if (!alike.empty()) {
            cause.evidence = c.evidence + ". The held-out data cannot tell it from " + [&] {
                std::string s;
                for (const auto &a : alike) s += (s.empty() ? "" : ", ") + a;
                return s;
            }() + ": a candidate, not a certain cause";
        }
        out.causes.push_back(std::move(cause));
        if (progress)
            progress("named " + *best + (alike.empty() ? "" : " (with candidates alike)"));
        tried = nlohmann::json::object();
        std::erase(left, *best);
        for (const std::string &r : c.retire) std::erase(left, r);
        current_mse = c.heldout_mse;
        residual = std::move(c.residual);
    }
    out.not_named = tried;
    return out;
}

} // namespace undertow::diagnose
