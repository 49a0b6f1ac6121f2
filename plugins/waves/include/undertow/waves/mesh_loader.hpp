// Vehicle meshes through assimp (STL, OBJ, PLY, Collada, glTF and the rest
// it reads), mapped into body FLU metres: a unit scale, which mesh axes are
// forward and up, and where the body origin is.
#pragma once

#include <string>
#include <vector>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

struct MeshFrame {
    double unit_scale = 1.0;         // mesh units to metres (0.001 for millimetres)
    std::string forward_axis = "+x"; // the mesh axis that points forward: +x -x +y -y +z -z
    std::string up_axis = "+z";      // the mesh axis that points up
    Eigen::Vector3d origin_m = Eigen::Vector3d::Zero(); // body origin in the mapped frame
};

// Throws undertow::Error naming the file: unreadable, not a mesh assimp reads,
// no triangles, a non-finite vertex, or an axis mapping that is not a frame.
// Vertices closer than 1e-9 of the mesh size are welded, so faces share them.
// `triangle_budget` is what is left of one model's triangles (the hull and
// all its parts share limits::kMeshTrianglesMax): the file's own count (an
// STL's or PLY's header, an OBJ's face lines) is checked against it before
// assimp reads the file, and the triangles made after.
TriangleMesh load_mesh(const std::string &path, const MeshFrame &frame = {},
                       long long triangle_budget = -1);

// The fewest triangles the file says it holds, read from its header (binary
// STL, PLY) or its face lines (OBJ, ASCII STL), without parsing it; 0 for
// other formats.
unsigned long long declared_triangles(const std::string &path);

// Triangle corners (three per face) to an indexed mesh, welded as above:
// rotated by R (rows: body axes in the soup's coordinates), scaled, and
// shifted so that `origin` (in the scaled, rotated frame) becomes zero.
TriangleMesh weld_soup(const std::vector<Eigen::Vector3d> &soup,
                       const Eigen::Matrix3d &R = Eigen::Matrix3d::Identity(),
                       double unit_scale = 1.0,
                       const Eigen::Vector3d &origin = Eigen::Vector3d::Zero());

} // namespace undertow::waves
