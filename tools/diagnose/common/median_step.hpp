// The typical spacing of a record's times, which the diagnosis and its
// figures measure gaps against (a mooring turned around, a month without
// data): the median of the steps between consecutive times.
#pragma once

#include <algorithm>
#include <vector>

namespace undertow::diagnose {

// The median of steps[i] (any order; the copy is reordered, the caller's is
// not). 0 for no steps.
inline double median_of_steps(std::vector<double> steps) {
    if (steps.empty()) return 0;
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    return steps[steps.size() / 2];
}

// The median step of ascending times.
inline double median_step(const std::vector<double> &times) {
    std::vector<double> steps;
    for (size_t i = 1; i < times.size(); ++i) steps.push_back(times[i] - times[i - 1]);
    return median_of_steps(std::move(steps));
}

} // namespace undertow::diagnose
