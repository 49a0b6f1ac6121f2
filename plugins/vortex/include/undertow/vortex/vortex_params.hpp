// Plain parameters of the layered vortex field; no JSON, no ABI. The
// defaults are the seed report's simulator plugin (section 4.2).
#pragma once

#include <array>
#include <cstdint>

namespace undertow::vortex {

enum class Blend { Linear, Smooth };  // between layers, by relative depth
enum class TimeMode { Smooth, Step }; // how vortex parameters evolve
enum class CirculationSign { Random, Positive };

// Standard deviations of one change, for the position (m, per axis), the
// circulation (m²/s) and the core radius (m) of a vortex.
struct Variation {
    double position_m = 0.0;
    double circulation = 0.0;
    double core_radius_m = 0.0;
};

struct DepthVariation {
    double transition_depth_m = 250.0;
    // Per 100 m of depth, as the spread of a random walk down the layers:
    // fine above the transition and coarser below (seed, Figure 7).
    Variation shallow{15.0, 3.0, 1.5};
    Variation deep{80.0, 12.0, 6.0};
};

struct TimeEvolution {
    TimeMode mode = TimeMode::Smooth;
    double change_period_s = 60.0;
    // Step: the seed's nudge per change period (a random walk).
    Variation step{2.0, 1.0, 0.5};
    // Smooth: the amplitude of bounded, stationary cubic B-spline processes
    // with knots every change period.
    Variation smooth{6.0, 3.0, 1.5};
};

// The seed's forecast noise: sigma = growth * ((t - t0)/dt) * |V|, capped.
struct ForecastNoise {
    bool enabled = false;
    double forecast_time_s = 0.0;     // t0
    double forecast_step_s = 10800.0; // dt (RTOFS: 3 h)
    double growth_per_step = 0.005;
    double cap_fraction = 0.5; // sigma <= cap_fraction * |V|
    double correlation_length_m = 250.0;
    double correlation_depth_m = 50.0;
    double correlation_time_s = 1800.0;
    int modes = 32; // random Fourier modes per component
};

struct VortexFieldParams {
    uint64_t seed = 1;
    std::array<double, 4> domain_m{-1000.0, 1000.0, -1000.0, 1000.0}; // x_min x_max y_min y_max
    int vortices_min = 80;
    int vortices_max = 80; // per layer, drawn once from the seed
    int layers = 10;
    double layer_spacing_m = 10.0;
    double circulation_min = 20.0, circulation_max = 80.0; // |Γ|, m²/s
    double core_radius_min = 20.0, core_radius_max = 50.0; // δ, m
    CirculationSign sign = CirculationSign::Random;
    double velocity_scale = 1.0;
    Blend blend = Blend::Smooth;
    DepthVariation depth;
    TimeEvolution time;
    ForecastNoise noise;
};

} // namespace undertow::vortex
