// The wave part of the deep-water free-surface Green function (John 1950;
// Wehausen and Laitone 1960, eq. 13.17), for the time factor e^{+iωt} and
// waves going out from the source:
//
//   G(x, ξ) = -(1/4π) [ 1/r + 1/r₁ + 2k (L(X, p) - iπ e^{-p} J₀(X)) ]
//
// r the distance from ξ, r₁ from its mirror image above the surface, X = kR
// with R the horizontal distance, p = -k (z + ζ) > 0 the summed depths, and
//
//   L(X, p) = PV ∫₀^∞ e^{-up} J₀(uX) / (u - 1) du.
//
// L satisfies ∂L/∂p = -(L + 1/ρ₁), ρ₁ = √(X² + p²) (from u/(u-1) = 1 +
// 1/(u-1) and the Laplace transform of J₀), which gives, integrating in p from
// the surface value L(X, 0) = -(π/2) (H₀(X) + Y₀(X)) (Struve and Bessel),
//
//   L = e^{-p} [L₀(X) + ln X + X - ln(p + ρ₁) - ρ₁] - e^{-p} ∫₀^p (e^s - 1 - s) / √(X² + s²) ds.
//
// The logarithm singular where both points reach the surface, the cusp in X
// that L₀ and the integral each have at X = 0, and the X² ln X they both
// have (from s²/2 under the integral) are written out analytically; what is
// left, a function of X and one of (X, p), is smooth and flat at X = 0. Both
// are tabulated once (X up to 50 in steps of 0.01 and 0.05, p up to 24 in
// steps of 0.05, cubic Lagrange in each variable: the approach
// of Delhommeau's tabulation in Nemoh and Capytaine); beyond the table, ρ₁ is at least 24 and
// L = -π e^{-p} Y₀(X) + R with R the non-oscillating part's asymptotic series
// -Σ n! P_n(p/ρ₁) / ρ₁^{n+1} (from 1/(u-1) = -Σ uⁿ near u = 0); for p ≥ 24 the
// oscillating part, under e^{-24} |Y₀|, is left out.
#pragma once

namespace undertow::waves {

struct WaveTerm {
    double l = 0, l_x = 0, l_p = 0;    // L and its derivatives in X and p
    double j0 = 0, j0_x = 0, j0_p = 0; // e^{-p} J₀(X) and its derivatives
};

// X ≥ 0, p > 0 (the source and the point below the surface, not both on it).
WaveTerm deep_water_wave_term(double x, double p);
// The same with only L (the principal value, the real part): j0 and its
// derivatives zero. The same bits in L as deep_water_wave_term's.
WaveTerm deep_water_principal_value(double x, double p);

// J₀(X) and J₁(X), X ≥ 0, from the same table (X < 50; beyond, the library's).
struct BesselJ01 {
    double j0, j1;
};
BesselJ01 bessel_j0_j1(double x);

// The same by direct numerical quadrature of the defining integral, slow: the
// independent check of the tabulation (tests).
double deep_water_wave_term_by_quadrature(double x, double p);

} // namespace undertow::waves
