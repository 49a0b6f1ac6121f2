// The bodies of meshes/ built in memory from their formulas, so that a
// model needs no file: "builtin:remus100" and the rest.
#pragma once

#include <string>
#include <vector>

#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::meshes {
struct Soup;
}

namespace undertow::waves {

// Names after "builtin:". Throws undertow::Error for an unknown name.
TriangleMesh builtin_mesh(const std::string &name);
// A generated body (meshes/generator/bodies.hpp) as a welded mesh.
TriangleMesh mesh_from_soup(const meshes::Soup &s);
std::vector<std::string> builtin_mesh_names();

} // namespace undertow::waves
