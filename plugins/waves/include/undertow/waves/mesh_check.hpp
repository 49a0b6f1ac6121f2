// What is wrong with a mesh, and the repairs that are safe: degenerate and
// duplicate faces, coincident faces of opposite orientation (zero-thickness
// sheets), open and non-manifold edges, inconsistent or inverted
// orientation, disconnected parts. Every finding and every repair is said.
#pragma once

#include <string>
#include <vector>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

struct MeshReport {
    size_t faces_in = 0, faces_out = 0;
    size_t degenerate = 0, duplicates = 0, opposite_pairs = 0;
    size_t open_edges = 0, non_manifold_edges = 0;
    size_t parts = 0, closed_parts = 0, parts_reoriented = 0, parts_inverted = 0, cavities = 0;
    double volume_m3 = 0, wetted_area_m2 = 0;
    Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
    bool watertight = false;           // after repair: every edge shared by exactly two faces
    std::vector<std::string> messages; // what was found and what was done
};

// Repairs mesh in place and reports. Never throws for a bad mesh.
MeshReport check_and_repair(TriangleMesh &mesh);

} // namespace undertow::waves
