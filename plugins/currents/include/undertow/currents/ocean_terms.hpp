// Terms a measured record can ask for (undertow diagnose names them): an
// inertial oscillation, which turns clockwise in the northern hemisphere at
// f = 2Ω sin(latitude), a linear vertical shear, and a steady bottom
// boundary layer.
#pragma once

#include <cmath>

#include "undertow/currents/current_source.hpp"
#include "undertow/currents/depth_profile.hpp"

namespace undertow::currents {

inline constexpr double kEarthRotation = 7.2921e-5; // rad/s

// u + i v = A e^{-i (f t - φ)}: clockwise for f > 0 (north), counter-
// clockwise for f < 0 (south). Uniform in space.
class InertialOscillation final : public CurrentSource {
  public:
    InertialOscillation(double amplitude, double f, double phase)
        : a_(amplitude), f_(f), phase_(phase) {}
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        const double th = f_ * t - phase_;
        for (size_t q = 0; q < xyz.size() / 3; ++q) {
            uvw[3 * q] = a_ * std::cos(th);
            uvw[3 * q + 1] = -a_ * std::sin(th);
            uvw[3 * q + 2] = 0;
            valid[q] = 1;
        }
    }
    std::string describe() const override;

  private:
    double a_, f_, phase_;
};

// (u, v) = (du/dz, dv/dz) (z - z_ref), z up; points above the surface take z = 0.
class VerticalShear final : public CurrentSource {
  public:
    VerticalShear(double du_dz, double dv_dz, double z_ref) : du_(du_dz), dv_(dv_dz), z0_(z_ref) {}
    void eval(double, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        for (size_t q = 0; q < xyz.size() / 3; ++q) {
            const double dz = std::min(xyz[3 * q + 2], 0.0) - z0_;
            uvw[3 * q] = du_ * dz;
            uvw[3 * q + 1] = dv_ * dz;
            uvw[3 * q + 2] = 0;
            valid[q] = 1;
        }
    }
    std::string describe() const override;

  private:
    double du_, dv_, z0_;
};

// A steady current (u, v) at the profile's reference depth, scaled with
// height above the sea floor by its log or power layer: a bottom boundary
// layer. Below the sea floor there is no water, and no value (as a tide's
// profile); above the surface it takes the surface's value.
class BoundaryLayer final : public CurrentSource {
  public:
    BoundaryLayer(double u, double v, const DepthProfile &profile)
        : u_(u), v_(v), profile_(profile) {}
    void eval(double, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        for (size_t q = 0; q < xyz.size() / 3; ++q) {
            const double f = profile_.factor(-xyz[3 * q + 2]);
            const bool water = f >= 0;
            uvw[3 * q] = water ? f * u_ : std::nan("");
            uvw[3 * q + 1] = water ? f * v_ : std::nan("");
            uvw[3 * q + 2] = water ? 0 : std::nan("");
            valid[q] = water ? 1 : 0;
        }
    }
    std::string describe() const override;

  private:
    double u_, v_;
    DepthProfile profile_;
};

} // namespace undertow::currents
