// A vehicle's body velocities in an irregular sea, from rest: per mode 40
// sines of random phase at 0.3-3 rad/s under a spectrum peaked at `peak`
// rad/s (amplitudes 0.3 m/s for surge, sway and heave, 0.1 rad/s for the
// rotations). The radiation-memory test and benchmark judge the state-space
// load against the convolution on it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace undertow::testing {

inline std::vector<double> irregular_motion(size_t steps, double dt, double peak = 0.9) {
    std::vector<double> v(6 * steps, 0.0);
    uint64_t state = 12345;
    auto uniform = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    for (int i = 0; i < 6; ++i)
        for (int c = 0; c < 40; ++c) {
            const double w = 0.3 + 2.7 * (c + uniform()) / 40.0;
            const double amplitude = (i < 3 ? 0.3 : 0.1) * std::exp(-std::pow(w - peak, 2) / 0.5);
            const double phase = 6.283185307179586 * uniform();
            for (size_t n = 0; n < steps; ++n) {
                const double t = dt * static_cast<double>(n);
                v[6 * n + static_cast<size_t>(i)] +=
                    amplitude * std::cos(w * t + phase) * (1 - std::exp(-t / 5.0));
            }
        }
    return v;
}

} // namespace undertow::testing
