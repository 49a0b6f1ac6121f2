#include "undertow/sdk/limits.hpp"

#include <cmath>

namespace undertow::limits {

std::string wave_condition_problem(double omega, double heading, double speed, double submergence) {
    if (!std::isfinite(omega) || !(omega >= kOmegaMin) || omega > kOmegaMax)
        return "omega must be in [1e-6, 1000] rad/s";
    if (!std::isfinite(heading) || std::fabs(heading) > kHeadingMax)
        return "heading must be finite, |heading| <= 1000 rad";
    if (!std::isfinite(speed) || std::fabs(speed) > kSpeedMax)
        return "speed must be finite, |U| <= 100 m/s";
    if (!std::isfinite(submergence) || !(submergence > 0) || submergence > kSubmergenceMax)
        return "submergence must be in (0, 1e5] m";
    return "";
}

} // namespace undertow::limits
