// A BEM code's frequency-domain solution for one rigid body, read from the
// files naval architects have (docs/waves.md "BEM databases"): Capytaine's
// NetCDF dataset or WAMIT's numeric output (.1, .3, .3fk, .3sc, .hst). The
// readers undo each format's conventions, so that what they return is in
// the project's: SI units, phases for e^{+iωt} with the elevation at the
// body origin as reference, β the direction the waves travel relative to
// body x (0 following, π/2 towards the body's left), modes and moments as
// in wave_model.hpp, matrices [force mode][motion mode].
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

struct HydroDatabase {
    std::string source; // the file(s), for messages
    Water water;
    // Depth of the body origin (the BEM's reference point) below the mean
    // surface, m.
    double submergence = 0;
    std::vector<double> omega;                 // rad/s, ascending, finite and positive
    std::vector<double> heading;               // rad, ascending, within [0, 2π)
    std::vector<Matrix6d> added_mass, damping; // per omega
    // Per omega and heading, at index i_omega * heading.size() + i_heading.
    std::vector<ModeVector> froude_krylov, diffraction, excitation;
    bool split = true; // froude_krylov and diffraction were given, not only their sum
    std::optional<Matrix6d> added_mass_infinite; // when the file holds ω = ∞
    Matrix6d hydrostatics = Matrix6d::Zero();    // N/m, N, N m/rad; informative
    // The body's displaced volume, m³, when the file holds it (Capytaine's
    // disp_mass / rho): a mesh held against the database is checked with it.
    std::optional<double> displaced_volume;
};

// Throws undertow::Error (ENV_ERROR) naming the file and the variable when
// the file cannot be read as one rigid body's six-dof solution, or holds a
// missing value, an inconsistent sum or an unknown convention.
HydroDatabase read_capytaine(const std::string &path);

struct WamitSettings {
    double ulen = 1.0; // m, the length the files are made dimensionless with
    Water water;       // the files do not hold ρ, g or the depth
    double submergence = 2.0;
    // The `.1` file's index order: the manual's (I the force mode, J the
    // motion mode) or Capytaine's exporter's (I the motion mode).
    bool motion_first = false;
};

// `path` is the files' common stem or any of them (remus_d2_wamit.1). The
// `.1` and `.3` files are needed; `.3fk` and `.3sc` split the excitation
// when both are there; `.hst` is read when there.
HydroDatabase read_wamit(const std::string &path, const WamitSettings &settings);

// By the file's name: a Capytaine NetCDF for .nc, else WAMIT files (their
// stem or any of them, read with `wamit`).
HydroDatabase read_database_file(const std::string &path, const WamitSettings &wamit);

// The checks every reader ends with: sizes, order, finite values, and the
// excitation equal to its parts. Throws undertow::Error naming the source.
void check_database(const HydroDatabase &db);

} // namespace undertow::waves
