// The SDF <plugin> reader and the shared key checks on arbitrary XML.
#include <cstdint>
#include <string>

#include "undertow/sdk/config.hpp"
#include "undertow/sdk/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 1 << 16) return 0;
    std::string text(reinterpret_cast<const char *>(data), size);
    if (text.find('<') == std::string::npos) text = "<" + text;
    try {
        undertow::Config c = undertow::Config::parse(text);
        c.number("seed", 0, -1e300, 1e300);
        c.child("noise").boolean("enabled", false);
        for (const undertow::Config &s : c.list("sources")) s.text("type", "");
        c.check_all_keys_used();
    } catch (const undertow::Error &) {
    }
    return 0;
}
