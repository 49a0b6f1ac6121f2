// The wave plugin's configuration keys (docs/waves.md lists them all) read
// into plain settings.
#pragma once

#include <string>

#include "undertow/sdk/config.hpp"
#include "undertow/waves/calibration.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/sea_state.hpp"
#include "undertow/waves/strip_model.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/vehicle_body.hpp"

namespace undertow::waves {

struct WavesSetup {
    std::string mesh = "builtin:remus100";
    MeshFrame frame;
    int strips = 40;
    Water water;
    StripOptions options;
    FinOptions fins;
    SeaSpec sea;
    double submergence = 2.0; // nominal, m
    double speed = 0.0;       // nominal, m/s
    ValidityLimits limits;
    Calibration calibration;
};

// Throws undertow::Error naming the key.
WavesSetup read_waves_config(const Config &c);

// The vehicle the setup names: a built-in mesh or a file.
VehicleBody build_vehicle(const WavesSetup &s);

} // namespace undertow::waves
