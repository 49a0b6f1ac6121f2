#include "analysis/tidal_ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace undertow::currents {
namespace {

using cd = std::complex<double>;
constexpr double kDeg = 180.0 / M_PI;

// u + i v = a₊ e^{ia} + a₋ e^{−ia}: the counter-clockwise and clockwise
// rotary parts, whose lengths add to the major axis and subtract to the
// minor one, and whose angles average to the inclination.
struct Rotary {
    cd plus, minus;
};
Rotary rotary_of(const Eigen::Vector4d &x) {
    return {0.5 * cd(x[0] + x[3], x[2] - x[1]), 0.5 * cd(x[0] - x[3], x[2] + x[1])};
}
// d a₊ / d(Xu, Yu, Xv, Yv) and d a₋ / d(...).
const cd kPlus[4] = {cd(0.5, 0), cd(0, -0.5), cd(0, 0.5), cd(0.5, 0)};
const cd kMinus[4] = {cd(0.5, 0), cd(0, 0.5), cd(0, 0.5), cd(-0.5, 0)};

double wrap(double deg, double period) {
    const double w = std::fmod(deg, period);
    return w < 0 ? w + period : w;
}

} // namespace

Ellipse ellipse_of(const Eigen::Vector4d &coefficients) {
    const Rotary r = rotary_of(coefficients);
    const double ep = std::arg(r.plus) * kDeg, em = std::arg(r.minus) * kDeg;
    Ellipse e;
    e.major = std::abs(r.plus) + std::abs(r.minus);
    e.minor = std::abs(r.plus) - std::abs(r.minus);
    e.inclination_deg = wrap(0.5 * (ep + em), 180);
    e.phase_deg = wrap(e.inclination_deg - ep, 360);
    return e;
}

Ellipse half_widths_95(const Eigen::Vector4d &coefficients, const Eigen::Matrix4d &covariance) {
    const Rotary r = rotary_of(coefficients);
    // A length floor keeps a circular or vanishing ellipse's angle finite
    // (and huge) rather than infinite.
    const double scale = std::max(std::abs(r.plus) + std::abs(r.minus), 1e-300);
    auto floor = [&](cd z) { return std::max(std::abs(z), 1e-12 * scale); };
    const double np = floor(r.plus), nm = floor(r.minus);
    Eigen::Matrix4d J; // rows: major, minor, inclination, phase
    for (int k = 0; k < 4; ++k) {
        const double dnp = std::real(std::conj(r.plus) * kPlus[k]) / np,
                     dnm = std::real(std::conj(r.minus) * kMinus[k]) / nm,
                     dep = std::imag(std::conj(r.plus) * kPlus[k]) / (np * np) * kDeg,
                     dem = std::imag(std::conj(r.minus) * kMinus[k]) / (nm * nm) * kDeg;
        J(0, k) = dnp + dnm;
        J(1, k) = dnp - dnm;
        J(2, k) = 0.5 * (dep + dem);
        J(3, k) = 0.5 * (dem - dep); // g = θ − ε₊ = (ε₋ − ε₊) / 2
    }
    const Eigen::Vector4d var = (J * covariance * J.transpose()).diagonal();
    auto w = [&](int i) { return 1.96 * std::sqrt(std::max(var[i], 0.0)); };
    return {w(0), w(1), w(2), w(3)};
}

} // namespace undertow::currents
