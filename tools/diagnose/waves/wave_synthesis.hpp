// Wave-load measurements made from a model, for the hidden-effect tests, the
// campaign and the worked example: the model's loads through the ABI on a
// grid of conditions, plus complex Gaussian noise. The same configuration,
// grid, noise and seed give the same table, bit for bit.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/wave_record.hpp"

namespace undertow::diagnose {

struct WaveTableGrid {
    std::vector<double> omegas;       // rad/s, absolute
    std::vector<double> headings_deg; // relative to body x: 0 following, 180 head seas
    std::vector<double> speeds;       // m/s
    std::vector<double> submergences; // m
    std::vector<int> modes;           // 0 surge .. 5 yaw
    double depth = std::numeric_limits<double>::infinity();
    double wave_amplitude = 0.1; // m
};

// 13 frequencies 0.6-3.0 rad/s, headings 0-180 deg by 45, speeds 0 and
// 1.5 m/s, 2 m down, surge, sway, heave, pitch and yaw: 650 measurements.
WaveTableGrid default_wave_grid();

// noise: the standard deviation of the real and of the imaginary part of
// each load, as a fraction of that mode's RMS load over the grid.
WaveRecord synthesize_wave_table(const nlohmann::json &config, const WaveTableGrid &grid,
                                 double noise, uint64_t seed);

// The frequency-domain CSV of docs/diagnose.md, with `comment` lines first.
void write_wave_table(const WaveRecord &rec, const std::string &path,
                      const std::vector<std::string> &comment = {});

} // namespace undertow::diagnose
