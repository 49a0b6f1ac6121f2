// The Cummins memory term for a time-stepping host: F(t) = -Σ K(jΔt) ν(t - jΔt) Δt
// over the kernel the wave plugin returns (env_wave_impulse_response); the
// infinite-frequency added mass goes into the body's inertia.
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <vector>

namespace undertow::mujoco_host {

class RadiationMemory {
  public:
    RadiationMemory() = default;
    // kernel: 36 n doubles, row-major 6 x 6 per sample, at spacing dt.
    RadiationMemory(std::vector<double> kernel, double dt);
    // Pushes the body-frame velocity (surge..yaw) of this step and returns the
    // memory load (body frame, N and N m), trapezoidal in time.
    std::array<double, 6> push(const std::array<double, 6> &nu);
    bool empty() const { return n_ == 0; }

  private:
    std::vector<double> kernel_;
    double dt_ = 0;
    size_t n_ = 0;
    std::deque<std::array<double, 6>> history_; // newest first
};

} // namespace undertow::mujoco_host
