// A body's mass properties, for its motion at the wave frequency.
#pragma once

#include <Eigen/Core>

namespace undertow::waves {

// Free at the wave frequency and held only in the mean (a vehicle whose depth
// and heading controllers are slow against the waves), body FLU.
struct RigidBody {
    double mass = 0;                                             // kg
    Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero(); // m
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); // kg m², about the centre of gravity
};

} // namespace undertow::waves
