// A tidal current: a mean plus harmonic constituents per axis (or as
// ellipses), with phases relative to the model epoch or absolute in UTC
// (Greenwich phase lags with the astronomical argument V + u and the nodal
// factor f, as tide tables give them), and an optional depth profile.
#pragma once

#include <vector>

#include "undertow/currents/current_source.hpp"
#include "undertow/currents/depth_profile.hpp"
#include "undertow/currents/tidal_constituents.hpp"

namespace undertow::currents {

struct TidalComponent {
    const Constituent *constituent = nullptr;
    double amp_u = 0, phase_u_deg = 0, amp_v = 0, phase_v_deg = 0; // m/s, deg
};

// Ellipse parameters (major, minor > 0 counter-clockwise, inclination from
// east, phase) to per-axis amplitude and phase.
TidalComponent from_ellipse(const Constituent *c, double major, double minor,
                            double inclination_deg, double phase_deg);

struct TideParams {
    double mean_u = 0, mean_v = 0;
    std::vector<TidalComponent> components;
    bool utc_phases = false; // false: u = A cos(ω t - φ) with t from the epoch
    double epoch_unix_s = 0;
    DepthProfile profile;
};

class TidalCurrent final : public CurrentSource {
  public:
    explicit TidalCurrent(TideParams p) : p_(std::move(p)) {}
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override;
    std::string describe() const override;
    // u, v at the reference depth.
    void at(double t, double &u, double &v) const;

  private:
    TideParams p_;
};

} // namespace undertow::currents
