// A REMUS 100 in MuJoCo: its MJCF (mesh from meshes/remus100.stl, inertia
// with the added mass folded in) and the Fossen-style loads the host applies
// each step, as UUV Simulator's underwater object does.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace undertow::mujoco_host {

// Prestero (2001) REMUS 100 rigid-body and hydrodynamic values, SI units.
struct RemusParams {
    double mass = 30.48;                        // kg
    Eigen::Vector3d cg{0.0, 0.0, -0.0196};      // centre of gravity, body FLU from the CB
    Eigen::Vector3d inertia{0.177, 3.45, 3.45}; // kg m², about the CG
    double volume = 0.031788;                   // m³, of meshes/remus100.stl
    double rho = 1025.0, g = 9.81;
    double surge_added_mass = 0.93; // kg, -X_u̇ (strip theory has none)
    // Quadratic damping, body FLU, on the velocity relative to the water:
    // X_u|u|, Y_v|v|, Z_w|w|, K_p|p|, M_q|q|, N_r|r| (kg/m, kg m²).
    std::array<double, 6> quadratic{1.62, 131.0, 131.0, 0.0013, 9.40, 9.40};
    // Linear damping at low speed (kg/s, kg m²/s): a twentieth of the
    // quadratic terms at 1 m/s or 1 rad/s, so that slow drifts settle.
    std::array<double, 6> linear{0.08, 6.55, 6.55, 0.02, 0.47, 0.47};
};

// Added mass that MuJoCo carries as inertia: one scalar mass for every
// translation (MuJoCo bodies have one), and the rotational terms.
struct FoldedInertia {
    double translational = 0;            // kg, added to the mass (A22 = A33 from strips)
    Eigen::Vector3d rotational{0, 0, 0}; // kg m², added to Ixx, Iyy, Izz
};

// The MJCF of one REMUS with a free joint, named `name`, at `start` (world
// ENU). `mesh_path` is an STL file MuJoCo loads for the geometry.
std::string remus_mjcf(const std::vector<std::string> &names,
                       const std::vector<Eigen::Vector3d> &starts, const std::string &mesh_path,
                       const RemusParams &p, const FoldedInertia &folded);

struct BodyKinematics {
    Eigen::Vector3d position; // world ENU, body origin (CB)
    Eigen::Quaterniond orientation;
    Eigen::Vector3d velocity; // body FLU, m/s
    Eigen::Vector3d angular;  // body FLU, rad/s
};

// Hydrostatics and damping as a world-frame wrench about the body origin:
// buoyancy at the centre of buoyancy, damping on the velocity relative to
// the current (world ENU, m/s, at the body), and the lagged correction
// that gives surge its own added mass where MuJoCo's one mass carries A22.
std::array<double, 6> hydrodynamic_wrench(const BodyKinematics &k,
                                          const Eigen::Vector3d &current_world,
                                          const RemusParams &p, const FoldedInertia &folded,
                                          double surge_acceleration);

} // namespace undertow::mujoco_host
