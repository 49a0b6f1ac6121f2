// The data readers on arbitrary file contents: NetCDF (the first byte 0),
// gz-sim CSV (1) and NOAA station JSON (2). An error names the file; a
// reader that accepts a file must then answer lookups without crashing.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "csv_grid.hpp"
#include "undertow/currents/gridded_current.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/currents/station_series.hpp"
#include "undertow/sdk/error.hpp"

using namespace undertow::currents;

namespace {

std::string scratch_file() {
    static const std::string path = "/tmp/undertow_fuzz_" + std::to_string(getpid());
    return path;
}

void probe(const CurrentSource &s) {
    double xyz[9] = {0, 0, 0, 1e3, -1e3, -10, 1e9, 1e9, -1e9}, uvw[9];
    uint8_t valid[3];
    s.eval(0.0, xyz, uvw, valid);
    s.eval(1e6, xyz, uvw, valid);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 1 || size > 1 << 20) return 0;
    const std::string path = scratch_file() + (data[0] % 3 == 0   ? ".nc"
                                               : data[0] % 3 == 1 ? ".csv"
                                                                  : ".json");
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    try {
        switch (data[0] % 3) {
        case 0: {
            NetcdfGridOptions o;
            o.path = path;
            GridOptions g;
            g.masked = MaskedPolicy::Nearest;
            GriddedCurrent c(std::make_unique<NetcdfGridReader>(o), g);
            probe(c);
            break;
        }
        case 1: {
            GriddedCurrent c(std::make_unique<CsvGridReader>(path, CsvColumns{}, 0.0),
                             GridOptions{});
            probe(c);
            break;
        }
        default: {
            StationCurrent s(read_noaa_station_json(path), StationOptions{});
            probe(s);
        }
        }
    } catch (const undertow::Error &e) {
        if (std::string(e.what()).find(path) == std::string::npos)
            __builtin_trap(); // names the file
    }
    std::remove(path.c_str());
    return 0;
}
