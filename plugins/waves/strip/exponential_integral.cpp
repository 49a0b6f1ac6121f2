#include "strip/exponential_integral.hpp"

#include <cmath>
#include <numbers>

namespace undertow::waves {

std::complex<double> expint_e1(std::complex<double> z) {
    using c = std::complex<double>;
    constexpr double kEuler = 0.57721566490153286061;
    constexpr double kPi = std::numbers::pi;
    const double r = std::abs(z);
    if (r == 0) return {INFINITY, 0};
    // The power series: its terms reach e^{|z|}, which costs accuracy only
    // where E1 is small, on the right; within 45° of the negative axis E1
    // itself is near e^{|z|}/|z|, so the series holds there out to |z| = 40.
    // The continued fraction converges everywhere off the cut but slowly
    // beside it (12000 steps at -10+0.5i), so it takes the rest.
    const bool left_wedge = z.real() < 0 && std::fabs(z.imag()) <= -z.real();
    if (r < 2.0 || (left_wedge && r < 40.0)) {
        c sum = 0, term = 1;
        for (int n = 1; n < 400; ++n) {
            term *= -z / static_cast<double>(n);
            const c add = term / static_cast<double>(n);
            sum += add;
            if (std::abs(add) < 1e-17 * std::abs(sum) && static_cast<double>(n) > r) break;
        }
        return -kEuler - std::log(z) - sum;
    }
    if (left_wedge) {
        // Far out beside the cut: the asymptotic series of -Ei(-z), with the
        // Stokes term that puts E1 on its principal branch.
        c sum = 1, term = 1;
        for (int n = 1; n < 40; ++n) {
            term *= -static_cast<double>(n) / z;
            sum += term;
        }
        return std::exp(-z) / z * sum - c(0, z.imag() >= 0 ? kPi : -kPi);
    }
    // Modified Lentz on E1(z) = e^{-z} / (z + 1/(1 + 1/(z + 2/(1 + 2/(z + ...))))),
    // in the even form e^{-z} · 1/(z+1- 1²/(z+3- 2²/(z+5- ...))).
    const double tiny = 1e-300;
    c b = z + 1.0, f = 1.0 / b, C = 1.0 / tiny, D = f;
    for (int i = 1; i < 5000; ++i) {
        const double a = -static_cast<double>(i) * static_cast<double>(i);
        b += 2.0;
        D = 1.0 / (a * D + b);
        C = b + a / C;
        const c delta = C * D;
        f *= delta;
        if (std::abs(delta - 1.0) < 1e-16) break;
    }
    return f * std::exp(-z);
}

} // namespace undertow::waves
