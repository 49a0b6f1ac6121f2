// The 3-D solutions' cache readers, the unbounded flow's (flow_cache.cpp)
// and the free surface's (free_surface_cache.cpp), on arbitrary file
// contents: a file is a solution for this body, with finite numbers, or it
// is not one (null) and the body would be solved again; nothing else. The
// body is an octahedron, small enough that a seed holds a whole solution;
// the seeds were written by the caches themselves (UNDERTOW_FUZZ_WRITE_SEED=
// FILE writes the flow's, UNDERTOW_FUZZ_WRITE_FS_SEED=FILE the free
// surface's, 2 m down).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "panel/free_surface_cache.hpp"
#include "undertow/waves/free_surface_flow.hpp"
#include "undertow/waves/potential_flow_3d.hpp"

using namespace undertow::waves;

namespace {

const TriangleMesh &octahedron() {
    static const TriangleMesh m = [] {
        TriangleMesh t;
        t.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 0.5, 0}, {0, -0.5, 0}, {0, 0, 0.5}, {0, 0, -0.5}};
        t.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                   {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
        return t;
    }();
    return m;
}

constexpr double kDensity = 1025.0;
constexpr size_t kPanels = 8;
constexpr double kSubmergence = 2.0;
constexpr size_t kWaveNumbers = 25;

const PotentialFlow3d &unbounded() {
    static const PotentialFlow3d flow(octahedron(), {}, kDensity, kPanels);
    return flow;
}

uint64_t free_surface_key() {
    static const uint64_t key = free_surface_cache_key(octahedron(), {}, Water{kDensity},
                                                       kSubmergence, kPanels, unbounded());
    return key;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    const std::vector<bool> skip(octahedron().faces.size(), false);
    if (const char *seed = std::getenv("UNDERTOW_FUZZ_WRITE_SEED")) {
        // Solve once with the cache in a fresh folder, and keep its file.
        const std::string dir =
            std::string("/tmp/undertow_fuzz_cache_seed_") + std::to_string(getpid());
        setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
        shared_potential_flow(octahedron(), skip, kDensity, kPanels);
        const std::string file =
            dir + "/" + flow_cache_file_name(octahedron(), skip, kDensity, kPanels);
        std::rename(file.c_str(), seed);
        rmdir(dir.c_str());
        std::exit(0);
    }
    if (const char *seed = std::getenv("UNDERTOW_FUZZ_WRITE_FS_SEED")) {
        const std::string dir =
            std::string("/tmp/undertow_fuzz_fs_seed_") + std::to_string(getpid());
        setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
        const FreeSurfaceFlow solved(octahedron(), {}, Water{kDensity}, kSubmergence, kPanels,
                                     unbounded());
        const std::string file = dir + "/" + free_surface_cache_name(free_surface_key());
        std::rename(file.c_str(), seed);
        rmdir(dir.c_str());
        std::exit(0);
    }
    if (size > 1 << 20) return 0;
    const std::string path = "/tmp/undertow_fuzz_flow_cache_" + std::to_string(getpid()) + ".bin";
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    const auto flow = read_flow_cache_file(path, octahedron(), skip, kDensity, kPanels);
    if (flow) {
        if (!flow->added_mass().allFinite()) __builtin_trap();
        for (const FlowPanel &p : flow->panels())
            if (!p.point.allFinite() || !p.area_normal.allFinite() || !p.potential_flux.allFinite())
                __builtin_trap();
    }
    if (const auto fs = read_free_surface_cache_file(path, free_surface_key(), kWaveNumbers)) {
        if (fs->nodes.size() != kWaveNumbers || !fs->fine_added_mass.allFinite()) __builtin_trap();
        for (const auto &node : fs->nodes) {
            if (!node.added_mass.allFinite() || !node.damping.allFinite()) __builtin_trap();
            for (const auto &p : node.panels)
                if (!p.point.allFinite() || !p.potential_flux.allFinite()) __builtin_trap();
        }
    }
    std::remove(path.c_str());
    return 0;
}
