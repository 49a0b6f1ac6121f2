// A BEM code's database as wave-load measurements, so that "what the model
// gets wrong" runs on an independent 3-D answer as well as on tank data:
// the excitation (Froude-Krylov + diffraction) at every frequency and wave
// direction the file holds, in the project's conventions (the waves
// plugin's readers convert them), at the file's submergence and water
// depth, zero speed.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "records/wave_record.hpp"

namespace undertow::diagnose {

// A Capytaine NetCDF (.nc) or a WAMIT output file (.1, .3, .3fk, .3sc,
// .hst), by its name's extension (a bare WAMIT stem is not recognised).
bool looks_like_database(const std::string &path);

struct DatabaseRecordSettings {
    double wave_amplitude = 0.1; // m: the loads are linear, this only sets the table's units
    // WAMIT files hold no water, depth or submergence: these are used.
    double density = 1025, gravity = 9.81, submergence = 2.0, ulen = 1.0;
};

// The water, submergence and WAMIT length scale a waves plugin
// configuration states (its own defaults otherwise).
DatabaseRecordSettings database_settings_of(const nlohmann::json &waves_config);

// Throws undertow::Error naming the file and the variable when the reader
// refuses it.
WaveRecord read_database_record(const std::string &path, const DatabaseRecordSettings &s = {});

} // namespace undertow::diagnose
