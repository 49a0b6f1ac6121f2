// The fit behind include/undertow/radiation.h: a kernel sampled in time as a
// sum of positive-real filters times positive semidefinite matrices, and the
// exact step of those filters for a velocity linear over the step.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace undertow::radiation {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// One filter: g(t) = e^{-a t} (w == 0), or e^{-a t}(cos w t + sign (a / w) sin w t).
struct Term {
    double a = 0, w = 0;
    int sign = 0;
    Matrix6d P = Matrix6d::Zero(); // symmetric, positive semidefinite
    double g(double t) const;
    std::complex<double> transform(double omega) const; // ∫_0^∞ g(t) e^{-iωt} dt
};

struct Fit {
    std::vector<Term> terms;
    double error = 0;  // relative: on the scaled kernel, or on a diagonal K_ii(iw) if more
    double length = 0; // s, the span fitted
    bool met = false;  // error <= the tolerance asked for
    Matrix6d kernel(double t) const;
};

// samples[n]: K(n h), 6 x 6. Throws std::invalid_argument on non-finite samples.
Fit fit_kernel(const std::vector<Matrix6d> &samples, double h, double tolerance);

// The filters' step for a fixed dt: per pole (a, w), z_{n+1} = E z_n + W0 v_n + W1 v_{n+1}.
struct Stepper {
    struct Pole {
        double a, w; // the pole -a + i w
        std::complex<double> E, W0, W1;
        bool complex_pole;
        size_t offset; // where its state starts
    };
    std::vector<Pole> poles;
    // Each term's pole, and the factor on Im z (sign a / w; 0 for a real pole).
    std::vector<size_t> pole_of_term;
    std::vector<double> im_factor;
    std::vector<Matrix6d> P;
    size_t state_size = 6; // the previous velocity, then 6 (real) or 12 (complex) per pole

    Stepper(const Fit &fit, double dt);
    // One vehicle: false (state untouched) for a non-finite velocity.
    bool step(const double *velocity, double *state, double *force) const;
};

} // namespace undertow::radiation
