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
        constexpr size_t kChunk = 64;
        double xi[2 * kChunk];
        const size_t n = xyz.size() / 3;
        for (size_t q0 = 0; q0 < n; q0 += kChunk) {
            const size_t m = std::min(kChunk, n - q0);
            field_.sample(t, xyz.subspan(3 * q0, 3 * m), std::span<double>(xi, 2 * m));
            for (size_t j = 0; j < m; ++j) {
                uvw[3 * (q0 + j)] = sigma_ * xi[2 * j];
                uvw[3 * (q0 + j) + 1] = sigma_ * xi[2 * j + 1];
                uvw[3 * (q0 + j) + 2] = 0.0;
                valid[q0 + j] = 1;
            }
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
