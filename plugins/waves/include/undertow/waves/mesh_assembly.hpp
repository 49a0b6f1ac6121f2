// A vehicle from several mesh files: a hull and the appendages that ship as
// files of their own (LAUV's fins, a sail, a sonar dome), each placed by a
// pose. The parts may overlap the hull; the slicer cuts their union.
#pragma once

#include <Eigen/Core>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

// Where a part's own origin and axes sit in body FLU: rotated by roll about
// body x, then pitch about y, then yaw about z (fixed axes, the URDF and SDF
// order: R = Rz(yaw) Ry(pitch) Rx(roll)), then moved by `position_m`.
struct PartPose {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();

    Eigen::Matrix3d rotation() const;
};

// Adds `part`'s faces to `body`, its vertices posed. A rotation keeps the
// faces' orientation, so outward stays outward; the part's vertices are not
// welded to the body's, so it stays a part of its own.
void append_posed(TriangleMesh &body, const TriangleMesh &part, const PartPose &pose);

} // namespace undertow::waves
