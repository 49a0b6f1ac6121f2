// The analytical terms as sources of a composed model: a uniform vector, the
// layered vortex field, and a coherent random field of fixed spread.
#pragma once

#include <array>
#include <cmath>

#include "undertow/currents/current_source.hpp"
#include "undertow/vortex/forecast_noise.hpp"
#include "undertow/vortex/vortex_field.hpp"

namespace undertow::currents {

class UniformSource final : public CurrentSource {
  public:
    explicit UniformSource(std::array<double, 3> v) : v_(v) {}
    void eval(double, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        for (size_t q = 0; q < xyz.size() / 3; ++q) {
            for (int k = 0; k < 3; ++k)
                uvw[3 * q + static_cast<size_t>(k)] = v_[static_cast<size_t>(k)];
            valid[q] = 1;
        }
    }
    std::string describe() const override { return "uniform"; }

  private:
    std::array<double, 3> v_;
};

class VortexSource final : public CurrentSource {
  public:
    explicit VortexSource(const vortex::VortexFieldParams &p) : f_(p) {}
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        f_.velocity(t, xyz, uvw);
        std::fill(valid.begin(), valid.end(), uint8_t{1});
    }
    std::string describe() const override {
        return "vortex field, seed " + std::to_string(f_.params().seed) + ", " +
               std::to_string(f_.vortex_count()) + " vortices x " +
               std::to_string(f_.params().layers) + " layers";
    }
    const vortex::VortexField &field() const { return f_; }

  private:
    vortex::VortexField f_;
};

// sigma_m_s times a unit-variance smooth random field in x, y, z and t.
class NoiseSource final : public CurrentSource {
  public:
    NoiseSource(const vortex::ForecastNoise &shape, uint64_t seed, double sigma_m_s)
        : field_(shape, seed), sigma_(sigma_m_s) {}
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override {
        for (size_t q = 0; q < xyz.size() / 3; ++q) {
            double xi[2];
            field_.sample(xyz[3 * q], xyz[3 * q + 1], std::min(0.0, xyz[3 * q + 2]), t, xi,
                          nullptr);
            uvw[3 * q] = sigma_ * xi[0];
            uvw[3 * q + 1] = sigma_ * xi[1];
            uvw[3 * q + 2] = 0.0;
            valid[q] = 1;
        }
    }
    std::string describe() const override {
        return "coherent noise, sigma " + std::to_string(sigma_) + " m/s";
    }

  private:
    vortex::ForecastNoiseField field_;
    double sigma_;
};

} // namespace undertow::currents
