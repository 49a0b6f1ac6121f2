// What a current meter does to the water's velocity before it reports it:
// the `sensor` block of the currents plugin (docs/currents.md). A compass
// offset turns the horizontal velocity counter-clockwise (ENU), a speed
// gain scales it, and a bias adds to each channel. undertow diagnose names
// these as sensor effects; the plugin applies them so that its output is
// what that instrument would have recorded.
#pragma once

#include <cmath>

namespace undertow::currents {

struct SensorResponse {
    double compass_offset = 0; // rad, counter-clockwise seen from above
    double speed_gain = 1;
    double bias_u = 0, bias_v = 0; // m/s, east and north
    bool exact() const {
        return compass_offset == 0 && speed_gain == 1 && bias_u == 0 && bias_v == 0;
    }
    void apply(double &u, double &v) const {
        const double c = std::cos(compass_offset), s = std::sin(compass_offset);
        const double ru = c * u - s * v, rv = s * u + c * v;
        u = speed_gain * ru + bias_u, v = speed_gain * rv + bias_v;
    }
};

} // namespace undertow::currents
