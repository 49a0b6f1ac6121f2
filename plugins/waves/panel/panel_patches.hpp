// The panels of the 3-D solve: a fine mesh's triangles grouped into at most
// a given number of compact patches of like orientation, so that a dense
// solve stays within a second while every triangle keeps its own geometry
// for the near field and the integrals.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "panel/patch_tree.hpp"
#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

struct Patch {
    std::vector<int> faces;      // indices into the mesh's faces
    double area = 0;             // m²
    Eigen::Vector3d centroid;    // area centroid, m
    Eigen::Vector3d area_normal; // Σ n dS, outward, m²
    Eigen::Vector3d area_moment; // Σ r × n dS about the body origin, m³
    Eigen::Vector3d normal;      // unit, outward
    Eigen::Vector3d collocation; // centroid of the face nearest the area centroid
    int collocation_face = -1;
    double radius = 0; // every face lies within this of the centroid, m
    PatchTree tree;    // its faces as clusters, for the near field
};

// Recursive bisection at the median of whichever of position and
// orientation (scaled by the group's size) spreads most, so that the two
// faces of a thin fin never share a patch. `faces` lists the faces to use;
// the result has min(faces, max_patches) patches.
std::vector<Patch> group_patches(const TriangleMesh &mesh, const std::vector<int> &faces,
                                 size_t max_patches);

} // namespace undertow::waves
