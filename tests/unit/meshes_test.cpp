// The shipped meshes: rebuilt bytes equal the committed files, and the
// geometry matches its formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "bodies.hpp"
#include "body_profiles.hpp"

using namespace undertow::meshes;
namespace fs = std::filesystem;

namespace {

std::string bytes(const fs::path &p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Vertices of a binary STL.
std::vector<P3> stl_vertices(const fs::path &p) {
    const std::string b = bytes(p);
    uint32_t n = 0;
    std::memcpy(&n, b.data() + 80, 4);
    std::vector<P3> v;
    for (uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
            float f[3];
            std::memcpy(f, b.data() + 84 + 50 * t + 12 + 12 * k, 12);
            v.push_back({f[0], f[1], f[2]});
        }
    return v;
}

} // namespace

TEST(Meshes, RebuildingWritesTheCommittedBytes) {
    const fs::path out =
        fs::temp_directory_path() / ("undertow_meshes_" + std::to_string(getpid()));
    fs::create_directories(out);
    Remus r = remus100();
    Soup all = r.hull;
    all.append(r.fins);
    write_binary_stl(all, (out / "remus100.stl").string(),
                     "undertow: REMUS 100, Myring hull (Prestero 2001) and four fins");
    write_binary_stl(r.hull, (out / "remus100_hull.stl").string(),
                     "undertow: REMUS 100 hull without fins");
    write_binary_stl(r.fin_part, (out / "remus100_fin.stl").string(),
                     "undertow: REMUS 100 upper rudder at x = 0, to be posed at x = -0.66 m");
    for (const char *f : {"remus100.stl", "remus100_hull.stl", "remus100_fin.stl"})
        EXPECT_EQ(bytes(out / f), bytes(fs::path(UNDERTOW_SOURCE_DIR) / "meshes" / f))
            << f << " differs from a rebuild";
    fs::remove_all(out);
}

TEST(Meshes, RemusHullRadiiFollowTheMyringProfile) {
    const std::vector<P3> v =
        stl_vertices(fs::path(UNDERTOW_SOURCE_DIR) / "meshes/remus100_hull.stl");
    Remus r = remus100();
    double worst = 0;
    size_t checked = 0;
    for (const P3 &p : v) {
        const double rad = std::hypot(p[1], p[2]);
        if (rad < 1e-6) continue; // cap centres
        const double expect = Remus100::radius(r.cb_from_nose - p[0]);
        worst = std::max(worst, std::fabs(rad - expect) / expect);
        ++checked;
    }
    EXPECT_GT(checked, 10000u);
    EXPECT_LT(worst, 0.005); // the bound; float storage gives about 1e-6
    EXPECT_LT(worst, 1e-5);
    EXPECT_NEAR(Remus100::radius(0.0), 0.0388, 1e-4);              // nose face
    EXPECT_NEAR(Remus100::radius(Remus100::length), 0.0162, 1e-4); // tail face
}

TEST(Meshes, VolumesAndCentreOfBuoyancy) {
    Remus r = remus100();
    EXPECT_NEAR(r.hull.volume(), 0.03166, 0.005 * 0.03166);
    EXPECT_NEAR(r.cb_from_nose, 0.606, 0.001);
    const double fins = r.fins.volume() / r.hull.volume();
    EXPECT_GT(fins, 0.005);
    EXPECT_LT(fins, 0.009);
    EXPECT_NEAR(cylinder(0.0955, 2.0, 96, 40).volume(), M_PI * 0.0955 * 0.0955 * 2.0,
                0.005 * 0.0573);
    for (double a : {0.4, 0.8, 1.6}) {
        const double exact = 4.0 / 3.0 * M_PI * a * 0.01;
        EXPECT_NEAR(prolate_spheroid(a, 0.1, 96, 80).volume(), exact, 0.005 * exact) << a;
    }
    EXPECT_NEAR(sphere(0.1, 96, 64).volume(), 4.0 / 3.0 * M_PI * 1e-3, 0.005 * 4.19e-3);
}
