// The vehicle's hydrodynamic coefficients written as the <plugin> block of a
// simulator that takes Fossen-style coefficients, inside a small SDF model so
// that the file loads as it is (libsdformat) and the block can be copied into
// the user's own model:
//   gz-hydrodynamics  Gazebo Sim's Hydrodynamics system (Fortress names:
//                     ignition-gazebo-hydrodynamics-system)
//   uuv-fossen        UUV Simulator's underwater object plugin, HMFossen model
#pragma once

#include <string>

#include <Eigen/Core>

namespace undertow::mesh2forces {

struct HydrodynamicCoefficients {
    std::string model_name = "vehicle", link_name = "base_link";
    Eigen::Matrix<double, 6, 6> added_mass; // A, body FLU about the body origin: kg, kg m, kg m²
    Eigen::Matrix<double, 6, 6> damping;    // B (wave radiation), kg/s, kg m/s, kg m²/s
    double omega_rad_s = 0;                 // where A and B were taken; infinity: A(∞), B = 0
    double submergence_m = 0;
    double density_kg_m3 = 1025;
    double volume_m3 = 0;
    Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero(); // body FLU, m
    std::string source;                                           // what made the numbers
};

// "gz-hydrodynamics" or "uuv-fossen"; throws std::invalid_argument otherwise.
std::string hydrodynamics_sdf(const std::string &format, const HydrodynamicCoefficients &c);

} // namespace undertow::mesh2forces
