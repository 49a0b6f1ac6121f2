// ROS time to a model's time (model_file/model_time.hpp). A model without an
// "epoch" key takes ROS time's seconds as t.
#pragma once

#include <ros/time.h>

#include "model_file/model_time.hpp"

namespace undertow::ros_bridge {

struct ModelClock {
    double epoch_unix_s = 0.0; // what the model's t = 0 is, in ROS (Unix) seconds

    double t(const ros::Time &stamp) const {
        return tools::model_time(stamp.sec, stamp.nsec, epoch_unix_s);
    }
};

} // namespace undertow::ros_bridge
