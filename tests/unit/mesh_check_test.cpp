// Loading with assimp and checking, on the generated meshes (clean, known
// answers) and on the three real, messy meshes in shared/meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/limits.hpp"
#include "undertow/waves/embree_solid.hpp"
#include "undertow/waves/mesh_check.hpp"
#include "undertow/waves/mesh_loader.hpp"

using namespace undertow::waves;
namespace fs = std::filesystem;

namespace {

std::string ours(const char *f) { return std::string(UNDERTOW_SOURCE_DIR) + "/meshes/" + f; }
std::string shared(const char *f) { return std::string(UNDERTOW_SHARED_MESHES) + "/" + f; }

std::string load_error(const std::string &path, const MeshFrame &frame = {}) {
    try {
        load_mesh(path, frame);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(MeshCheck, GeneratedRemusIsCleanWithItsVolumeAndCentre) {
    TriangleMesh m = load_mesh(ours("remus100_hull.stl"));
    MeshReport r = check_and_repair(m);
    EXPECT_TRUE(r.watertight);
    EXPECT_EQ(
        r.duplicates + r.opposite_pairs + r.degenerate + r.parts_inverted + r.parts_reoriented, 0u);
    EXPECT_EQ(r.parts, 1u);
    EXPECT_NEAR(r.volume_m3, 0.03166, 0.005 * 0.03166);
    EXPECT_NEAR(r.centre_of_buoyancy.x(), 0.0, 1e-3); // the mesh origin is the centre of buoyancy
    EXPECT_EQ(r.messages.front(), "clean: closed, manifold, consistently oriented outwards");
}

TEST(MeshCheck, RemusWithFinsHasFiveClosedParts) {
    TriangleMesh m = load_mesh(ours("remus100.stl"));
    MeshReport r = check_and_repair(m);
    EXPECT_EQ(r.parts, 5u);
    EXPECT_EQ(r.closed_parts, 5u);
    EXPECT_GT(r.volume_m3, 0.03166);
}

TEST(MeshCheck, InvertedNormalsAreFoundAndFlipped) {
    TriangleMesh m = load_mesh(ours("sphere.stl"));
    for (auto &f : m.faces) std::swap(f[1], f[2]);
    // Flip half the faces of a second copy too: inconsistent orientation.
    MeshReport r = check_and_repair(m);
    EXPECT_EQ(r.parts_inverted, 1u);
    EXPECT_NEAR(r.volume_m3, 4.0 / 3.0 * M_PI * 1e-3, 0.005 * 4.19e-3);
    TriangleMesh n = load_mesh(ours("sphere.stl"));
    for (size_t i = 0; i < n.faces.size(); i += 2) std::swap(n.faces[i][1], n.faces[i][2]);
    MeshReport q = check_and_repair(n);
    EXPECT_EQ(q.parts_reoriented, 1u);
    EXPECT_TRUE(q.watertight);
    EXPECT_NEAR(q.volume_m3, 4.0 / 3.0 * M_PI * 1e-3, 0.005 * 4.19e-3);
}

TEST(MeshCheck, AnInwardShellInsideAnotherIsACavity) {
    TriangleMesh outer = load_mesh(ours("sphere.stl"));
    const size_t nv = outer.vertices.size(), nf = outer.faces.size();
    for (size_t i = 0; i < nv; ++i) outer.vertices.push_back(0.5 * outer.vertices[i]);
    for (size_t f = 0; f < nf; ++f) {
        auto t = outer.faces[f];
        outer.faces.push_back({t[0] + static_cast<int>(nv), t[2] + static_cast<int>(nv),
                               t[1] + static_cast<int>(nv)});
    }
    MeshReport r = check_and_repair(outer);
    EXPECT_EQ(r.parts, 2u);
    EXPECT_EQ(r.cavities, 1u);
    EXPECT_EQ(r.parts_inverted, 0u);
    EXPECT_NEAR(r.volume_m3, 4.0 / 3.0 * M_PI * (1e-3 - 1.25e-4), 0.005 * 3.7e-3);
}

TEST(MeshCheck, EcaA9DuplicatesAndSheetsAreFoundAndRemoved) {
    TriangleMesh m = load_mesh(shared("eca_a9.stl"));
    MeshReport r = check_and_repair(m);
    // shared/meshes/README.md: 4452 triangles, 1878 distinct, 348 opposite
    // pairs, volume near 0.077 m³. Distinct vertex sets here: 1877 proper
    // faces plus 2 degenerate ones (the README's count by coordinates
    // merges those two).
    EXPECT_EQ(r.faces_in, 4452u);
    EXPECT_EQ(r.faces_in - r.duplicates - r.opposite_pairs, 1879u);
    EXPECT_EQ(r.degenerate, 2u);
    EXPECT_EQ(r.opposite_pairs, 348u);
    EXPECT_NEAR(r.volume_m3, 0.077, 0.002);
    EXPECT_GT(r.non_manifold_edges, 0u);
    EXPECT_FALSE(r.watertight);
    bool said = false;
    for (const auto &s : r.messages) said |= s.find("zero-thickness sheets") != std::string::npos;
    EXPECT_TRUE(said);
    const Eigen::Vector3d lo = m.min_corner(), hi = m.max_corner();
    EXPECT_NEAR(lo.x(), -0.968, 0.01);
    EXPECT_NEAR(hi.x(), 0.968, 0.01);
    EXPECT_NEAR(hi.z(), 0.344, 0.01);
}

TEST(MeshCheck, LauvAndRexRovAreClosed) {
    TriangleMesh l = load_mesh(shared("lauv_body.stl"));
    MeshReport rl = check_and_repair(l);
    EXPECT_EQ(rl.faces_in, 124u);
    EXPECT_TRUE(rl.watertight);
    EXPECT_NEAR(rl.volume_m3, 0.0106, 0.0006);
    EXPECT_NEAR(l.min_corner().x(), -0.572, 0.002);
    EXPECT_NEAR(l.max_corner().x(), 0.375, 0.002);
    TriangleMesh x = load_mesh(shared("rexrov_no_props.stl"));
    MeshReport rx = check_and_repair(x);
    EXPECT_EQ(rx.faces_in, 288u);
    EXPECT_TRUE(rx.watertight);
    // The bottom slab (12 faces) is a free-standing box with inward normals:
    // an authoring error, flipped. shared/meshes/README.md's "about 1.28 m³"
    // is the signed sum before that repair: 1.576 + 2 x 0.048 - 0.389.
    EXPECT_EQ(rx.parts_inverted, 1u);
    EXPECT_EQ(rx.cavities, 0u);
    EXPECT_NEAR(rx.volume_m3, 1.28 + 2 * 0.389, 0.01);
    const Eigen::Vector3d size = x.max_corner() - x.min_corner();
    EXPECT_NEAR(size.x(), 2.61, 0.02);
    EXPECT_NEAR(size.y(), 1.51, 0.02);
    EXPECT_NEAR(size.z(), 1.60, 0.02);
}

TEST(MeshLoad, UnitScaleAndAxisMapping) {
    MeshFrame f;
    f.unit_scale = 1000.0; // pretend the file is in km
    f.forward_axis = "-y"; // mesh -y points forward
    f.up_axis = "+x";
    TriangleMesh m = load_mesh(ours("cylinder.stl"), f);
    // The cylinder's axis (mesh x) is now body up; its length 2 m -> 2000 m.
    const Eigen::Vector3d size = m.max_corner() - m.min_corner();
    EXPECT_NEAR(size.z(), 2000.0, 1e-3);
    EXPECT_NEAR(size.x(), 191.0, 0.5);
    MeshReport r = check_and_repair(m);
    EXPECT_TRUE(r.watertight);
    EXPECT_EQ(r.parts_inverted, 0u); // a proper rotation keeps the normals outwards
}

TEST(MeshLoad, BadFilesAndFramesAreNamedErrors) {
    const fs::path dir = fs::temp_directory_path() / ("undertow_mesh_" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "text.stl") << "this is not a mesh\n";
    {
        std::ifstream in(shared("lauv_body.stl"), std::ios::binary);
        std::string b((std::istreambuf_iterator<char>(in)), {});
        std::ofstream(dir / "cut.stl", std::ios::binary).write(b.data(), 500);
    }
    for (const char *f : {"text.stl", "cut.stl"}) {
        const std::string e = load_error((dir / f).string());
        EXPECT_NE(e.find(f), std::string::npos) << e;
    }
    EXPECT_NE(load_error("/no/mesh.stl").find("/no/mesh.stl"), std::string::npos);
    MeshFrame bad;
    bad.forward_axis = "+z";
    EXPECT_NE(load_error(ours("sphere.stl"), bad).find("must differ"), std::string::npos);
    bad.forward_axis = "north";
    EXPECT_NE(load_error(ours("sphere.stl"), bad).find("\"north\""), std::string::npos);
    fs::remove_all(dir);
}

TEST(MeshCheck, AMillionIdenticalFacesCollapseToOne) {
    const fs::path p =
        fs::temp_directory_path() / ("undertow_million_" + std::to_string(getpid()) + ".stl");
    {
        std::ofstream out(p, std::ios::binary);
        char head[80] = {};
        out.write(head, 80);
        const uint32_t n = 1000000;
        out.write(reinterpret_cast<const char *>(&n), 4);
        const float rec[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
        const uint16_t attr = 0;
        for (uint32_t i = 0; i < n; ++i) {
            out.write(reinterpret_cast<const char *>(rec), sizeof rec);
            out.write(reinterpret_cast<const char *>(&attr), 2);
        }
    }
    TriangleMesh m = load_mesh(p.string());
    MeshReport r = check_and_repair(m);
    EXPECT_EQ(r.faces_in, 1000000u);
    EXPECT_EQ(r.duplicates, 999999u);
    EXPECT_EQ(r.faces_out, 1u);
    EXPECT_EQ(r.open_edges, 3u);
    EXPECT_FALSE(r.watertight);
    fs::remove(p);
}

TEST(MeshLoad, NanVerticesAndBadPlyHeadersAreRefused) {
    const fs::path dir =
        fs::temp_directory_path() / ("undertow_mesh_nan_" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "nan.stl")
        << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\n"
           "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    std::string e = load_error((dir / "nan.stl").string());
    EXPECT_NE(e.find("nan.stl"), std::string::npos) << e;
    // The header that made assimp loop forever (kept in tests/fuzz/corpus/mesh).
    std::ofstream(dir / "hang.ply")
        << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_he\xc3\x9f"
           "ader\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    e = load_error((dir / "hang.ply").string());
    EXPECT_NE(e.find("not a PLY keyword"), std::string::npos) << e;
    fs::remove_all(dir);
}

namespace {

// An OBJ of n×n×n unit cubes with gaps between them; in every second cube a
// smaller one with inward faces: a cavity each.
void write_boxes(const fs::path &p, int n) {
    std::ofstream out(p);
    long long base = 1;
    auto cube = [&](double x, double y, double z, double a, bool inward) {
        for (int k = 0; k < 8; ++k)
            out << "v " << x + a * (k & 1) << ' ' << y + a * ((k >> 1) & 1) << ' '
                << z + a * ((k >> 2) & 1) << '\n';
        // Outward quads of the cube with corners numbered by their bits.
        static const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                        {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto &q : quads) {
            out << 'f';
            for (int k = 0; k < 4; ++k) out << ' ' << base + q[inward ? 3 - k : k];
            out << '\n';
        }
        base += 8;
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                cube(2.0 * i, 2.0 * j, 2.0 * k, 1.0, false);
                if ((i + j + k) % 2 == 0)
                    cube(2.0 * i + 0.25, 2.0 * j + 0.25, 2.0 * k + 0.25, 0.5, true);
            }
}

} // namespace

// Issue 18 item 5: each closed part used to copy every vertex, and every
// inward shell was ray-tested against every other part, so 20000 small boxes
// took 7.6 GB. Now the work grows with the faces.
TEST(MeshCheck, ManyClosedPartsWithCavitiesAreCheckedInLinearMemory) {
    const fs::path p =
        fs::temp_directory_path() / ("undertow_boxes_" + std::to_string(getpid()) + ".obj");
    const int n = 22; // 10648 cubes, 5324 of them with a cavity
    write_boxes(p, n);
    TriangleMesh m = load_mesh(p.string());
    MeshReport r = check_and_repair(m);
    const size_t cubes = static_cast<size_t>(n * n * n), cavities = (cubes + 1) / 2;
    EXPECT_EQ(r.parts, cubes + cavities);
    EXPECT_EQ(r.closed_parts, cubes + cavities);
    EXPECT_EQ(r.cavities, cavities);
    EXPECT_EQ(r.parts_inverted, 0u);
    EXPECT_TRUE(r.watertight);
    EXPECT_NEAR(r.volume_m3, cubes * 1.0 - cavities * 0.125, 1e-9 * cubes);
    fs::remove(p);
}

// Issue 18 item 5: a polygon was fanned into triangles before degenerate ones
// were dropped (a 40 MB one-polygon OBJ took 2.1 GB). Fan triangles that
// repeat a vertex are not made, and the fan is counted against the triangle
// limit before any is made.
TEST(MeshLoad, PolygonsAreCountedBeforeTheyAreFanned) {
    const fs::path dir =
        fs::temp_directory_path() / ("undertow_mesh_fan_" + std::to_string(getpid()));
    fs::create_directories(dir);
    {
        std::ofstream out(dir / "repeated.obj");
        out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3";
        for (int k = 0; k < 300000; ++k) out << " 3";
        out << '\n';
    }
    TriangleMesh m = load_mesh((dir / "repeated.obj").string());
    EXPECT_EQ(m.faces.size(), 1u); // only (1 2 3): every later fan triangle repeats point 3
    {
        std::ofstream out(dir / "huge.obj");
        // One corner more than the limit allows: the count is of the fan,
        // before the repeats are seen.
        out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1";
        for (long long k = 0; k < undertow::limits::kMeshTrianglesMax + 2; ++k)
            out << (k % 2 ? " 3" : " 2");
        out << '\n';
    }
    const std::string e = load_error((dir / "huge.obj").string());
    EXPECT_NE(e.find("more than the limit of 2000000"), std::string::npos) << e;
    EXPECT_NE(e.find("huge.obj"), std::string::npos) << e;
    fs::remove_all(dir);
}

TEST(MeshCheck, AQueryAtAPointNotFiniteIsAnErrorNotAnAbort) {
    // Debian's Embree asserts ray.valid(): a NaN or single-precision
    // overflowing origin aborted the host (fuzz_slice, a malformed OBJ).
    const TriangleMesh box = load_mesh(ours("sphere.stl"));
    const EmbreeSolid solid(box);
    EXPECT_TRUE(solid.inside(Eigen::Vector3d(0, 0, 0)));
    for (const Eigen::Vector3d &p :
         {Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d(0, INFINITY, 0),
          Eigen::Vector3d(0, 0, 1e39)}) {
        try {
            (void)solid.inside(p);
            ADD_FAILURE() << "no error at " << p.transpose();
        } catch (const undertow::Error &e) {
            EXPECT_NE(std::string(e.what()).find("not finite in single precision"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(MeshCheck, ANonFiniteVertexIsRefusedWithItsLine) {
    const fs::path p = fs::temp_directory_path() / "undertow_nonfinite_vertex.obj";
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n";
    const std::string e = load_error(p.string());
    EXPECT_NE(e.find("a vertex is not finite, line 3: \"v 0 1e999 0\""), std::string::npos) << e;
    fs::remove(p);
}

TEST(MeshCheck, AFileIsRefusedByItsDeclaredCountBeforeItIsParsed) {
    // A binary STL whose header claims three million triangles and holds
    // one: refused on its header, against the model's budget.
    const fs::path p = fs::temp_directory_path() / "undertow_declared_3e6.stl";
    {
        std::ofstream out(p, std::ios::binary);
        char header[80] = {};
        out.write(header, 80);
        const uint32_t n = 3'000'000;
        out.write(reinterpret_cast<const char *>(&n), 4);
        const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
        out.write(reinterpret_cast<const char *>(tri), sizeof tri);
        out.write("\0\0", 2);
    }
    EXPECT_EQ(declared_triangles(p.string()), 3'000'000u);
    std::string e = load_error(p.string());
    EXPECT_NE(e.find("the file declares 3000000 triangles, more than the limit"), std::string::npos)
        << e;
    // What is left of a model's budget, for a part after its hull.
    try {
        load_mesh(ours("sphere.stl"), MeshFrame{}, 5);
        ADD_FAILURE() << "the sphere within a budget of 5";
    } catch (const undertow::Error &err) {
        EXPECT_NE(std::string(err.what()).find("more than the 5 left of the limit"),
                  std::string::npos)
            << err.what();
    }
    fs::remove(p);
}

// fuzz_slice: an ASCII PLY face listing 3·10²⁴ vertices made assimp ask for
// 30 GB. Each list count is read before assimp sees the file; a well-formed
// file still loads.
TEST(MeshCheck, APlyFaceListingMoreVerticesThanItsTypeHoldsIsRefused) {
    const fs::path p = fs::temp_directory_path() / "undertow_ply_list_count.ply";
    auto write = [&](const std::string &third_face) {
        std::ofstream out(p, std::ios::binary);
        out << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n"
            << third_face << "\n3 1 2 3\n";
    };
    write("3 0 3 2");
    EXPECT_NO_THROW(load_mesh(p.string()));
    write("3333333333333333333333333 0 3 2");
    std::string e = load_error(p.string());
    EXPECT_NE(e.find("PLY face 2 (line 7 after the header) lists 3333333333333333333333"),
              std::string::npos)
        << e;
    write("256 0 3 2");
    e = load_error(p.string());
    EXPECT_NE(e.find("more than 255"), std::string::npos) << e;
    fs::remove(p);
}

// fuzz_slice: a NUL inside a vertex line ended the line for assimp, not for
// the check, and a face's count of 3·10²⁷ passed it as a coordinate. Lines
// are text; a Windows line end is still one.
TEST(MeshCheck, APlyBodyWithAControlByteIsRefusedAndWindowsLineEndsLoad) {
    const fs::path p = fs::temp_directory_path() / "undertow_ply_control_byte.ply";
    auto write = [&](const std::string &second_vertex, const char *eol) {
        std::ofstream out(p, std::ios::binary);
        out << "ply" << eol << "format ascii 1.0" << eol << "element vertex 4" << eol
            << "property float x" << eol << "property float y" << eol << "property float z" << eol
            << "element face 4" << eol << "property list uchar int vertex_indices" << eol
            << "end_header" << eol << "0 0 0" << eol << second_vertex << eol << "0 1 0" << eol
            << "0 0 1" << eol << "3 0 2 1" << eol << "3 0 1 3" << eol << "3 0 3 2" << eol
            << "3 1 2 3" << eol;
    };
    write("1 0 0", "\r\n");
    EXPECT_NO_THROW(load_mesh(p.string()));
    write(std::string("1 0", 3) + '\0' + " 0", "\n");
    const std::string e = load_error(p.string());
    EXPECT_NE(e.find("PLY ascii vertex 1 (line 2 after the header) holds the control byte 0"),
              std::string::npos)
        << e;
    fs::remove(p);
}
