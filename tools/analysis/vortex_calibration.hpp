// Fits the vortex field's statistics to a measured or forecast field on a
// grid: mean speed, speed spread and the spatial correlation length of the
// velocity. The core radii (and with them the vortex spacing, kept at the
// default's 6.4 mean core radii) set the correlation length; the velocity
// scale then sets the mean speed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "undertow/vortex/vortex_params.hpp"

namespace undertow::currents {

struct FieldStats {
    double mean_speed = 0, std_speed = 0, correlation_length_m = 0;
    size_t samples = 0;
};

// u, v on an nx by ny grid (row-major, x fastest), valid[i] = 0 where there
// is no value. The correlation length is where the autocorrelation of the
// velocity fluctuations along x and y first falls below 1/e.
FieldStats grid_statistics(const std::vector<double> &x, const std::vector<double> &y,
                           const std::vector<double> &u, const std::vector<double> &v,
                           const std::vector<uint8_t> &valid);

struct VortexCalibration {
    vortex::VortexFieldParams params;
    FieldStats target, before, after;
    double core_scale = 1; // factor on the default core radii
};

// Evaluates candidates on the same grid nodes as the target (water nodes only).
VortexCalibration calibrate_vortex(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<uint8_t> &valid, const FieldStats &target,
                                   vortex::VortexFieldParams start);

} // namespace undertow::currents
