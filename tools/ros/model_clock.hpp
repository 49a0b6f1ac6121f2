// ROS time to a model's time: t = (sec - epoch) + nsec * 1e-9, in that order,
// so that a test (or another host) that writes the same expression gets the
// same bits. A model without an "epoch" key takes ROS time's seconds as t.
#pragma once

#include <ros/time.h>

namespace undertow::ros_bridge {

struct ModelClock {
    double epoch_unix_s = 0.0; // what the model's t = 0 is, in ROS (Unix) seconds

    double t(const ros::Time &stamp) const {
        return (static_cast<double>(stamp.sec) - epoch_unix_s) +
               static_cast<double>(stamp.nsec) * 1e-9;
    }
};

} // namespace undertow::ros_bridge
