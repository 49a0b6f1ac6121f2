#include "common/diagnosis_driver.hpp"

#include <cmath>

namespace undertow::diagnose {

Diagnosis run_diagnosis(DiagnosisDomain &domain, const DiagnoseOptions &o) {
    auto say = [&](const std::string &m) {
        if (o.progress) o.progress(m);
    };
    Diagnosis d;
    domain.simulate_baseline(d);

    CauseProblem problem = domain.cause_problem();
    problem.judging.min_gain = o.min_gain;
    d.heldout_rms_before = std::sqrt(problem.heldout_mse);
    CauseSelection sel = select_causes(problem.effects, std::move(problem.residual),
                                       problem.heldout_mse, problem.judging, problem.search, say);
    d.causes = std::move(sel.causes);
    for (size_t k = 0; k < d.causes.size(); ++k)
        d.causes[k].parameters = domain.final_parameters(k, d.causes[k].effect);
    d.not_named = std::move(sel.not_named);

    say("measuring the extended model through the ABI");
    d.extended_config = domain.extended_model();
    domain.measure_extended(d.extended_config, d);
    if (!o.report_dir.empty()) d.report = domain.write_report(o.report_dir, o.overwrite_report, d);
    return d;
}

} // namespace undertow::diagnose
