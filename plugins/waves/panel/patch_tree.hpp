// A patch's faces as a tree of clusters, so that a patch near a point costs
// what its nearness needs rather than what its meshing gives: a cluster
// farther than kPatchFarRadii of its radii from the point acts as one source
// at its area centroid (the rule the whole patch already follows), a nearer
// one is opened, and a face is integrated exactly (source_triangle). A
// 41 472-face cylinder has 14 faces to a panel where the REMUS has 6; without
// the tree its 3-D solve cost 2.3 times the REMUS's.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "panel/source_triangle.hpp"
#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

// A patch farther than this many of its radii from a point acts as one
// source at its centroid: about its area centroid the patch has no dipole
// moment, so the error falls like (radius / distance)².
constexpr double kPatchFarRadii = 4.0;

class PatchTree {
  public:
    // The target points a patch's integrals are sampled at: its faces while it
    // has at most this many, else as many clusters of them.
    static constexpr int kSamples = 8;

    struct Sample {
        Eigen::Vector3d point;       // a face's centroid, or a cluster's area centroid
        Eigen::Vector3d area_normal; // Σ n dS over the faces it stands for, m²
        Eigen::Vector3d area_moment; // Σ x_f × n dS over them, m³
        int face = -1;               // the face when it stands for one, else -1
    };

    PatchTree() = default;
    PatchTree(const TriangleMesh &mesh, std::vector<int> faces);

    // The flow at x of a unit-strength source on the patch; `on_face` is the
    // face x lies on (-1: none); `mirror_z` takes the patch's image in the
    // plane z = mirror_z instead (each face wound the other way).
    SourceInfluence source_at(const TriangleMesh &mesh, const Eigen::Vector3d &x, int on_face,
                              std::optional<double> mirror_z) const;

    const std::vector<Sample> &samples() const { return samples_; }

  private:
    struct Node {
        Eigen::Vector3d centroid;
        double area = 0, radius = 0;
        int begin = 0, end = 0;    // faces_[begin, end)
        int left = -1, right = -1; // children, or -1 for a face
    };
    int build(const TriangleMesh &mesh, int begin, int end);

    std::vector<int> faces_;  // in tree order
    std::vector<Node> nodes_; // nodes_[0] is the root
    std::vector<Sample> samples_;
};

} // namespace undertow::waves
