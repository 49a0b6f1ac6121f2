// Inside-or-outside queries against a triangle mesh through an Embree BVH,
// by the parity of ray crossings, part by part: the solid is the union of
// the mesh's closed parts (a fin that pierces the hull, a mast standing in
// it), where one parity over every face would count their overlap as
// water. The parts that are not closed are taken together, by one parity.
// Works on meshes whose orientation cannot be trusted, because parity
// ignores which way a face points.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

class EmbreeSolid {
  public:
    explicit EmbreeSolid(const TriangleMesh &mesh); // throws undertow::Error if Embree fails
    ~EmbreeSolid();
    EmbreeSolid(const EmbreeSolid &) = delete;
    EmbreeSolid &operator=(const EmbreeSolid &) = delete;

    // True when p lies inside the solid. Three rays in skew directions vote,
    // so one ray grazing an edge or a leftover sheet cannot decide alone.
    // Thread-safe.
    bool inside(const Eigen::Vector3d &p) const;

  private:
    // The ray from p along dir crosses the scene's faces an odd number of times.
    bool odd_crossings(const void *scene, const Eigen::Vector3d &p,
                       const Eigen::Vector3d &dir) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace undertow::waves
