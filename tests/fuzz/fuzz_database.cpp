// The BEM database readers on arbitrary contents: a Capytaine NetCDF file
// (first byte even) or the WAMIT files (odd: .1, .3, .3fk, .3sc and .hst
// separated by NUL bytes). An error names the file; a database that is read
// must then answer every entry point's question without crashing.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/database_model.hpp"

using namespace undertow::waves;

namespace {

void write(const std::string &path, const uint8_t *data, size_t size) {
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
}

void probe(const DatabaseModel &m) {
    for (double w : {0.1, 1.0, 3.3, 50.0})
        for (double b : {0.0, 1.0, 4.0, -7.0}) {
            m.transfer({w, b, 0.5, 2.0});
            m.radiation({w, b, 0.5, 2.0});
            m.condition_warnings({w, b, 0.5, 2.0});
        }
    m.impulse_response(2.0, 0.1, 16);
    m.added_mass_infinite(1.0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 1 || size > 1 << 20) return 0;
    const std::string stem = "/tmp/undertow_fuzz_db_" + std::to_string(getpid());
    try {
        if (data[0] % 2 == 0) {
            write(stem + ".nc", data + 1, size - 1);
            probe(DatabaseModel(read_capytaine(stem + ".nc")));
        } else {
            const char *ext[5] = {".1", ".3", ".3fk", ".3sc", ".hst"};
            size_t at = 1;
            for (int i = 0; i < 5; ++i) {
                size_t end = at;
                while (end < size && data[end] != 0) ++end;
                if (at <= size)
                    write(stem + ext[i], data + at, end - at);
                else
                    std::remove((stem + ext[i]).c_str());
                at = end + 1;
            }
            probe(DatabaseModel(read_wamit(stem, {})));
        }
    } catch (const undertow::Error &) {
    }
    return 0;
}
