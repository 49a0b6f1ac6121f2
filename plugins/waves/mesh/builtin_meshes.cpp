#include "mesh/builtin_meshes.hpp"

#include "bodies.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/waves/mesh_loader.hpp"

namespace undertow::waves {

TriangleMesh mesh_from_soup(const meshes::Soup &s) {
    std::vector<Eigen::Vector3d> corners;
    corners.reserve(3 * s.tris.size());
    for (const auto &t : s.tris)
        for (const auto &p : t) corners.emplace_back(p[0], p[1], p[2]);
    return weld_soup(corners);
}

std::vector<std::string> builtin_mesh_names() {
    return {"remus100",   "remus100_hull", "remus100_fin", "cylinder",
            "spheroid_4", "spheroid_8",    "spheroid_16",  "sphere"};
}

// The same calls as the generator that wrote meshes/*.stl.
TriangleMesh builtin_mesh(const std::string &name) {
    if (name == "remus100" || name == "remus100_hull") {
        meshes::Remus r = meshes::remus100();
        if (name == "remus100") r.hull.append(r.fins);
        return mesh_from_soup(r.hull);
    }
    if (name == "remus100_fin") return mesh_from_soup(meshes::remus100().fin_part);
    if (name == "cylinder") return mesh_from_soup(meshes::cylinder(0.0955, 2.0, 96, 40));
    if (name == "spheroid_4") return mesh_from_soup(meshes::prolate_spheroid(0.4, 0.1, 96, 80));
    if (name == "spheroid_8") return mesh_from_soup(meshes::prolate_spheroid(0.8, 0.1, 96, 120));
    if (name == "spheroid_16") return mesh_from_soup(meshes::prolate_spheroid(1.6, 0.1, 96, 160));
    if (name == "sphere") return mesh_from_soup(meshes::sphere(0.1, 96, 64));
    std::string known;
    for (const auto &n : builtin_mesh_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error(ENV_ERROR, "unknown built-in mesh \"" + name + "\" (known: " + known + ")");
}

} // namespace undertow::waves
