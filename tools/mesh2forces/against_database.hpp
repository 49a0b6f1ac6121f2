// mesh2forces --against: the strip model on the user's mesh against their
// own BEM database, at the database's nodes (no interpolation), per mode
// and term, so that what strip theory gets wrong for this vehicle is seen.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "undertow/waves/hydro_database.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::mesh2forces {

// The database a path names: `.nc` is Capytaine's NetCDF, anything else a
// WAMIT stem or file (ULEN 1, the manual's index order, ρ and g of `water`).
waves::HydroDatabase load_against(const std::string &path, const waves::Water &water,
                                  double submergence);

// Every node of the database: ratios |strips| / |database| and phase
// differences (strips minus database, degrees) of the Froude-Krylov,
// diffraction and total loads per mode, and of the diagonal added mass and
// damping; with a summary per term and mode over the loads that are at
// least 1 % of the largest force (or moment) of their term.
nlohmann::json against_database(const waves::StripModel &strips, const waves::HydroDatabase &db);

// The summary as a table on stdout.
void print_against(const nlohmann::json &against);

} // namespace undertow::mesh2forces
