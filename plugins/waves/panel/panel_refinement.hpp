// The faces the 3-D solves use, from any mesh: a user's mesh is often a visual
// one (the LAUV's 124 triangles), whose faces taken as panels leave the flow
// unresolved (its surge diffraction 36 % off). Each face is split into four
// at its edges' midpoints, the same geometry finer, until there are enough
// faces for every panel to hold several (the grouping into panels then
// carries the surface's own shape into each panel's near field).
#pragma once

#include <vector>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

// The faces per panel a coarse mesh is refined to: two. Four made the LAUV's
// solve (its slivers' exact near fields) 13 s instead of 3.6 s; its added mass
// then differs by 1.2-1.4 % in sway, heave and pitch and 5.8 % in surge, more
// than the 0.7 % that half the panels on the same faces show (docs/waves.md).
constexpr size_t kRefinedFacesPerPanel = 2;

struct RefinedMesh {
    TriangleMesh mesh;
    std::vector<bool> skip_face; // a face's children keep its flag
    int levels = 0;              // times every face was split in four
};

// Split until the faces that are not skipped number at least `min_faces`
// (or after six levels). A mesh already that fine is returned as it is.
RefinedMesh refine_for_panels(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                              size_t min_faces);

// What a solve of at most `max_panels` panels works on: the mesh refined for
// them, its faces in water, and how many panels they make. A panel of several
// faces carries the mesh's own curvature into its near field; a panel of one
// flat face does not, and the error of flat panels on a curved body falls
// only like their size (the sphere's added mass: 1.1-1.6 % high with one face
// per panel, 0.2-0.6 % with four to eight): about four faces per panel, one
// each up to 500.
struct PanelFaces {
    RefinedMesh refined;
    std::vector<int> faces;
    size_t panels = 0;
};
PanelFaces panel_faces(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                       size_t max_panels);

} // namespace undertow::waves
