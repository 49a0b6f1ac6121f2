// One vehicle of the world: its ground-truth odometry in, the current at its
// position (world ENU) and, with a waves model, the wave wrench on it (body
// FLU, about the body origin) out, each stamped with the odometry's time.
#pragma once

#include <string>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "model_clock.hpp"
#include "undertow/loader.h"
#include "world_frame.hpp"

namespace undertow::ros_bridge {

// A loaded model and the clock that maps ROS time onto its t.
struct BoundModel {
    undertow_env *env = nullptr; // null: not given
    ModelClock clock;
};

struct Models {
    BoundModel currents, waves;
};

class VehicleBridge {
  public:
    VehicleBridge(ros::NodeHandle &nh, const std::string &name, const std::string &pose_topic,
                  Models models, const WorldFrame &frames);

    void on_odometry(const nav_msgs::Odometry::ConstPtr &m);

  private:
    std::string name_;
    Models models_;
    const WorldFrame &frames_;
    ros::Subscriber odometry_;
    ros::Publisher current_, wrench_;
};

} // namespace undertow::ros_bridge
