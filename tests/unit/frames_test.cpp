#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "undertow/frames.h"

namespace {

Eigen::Quaterniond to_eigen(const double q[4]) { return {q[0], q[1], q[2], q[3]}; }

} // namespace

TEST(Frames, EnuNedAxesMapAsDocumented) {
    const double east[3] = {1, 0, 0}, north[3] = {0, 1, 0}, up[3] = {0, 0, 1};
    double o[3];
    env_enu_to_ned(east, o);
    EXPECT_EQ(o[0], 0);
    EXPECT_EQ(o[1], 1);
    EXPECT_EQ(o[2], 0);
    env_enu_to_ned(north, o);
    EXPECT_EQ(o[0], 1);
    EXPECT_EQ(o[1], 0);
    EXPECT_EQ(o[2], 0);
    env_enu_to_ned(up, o);
    EXPECT_EQ(o[0], 0);
    EXPECT_EQ(o[1], 0);
    EXPECT_EQ(o[2], -1);
    const double left[3] = {0, 1, 0};
    env_flu_to_frd(left, o);
    EXPECT_EQ(o[0], 0);
    EXPECT_EQ(o[1], -1);
    EXPECT_EQ(o[2], 0);
}

TEST(Frames, ConversionsAreInvolutionsAndAliasSafe) {
    double v[3] = {0.3, -1.2, 4.5};
    env_enu_to_ned(v, v);
    env_ned_to_enu(v, v);
    EXPECT_EQ(v[0], 0.3);
    EXPECT_EQ(v[1], -1.2);
    EXPECT_EQ(v[2], 4.5);
    env_flu_to_frd(v, v);
    env_frd_to_flu(v, v);
    EXPECT_EQ(v[0], 0.3);
    EXPECT_EQ(v[1], -1.2);
    EXPECT_EQ(v[2], 4.5);
}

// For any attitude, rotating a body vector in ENU/FLU and converting must
// equal converting first and rotating with the NED/FRD quaternion.
TEST(Frames, QuaternionConversionCommutesWithRotation) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
        q.normalize();
        const double q_enu_flu[4] = {q.w(), q.x(), q.y(), q.z()};
        double q_ned_frd[4];
        env_quat_enu_flu_to_ned_frd(q_enu_flu, q_ned_frd);
        EXPECT_NEAR(to_eigen(q_ned_frd).norm(), 1.0, 1e-14);

        const double v_flu[3] = {n(rng), n(rng), n(rng)};
        Eigen::Vector3d w_enu = q * Eigen::Vector3d(v_flu[0], v_flu[1], v_flu[2]);
        double w_enu_a[3] = {w_enu.x(), w_enu.y(), w_enu.z()}, w_ned[3];
        env_enu_to_ned(w_enu_a, w_ned);

        double v_frd[3];
        env_flu_to_frd(v_flu, v_frd);
        Eigen::Vector3d w_ned2 =
            to_eigen(q_ned_frd) * Eigen::Vector3d(v_frd[0], v_frd[1], v_frd[2]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(w_ned[k], w_ned2[k], 1e-12);

        double back[4];
        env_quat_ned_frd_to_enu_flu(q_ned_frd, back);
        // Same rotation: q and -q are equal.
        EXPECT_NEAR(std::abs(to_eigen(back).dot(q)), 1.0, 1e-12);
    }
}

TEST(Frames, LevelVehicleHeadingNorthIsYawZeroInNed) {
    // Body x along north in ENU: yaw +90 deg about up.
    const double s = std::sqrt(0.5);
    const double q_enu_flu[4] = {s, 0, 0, s};
    double q[4];
    env_quat_enu_flu_to_ned_frd(q_enu_flu, q);
    Eigen::Matrix3d R = to_eigen(q).toRotationMatrix();
    EXPECT_NEAR((R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}
