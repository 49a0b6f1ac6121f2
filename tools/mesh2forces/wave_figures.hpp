// The figures of mesh2forces: transfer functions against frequency, the
// mesh with its strips, one section's contour and normals, and dynamic
// pressure against submergence (the seed's Figure 18, consistently labelled).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "undertow/waves/strip_model.hpp"
#include "undertow/waves/vehicle_body.hpp"

namespace undertow::mesh2forces {

struct SweepPoint {
    double omega;
    waves::TransferTerms terms;
};

// Each writes one PNG and returns its path.
std::vector<std::string> transfer_figures(const std::vector<SweepPoint> &sweep, double amplitude,
                                          const std::string &title, const std::string &dir);
std::string strips_figure(const waves::VehicleBody &v, const std::string &title,
                          const std::string &dir);
std::string section_figure(const waves::VehicleBody &v, const std::string &dir);
std::string pressure_figure(const waves::Water &water, double amplitude, const std::string &dir);
// --against: |model| / |database| and the phase error of the total sway,
// heave, pitch and yaw against ω, one colour per heading; `compared`
// (null when not given) is the other --corrections setting, as crosses.
std::string against_figure(const nlohmann::json &against, const nlohmann::json &compared,
                           const std::string &setting, const std::string &other_setting,
                           const std::string &dir);

} // namespace undertow::mesh2forces
