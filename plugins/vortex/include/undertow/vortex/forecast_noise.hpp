// The seed's forecast noise, made coherent: a smooth random field of unit
// variance (random Fourier modes with a Gaussian covariance in x, y, z and
// t), scaled by sigma = min(growth * (t - t0)/dt, cap) * |V_pred|. The same
// point and time always give the same value.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "undertow/vortex/vortex_params.hpp"

namespace undertow::vortex {

class ForecastNoiseField {
  public:
    ForecastNoiseField() = default;
    ForecastNoiseField(const ForecastNoise &p, uint64_t seed);

    bool enabled() const { return p_.enabled; }
    // sigma / |V_pred| at time t.
    double relative_sigma(double t) const;
    // Unit-variance field values at the points xyz (3n, world ENU m; above
    // the surface the surface's) and time t: xi gets u and v per point (2n);
    // dxi, when not empty, d xi_u/dx, d xi_u/dy, d xi_v/dx, d xi_v/dy (4n).
    void sample(double t, std::span<const double> xyz, std::span<double> xi,
                std::span<double> dxi = {}) const;

  private:
    struct Modes {
        std::vector<double> kx, ky, kz, w, phase;
    };
    ForecastNoise p_;
    Modes modes_[2];
    double max_k_[4] = {}; // the largest |kx|, |ky|, |kz|, |w| of either component
    double amplitude_ = 0.0;
};

} // namespace undertow::vortex
