// A source of current velocity: one term of a composed current model.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace undertow::currents {

class CurrentSource {
  public:
    virtual ~CurrentSource() = default;
    // Velocity (world ENU, m/s) at n points xyz (world ENU, m) at model time
    // t (s since the epoch). valid[i] = 0 where the source has no value (the
    // point is outside its data, or masked); uvw is then NaN there.
    virtual void eval(double t, std::span<const double> xyz, std::span<double> uvw,
                      std::span<uint8_t> valid) const = 0;
    // One line for logs and reports: what was read and how it is used.
    virtual std::string describe() const = 0;
};

} // namespace undertow::currents
