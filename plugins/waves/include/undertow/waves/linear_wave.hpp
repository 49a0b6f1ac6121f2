// Linear (Airy) waves in water of depth h, with the conventions of
// physics.md section 1: world ENU, z = 0 at the mean surface, the wave
// travels towards `direction` (rad, counter-clockwise from east), and with
// θ = ω t - k (x cos β + y sin β) the elevation is η = A cos θ.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace undertow::waves {

inline constexpr double kGravity = 9.81;

// Wave number k (1/m) for angular frequency ω (rad/s) in depth h (m; an
// infinite or non-positive h means deep water), from ω² = g k tanh(k h) by
// Newton's method from max(ω²/g, ω/sqrt(g h)). Throws std::domain_error for
// ω <= 0 or non-finite input.
double wave_number(double omega, double depth, double g = kGravity);

// Waves riding on a uniform current U_c along their direction of travel:
// the absolute frequency is Doppler shifted, ω = σ(k) + k U_c with
// σ² = g k tanh(k h) the intrinsic frequency. Returns the wave number of the
// branch that meets U_c = 0 continuously, and sets sigma; NaN (and sigma
// NaN) where a current against the waves blocks them (no such k).
double wave_number_in_current(double omega, double depth, double current, double &sigma,
                              double g = kGravity);

// ω_e = ω - k U cos β for a body moving at U along its x axis, β the wave
// heading relative to that axis (0 following seas, π head seas).
// Group velocity in depth h (infinite: deep water), m/s.
double group_velocity(double omega, double k, double depth);

inline double encounter_frequency(double omega, double k, double speed, double heading) {
    return omega - k * speed * std::cos(heading);
}

// What a user should hear of an encounter frequency: below a tenth of ω in
// size (the body nearly rides with the waves) and negative (following waves
// the body overtakes), each naming what the models do there. Empty otherwise.
std::vector<std::string> encounter_warnings(double omega, double k, double speed, double heading);

struct RegularWave {
    double amplitude;   // A, m
    double omega;       // absolute frequency, rad/s
    double direction;   // β in the world, rad
    double depth;       // h, m (infinity for deep water)
    double phase = 0.0; // added to θ, rad
    double g = kGravity;
    double k = 0.0; // filled by make()

    static RegularWave make(double amplitude, double omega, double direction, double depth,
                            double phase = 0.0);

    double theta(double x, double y, double t) const {
        return omega * t - k * (x * std::cos(direction) + y * std::sin(direction)) + phase;
    }
    // cosh k(z+h)/cosh kh and sinh k(z+h)/cosh kh, evaluated without overflow:
    // for deep water, and wherever k h is large, the ratios are exponentials.
    // Inline: the time-domain wave load calls them per component per step.
    double C(double z) const {
        if (!std::isfinite(depth) || k * depth > 20.0) return std::exp(k * z);
        return std::cosh(k * (z + depth)) / std::cosh(k * depth);
    }
    double S(double z) const {
        if (!std::isfinite(depth) || k * depth > 20.0) return std::exp(k * z);
        return std::sinh(k * (z + depth)) / std::cosh(k * depth);
    }

    double elevation(double x, double y, double t) const {
        return amplitude * std::cos(theta(x, y, t));
    }
    // Dynamic pressure ρ g A C(z) cos θ (Pa) for density rho.
    double dynamic_pressure(double rho, double x, double y, double z, double t) const {
        return rho * g * amplitude * C(z) * std::cos(theta(x, y, t));
    }
    // Orbital velocity and acceleration, world ENU.
    std::array<double, 3> velocity(double x, double y, double z, double t) const;
    std::array<double, 3> acceleration(double x, double y, double z, double t) const;
};

// The incident wave at a point, per metre of amplitude: its phase factor
// e^{-ik(x cos β + y sin β)} and the depth ratios C(z), S(z), computed once
// for the pressure and the velocity together (the panel loops' cost is these
// transcendentals). cb, sb: cos β, sin β.
struct IncidentWaveAt {
    std::complex<double> e;
    double c, s;
};
inline IncidentWaveAt incident_wave_at(const RegularWave &w, double cb, double sb, double x,
                                       double y, double z) {
    const double phase = -w.k * (x * cb + y * sb);
    const double c = w.C(z);
    const bool exponential = !std::isfinite(w.depth) || w.k * w.depth > 20.0;
    return {{std::cos(phase), std::sin(phase)}, c, exponential ? c : w.S(z)};
}

// The complex amplitude of the wave's velocity per metre of amplitude, for
// the time factor e^{iωt} and the elevation e^{iωt} at the origin (the phase
// convention of wave_model.hpp), at a point whose incident wave is `a`, in a
// frame whose x axis the heading β is measured from: the wave travels
// towards (cos β, sin β).
inline std::array<std::complex<double>, 3> incident_velocity(const RegularWave &w, double cb,
                                                             double sb, const IncidentWaveAt &a) {
    constexpr std::complex<double> I(0.0, 1.0);
    const double amp = w.g * w.k / w.omega;
    return {amp * a.e * a.c * cb, amp * a.e * a.c * sb, amp * a.e * I * a.s};
}

// The same at (x, y) and height z (clamped to the water).
inline std::array<std::complex<double>, 3> incident_velocity(const RegularWave &w, double heading,
                                                             double x, double y, double z) {
    const double cb = std::cos(heading), sb = std::sin(heading);
    return incident_velocity(w, cb, sb, incident_wave_at(w, cb, sb, x, y, z));
}

} // namespace undertow::waves
