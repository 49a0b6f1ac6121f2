// Cuts a body into strips: N planes x = const, each cut exactly (plane
// against triangle, no sampling) into closed contours with outward normals,
// areas and centroids. Appendages (fins) come out as their own contours.
#pragma once

#include <string>
#include <vector>

#include "undertow/waves/embree_solid.hpp"
#include "undertow/waves/section.hpp"
#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

struct SliceReport {
    size_t contours = 0, appendage_contours = 0;
    size_t open_cuts_closed = 0; // contours closed across a gap left by open edges
    size_t hole_contours = 0;    // contours around no solid (cavities, tunnels), dropped
    size_t empty_sections = 0;   // planes that cut nothing
    double largest_gap_m = 0;    // widest gap closed
    std::vector<std::string> messages;
};

struct SlicedBody {
    std::vector<Section> sections; // from aft (smallest x) to fore
    double x_min = 0, x_max = 0;   // body extent along x, m
    int hull_part = -1;            // the part with the largest volume
    SliceReport report;
};

// Cuts `strips` sections at the centres of equal strips spanning the body's
// x extent. The mesh should have been through check_and_repair; Embree tells
// the solid side of each contour, so the orientation of faces is not trusted.
// Throws undertow::Error if strips < 1 or the mesh is empty.
SlicedBody slice_body(const TriangleMesh &mesh, const EmbreeSolid &solid, int strips);

// Cuts one plane. mesh_size is the diagonal of the mesh's box (the scale of
// the solid-side probes), computed once by the caller: per plane it cost a
// third of a slice.
Section cut_section(const TriangleMesh &mesh, const std::vector<int> &part_of_face,
                    const std::vector<int> &faces, int hull_part, const EmbreeSolid &solid,
                    double x, double width, double mesh_size, SliceReport &report);

} // namespace undertow::waves
