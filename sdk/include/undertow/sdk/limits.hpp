// The physical ranges of a wave condition, checked alike by every door: the
// ABI's frequency-domain entry points and the tools that build the model
// directly (mesh2forces). Beyond them the model has no meaning, and its
// numbers overflow (fuzz findings in docs/hardening.md).
#pragma once

#include <string>

namespace undertow::limits {

inline constexpr double kOmegaMin = 1e-6;        // rad/s: a period of 72 days
inline constexpr double kOmegaMax = 1e3;         // rad/s
inline constexpr double kHeadingMax = 1e3;       // |rad|
inline constexpr double kSpeedMax = 100;         // |m/s|
inline constexpr double kSubmergenceMax = 1e5;   // m
inline constexpr double kWaterDepthMin = 0.01;   // m, as the waves configuration
inline constexpr double kWaterDepthMax = 1e5;    // m
inline constexpr double kWaveAmplitudeMax = 100; // m
// Each sea component is tabulated over the relative heading when a model is
// built: 2048 take seconds, 8192 took 95 s.
inline constexpr long long kSeaComponentsMax = 2048;
// Triangles of a vehicle mesh after polygons are fanned: about 0.5 kB each
// while it is checked and repaired, so the limit needs about 1 GB. Hull
// meshes in use have 10^3 to 10^5.
inline constexpr long long kMeshTrianglesMax = 2'000'000;
// Levels of objects and arrays in a JSON configuration (the deepest real one
// has five: a composed current's grid source with its fallback's fields).
inline constexpr int kConfigNestingMax = 32;

// "" when the condition is in range, else the reason, naming the quantity.
std::string wave_condition_problem(double omega, double heading, double speed, double submergence);

} // namespace undertow::limits
