#include "undertow/waves/vehicle_body.hpp"

#include "strip/fin_placement.hpp"
#include "undertow/sdk/error.hpp"

namespace undertow::waves {

namespace {

VehicleBody build(TriangleMesh mesh, const std::string &name, int strips, const FinOptions &fins,
                  const Water &water, const StripOptions &options) {
    VehicleBody v;
    v.mesh = std::move(mesh);
    v.mesh_report = check_and_repair(v.mesh);
    for (const auto &m : v.mesh_report.messages) v.messages.push_back(name + ": " + m);
    if (v.mesh.faces.empty() || !(v.mesh_report.volume_m3 > 0))
        throw Error(ENV_ERROR, name + ": refused: after repair the mesh encloses no volume (" +
                                   std::to_string(v.mesh_report.open_edges) + " open edges, " +
                                   std::to_string(v.mesh.faces.size()) + " faces)");
    v.solid = std::make_unique<EmbreeSolid>(v.mesh);
    v.sliced = slice_body(v.mesh, *v.solid, strips);
    for (const auto &m : v.sliced.report.messages) v.messages.push_back(name + ": slicing: " + m);
    if (v.sliced.report.contours == 0)
        throw Error(ENV_ERROR, name + ": refused: no plane cut a solid contour");
    std::vector<Fin> all;
    if (fins.from_mesh) all = fins_from_sections(v.sliced, fins.area, fins.lift_slope);
    if (fins.from_mesh)
        v.messages.push_back(name + ": " + std::to_string(all.size()) +
                             " fin(s) found as appendage parts of the mesh");
    all.insert(all.end(), fins.extra.begin(), fins.extra.end());
    v.model = std::make_unique<StripModel>(v.sliced, v.mesh, std::move(all), water, options,
                                           v.solid.get());
    if (!v.model->flow_cache_note().empty()) v.messages.push_back(v.model->flow_cache_note());
    return v;
}

} // namespace

VehicleBody build_vehicle(TriangleMesh mesh, const std::string &name, int strips,
                          const FinOptions &fins, const Water &water, const StripOptions &options) {
    try {
        return build(std::move(mesh), name, strips, fins, water, options);
    } catch (const Error &e) {
        // Errors from the geometry below (the Embree solid, the slicer) do
        // not know the mesh's name.
        const std::string what = e.what();
        if (what.find(name) != std::string::npos) throw;
        throw Error(e.status(), name + ": " + what);
    }
}

VehicleBody build_vehicle(const std::string &path, const MeshFrame &frame, int strips,
                          const FinOptions &fins, const Water &water, const StripOptions &options) {
    return build_vehicle(load_mesh(path, frame), path, strips, fins, water, options);
}

} // namespace undertow::waves
