// The time-domain wave load: the wave model's transfer functions for every
// component of a sea, tabulated over the relative heading once, then summed
// at each call for the body's position, yaw, depth and speed. This is what
// makes env_wave_eval cheap enough to call every physics step.
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "undertow/waves/calibration.hpp"
#include "undertow/waves/sea_state.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

class WaveLoadTable {
  public:
    static constexpr int kHeadings = 360; // table step 1°, linear interpolation

    // Builds the tables at the nominal submergence and speed (the sectional
    // damping is taken at that speed's encounter frequency) for the sea as
    // the calibration says it is. progress(done, total) is called after each
    // component.
    WaveLoadTable(const WaveModel &model, std::vector<WaveComponent> sea, double submergence,
                  double nominal_speed, const Calibration &calibration = {},
                  const std::function<void(size_t, size_t)> &progress = nullptr);

    // Wrench (body FLU, N and N m about the body origin) at time t for a body
    // whose origin is at `position` (world ENU), turned by `yaw` (rad, body x
    // from east) and moving forward at `speed` (m/s). Roll and pitch are
    // taken as small, as strip theory does. Depth away from the nominal
    // submergence scales each component by C(z)/C(z0) (horizontal modes) or
    // S(z)/S(z0) (heave, pitch). A sensor delay τ reports the load of the
    // body τ earlier, where it was at speed along its heading.
    std::array<double, 6> wrench(double t, const Eigen::Vector3d &position, double yaw,
                                 double speed) const;

    // Incident orbital velocity and acceleration at a world point (ENU);
    // points above the mean surface get the surface value.
    void kinematics(double t, const double xyz[3], double velocity[3],
                    double acceleration[3]) const;
    double elevation(double t, double x, double y) const;

    const std::vector<WaveComponent> &sea() const { return sea_; }
    double max_k() const { return max_k_; }

  private:
    struct Component {
        double k, sigma, cosd, sind;             // sigma: the intrinsic frequency (Doppler)
        double c0, s0;                           // C and S at the nominal depth
        std::vector<std::complex<double>> table; // kHeadings × (hull0, hull1, fins1) × 6
    };
    double C(const Component &c, double z) const;
    double S(const Component &c, double z) const;

    std::vector<WaveComponent> sea_;
    std::vector<Component> comp_;
    double depth_, g_, z0_, max_k_ = 0, delay_ = 0;
};

} // namespace undertow::waves
