// What a user chooses for one diagnosis, whatever its domain.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace undertow::diagnose {

struct DiagnoseOptions {
    double holdout = 0.3; // the last fraction of the record in time
    // A held-out part given as a file of its own (records/heldout_join.hpp):
    // its name, and for currents how many of the joined record's samples,
    // from the first, are the fitted part. Empty and 0: `holdout` splits.
    std::string heldout_file;
    size_t training_samples = 0;
    bool robust_tide = false; // the tide (and the classical answer) fitted robustly (--robust)
    double min_gain = 0;      // a floor, beside the significance test, on the relative fall of the
                              // held-out mean square
    std::string report_dir;   // empty: no report
    bool overwrite_report = false; // replace files already in report_dir (--force)
    size_t threads = 0;            // wave loads: threads sweeping the conditions (0: up to 2); the
                                   // answer is the same for any
    // Wave loads take seconds to minutes: each stage is told here (may be empty).
    std::function<void(const std::string &)> progress;
};

} // namespace undertow::diagnose
