// Numbers as a report prints them: to a stated number of decimals, or of
// significant figures, so that a value carries the digits the data support
// and no more (an RMS of 0.180011 N reads 0.18).
#pragma once

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

inline std::string fixed(double v, int decimals = 3) {
    std::ostringstream s;
    s.precision(decimals);
    s << std::fixed << v;
    return s.str();
}

inline std::string significant(double v, int digits = 3) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

// Every floating-point number in j to `digits` significant figures, for a
// reader; what a program loads (an extended configuration) stays exact.
inline nlohmann::json rounded(const nlohmann::json &j, int digits = 4) {
    if (j.is_number_float()) return std::stod(significant(j.get<double>(), digits));
    nlohmann::json out = j;
    if (out.is_structured())
        for (auto &v : out) v = rounded(v, digits);
    return out;
}

} // namespace undertow::diagnose
