// Wave-load measurements for undertow diagnose (docs/diagnose.md):
//  - a frequency-domain table, header
//    omega_rad_s,wave_amplitude_m,heading_deg,water_depth_m,submergence_m,speed_m_s,mode,amplitude,phase_deg
//    (any order; the load is amplitude cos(ω_e t + phase) when the incident
//    elevation at the body origin is A cos(ω_e t); water_depth_m may be inf;
//    an optional amplitude_std states each part's standard deviation);
//  - a time series, header t_s,eta_m and any of fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm
//    (body FLU, about the body origin), with the conditions in `# key: value`
//    lines before it: omega_rad_s (one or several absolute frequencies, the
//    wave a tank makes), heading_deg, water_depth_m, submergence_m, speed_m_s.
//    The amplitude and phase of the elevation and of every load at each
//    encounter frequency are fitted by least squares, separately on the
//    first and the last part of the record in time.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace undertow::diagnose {

inline constexpr const char *kWaveModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

struct WaveMeasurement {
    double omega = 0;          // absolute wave frequency, rad/s
    double wave_amplitude = 0; // m
    double heading = 0;        // rad, relative to body x: 0 following, π head seas
    double depth = std::numeric_limits<double>::infinity(); // m
    double submergence = 0;                                 // m
    double speed = 0;                                       // m/s
    int mode = 0;                                           // 0 surge .. 5 yaw
    std::complex<double> load;                              // N or N m: amplitude e^{i phase}
    // The measurement's own standard deviation of the load's real and of
    // its imaginary part (the table's optional amplitude_std); NaN: not given.
    double load_std = std::numeric_limits<double>::quiet_NaN();
    size_t line = 0; // where it came from, for messages
    int part = -1;   // time series: 0 the training part, 1 the held-out part
};

struct WaveRecord {
    std::string file;
    bool time_series = false;
    // A solver's table (a BEM database), not an instrument's record: no
    // load cell made it, so no sensor effect is a candidate cause.
    bool computed = false;
    std::vector<WaveMeasurement> rows;
};

// The distinct conditions of a record (water depth, ω, heading, speed,
// submergence), numbered in sorted order: of[r] is row r's. Returns how
// many there are.
size_t number_conditions(const WaveRecord &rec, std::vector<size_t> &of);

// Chooses the reader by the header: t_s starts a time series. holdout is
// the last fraction in time a time series holds out; 0 fits the whole
// series as one part (its rows' part 0), for a held-out part given as a
// file of its own (records/heldout_join.hpp).
WaveRecord read_wave_record(const std::string &path, double holdout = 0.3);

// True when the file's header row names wave-load columns, so the CLI can
// say which kind of data it was given.
bool looks_like_wave_record(const std::string &path);

} // namespace undertow::diagnose
