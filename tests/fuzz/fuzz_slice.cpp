// Slicing and the strip integrals on whatever assimp returns for arbitrary
// file contents, after check_and_repair: every section must be finite, every
// contour closed with positive area, every Froude-Krylov term finite. The
// first byte picks the format (STL, OBJ, PLY), the second the strip count.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/mesh_check.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 2 || size > 1 << 18) return 0;
    static const char *ext[] = {".stl", ".obj", ".ply"};
    const std::string path =
        "/tmp/undertow_fuzz_slice_" + std::to_string(getpid()) + ext[data[0] % 3];
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 2, 1, size - 2, f);
    std::fclose(f);
    const int strips = 2 + data[1] % 30;
    try {
        StripOptions fk_only; // the panel solve is tested by the oracles; here the cut
        fk_only.diffraction = false;
        VehicleBody v = build_vehicle(path, MeshFrame{}, strips, FinOptions{}, Water{}, fk_only);
        for (const Section &s : v.sliced.sections) {
            if (!std::isfinite(s.area) || !std::isfinite(s.x)) __builtin_trap();
            for (const Contour &c : s.contours)
                if (c.points.size() < 3 || !(c.area > 0) || !std::isfinite(c.area))
                    __builtin_trap();
            for (const Panel &p : s.panels)
                if (!p.normal.allFinite() || !(p.length > 0)) __builtin_trap();
        }
        const double L = std::max(v.model->length(), 1e-6);
        const TransferTerms t = v.model->transfer({1.0, 0.7, 0.5, 3.0 * L + 1.0});
        for (int j = 0; j < 6; ++j)
            if (!std::isfinite(std::abs(t.total[j])) ||
                !std::isfinite(std::abs(t.froude_krylov_3d[j])))
                __builtin_trap();
    } catch (const undertow::Error &e) {
        if (std::string(e.what()).find(path) == std::string::npos &&
            std::string(e.what()).find("strips") == std::string::npos)
            __builtin_trap();
    }
    std::remove(path.c_str());
    return 0;
}
