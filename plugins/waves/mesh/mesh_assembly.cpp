#include "undertow/waves/mesh_assembly.hpp"

#include <Eigen/Geometry>

namespace undertow::waves {

Eigen::Matrix3d PartPose::rotation() const {
    using Eigen::AngleAxisd;
    return (AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
            AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
            AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

void append_posed(TriangleMesh &body, const TriangleMesh &part, const PartPose &pose) {
    const Eigen::Matrix3d R = pose.rotation();
    const int offset = static_cast<int>(body.vertices.size());
    body.vertices.reserve(body.vertices.size() + part.vertices.size());
    for (const auto &p : part.vertices) body.vertices.push_back(R * p + pose.position_m);
    body.faces.reserve(body.faces.size() + part.faces.size());
    for (const auto &f : part.faces)
        body.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
}

} // namespace undertow::waves
