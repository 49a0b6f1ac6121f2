// What a measurement campaign says the model or its inputs get wrong, as
// terms of the wave plugin (the `calibration` block, docs/waves.md): each is
// an effect `undertow diagnose` can name and fit. The scales of the sectional
// coefficients and of the fin lift live in StripOptions; these act on the
// wave the body meets and on the load it reports.
#pragma once

#include <array>
#include <complex>
#include <vector>

#include "undertow/waves/sea_state.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

struct Calibration {
    double sensor_delay = 0;        // s: the reported load lags the true one (time_delay)
    double amplitude_scale = 1;     // the waves are this times the stated amplitude
    double heading_offset = 0;      // rad: the waves travel this much further counter-clockwise
    double current_along_waves = 0; // m/s: a uniform current along the waves' travel (Doppler)
    // Per mode (surge..yaw): the load cell reports gain e^{i phase} times the
    // true load of that mode (channel_gain).
    std::array<double, 6> channel_gain{1, 1, 1, 1, 1, 1};
    std::array<double, 6> channel_phase{}; // rad: the reported load leads the true one
    std::complex<double> channel_factor(int mode) const {
        return std::polar(channel_gain[static_cast<size_t>(mode)],
                          channel_phase[static_cast<size_t>(mode)]);
    }
    bool channels_exact() const {
        for (int j = 0; j < 6; ++j)
            if (channel_factor(j) != std::complex<double>(1, 0)) return false;
        return true;
    }
};

// These two functions are the whole of the calibration's maths, for the
// plugin and for undertow diagnose's fitted form alike.

// The condition as the body meets it in the water's frame: ω the intrinsic
// frequency, the heading turned by the offset. Throws undertow::Error where
// the current blocks the waves.
WaveCondition water_frame(const Water &water, const Calibration &cal, WaveCondition c);

// The reported load per unit of the load the stated wave makes, at encounter
// frequency ω_e: the amplitude scale times the sensor delay's e^{-i ω_e τ}
// (every mode alike; the channels' own factors come on top).
std::complex<double> reported_load_factor(const Calibration &cal, double omega_e);

// The transfer terms (physics.md section 1 phases, per metre of the stated
// amplitude) at a condition whose ω is the absolute frequency a fixed probe
// sees: the model is solved in the water's frame at the intrinsic frequency,
// the heading is turned by the offset, every term is scaled and delayed
// by e^{-i ω_e τ}, and each mode takes its channel's factor.
TransferTerms calibrated_transfer(const WaveModel &model, const Calibration &cal, WaveCondition c);

// The sea as it really is: amplitudes scaled and directions turned.
std::vector<WaveComponent> calibrated_sea(std::vector<WaveComponent> sea, const Calibration &cal);

} // namespace undertow::waves
