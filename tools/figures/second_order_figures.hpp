#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace undertow::figures {

// The mean second-order load on a body held in waves (mean_wave_load.hpp):
// the REMUS 100's mean heave force and pitch moment against ω at 1, 2 and
// 3 m in head seas, and the checks on the sphere of bem_dir's
// reference_near_surface.json: 5 m down against the small-body limit (by
// Lagally's theorem and by the pressure on the hull), and 0.8 m down with the
// free surface in the scattered flow and without it.
nlohmann::json second_order_figures(const std::string &bem_dir, const std::string &out_dir,
                                    bool progress);

} // namespace undertow::figures
