// Figures of the data-driven currents: the RTOFS forecast beside the vortex
// field calibrated to it, and a harmonic tide fitted to the NOAA station
// against the station's own later measurements.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace undertow::figures {

nlohmann::json currents_figures(const std::string &data_dir, const std::string &out_dir,
                                bool progress);

} // namespace undertow::figures
