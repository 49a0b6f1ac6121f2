// The host loop: MuJoCo steps the vehicles; each step the host asks
// Undertow, through the loader, for the current at every vehicle (one
// batched env_current_eval) and the wave wrench (env_wave_eval), adds
// buoyancy and damping, and applies the sum through xfrc_applied.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "radiation_memory.hpp"
#include "undertow/loader.h"
#include "undertow/radiation.h"
#include "vehicle.hpp"

namespace undertow::mujoco_host {

struct HostOptions {
    std::string currents_plugin, currents_config; // empty plugin: still water
    std::string waves_config;                     // empty: no waves
    bool radiation = false; // fold A(∞) into inertia and add the Cummins memory
    double submergence_for_radiation = 3.0;
    // The memory as libundertow's state-space model (undertow/radiation.h), or,
    // as the reference, the convolution over the sampled kernel.
    bool radiation_convolution = false;
    std::vector<Eigen::Vector3d> starts; // one vehicle each
    std::string mesh_path, mjcf_out;     // MJCF is written here before loading
};

// A world-frame wrench about the body origin that a scenario adds (a depth
// hold, a mooring).
using ExtraLoad = std::function<std::array<double, 6>(size_t vehicle, const BodyKinematics &)>;

class MujocoHost {
  public:
    explicit MujocoHost(const HostOptions &o); // throws std::runtime_error with the reason
    ~MujocoHost();
    MujocoHost(const MujocoHost &) = delete;
    MujocoHost &operator=(const MujocoHost &) = delete;

    void step(const ExtraLoad &extra = nullptr);
    double time() const { return d_->time; }
    double dt() const { return m_->opt.timestep; }
    size_t vehicles() const { return bodies_.size(); }
    BodyKinematics kinematics(size_t i) const;
    Eigen::Vector3d current_at(size_t i) const { return current_[i]; }
    // The current at arbitrary points, through the same plugin (world ENU).
    std::vector<Eigen::Vector3d> current(double t, const std::vector<Eigen::Vector3d> &xyz) const;
    const RemusParams &params() const { return p_; }
    const FoldedInertia &folded() const { return f_; }

  private:
    RemusParams p_;
    FoldedInertia f_;
    mjModel *m_ = nullptr;
    mjData *d_ = nullptr;
    undertow_env *currents_ = nullptr, *waves_ = nullptr;
    std::vector<int> bodies_;
    std::vector<Eigen::Vector3d> current_;
    std::vector<double> last_surge_, surge_acc_;
    std::vector<RadiationMemory> memory_; // the convolution, when asked for
    undertow_radiation *radiation_ = nullptr;
    std::vector<double> radiation_state_; // state_size per vehicle
    std::vector<double> xyz_, uvw_;       // batch buffers, reused
};

} // namespace undertow::mujoco_host
