// An indexed triangle mesh in body FLU metres, with the integrals strip
// theory and hydrostatics need.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace undertow::waves {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> faces; // counter-clockwise seen from outside

    double area() const;
    double signed_volume() const;            // divergence theorem
    Eigen::Vector3d volume_centroid() const; // centre of buoyancy when submerged
    Eigen::Vector3d min_corner() const;
    Eigen::Vector3d max_corner() const;
};

// Connected parts of the mesh (faces sharing a vertex), one id per face.
std::vector<int> face_parts(const TriangleMesh &mesh);

} // namespace undertow::waves
