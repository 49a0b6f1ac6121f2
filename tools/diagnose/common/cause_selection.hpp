// The search both diagnoses share. Each round fits every effect not yet
// named on what the model still gets wrong and judges it on the held-out
// part. An effect is named only when it pays there significantly more than
// what is left pays by chance (significance.hpp's payment test, Bonferroni
// over the round's effects), when its parameters pay for themselves (an
// Akaike-like penalty) and, for an effect that claims an exact form (a
// sensor's or the sea's), when what its form leaves is noise, or no more
// structure than a freer effect of the same round that pays leaves (what
// no candidate's form explains, a record's weather, is not held against
// one). Among those, the best penalised score is named, so that of
// candidates that fit alike the one with fewer parameters wins (a compass
// offset of one angle over a tide correction of every constituent); any
// other whose held-out error is not significantly worse is a candidate
// beside it, and the cause is then not certain. What an effect is and how it is fitted belongs to
// each diagnosis; the rule that names it lives here.
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnosis.hpp"
#include "common/significance.hpp"

namespace undertow::diagnose {

struct EffectTrial {
    bool fitted = false;
    std::string why;                            // why it could not be fitted
    double heldout_mse = 0;                     // on the held-out part, with the effect added
    double parameter_count = 1;                 // what the penalty counts
    nlohmann::json parameters;                  // shown with the trial (null: not shown)
    std::vector<std::complex<double>> residual; // every row, with the effect added
    // The structure of what it leaves (StructureTest::judged false: not
    // tested), and whether the effect claims an exact form; `form_scope`
    // says which rows the test looked at (" in heave"; empty: all), and
    // only tests of the same rows are compared.
    StructureTest left;
    bool exact_form = false;
    std::string form_scope;
};

struct NamedCause {
    double heldout_mse = 0;                     // after naming it (and any joint refit)
    nlohmann::json parameters;                  // names with units
    std::string evidence;                       // one sentence a reader can check
    std::vector<std::string> retire;            // effects it makes moot (a tide carries its mean)
    std::vector<std::complex<double>> residual; // every row, after naming it
};

struct CauseSearch {
    // Fits the effect on what is left; called for every effect each round.
    std::function<EffectTrial(const std::string &effect)> trial;
    // Takes the chosen effect into the model; called once per named cause,
    // after the trials of its round.
    std::function<NamedCause(const std::string &effect)> name;
};

struct CauseJudging {
    std::vector<double> weight;  // per row
    std::vector<size_t> heldout; // the held-out rows, in their sequences' order
    double alpha = 0.01;         // the level of each round's tests together
    double min_gain = 0;         // and a floor on the relative fall of the held-out mean square
};

struct CauseSelection {
    std::vector<DiagnosedCause> causes;                  // in the order named
    nlohmann::json not_named = nlohmann::json::object(); // the last round's trials
};

CauseSelection select_causes(std::vector<std::string> effects,
                             std::vector<std::complex<double>> residual, double heldout_mse,
                             const CauseJudging &judging, const CauseSearch &search,
                             const std::function<void(const std::string &)> &progress);

} // namespace undertow::diagnose
