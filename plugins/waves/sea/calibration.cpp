#include "undertow/waves/calibration.hpp"

#include <cmath>
#include <string>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

WaveCondition water_frame(const Water &water, const Calibration &cal, WaveCondition c) {
    if (cal.current_along_waves != 0) {
        double sigma = 0;
        wave_number_in_current(c.omega, water.depth, cal.current_along_waves, sigma, water.gravity);
        if (!(sigma > 1e-6))
            throw Error(ENV_ERROR, "calibration.current_along_waves_m_s: a current of " +
                                       std::to_string(cal.current_along_waves) +
                                       " m/s blocks waves of " + std::to_string(c.omega) +
                                       " rad/s");
        c.omega = sigma;
    }
    c.heading += cal.heading_offset;
    return c;
}

TransferTerms calibrated_transfer(const WaveModel &model, const Calibration &cal, WaveCondition c) {
    TransferTerms t = model.transfer(water_frame(model.water(), cal, c));
    if (cal.sensor_delay != 0 || cal.amplitude_scale != 1 || !cal.channels_exact()) {
        const cplx f = reported_load_factor(cal, t.omega_e);
        for (ModeVector *m :
             {&t.froude_krylov, &t.froude_krylov_3d, &t.diffraction, &t.fins, &t.total})
            for (int j = 0; j < 6; ++j) (*m)[j] *= f * cal.channel_factor(j);
    }
    return t;
}

std::complex<double> reported_load_factor(const Calibration &cal, double omega_e) {
    return cal.amplitude_scale * std::polar(1.0, -omega_e * cal.sensor_delay);
}

std::vector<WaveComponent> calibrated_sea(std::vector<WaveComponent> sea, const Calibration &cal) {
    for (WaveComponent &w : sea) {
        w.amplitude *= cal.amplitude_scale;
        w.direction += cal.heading_offset;
    }
    return sea;
}

} // namespace undertow::waves
