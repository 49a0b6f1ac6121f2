#include "undertow/waves/sea_state.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "undertow/sdk/error.hpp"

namespace undertow::waves {

namespace {

constexpr double kPi = std::numbers::pi;

// A uniform double in [0, 1) from the generator's own bits: the standard
// distributions are implementation-defined, and runs must repeat across
// standard libraries.
double uniform01(std::mt19937_64 &g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double spectrum(const SeaSpec &s, double omega) {
    if (s.spectrum == SeaSpec::Spectrum::PiersonMoskowitz)
        return pierson_moskowitz(omega, s.hs, s.tp);
    return jonswap(omega, s.hs, s.tp, s.gamma > 0 ? s.gamma : iec_gamma(s.hs, s.tp));
}

} // namespace

double pierson_moskowitz(double omega, double hs, double tp) {
    if (!(omega > 0)) return 0.0;
    const double wp = 2 * kPi / tp;
    const double r = wp / omega;
    return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) *
           std::exp(-1.25 * r * r * r * r);
}

double jonswap(double omega, double hs, double tp, double gamma) {
    if (!(omega > 0)) return 0.0;
    const double wp = 2 * kPi / tp;
    const double sigma = omega <= wp ? 0.07 : 0.09;
    const double x = (omega - wp) / (sigma * wp);
    return (1 - 0.287 * std::log(gamma)) * pierson_moskowitz(omega, hs, tp) *
           std::pow(gamma, std::exp(-0.5 * x * x));
}

double iec_gamma(double hs, double tp) {
    const double r = tp / std::sqrt(hs);
    if (r <= 3.6) return 5.0;
    if (r <= 5.0) return std::exp(5.75 - 1.15 * r);
    return 1.0;
}

double spreading_cos2s(double delta, double s) {
    const double norm = std::tgamma(s + 1) / (2 * std::sqrt(kPi) * std::tgamma(s + 0.5));
    return norm * std::pow(std::fabs(std::cos(0.5 * delta)), 2 * s);
}

std::vector<WaveComponent> make_sea(const SeaSpec &s) {
    if (s.spectrum == SeaSpec::Spectrum::Regular) {
        if (!(s.omega > 0) || !(s.amplitude >= 0))
            throw Error(ENV_ERROR, "sea: a regular wave needs omega > 0 and amplitude >= 0");
        return {{s.omega, s.amplitude, s.direction, s.phase}};
    }
    if (!(s.hs > 0) || !(s.tp > 0)) throw Error(ENV_ERROR, "sea: hs_m and tp_s must be > 0");
    if (s.frequencies < 1 || s.directions < 1)
        throw Error(ENV_ERROR, "sea: frequencies and directions must be at least 1");
    const double wp = 2 * kPi / s.tp;
    const double w0 = s.omega_min > 0 ? s.omega_min : 0.5 * wp;
    const double w1 = s.omega_max > 0 ? s.omega_max : 3.5 * wp;
    if (!(w1 > w0)) throw Error(ENV_ERROR, "sea: omega_max_rad_s must exceed omega_min_rad_s");

    // JONSWAP's closed form integrates to Hs²/16 only roughly: scale the
    // spectrum so that the whole of it does (1e5-point midpoint rule).
    double m0 = 0;
    const double top = 20.0 * wp, step = top / 1e5;
    for (int i = 0; i < 100000; ++i) m0 += spectrum(s, (i + 0.5) * step) * step;
    const double scale = s.hs * s.hs / 16.0 / m0;

    // Equal-energy direction bins of the cos-2s law: each bin's direction is
    // the median of its share.
    std::vector<double> dirs;
    if (s.directions == 1) {
        dirs.push_back(s.direction);
    } else {
        const int n = 20000;
        std::vector<double> cdf(n + 1, 0.0);
        for (int i = 0; i < n; ++i) {
            const double d = -kPi + (i + 0.5) * 2 * kPi / n;
            cdf[i + 1] = cdf[i] + spreading_cos2s(d, s.spreading_s) * 2 * kPi / n;
        }
        for (int j = 0; j < s.directions; ++j) {
            const double target = (j + 0.5) / s.directions * cdf[n];
            int i = 0;
            while (i < n && cdf[i + 1] < target) ++i;
            const double f = (target - cdf[i]) / (cdf[i + 1] - cdf[i]);
            dirs.push_back(s.direction - kPi + (i + f) * 2 * kPi / n);
        }
    }

    // Each frequency is drawn inside its bin, so that the record does not
    // repeat after 2π/Δω; phases are uniform. Both from the seed.
    std::mt19937_64 rng(s.seed);
    const double dw = (w1 - w0) / s.frequencies;
    std::vector<WaveComponent> sea;
    for (int i = 0; i < s.frequencies; ++i) {
        const double w = w0 + (i + uniform01(rng)) * dw;
        const double a = std::sqrt(2.0 * scale * spectrum(s, w) * dw / s.directions);
        for (double d : dirs) sea.push_back({w, a, d, 2 * kPi * uniform01(rng)});
    }
    return sea;
}

double elevation_variance(const std::vector<WaveComponent> &sea) {
    double v = 0;
    for (const auto &c : sea) v += 0.5 * c.amplitude * c.amplitude;
    return v;
}

} // namespace undertow::waves
