#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace undertow::figures {

// The wave plugin against the 3-D BEM of bem_dir (reference.json): per case,
// the ratio |Undertow| / |BEM| and the phase error of the total load against
// ω, one line per heading, with the 3-D corrections (lines) and strip theory
// alone (crosses), for heave, sway, pitch and yaw; and from
// reference_near_surface.json the sphere 0.3 m under: its added mass and
// damping against ω with the free surface and without, against the BEM.
nlohmann::json bem_figures(const std::string &bem_dir, const std::string &out_dir, bool progress);

} // namespace undertow::figures
