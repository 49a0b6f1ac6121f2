#include "undertow/currents/ocean_terms.hpp"

#include <numbers>
#include <string>

namespace undertow::currents {

std::string InertialOscillation::describe() const {
    return "inertial oscillation, amplitude " + std::to_string(a_) + " m/s, period " +
           std::to_string(2 * std::numbers::pi / std::fabs(f_) / 3600) + " h, " +
           (f_ > 0 ? "clockwise" : "counter-clockwise");
}

std::string VerticalShear::describe() const {
    return "vertical shear " + std::to_string(du_) + ", " + std::to_string(dv_) +
           " 1/s about z = " + std::to_string(z0_) + " m";
}

std::string BoundaryLayer::describe() const {
    const bool log = profile_.kind == DepthProfile::Kind::Log;
    return "bottom boundary layer (" +
           std::string(log ? "log, roughness " + std::to_string(profile_.roughness_m) + " m"
                           : "power " + std::to_string(profile_.exponent)) +
           "), " + std::to_string(u_) + ", " + std::to_string(v_) + " m/s at " +
           std::to_string(profile_.reference_depth_m) + " m depth in " +
           std::to_string(profile_.water_depth_m) + " m of water";
}

} // namespace undertow::currents
