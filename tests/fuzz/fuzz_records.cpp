// undertow diagnose's measurement readers on arbitrary file contents: the
// current CSV (the first byte 0), the wave-load frequency table (1), the
// tank time series (2) and a DOLfYN profile in NetCDF (3). Every refusal is
// an undertow::Error naming the file; a record that is accepted holds only
// finite numbers, below the surface, within the record limit.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "records/current_record.hpp"
#include "records/record_limits.hpp"
#include "records/wave_record.hpp"
#include "undertow/sdk/error.hpp"

using namespace undertow::diagnose;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 1 || size > 1 << 18) return 0;
    const uint8_t kind = data[0] % 4;
    const std::string path =
        "/tmp/undertow_fuzz_record_" + std::to_string(getpid()) + (kind == 3 ? ".nc" : ".csv");
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    // The time series needs its header to be reached: the input is what follows.
    if (kind == 2)
        std::fputs("# omega_rad_s: 1 2\n# heading_deg: 90\n# water_depth_m: inf\n"
                   "# submergence_m: 2\n# speed_m_s: 0\n",
                   f);
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    try {
        if (kind == 0 || kind == 3) {
            const CurrentRecord r = read_current_record(path);
            if (r.size() > kRecordRowsMax) __builtin_trap();
            for (size_t i = 0; i < r.size(); ++i)
                if (!std::isfinite(r.t[i] + r.x[i] + r.y[i] + r.z[i] + r.u[i] + r.v[i]) ||
                    r.z[i] > 0)
                    __builtin_trap();
        } else {
            // A fraction held out, and the whole record as one part (a
            // record that --heldout joins with another).
            for (double holdout : {0.3, 0.0}) {
                const WaveRecord r = read_wave_record(path, holdout);
                for (const auto &m : r.rows)
                    if (!std::isfinite(m.omega + m.wave_amplitude + m.heading + m.submergence +
                                       m.speed + std::abs(m.load)) ||
                        m.mode < 0 || m.mode > 5 ||
                        (holdout == 0.0 && r.time_series && m.part != 0))
                        __builtin_trap();
            }
        }
    } catch (const undertow::Error &e) {
        if (std::string(e.what()).find(path) == std::string::npos) __builtin_trap();
    }
    std::remove(path.c_str());
    return 0;
}
