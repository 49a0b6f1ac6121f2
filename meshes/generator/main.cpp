// undertow-mesh-generator: writes the meshes in meshes/ from their formulas.
// Usage: undertow-mesh-generator OUT_DIR [--json]
#include <cstdio>
#include <cstring>
#include <string>

#include "bodies.hpp"
#include "body_profiles.hpp"

using namespace undertow::meshes;

int main(int argc, char **argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::printf("usage: undertow-mesh-generator OUT_DIR [--json]\n"
                    "Writes remus100.stl (hull and fins), remus100_hull.stl, remus100_fin.stl,\n"
                    "cylinder.stl, "
                    "spheroid_4.stl, spheroid_8.stl, spheroid_16.stl and sphere.stl, in body FLU\n"
                    "metres with the origin at the centre of buoyancy (the centre, for the\n"
                    "simple bodies).\n");
        return argc < 2 ? 2 : 0;
    }
    const std::string out = argv[1];
    const bool json = argc > 2 && !std::strcmp(argv[2], "--json");
    try {
        Remus r = remus100();
        Soup all = r.hull;
        all.append(r.fins);
        struct Item {
            const char *name;
            Soup soup;
            const char *what;
        } items[] = {
            {"remus100.stl", all, "REMUS 100, Myring hull (Prestero 2001) and four fins"},
            {"remus100_hull.stl", r.hull, "REMUS 100 hull without fins"},
            {"remus100_fin.stl", r.fin_part,
             "REMUS 100 upper rudder at x = 0, to be posed at x = -0.66 m"},
            {"cylinder.stl", cylinder(0.0955, 2.0, 96, 40), "cylinder r 0.0955 m, length 2 m"},
            {"spheroid_4.stl", prolate_spheroid(0.4, 0.1, 96, 80),
             "prolate spheroid a/b = 4, b = 0.1 m"},
            {"spheroid_8.stl", prolate_spheroid(0.8, 0.1, 96, 120),
             "prolate spheroid a/b = 8, b = 0.1 m"},
            {"spheroid_16.stl", prolate_spheroid(1.6, 0.1, 96, 160),
             "prolate spheroid a/b = 16, b = 0.1 m"},
            {"sphere.stl", sphere(0.1, 96, 64), "sphere r 0.1 m"},
        };
        if (json) std::printf("{\"remus_cb_from_nose_m\": %.6f, \"meshes\": [", r.cb_from_nose);
        bool first = true;
        for (const Item &it : items) {
            write_binary_stl(it.soup, out + "/" + it.name, std::string("undertow: ") + it.what);
            if (json)
                std::printf("%s{\"file\": \"%s\", \"triangles\": %zu, \"volume_m3\": %.7f, "
                            "\"area_m2\": %.6f}",
                            first ? "" : ", ", it.name, it.soup.tris.size(), it.soup.volume(),
                            it.soup.area());
            else
                std::printf("%-18s %7zu triangles, volume %.6f m^3, area %.5f m^2\n", it.name,
                            it.soup.tris.size(), it.soup.volume(), it.soup.area());
            first = false;
        }
        if (json) std::printf("]}\n");
    } catch (const std::exception &e) {
        std::fprintf(stderr, "undertow-mesh-generator: %s\n", e.what());
        return 1;
    }
    return 0;
}
