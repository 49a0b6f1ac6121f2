// Configuration keys of the vortex plugin -> VortexFieldParams.
#pragma once

#include "undertow/sdk/config.hpp"
#include "undertow/vortex/vortex_params.hpp"

namespace undertow::vortex {

// Reads every key (profile first, then the keys that override it) and
// applies calibration to a target mean speed. Throws undertow::Error.
VortexFieldParams read_vortex_config(const Config &config);

// Mean horizontal speed of the surface layer at t = 0 on a 101 x 101 grid
// over the domain: the statistic of the seed's table.
double surface_mean_speed(const VortexFieldParams &p);

// Hard limits, checked before anything is allocated.
inline constexpr int kMaxVorticesPerLayer = 100000;
inline constexpr int kMaxLayers = 10000;
inline constexpr long long kMaxVortexTerms = 2000000; // vortices x layers
inline constexpr int kMaxNoiseModes = 1024;

} // namespace undertow::vortex
