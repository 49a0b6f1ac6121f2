// Odometry in UUV Simulator's world_ned reaches the ABI in world ENU and body
// FLU; odometry in the world frame reaches it as its own numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "world_frame.hpp"

using undertow::ros_bridge::FrameNames;
using undertow::ros_bridge::WorldFrame;

namespace {

nav_msgs::Odometry odometry(const char *frame, double yaw) {
    nav_msgs::Odometry m;
    m.header.frame_id = frame;
    m.pose.pose.position.x = 10, m.pose.pose.position.y = 20, m.pose.pose.position.z = 5;
    m.pose.pose.orientation.z = std::sin(yaw / 2), m.pose.pose.orientation.w = std::cos(yaw / 2);
    m.twist.twist.linear.x = 1.5; // along the frame's first axis
    m.twist.twist.angular.z = 0.2;
    return m;
}

} // namespace

TEST(RosWorldFrame, NedOdometryBecomesEnuAndFlu) {
    const WorldFrame frames(FrameNames{}, nullptr);
    env_body_state s{};
    std::string why;
    // NED: 10 m north, 20 m east, 5 m down, heading north, moving north at
    // 1.5 m/s (world-frame twist), turning clockwise seen from above.
    ASSERT_TRUE(frames.body_state(odometry("world_ned", 0.0), s, why)) << why;
    EXPECT_DOUBLE_EQ(s.position[0], 20); // east
    EXPECT_DOUBLE_EQ(s.position[1], 10); // north
    EXPECT_DOUBLE_EQ(s.position[2], -5); // up
    // Heading north in ENU is a yaw of +90 degrees about z up.
    EXPECT_NEAR(std::fabs(s.orientation[0]), std::cos(M_PI / 4), 1e-12);
    EXPECT_NEAR(s.orientation[3] * (s.orientation[0] > 0 ? 1 : -1), std::sin(M_PI / 4), 1e-12);
    EXPECT_NEAR(s.orientation[1], 0, 1e-12);
    EXPECT_NEAR(s.orientation[2], 0, 1e-12);
    // Moving forward, turning right: FLU surge +1.5, yaw rate -0.2.
    EXPECT_NEAR(s.linear_velocity[0], 1.5, 1e-12);
    EXPECT_NEAR(s.linear_velocity[1], 0, 1e-12);
    EXPECT_NEAR(s.linear_velocity[2], 0, 1e-12);
    EXPECT_NEAR(s.angular_velocity[2], -0.2, 1e-12);
}

TEST(RosWorldFrame, WorldOdometryKeepsItsOwnNumbers) {
    const WorldFrame frames(FrameNames{}, nullptr);
    env_body_state s{};
    std::string why;
    const nav_msgs::Odometry m = odometry("world", 0.7);
    ASSERT_TRUE(frames.body_state(m, s, why)) << why;
    EXPECT_EQ(s.position[0], 10);
    EXPECT_EQ(s.position[2], 5);
    EXPECT_EQ(s.orientation[0], m.pose.pose.orientation.w);
    EXPECT_EQ(s.orientation[3], m.pose.pose.orientation.z);
    // World-frame twist turned into the body: forward at yaw 0.7.
    EXPECT_NEAR(s.linear_velocity[0], 1.5 * std::cos(0.7), 1e-12);
    EXPECT_NEAR(s.linear_velocity[1], -1.5 * std::sin(0.7), 1e-12);
}

TEST(RosWorldFrame, AnUnknownFrameWithoutTfIsRefusedWithItsName) {
    const WorldFrame frames(FrameNames{}, nullptr);
    env_body_state s{};
    std::string why;
    EXPECT_FALSE(frames.body_state(odometry("odom", 0.0), s, why));
    EXPECT_NE(why.find("'odom'"), std::string::npos) << why;
    nav_msgs::Odometry bad = odometry("world", 0.0);
    bad.pose.pose.orientation.w = 0, bad.pose.pose.orientation.z = 0;
    EXPECT_FALSE(frames.body_state(bad, s, why));
}
