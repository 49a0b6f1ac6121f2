// The seed's forecast noise, made coherent: a smooth random field of unit
// variance (random Fourier modes with a Gaussian covariance in x, y, z and
// t), scaled by sigma = min(growth * (t - t0)/dt, cap) * |V_pred|. The same
// point and time always give the same value.
#pragma once

#include <cstdint>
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
    // Unit-variance field values for u and v, and optionally their x and y
    // derivatives (d xi_u/dx, d xi_u/dy, d xi_v/dx, d xi_v/dy).
    void sample(double x, double y, double z, double t, double xi[2], double dxi[4]) const;

  private:
    struct Mode {
        double kx, ky, kz, w, phase;
    };
    ForecastNoise p_;
    std::vector<Mode> modes_[2];
    double amplitude_ = 0.0;
};

} // namespace undertow::vortex
