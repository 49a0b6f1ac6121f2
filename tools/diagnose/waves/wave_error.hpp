// What a wave-load model gets wrong, in numbers: the held-out split, each
// mode's weight, the error per mode, the amplitude ratio and phase error
// against frequency, the residual by condition, and its split into the
// incident acceleration's and velocity's phase.
#pragma once

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/wave_record.hpp"

namespace undertow::diagnose {

using cplx = std::complex<double>;

extern const char *const kWaveUnits[6];

// 1 for the rows the fit may see. A frequency table holds out a seeded share
// of its conditions; a time series its last part in time; a record joined
// with a held-out file (records/heldout_join.hpp) that file's rows.
std::vector<char> split_wave_rows(const WaveRecord &rec, double holdout, uint64_t seed);

// Per row, 1 / (its mode's RMS measured training load)², so that forces and
// moments weigh alike; 0 for a mode that carries next to nothing, which
// `ignored` names with the reason.
std::vector<double> weigh_channels(const WaveRecord &rec, const std::vector<char> &train,
                                   nlohmann::json &ignored);

// Relative RMS over the rows of `part` (0 training, 1 held out, -1 all) and
// per mode in its units.
nlohmann::json error_of(const WaveRecord &rec, const std::vector<cplx> &pred,
                        const std::vector<double> &weight, const std::vector<char> &train,
                        int part);
nlohmann::json against_frequency(const WaveRecord &rec, const std::vector<cplx> &pred,
                                 const std::vector<double> &weight);
nlohmann::json by_condition(const WaveRecord &rec, const std::vector<cplx> &pred,
                            const std::vector<double> &weight, double WaveMeasurement::*field,
                            double unit);

struct PhaseSplit {
    double acceleration = 0, velocity = 0, phase_deg = 0;
};
// The share of a (weighted) complex difference in phase with the incident
// acceleration and with the velocity: the Froude-Krylov load is the
// acceleration's phase for a slender body, and v = a / (i ω_e).
PhaseSplit phase_split(const std::vector<cplx> &d, const std::vector<cplx> &ref,
                       const std::vector<double> &we, const std::vector<double> &w);

} // namespace undertow::diagnose
