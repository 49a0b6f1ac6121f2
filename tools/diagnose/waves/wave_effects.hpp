// The candidate effects undertow diagnose tries on wave-load measurements.
// Each is one number of the wave plugin's own configuration
// (docs/diagnose.md lists them with units):
//
//   diffraction_inertia  calibration.added_mass_scale      the sectional added mass
//   radiation_damping    calibration.wave_damping_scale    the wave (radiation) damping
//   fin_lift             calibration.fin_lift_scale        the fins' lift at speed
//   time_delay           calibration.sensor_delay_s        a lag of the load sensor
//   amplitude_scale      calibration.wave_amplitude_scale  the wave probe's calibration
//   heading_offset       calibration.heading_offset_deg    where the waves really come from
//   doppler_current      calibration.current_along_waves_m_s  a current along the waves
//   channel_gain_<mode>  calibration.channel_gain, channel_phase_deg  one load cell's gain
//                        and phase (surge, sway, heave, roll, pitch, yaw)
//   corrections_3d       "corrections": "3d"   the 3-D solution on the mesh, switched on
//                        (a baseline of strips alone; nothing is fitted)
//
// The first four and the channels enter the load linearly and are fitted in
// closed form; the delay, heading and current by a grid and Brent's search
// (common/bracketed_minimum.hpp). Weighted least squares,
// each mode's error relative to its measured RMS load.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "waves/wave_model.hpp"

namespace undertow::diagnose {

std::vector<std::string> wave_effect_names();

// What the effect is a claim about: "model_term" (the body's physics),
// "sensor" (the load cell) or "sea_state" (the waves as stated).
std::string wave_effect_kind(const std::string &name);
// The one mode a channel effect acts on (0 surge .. 5 yaw), -1 for the others.
int wave_effect_mode(const std::string &name);
// What the held-out penalty counts: 2 for a channel's complex factor, else 1.
int wave_effect_parameter_count(const std::string &name);

// The weighted squared error of a prediction on the rows in `use`.
struct WaveFit {
    const WaveRecord &rec;
    const WaveLoadPredictor &model;
    std::vector<double> weight; // per row: 1 / (the mode's RMS measured load)²
    std::vector<char> train;    // per row: 1 if the fit may see it
    double error(const std::vector<cplx> &predicted, bool heldout) const;
};

// p with effect `name` fitted on the training rows, the other numbers held.
// std::nullopt with `why` when the data cannot carry it.
std::optional<WaveParameters> fit_wave_effect(const std::string &name, const WaveFit &fit,
                                              WaveParameters p, std::string &why);

// Every named effect refitted together: the term scales jointly by linear
// least squares, the others one at a time, three rounds. linear_only: the
// scales and channels alone, in one round (no new sweep of the plugin).
WaveParameters refit_wave_effects(const std::vector<std::string> &names, const WaveFit &fit,
                                  WaveParameters p, bool linear_only = false);

// The effect's parameters, named with units, as p has them; for
// corrections_3d, what the 3-D solution gives (from `model`, when given).
nlohmann::json wave_effect_parameters(const std::string &name, const WaveParameters &p,
                                      const WaveLoadPredictor *model = nullptr);

// What the effect looks like in the data, in words, for the evidence.
std::string wave_effect_signature(const std::string &name);

} // namespace undertow::diagnose
