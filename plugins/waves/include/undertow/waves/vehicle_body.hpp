// From a mesh file to a strip model: load, check and repair, build the
// Embree BVH, slice, place the fins. What was found and done on the way is
// kept for the caller to print or log.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "undertow/waves/embree_solid.hpp"
#include "undertow/waves/mesh_check.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/section_slicer.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::waves {

struct FinOptions {
    bool from_mesh = true;    // place one fin per appendage part of the mesh
    double area = 6.65e-3;    // m², each (REMUS 100, Prestero 2001)
    double lift_slope = 3.12; // 1/rad, each
    std::vector<Fin> extra;   // configured fins, in addition
};

struct VehicleBody {
    TriangleMesh mesh;
    MeshReport mesh_report;
    std::unique_ptr<EmbreeSolid> solid;
    SlicedBody sliced;
    std::unique_ptr<StripModel> model;
    std::vector<std::string> messages; // mesh check, slicing, fins
};

// Throws undertow::Error naming the file when the mesh cannot be used: not
// readable, no closed volume, nothing to slice.
VehicleBody build_vehicle(const std::string &path, const MeshFrame &frame, int strips,
                          const FinOptions &fins, const Water &water, const StripOptions &options);

// The same from a mesh already in memory (body FLU, metres).
VehicleBody build_vehicle(TriangleMesh mesh, const std::string &name, int strips,
                          const FinOptions &fins, const Water &water, const StripOptions &options);

} // namespace undertow::waves
