// The free-surface Green function in water of depth h (John 1950; Wehausen
// and Laitone 1960, 13.18), for the time factor e^{+iωt} and outgoing waves,
// as images and deep-water wave terms plus a smooth remainder. With ν = ω²/g,
// k the real root of k tanh kh = ν, R the horizontal distance and z, ζ ≤ 0
// the point's and the source's heights,
//
//   -4π G = 1/r + 1/r₂ + Σᵢ ∫₀^∞ N(μ) e^{μvᵢ} J₀(μR) dμ,
//   N(μ) = (μ + ν) / [(μ - ν) - (μ + ν) e^{-2μh}],
//
// the integral a principal value at μ = k with -iπ times its residue added:
// r₂ the distance from the source's image in the floor, and the four images
// vᵢ = z + ζ, -(z + ζ + 4h), z - ζ - 2h and ζ - z - 2h (expanding N in
// e^{-2μh} gives each a series of images, summed here by the integral). N is 1
// plus c₀/(μ - k), c₀ = (k + ν)² / [2ν + 2h(k² - ν²)] its residue, plus a
// tail (2ν - c₀)/μ at large μ, plus what is left, M(μ), smooth and O(1/μ²).
// Each of the three has its integral in closed form or tabulated:
//
//   ∫ e^{μv} J₀ dμ = 1/ρᵢ (the image itself, ρᵢ = √(R² + vᵢ²)),
//   c₀ PV∫ e^{μv} J₀ / (μ - k) dμ = c₀ L(kR, -kv) (the deep-water term,
//     wave_green_function.hpp, at k and scaled by c₀ instead of 2ν),
//   (2ν - c₀) ∫ (1 - e^{-μh}) / μ e^{μv} J₀ dμ = (2ν - c₀) ln[(h - v + ρ_h) / (ρ - v)],
//
// and S(R, v) = ∫ M(μ) e^{μv} J₀(μR) dμ tabulated per wave number, by
// Gauss-Legendre quadrature in μ, M near its removed pole by Cauchy's
// integral on a circle around it (where N - c₀/(μ - k) is a difference of two
// near-equal large numbers). The three images beyond the first are at least
// the depth less the body's height away and smooth over it: they go whole
// into the tables, one over z + ζ and one over |z - ζ|. The outgoing waves
// are -iπ c₀ J₀(kR) Σ e^{kvᵢ} in closed form. In deep water c₀ = 2ν, the tail
// vanishes and the images beyond the first move away: this is the deep-water
// function again.
//
// The limits: k → ∞ (the surface at constant pressure), N → -1/(1 + e^{-2μh}):
// every image of the opposite sign, plus S of e^{-2μh}/(1 + e^{-2μh}). k → 0
// (a rigid lid over a rigid floor), N → 1/(1 - e^{-2μh}): the images of the
// same sign, whose sum diverges as ln R at large R like a line source's; it is
// renormalised by a constant, (1/2h) ln[2h / (h - v + ρ_h)] per image plus S
// of e^{-2μh}/(1 - e^{-2μh}) - e^{-μh}/(2hμ). A constant in G changes no
// normal velocity and, a body's ∮ n dS being zero, none of its loads.
#pragma once

#include <memory>

namespace undertow::waves {

// -4π G and its derivatives in R and in the point's z, real and imaginary.
struct FiniteDepthValue {
    double real = 0, real_r = 0, real_z = 0;
    double imag = 0, imag_r = 0, imag_z = 0;
};

class FiniteDepthGreenFunction {
  public:
    // Wave number k (1/m; 0 and ∞ the limits) in water `depth` m deep, for
    // horizontal distances up to `reach` and points and sources between
    // heights z_low and z_high (m, up from the surface, -depth < z_low ≤
    // z_high < 0).
    FiniteDepthGreenFunction(double k, double depth, double reach, double z_low, double z_high);
    ~FiniteDepthGreenFunction();
    FiniteDepthGreenFunction(FiniteDepthGreenFunction &&) noexcept;

    // -4π G less the three Rankine sources a panel integrates face by face:
    // the source itself, its image in the floor (both of the same sign) and
    // its image in the surface (the same sign at finite k, the opposite at ∞).
    // With `waves` false the real part alone.
    FiniteDepthValue operator()(double r, double z, double zeta, bool waves = true) const;
    // The imaginary part alone (the outgoing waves, in closed form), the real
    // part left zero.
    FiniteDepthValue waves(double r, double z, double zeta) const;

    double wave_number() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace undertow::waves
