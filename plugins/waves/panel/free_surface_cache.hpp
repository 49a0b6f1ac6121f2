// The free-surface solution's file in the 3-D solutions' disk cache
// (cache_files.hpp): a body's solution at one submergence is seconds to
// solve and the same bits read back. The file is a fixed header, then per
// wave number its added mass, damping and every patch's change in ∫ φ_j n dS,
// as they are in memory. It is taken back only as a regular file of this
// user's, of exactly the size its header says, whose checksum holds, for
// these inputs, every number finite.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "panel/cache_files.hpp"
#include "undertow/waves/free_surface_flow.hpp"

namespace undertow::waves {

// What a free-surface solution keeps once solved.
struct FreeSurfaceState {
    FreeSurfaceReport report;
    Matrix6d fine_added_mass = Matrix6d::Zero();
    bool port_starboard = false;
    double top_depth = 0, middle_depth = 0;
    std::vector<FreeSurfaceFlow::Solution> nodes;
};

// Everything the solution depends on, hashed: the mesh and the faces left
// out, the water, the submergence, the patch budget, and the infinite-fluid
// solution it is added to.
uint64_t free_surface_cache_key(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                                const Water &water, double submergence, size_t max_panels,
                                const PotentialFlow3d &infinite_fluid);
std::string free_surface_cache_name(uint64_t key); // "flow-fs-<key>.bin"

// Null when there is no such file or it is not exactly what was written for
// `key` with `nodes` wave numbers.
std::optional<FreeSurfaceState> read_free_surface_cache(int fd, uint64_t key, size_t nodes);
std::optional<FreeSurfaceState> read_free_surface_cache_file(const std::string &path, uint64_t key,
                                                             size_t nodes);
// "" or the problem (said once).
std::string write_free_surface_cache(const cache_files::Folder &folder, uint64_t key,
                                     const FreeSurfaceState &state);

} // namespace undertow::waves
