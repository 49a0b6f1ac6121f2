// A current that is the same vector everywhere and always: UUV Simulator's
// baseline, and the smallest model that exercises the whole plugin path.
#pragma once

#include <array>
#include <span>

namespace undertow {

class UniformCurrent {
  public:
    explicit UniformCurrent(std::array<double, 3> velocity_enu) : v_(velocity_enu) {}

    void eval(std::span<const double> xyz, std::span<double> uvw) const {
        for (size_t p = 0; p < xyz.size() / 3; ++p)
            for (int k = 0; k < 3; ++k) uvw[3 * p + k] = v_[k];
    }
    const std::array<double, 3> &velocity() const { return v_; }

  private:
    std::array<double, 3> v_;
};

} // namespace undertow
