// The minimum of a smooth function of one number inside a bracket, by
// Brent's method (Brent 1973, ch. 5): a parabola through the three best
// points where it steps inside the bracket and shrinks it fast enough, a
// golden-section step where it does not. Each evaluation of the wave
// diagnosis's heading and current is a sweep of the plugin over every
// condition; golden section alone took 16 of them to the resolution a
// parabola reaches in about six on these near-quadratic costs.
#pragma once

#include <cmath>

namespace undertow::diagnose {

struct BracketedMinimum {
    double x, f;
    int evaluations;
};

// The minimum of f in [a, b], from x inside it where f(x) = fx is known, to
// within `resolution` (absolute, > 0), after at most max_evaluations more
// calls of f. A non-finite f(u) counts as worse than any finite value.
template <class F>
BracketedMinimum bracketed_minimum(F &&f, double a, double b, double x, double fx,
                                   double resolution, int max_evaluations = 40) {
    const double golden = 0.5 * (3.0 - std::sqrt(5.0));
    double w = x, v = x, fw = fx, fv = fx;
    double step = 0, previous_step = 0; // the last step and the one before it
    int n = 0;
    while (n < max_evaluations) {
        const double mid = 0.5 * (a + b), tol = resolution, tol2 = 2 * tol;
        if (std::fabs(x - mid) <= tol2 - 0.5 * (b - a)) break;
        bool parabolic = false;
        if (std::fabs(previous_step) > tol) {
            // The vertex of the parabola through (x, fx), (w, fw), (v, fv),
            // as x + p / q.
            const double r = (x - w) * (fx - fv);
            double q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            q = 2 * (q - r);
            if (q > 0)
                p = -p;
            else
                q = -q;
            // Taken only inside the bracket and shorter than half the step
            // before last, so that the bracket keeps shrinking.
            if (std::fabs(p) < std::fabs(0.5 * q * previous_step) && p > q * (a - x) &&
                p < q * (b - x)) {
                previous_step = step;
                step = p / q;
                const double u = x + step;
                if (u - a < tol2 || b - u < tol2) step = x < mid ? tol : -tol;
                parabolic = true;
            }
        }
        if (!parabolic) {
            previous_step = (x < mid ? b : a) - x;
            step = golden * previous_step;
        }
        const double u = std::fabs(step) >= tol ? x + step : x + (step > 0 ? tol : -tol);
        double fu = f(u);
        ++n;
        if (!std::isfinite(fu)) fu = HUGE_VAL;
        if (fu <= fx) {
            (u < x ? b : a) = x;
            v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
        } else {
            (u < x ? a : b) = u;
            if (fu <= fw || w == x) {
                v = w, fv = fw, w = u, fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u, fv = fu;
            }
        }
    }
    return {x, fx, n};
}

} // namespace undertow::diagnose
