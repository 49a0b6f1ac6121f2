// How a current measured or given at one depth scales with depth: uniform
// (DAVE's single value), a logarithmic bottom boundary layer, or a power law.
#pragma once

namespace undertow::currents {

struct DepthProfile {
    enum class Kind { Uniform, Log, Power } kind = Kind::Uniform;
    double water_depth_m = 0.0;     // sea floor at z = -water_depth_m
    double reference_depth_m = 0.0; // where the given amplitudes hold, m below the surface
    double roughness_m = 0.001;     // z0 of the log layer
    double exponent = 1.0 / 7.0;    // power law u ~ (height above bottom)^exponent

    // Factor at depth d (m, positive down); negative below the sea floor.
    double factor(double depth_m) const;
};

} // namespace undertow::currents
