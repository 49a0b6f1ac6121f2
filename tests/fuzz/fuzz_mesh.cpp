// Mesh loading (assimp) and Undertow's own checking and repair on arbitrary
// file contents: the first byte picks the format (STL, OBJ, PLY).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/mesh_check.hpp"
#include "undertow/waves/mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 1 || size > 1 << 20) return 0;
    static const char *ext[] = {".stl", ".obj", ".ply"};
    const std::string path =
        "/tmp/undertow_fuzz_mesh_" + std::to_string(getpid()) + ext[data[0] % 3];
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    try {
        undertow::waves::TriangleMesh m = undertow::waves::load_mesh(path);
        undertow::waves::MeshReport r = undertow::waves::check_and_repair(m);
        if (r.messages.empty()) __builtin_trap(); // a report always says something
    } catch (const undertow::Error &e) {
        if (std::string(e.what()).find(path) == std::string::npos) __builtin_trap();
    }
    std::remove(path.c_str());
    return 0;
}
