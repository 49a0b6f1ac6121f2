// Seas as sums of regular components: one regular wave, or an irregular sea
// from a Pierson-Moskowitz or JONSWAP spectrum with cos-2s directional
// spreading (physics.md section 6). The same specification and seed give
// the same components, bit for bit, on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace undertow::waves {

struct WaveComponent {
    double omega;     // absolute frequency, rad/s
    double amplitude; // m
    double direction; // world, rad: where the component travels, counter-clockwise from east
    double phase;     // rad, at the world origin and t = 0
};

struct SeaSpec {
    enum class Spectrum { Regular, PiersonMoskowitz, Jonswap } spectrum = Spectrum::Regular;
    // Regular
    double amplitude = 0.1, omega = 1.0, phase = 0.0;
    // Irregular
    double hs = 1.0, tp = 8.0;
    double gamma = 3.3; // JONSWAP peak enhancement; <= 0 means the IEC rule
    double spreading_s = 10.0;
    int frequencies = 64, directions = 1;
    double omega_min = 0, omega_max = 0; // rad/s; 0: 0.5 ωp and 3.5 ωp
    uint64_t seed = 1;
    // Both
    double direction = 0.0; // mean direction, rad
};

// S(ω), m² s/rad.
double pierson_moskowitz(double omega, double hs, double tp);
double jonswap(double omega, double hs, double tp, double gamma);
// IEC 61400-3 rule for γ from Hs (m) and Tp (s).
double iec_gamma(double hs, double tp);
// cos-2s spreading density over Δ = direction - mean, per rad, integrating to 1 over (-π, π].
double spreading_cos2s(double delta, double s);

// Throws undertow::Error for a specification that makes no sea.
std::vector<WaveComponent> make_sea(const SeaSpec &spec);

// The variance of the elevation, Σ a²/2 (m²): Hs²/16 for a spectrum.
double elevation_variance(const std::vector<WaveComponent> &sea);

} // namespace undertow::waves
