// The five steps every diagnosis runs, once: simulate the record with the
// configured model through the plugins' ABI and show what it gets wrong;
// name the causes one at a time while each pays on held-out data
// (cause_selection.hpp); write the extended model as a plugin
// configuration; measure it through the ABI; report. What a domain is
// (currents, wave loads) is a DiagnosisDomain: its record, its effects and
// how they are fitted, its model file, its report. A new domain is one
// more of these, not a copy of the steps.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/cause_selection.hpp"
#include "common/diagnose_options.hpp"
#include "common/diagnosis.hpp"

namespace undertow::diagnose {

// What the cause search starts from: the effects to try, what the baseline
// leaves (every row) and its held-out mean square, how the held-out part is
// judged, and the domain's fit of one effect and its naming of one.
struct CauseProblem {
    std::vector<std::string> effects;
    std::vector<std::complex<double>> residual;
    double heldout_mse = 0;
    CauseJudging judging;
    CauseSearch search;
};

class DiagnosisDomain {
  public:
    virtual ~DiagnosisDomain() = default;
    // 1-2. Simulates the record with the baseline through the ABI; fills
    // d.data (the record and its split), d.baseline (what the model gets
    // wrong) and any details of its own.
    virtual void simulate_baseline(Diagnosis &d) = 0;
    // 3. The search, once the baseline is simulated; the domain's state
    // (what is named, what is left) lives in the domain and is what
    // search's functions change.
    virtual CauseProblem cause_problem() = 0;
    // The parameters of the k-th named cause as they ended after every
    // refit (a later cause may have changed an earlier one's).
    virtual nlohmann::json final_parameters(size_t k, const std::string &effect) const = 0;
    // 4. The baseline with the named causes, {"plugin", "config"}.
    virtual nlohmann::json extended_model() const = 0;
    // 5. Runs `extended` through the ABI: d.heldout_rms_after, d.unexplained
    // and any details of its own.
    virtual void measure_extended(const nlohmann::json &extended, Diagnosis &d) = 0;
    // report.md and its figures in dir; returns report.md's path.
    virtual std::string write_report(const std::string &dir, bool overwrite,
                                     const Diagnosis &d) const = 0;
};

// Throws undertow::Error with the reason for a model that cannot be built.
Diagnosis run_diagnosis(DiagnosisDomain &domain, const DiagnoseOptions &o);

} // namespace undertow::diagnose
