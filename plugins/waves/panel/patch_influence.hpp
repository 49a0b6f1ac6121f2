// The Rankine influence of constant-strength source patches at every patch's
// collocation point: the normal velocity and, when asked, the potential per
// unit source strength, of the patches themselves or of their mirror images in
// a horizontal plane (the free surface's image system). Far from a patch it is
// one source at its centroid; nearer, its tree of clusters (patch_tree).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "panel/panel_patches.hpp"

namespace undertow::waves {

struct PatchInfluence {
    // Row i, column j: at patch i's collocation point per unit strength on
    // patch j. The normal velocity holds the jump ½ on the diagonal for the
    // patches' own sources. The potential is empty unless asked for.
    Eigen::MatrixXd normal_velocity, potential;
};

// `mirror_z`: the image sources in the plane z = mirror_z (body frame) instead
// of the patches' own. Columns split between two threads: each entry is
// computed the same way on any count.
PatchInfluence rankine_patch_influence(const TriangleMesh &mesh, const std::vector<Patch> &patches,
                                       std::optional<double> mirror_z, bool with_potential);

} // namespace undertow::waves
