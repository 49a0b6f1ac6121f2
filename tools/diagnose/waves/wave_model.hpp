// The wave plugin as undertow diagnose fits it: the plugin's own terms and
// calibration reduced to a few numbers, and their prediction of every
// measurement built from the plugin's per-term transfer functions, taken
// through the ABI (env_wave_transfer) from two instances per water depth:
// one with the added mass alone in the diffraction term, one with the wave
// damping alone. The diffraction term is linear in the two, and the
// delay, amplitude, heading and current act on the condition and the
// result as the plugin's calibration block does (plugins/waves/calibration).
// A baseline of strips alone ("corrections": "none") gets a second pair with
// the 3-D corrections, so that switching them on is an effect as well.
#pragma once

#include <array>
#include <complex>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/wave_record.hpp"

namespace undertow::diagnose {

using cplx = std::complex<double>;

struct WaveParameters {
    // Scales of the terms; 0 is the term switched off.
    double froude_krylov = 1, added_mass = 0, wave_damping = 0, fin_lift = 0;
    double sensor_delay = 0;    // s
    double amplitude_scale = 1; // -
    double heading_offset = 0;  // rad
    double current = 0;         // m/s along the waves
    // Per mode: the load cell's complex factor (gain e^{i phase}).
    std::array<cplx, 6> channel{1, 1, 1, 1, 1, 1};
    // The plugin's 3-D corrections: 0 strips alone, 1 on. Not fitted: the
    // 3-D solution on the mesh decides them.
    double corrections_3d = 0;
};

// What a waves plugin configuration says, in those numbers.
WaveParameters wave_parameters_of(const nlohmann::json &config);
// The configuration as it was, with the terms and calibration of p.
nlohmann::json wave_config_with(const nlohmann::json &config, const WaveParameters &p);
// The configuration for water of the given depth (inf: deep water).
nlohmann::json with_depth(nlohmann::json config, double depth);

class WaveLoadPredictor {
  public:
    // threads: how many sweep the conditions (0: the machine's, at most 2).
    WaveLoadPredictor(const nlohmann::json &baseline_config, const WaveRecord &rec,
                      size_t threads = 0);
    ~WaveLoadPredictor();

    // The load of every measurement (N or N m, for its wave amplitude).
    std::vector<cplx> predict(const WaveParameters &p) const;
    // The Froude-Krylov load per row at p's heading and current: in phase
    // with the incident acceleration for a slender body; the reference the
    // residual's phase is judged against.
    std::vector<cplx> acceleration_reference(const WaveParameters &p) const;
    // The encounter frequency of every row under p.
    std::vector<double> encounter(const WaveParameters &p) const;
    // False (with why) where the current blocks a measurement's waves.
    bool admissible(const WaveParameters &p, std::string *why = nullptr) const;
    // True when the baseline is strips alone, so the 3-D corrections can be
    // switched on.
    bool can_correct_3d() const;
    // What the 3-D solution changes, from env_wave_radiation on both
    // pairs at the record's median frequency and its deepest submergence:
    // the diagonal added masses and the heave-pitch coupling A35, strips
    // and 3-D. Empty when !can_correct_3d().
    nlohmann::json corrections_3d_solution() const;

  private:
    struct Terms {
        std::array<cplx, 6> fk, added_mass, damping, fins;
        // What the 3-D corrections add to the first three (zero without them).
        std::array<cplx, 6> fk_3d{}, added_mass_3d{}, damping_3d{};
        double omega_e = 0;
    };
    const std::vector<Terms> &terms_at(double heading_offset, double current) const;

    struct Instances;
    std::unique_ptr<Instances> env_;
    const WaveRecord &rec_;
    double gravity_ = 0; // the baseline's, m/s², for the dispersion
    size_t threads_ = 0;
    std::vector<size_t> condition_of_;          // row -> distinct condition
    std::vector<const WaveMeasurement *> cond_; // a row of each distinct condition
    mutable std::mutex mutex_;
    mutable std::map<std::pair<double, double>, std::vector<Terms>> cache_;
};

// Every measurement through the ABI with the plugin configured by `config`
// (its own instance per water depth): the total term of the row's mode
// times its wave amplitude. warnings collects what the plugin said.
std::vector<cplx> simulate_wave_loads(const nlohmann::json &config, const WaveRecord &rec,
                                      std::vector<std::string> &warnings, size_t threads = 0);

} // namespace undertow::diagnose
