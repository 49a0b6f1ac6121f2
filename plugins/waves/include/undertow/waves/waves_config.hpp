// The wave plugin's configuration keys (docs/waves.md lists them all) read
// into plain settings.
#pragma once

#include <string>

#include "undertow/sdk/config.hpp"
#include "undertow/waves/calibration.hpp"
#include "undertow/waves/hydro_database.hpp"
#include "undertow/waves/mesh_assembly.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/sea_state.hpp"
#include "undertow/waves/strip_model.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/vehicle_body.hpp"

namespace undertow::waves {

// `"model": "database"`: a BEM code's tables instead of strip theory.
struct DatabaseSpec {
    std::string format = "capytaine"; // or "wamit"
    std::string path;
    double ulen = 1.0;         // m, WAMIT's length scale
    bool motion_first = false; // WAMIT .1 rows as Capytaine's exporter writes them
};

// A mesh file of its own bolted onto the hull: fins, a sail, a dome.
struct AppendageSpec {
    std::string mesh;
    MeshFrame frame; // the file's own units and axes, read as the hull's are
    PartPose pose;   // where the mapped part sits in body FLU
};

struct WavesSetup {
    bool use_database = false;
    DatabaseSpec database;
    std::string mesh = "builtin:remus100";
    MeshFrame frame;
    std::vector<AppendageSpec> appendages;
    int strips = 40;
    Water water;
    StripOptions options;
    FinOptions fins;
    SeaSpec sea;
    double submergence = 2.0; // nominal, m
    // Given in the configuration, not defaulted: a database that states its
    // own water and depth holds them against these.
    bool submergence_given = false, water_given = false;
    double speed = 0.0; // nominal, m/s
    // env_wave_eval adds the second-order mean and slowly varying load
    // (sea/slow_drift_table.hpp); without the first order ("terms":
    // {"first_order": false}) it is that load alone.
    bool second_order = false, first_order = true;
    ValidityLimits limits;
    Calibration calibration;
};

// Throws undertow::Error naming the key.
WavesSetup read_waves_config(const Config &c);

// The vehicle the setup names: a built-in mesh or a file, with the
// appendage files posed onto it.
VehicleBody build_vehicle(const WavesSetup &s);

// The database the setup names. Its water and, where the configuration does
// not give one, its submergence become the setup's; a configured value the
// file contradicts is an error naming both.
HydroDatabase load_database(WavesSetup &s);

} // namespace undertow::waves
