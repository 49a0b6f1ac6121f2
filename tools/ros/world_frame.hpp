// A vehicle's odometry brought into the world ENU frame and the body FLU
// frame that Undertow's ABI speaks (include/undertow/frames.h): as it is when
// the message is in the world frame, through the fixed NED rotation when it is
// in UUV Simulator's `world_ned`, and through tf2 for any other frame when the
// node was asked to look transforms up.
#pragma once

#include <memory>
#include <string>

#include <nav_msgs/Odometry.h>
#include <tf2_ros/buffer.h>

#include "undertow/env.h"

namespace undertow::ros_bridge {

struct FrameNames {
    std::string world = "world";         // ENU, what the published currents are in
    std::string world_ned = "world_ned"; // NED beside it, same origin
    bool twist_in_world = true;          // UUV Simulator's pose_gt: world-frame rates
};

class WorldFrame {
  public:
    // tf: a buffer filled by a listener, or null to accept only the two
    // named frames.
    WorldFrame(FrameNames names, std::shared_ptr<tf2_ros::Buffer> tf);

    // The body state in world ENU / body FLU; false with a reason when the
    // message's frame cannot be brought into the world.
    bool body_state(const nav_msgs::Odometry &m, env_body_state &out, std::string &why) const;

    const FrameNames &names() const { return names_; }

  private:
    FrameNames names_;
    std::shared_ptr<tf2_ros::Buffer> tf_;
};

} // namespace undertow::ros_bridge
