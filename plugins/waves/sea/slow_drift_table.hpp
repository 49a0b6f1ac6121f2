// The second-order wave load in the time domain: the mean load of each sea
// component and the slowly varying load of each pair, by Newman's (1974)
// approximation of the difference-frequency transfer by the mean of the two
// components' own mean loads, T_ij ≈ (T_i + T_j)/2. With that, the load is
//
//   F(t) = Σ_i Σ_j a_i a_j ½(T_i + T_j) cos(θ_i - θ_j) = Re[P Q*],
//   P = Σ_i a_i T_i e^{iθ_i},   Q = Σ_j a_j e^{iθ_j},
//
// one sum per call, not a double one; its mean is Σ a_i² T_i = 2 ∫ S(ω) T(ω) dω.
// T is the model's mean load per m² (WaveModel::mean_load), tabulated at a
// few frequencies and every 10° of relative heading and interpolated (it is
// smooth in both); a depth away from the nominal one scales each component
// by C(z)/C(z0), as the first-order table does.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "undertow/waves/calibration.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/sea_state.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

class SlowDriftTable {
  public:
    static constexpr int kHeadings = 36;       // every 10°, linear interpolation
    static constexpr size_t kFrequencies = 24; // at most; fewer distinct ω: each its own

    // `sea` as the first-order table took it (calibrated_sea). progress(done,
    // total) after each frequency solved.
    SlowDriftTable(const WaveModel &model, const std::vector<WaveComponent> &sea,
                   double submergence, const Calibration &calibration,
                   const std::function<void(size_t, size_t)> &progress = nullptr);

    // Body FLU, N and N m about the body origin, for the body at `position`
    // (world ENU) turned by `yaw` (rad) at time t.
    std::array<double, 6> wrench(double t, const Eigen::Vector3d &position, double yaw) const;

    // The mean of wrench() over time at the nominal depth: Σ a_i² T_i.
    std::array<double, 6> mean(double yaw) const;

  private:
    struct Component {
        RegularWave wave; // its k and the water's depth: C(z)
        double cosd, sind, c0;
        std::vector<Vector6d> table; // kHeadings, relative heading 10° apart
    };
    Vector6d at(const Component &c, double relative_heading) const;

    std::vector<WaveComponent> sea_;
    std::vector<Component> comp_;
    double depth_, z0_;
};

} // namespace undertow::waves
