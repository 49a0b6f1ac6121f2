#include "vehicle_bridge.hpp"

#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>

namespace undertow::ros_bridge {

VehicleBridge::VehicleBridge(ros::NodeHandle &nh, const std::string &name,
                             const std::string &pose_topic, Models models, const WorldFrame &frames)
    : name_(name), models_(models), frames_(frames) {
    const std::string ns = "/" + name + "/";
    // tcpNoDelay: a vehicle's control loop waits on these, not on Nagle.
    odometry_ = nh.subscribe(ns + pose_topic, 10, &VehicleBridge::on_odometry, this,
                             ros::TransportHints().tcpNoDelay());
    if (models_.currents.env)
        current_ = nh.advertise<geometry_msgs::TwistStamped>(ns + "undertow/current_velocity", 10);
    if (models_.waves.env)
        wrench_ = nh.advertise<geometry_msgs::WrenchStamped>(ns + "undertow/wave_wrench", 10);
}

void VehicleBridge::on_odometry(const nav_msgs::Odometry::ConstPtr &m) {
    env_body_state body{};
    std::string why;
    if (!frames_.body_state(*m, body, why)) {
        ROS_WARN_THROTTLE(5.0, "undertow-ros: %s: %s", name_.c_str(), why.c_str());
        return;
    }
    if (undertow_env *env = models_.currents.env) {
        const double t = models_.currents.clock.t(m->header.stamp);
        double uvw[3];
        const env_status st = undertow_env_current_eval(env, t, 1, body.position, uvw);
        if (st >= ENV_DISCARD) {
            ROS_WARN_THROTTLE(5.0, "undertow-ros: %s: no current at (%g, %g, %g), t %g: %s",
                              name_.c_str(), body.position[0], body.position[1], body.position[2],
                              t, undertow_last_error(env));
        } else {
            geometry_msgs::TwistStamped out;
            out.header.stamp = m->header.stamp;
            out.header.frame_id = frames_.names().world;
            out.twist.linear.x = uvw[0];
            out.twist.linear.y = uvw[1];
            out.twist.linear.z = uvw[2];
            current_.publish(out);
        }
    }
    if (undertow_env *env = models_.waves.env) {
        const double t = models_.waves.clock.t(m->header.stamp);
        double wrench[6];
        const env_status st = undertow_env_wave_eval(env, t, &body, wrench);
        if (st >= ENV_DISCARD) {
            ROS_WARN_THROTTLE(5.0, "undertow-ros: %s: no wave wrench at t %g: %s", name_.c_str(), t,
                              undertow_last_error(env));
        } else {
            geometry_msgs::WrenchStamped out;
            out.header.stamp = m->header.stamp;
            out.header.frame_id =
                m->child_frame_id.empty() ? name_ + "/base_link" : m->child_frame_id;
            out.wrench.force.x = wrench[0];
            out.wrench.force.y = wrench[1];
            out.wrench.force.z = wrench[2];
            out.wrench.torque.x = wrench[3];
            out.wrench.torque.y = wrench[4];
            out.wrench.torque.z = wrench[5];
            wrench_.publish(out);
        }
    }
}

} // namespace undertow::ros_bridge
