#include "world_frame.hpp"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace undertow::ros_bridge {

namespace {

// world_ned -> world: x_enu = y_ned, y_enu = x_ned, z_enu = -z_ned. A body
// given in NED is FRD; FRD -> FLU flips y and z.
const tf2::Matrix3x3 kNedToEnu(0, 1, 0, 1, 0, 0, 0, 0, -1);
const tf2::Matrix3x3 kFrdToFlu(1, 0, 0, 0, -1, 0, 0, 0, -1);

void fill(const tf2::Vector3 &p, const tf2::Quaternion &q, const tf2::Vector3 &v_body,
          const tf2::Vector3 &w_body, env_body_state &out) {
    out.struct_size = sizeof(env_body_state);
    out.reserved0 = 0;
    out.position[0] = p.x(), out.position[1] = p.y(), out.position[2] = p.z();
    out.orientation[0] = q.w(), out.orientation[1] = q.x(), out.orientation[2] = q.y(),
    out.orientation[3] = q.z();
    out.linear_velocity[0] = v_body.x(), out.linear_velocity[1] = v_body.y(),
    out.linear_velocity[2] = v_body.z();
    out.angular_velocity[0] = w_body.x(), out.angular_velocity[1] = w_body.y(),
    out.angular_velocity[2] = w_body.z();
}

} // namespace

WorldFrame::WorldFrame(FrameNames names, std::shared_ptr<tf2_ros::Buffer> tf)
    : names_(std::move(names)), tf_(std::move(tf)) {}

bool WorldFrame::body_state(const nav_msgs::Odometry &m, env_body_state &out,
                            std::string &why) const {
    const auto &pp = m.pose.pose.position;
    const auto &pq = m.pose.pose.orientation;
    const auto &tl = m.twist.twist.linear;
    const auto &ta = m.twist.twist.angular;
    tf2::Vector3 p(pp.x, pp.y, pp.z), v(tl.x, tl.y, tl.z), w(ta.x, ta.y, ta.z);
    const tf2::Quaternion given(pq.x, pq.y, pq.z, pq.w);
    if (!(given.length2() > 0.5 && given.length2() < 2.0)) {
        why = "the pose's orientation is not a unit quaternion";
        return false;
    }
    const tf2::Quaternion q = given.normalized();
    const std::string &frame = m.header.frame_id.empty() ? names_.world : m.header.frame_id;
    tf2::Matrix3x3 R(q); // body -> message frame
    if (frame == names_.world) {
        // As given: the published current is evaluated at exactly these numbers.
    } else if (frame == names_.world_ned) {
        p = kNedToEnu * p;
        R = kNedToEnu * R * kFrdToFlu;
        if (names_.twist_in_world) {
            v = kNedToEnu * v, w = kNedToEnu * w;
        } else {
            v = kFrdToFlu * v, w = kFrdToFlu * w;
        }
    } else if (tf_) {
        geometry_msgs::TransformStamped ts;
        try {
            ts = tf_->lookupTransform(names_.world, frame, m.header.stamp, ros::Duration(0.05));
        } catch (const tf2::TransformException &e) {
            why =
                std::string("no transform from ") + frame + " to " + names_.world + ": " + e.what();
            return false;
        }
        tf2::Transform T;
        tf2::fromMsg(ts.transform, T);
        p = T * p;
        R = T.getBasis() * R;
        if (names_.twist_in_world) v = T.getBasis() * v, w = T.getBasis() * w;
    } else {
        why = "odometry in frame '" + frame + "', which is neither '" + names_.world + "' nor '" +
              names_.world_ned + "' (set ~use_tf to look it up)";
        return false;
    }
    // The ABI takes body-frame rates.
    if (names_.twist_in_world) v = R.transpose() * v, w = R.transpose() * w;
    tf2::Quaternion qw;
    R.getRotation(qw);
    if (frame == names_.world) qw = given; // the message's own numbers, untouched
    fill(p, qw, v, w, out);
    return true;
}

} // namespace undertow::ros_bridge
