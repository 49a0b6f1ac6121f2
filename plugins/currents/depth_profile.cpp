#include "undertow/currents/depth_profile.hpp"

#include <algorithm>
#include <cmath>

namespace undertow::currents {

double DepthProfile::factor(double depth_m) const {
    if (kind == Kind::Uniform) return 1.0;
    const double d = std::max(0.0, depth_m);
    if (d > water_depth_m) return -1.0;
    const double hab = water_depth_m - d, hab_ref = water_depth_m - reference_depth_m;
    if (kind == Kind::Log) {
        const double z0 = roughness_m;
        return std::log(std::max(hab, z0) / z0) / std::log(std::max(hab_ref, z0) / z0);
    }
    return std::pow(std::max(hab, 0.0) / hab_ref, exponent);
}

} // namespace undertow::currents
