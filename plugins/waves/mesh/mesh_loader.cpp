#include "undertow/waves/mesh_loader.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/limits.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::waves {

namespace {

constexpr std::uintmax_t kMaxFileBytes = 512ull << 20;

Eigen::Vector3d axis(const std::string &s, const std::string &path, const char *key) {
    if (s.size() == 2 && (s[0] == '+' || s[0] == '-') && s[1] >= 'x' && s[1] <= 'z') {
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        a[s[1] - 'x'] = s[0] == '+' ? 1.0 : -1.0;
        return a;
    }
    throw Error(ENV_ERROR,
                "mesh '" + path + "': " + key + " \"" + s + "\" is not one of +x -x +y -y +z -z");
}

// assimp's PLY reader loops forever on a header without a proper
// end_header line (found by fuzz_mesh), so PLY headers are checked here
// first: every line a known keyword, ending in end_header.
bool ply_header_ok(const std::string &path, std::string &why) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line)) return why = "empty file", false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line != "ply") return why = "a .ply file must start with \"ply\"", false;
    for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line == "end_header") return true;
        const std::string word = line.substr(0, line.find(' '));
        if (word != "format" && word != "element" && word != "property" && word != "comment" &&
            word != "obj_info")
            return why = "PLY header line \"" + line.substr(0, 40) + "\" is not a PLY keyword",
                   false;
    }
    return why = "PLY header has no end_header line", false;
}

// assimp's ASCII PLY reader allocates a face's index list by the count the
// line gives (found by fuzz_slice: a count of 3·10²⁴ asked for 30 GB), so in
// an ASCII file each list count is read first and must fit its declared type
// and at most 65535 vertices a face, on lines of text. Binary files are left
// to assimp.
bool ply_lists_ok(const std::string &path, std::string &why) {
    std::ifstream in(path, std::ios::binary);
    struct Element {
        std::string name;
        unsigned long long count = 0;
        bool list_first = false; // its first property is a list
        unsigned long long list_max = 0;
    };
    std::vector<Element> elements;
    bool ascii = false;
    std::string line;
    for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "end_header") break;
        if (word == "format") {
            std::string f;
            words >> f;
            ascii = f == "ascii";
        } else if (word == "element") {
            Element e;
            words >> e.name >> e.count;
            elements.push_back(e);
        } else if (word == "property" && !elements.empty()) {
            std::string kind, count_type;
            words >> kind >> count_type;
            Element &e = elements.back();
            const bool first = e.list_max == 0 && !e.list_first;
            if (kind == "list" && first) {
                e.list_first = true;
                e.list_max = count_type == "uchar" || count_type == "uint8" ||
                                     count_type == "char" || count_type == "int8"
                                 ? 255
                                 : 65535;
            } else if (first) {
                e.list_max = 1; // a plain first property: nothing to check
            }
        }
    }
    if (!ascii) return true;
    unsigned long long line_no = 0;
    for (const Element &e : elements)
        for (unsigned long long k = 0; k < e.count && std::getline(in, line); ++k) {
            ++line_no;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            // assimp ends a line at a NUL where getline does not, and the
            // count it then reads is one this check never saw (fuzz_slice).
            const auto control = std::find_if(line.begin(), line.end(), [](char ch) {
                return static_cast<unsigned char>(ch) < 0x20 && ch != '\t';
            });
            if (control != line.end())
                return why = "PLY ascii " + e.name + " " + std::to_string(k) + " (line " +
                             std::to_string(line_no) +
                             " after the header) holds the control byte " +
                             std::to_string(static_cast<unsigned char>(*control)),
                       false;
            if (!e.list_first) continue;
            const size_t b = line.find_first_not_of(" \t");
            if (b == std::string::npos) continue;
            errno = 0;
            char *end = nullptr;
            const unsigned long long c = std::strtoull(line.c_str() + b, &end, 10);
            if (errno == ERANGE || c > e.list_max)
                return why = "PLY " + e.name + " " + std::to_string(k) + " (line " +
                             std::to_string(line_no) + " after the header) lists " +
                             line.substr(b, 24) + " vertices, more than " +
                             std::to_string(e.list_max),
                       false;
        }
    return true;
}

// assimp gives a file to its PLY reader by name (".ply", any case) and by
// content (a file whose first 200 bytes hold "ply" as a word). The guard
// above must see every file that reader may get: a ".dat" holding "ply"
// hung mesh2forces and env_create, and so did a ".ply" whose first line is
// "plyply" (found by fuzz_mesh in CI).
bool assimp_may_read_as_ply(const std::string &path) {
    if (path.size() >= 4) {
        std::string ext = path.substr(path.size() - 4);
        for (char &ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (ext == ".ply") return true;
    }
    std::ifstream in(path, std::ios::binary);
    char head[200];
    in.read(head, sizeof head);
    const std::string s(head, static_cast<size_t>(in.gcount()));
    auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
    for (size_t i = 0; i + 3 <= s.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[i])) == 'p' &&
            std::tolower(static_cast<unsigned char>(s[i + 1])) == 'l' &&
            std::tolower(static_cast<unsigned char>(s[i + 2])) == 'y' &&
            (i == 0 || !word_char(s[i - 1])) && (i + 3 == s.size() || !word_char(s[i + 3])))
            return true;
    return false;
}

// For a text mesh, ", line N: TEXT", the first line holding a number that is
// not finite in double precision (nan, inf, 1e999), or "" when none is.
std::string non_finite_line(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    for (size_t n = 1; std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            char *end = nullptr;
            const double v = std::strtod(word.c_str(), &end);
            if (end != word.c_str() && *end == '\0' && !std::isfinite(v))
                return ", line " + std::to_string(n) + ": \"" + line.substr(0, 80) + "\"";
        }
    }
    return "";
}

// Triangles the fan of every face would make, counted before any is made:
// a 40 MB one-polygon OBJ took 2.1 GB.
unsigned long long fan_triangles(const aiScene *scene) {
    unsigned long long n = 0;
    for (unsigned i = 0; scene->mMeshes && i < scene->mNumMeshes; ++i) {
        const aiMesh *mesh = scene->mMeshes[i];
        if (!mesh || !mesh->mFaces) continue;
        for (unsigned f = 0; f < mesh->mNumFaces; ++f)
            if (mesh->mFaces[f].mNumIndices >= 3) n += mesh->mFaces[f].mNumIndices - 2;
    }
    return n;
}

void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent,
             std::vector<Eigen::Vector3d> &soup, int depth = 0) {
    if (depth > 256) throw Error(ENV_ERROR, "the scene graph nests deeper than 256 nodes");
    const aiMatrix4x4 m = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        if (!scene->mMeshes || node->mMeshes[i] >= scene->mNumMeshes) continue;
        const aiMesh *mesh = scene->mMeshes[node->mMeshes[i]];
        if (!mesh || !mesh->mVertices || !mesh->mFaces) continue;
        // Nodes may place one mesh many times.
        if (soup.size() / 3 > static_cast<size_t>(limits::kMeshTrianglesMax))
            throw Error(ENV_ERROR, "the scene places more than " +
                                       std::to_string(limits::kMeshTrianglesMax) +
                                       " triangles, the limit");
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace &face = mesh->mFaces[f];
            if (face.mNumIndices < 3 || !face.mIndices) continue; // points and lines carry no area
            bool in_range = true;
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                in_range &= face.mIndices[k] < mesh->mNumVertices;
            if (!in_range) throw Error(ENV_ERROR, "a face refers to a vertex that does not exist");
            const aiVector3D p0 = m * mesh->mVertices[face.mIndices[0]];
            // A fan: exact for the convex polygons mesh files hold. A triangle
            // with two corners at one point has no area and is not made at
            // all (assimp gives every corner its own vertex, so the test is on
            // positions, not indices).
            for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
                const aiVector3D p1 = m * mesh->mVertices[face.mIndices[k]];
                const aiVector3D p2 = m * mesh->mVertices[face.mIndices[k + 1]];
                if (p0 == p1 || p1 == p2 || p0 == p2) continue;
                soup.emplace_back(p0.x, p0.y, p0.z);
                soup.emplace_back(p1.x, p1.y, p1.z);
                soup.emplace_back(p2.x, p2.y, p2.z);
            }
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        if (node->mChildren && node->mChildren[c])
            collect(scene, node->mChildren[c], m, soup, depth + 1);
}

} // namespace

unsigned long long declared_triangles(const std::string &path) {
    require_regular_file(path, "mesh", kMaxFileBytes);
    std::ifstream in(path, std::ios::binary);
    char head[84] = {};
    in.read(head, sizeof head);
    const auto got = static_cast<size_t>(in.gcount());
    const std::string start(head, std::min<size_t>(got, 5));
    std::string ext = path.substr(
        path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
    for (char &ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    in.clear();
    in.seekg(0);
    unsigned long long n = 0;
    std::string line;
    if (ext == ".stl" && start != "solid" && got == 84) {
        uint32_t count = 0;
        std::memcpy(&count, head + 80, sizeof count);
        return count;
    }
    if (ext == ".ply") {
        for (int k = 0; k < 10000 && std::getline(in, line); ++k) {
            if (line.rfind("end_header", 0) == 0) break;
            if (line.rfind("element face ", 0) == 0)
                return std::strtoull(line.c_str() + 13, nullptr, 10);
        }
        return 0;
    }
    if (ext == ".obj" || ext == ".stl") {
        const char *word = ext == ".obj" ? "f" : "facet";
        while (std::getline(in, line)) {
            const size_t b = line.find_first_not_of(" \t");
            if (b != std::string::npos && line.compare(b, std::strlen(word), word) == 0 &&
                b + std::strlen(word) < line.size() &&
                std::isspace(static_cast<unsigned char>(line[b + std::strlen(word)])))
                ++n;
        }
    }
    return n;
}

TriangleMesh load_mesh(const std::string &path, const MeshFrame &frame, long long triangle_budget) {
    auto fail = [&](const std::string &what) {
        return Error(ENV_ERROR, "mesh '" + path + "': " + what);
    };
    require_regular_file(path, "mesh", kMaxFileBytes);
    const bool shared_budget = triangle_budget >= 0;
    const auto budget = static_cast<unsigned long long>(shared_budget ? triangle_budget
                                                                      : limits::kMeshTrianglesMax);
    const std::string over_budget =
        shared_budget
            ? " triangles, more than the " + std::to_string(budget) + " left of the limit of " +
                  std::to_string(limits::kMeshTrianglesMax) +
                  " for the hull and all its parts together"
            : " triangles, more than the limit of " + std::to_string(limits::kMeshTrianglesMax);
    if (const unsigned long long declared = declared_triangles(path); declared > budget)
        throw fail("the file declares " + std::to_string(declared) + over_budget);
    if (!(frame.unit_scale > 0) || !std::isfinite(frame.unit_scale))
        throw fail("unit scale must be finite and > 0");
    const Eigen::Vector3d fwd = axis(frame.forward_axis, path, "forward axis"),
                          up = axis(frame.up_axis, path, "up axis");
    if (std::fabs(fwd.dot(up)) > 0.5) throw fail("forward and up axes must differ");
    Eigen::Matrix3d R; // rows: body x, y, z in mesh coordinates
    R.row(0) = fwd.transpose();
    R.row(2) = up.transpose();
    R.row(1) = up.cross(fwd).transpose(); // left = up x forward

    if (assimp_may_read_as_ply(path)) {
        std::string why;
        if (!ply_header_ok(path, why) || !ply_lists_ok(path, why))
            throw fail(why + " (assimp reads it as PLY, by its name or by \"ply\" in its first "
                             "200 bytes)");
    }
    Assimp::Importer importer;
    // Welding is done below by position; assimp's own would keep STL faces
    // apart because their normals differ.
    // No post-processing: assimp's steps abort() on out-of-range face indices
    // (a PLY found by fuzz_mesh), so indices are checked and polygons fanned
    // into triangles here instead.
    const aiScene *scene = importer.ReadFile(path, 0);
    if (!scene || !scene->mRootNode)
        throw fail(std::string("assimp: ") + importer.GetErrorString());
    const unsigned long long triangles = fan_triangles(scene);
    if (triangles > budget) throw fail(std::to_string(triangles) + over_budget);
    std::vector<Eigen::Vector3d> soup;
    try {
        collect(scene, scene->mRootNode, aiMatrix4x4(), soup);
    } catch (const Error &e) {
        throw fail(e.what());
    }
    if (soup.size() < 3) throw fail("no triangles");
    for (const auto &p : soup)
        if (!p.allFinite()) throw fail("a vertex is not finite" + non_finite_line(path));

    return weld_soup(soup, R, frame.unit_scale, frame.origin_m);
}

TriangleMesh weld_soup(const std::vector<Eigen::Vector3d> &soup, const Eigen::Matrix3d &R,
                       double unit_scale, const Eigen::Vector3d &origin) {
    TriangleMesh mesh;
    if (soup.empty()) return mesh;
    Eigen::Vector3d lo = soup[0], hi = soup[0];
    for (const auto &p : soup) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double size = std::max((hi - lo).maxCoeff(), 1e-300);
    const double quantum = 1e-9 * size;
    // Corners on the same lattice point are one vertex. Sorting the corners by
    // point keeps memory to a few words per corner (a tree of points took
    // about ten times the soup), and numbering each point where it first
    // appears keeps the vertex order of the file.
    using Key = std::array<long long, 3>;
    std::vector<Key> keys(soup.size());
    for (size_t i = 0; i < soup.size(); ++i)
        keys[i] = {std::llround((soup[i].x() - lo.x()) / quantum),
                   std::llround((soup[i].y() - lo.y()) / quantum),
                   std::llround((soup[i].z() - lo.z()) / quantum)};
    std::vector<size_t> order(soup.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
    std::vector<size_t> first(soup.size()); // each corner's first corner on its point
    for (size_t k = 0; k < order.size(); ++k)
        first[order[k]] =
            k > 0 && keys[order[k]] == keys[order[k - 1]] ? first[order[k - 1]] : order[k];
    std::vector<int> vertex_of(soup.size(), -1);
    std::vector<int> corner_vertex(soup.size());
    for (size_t i = 0; i < soup.size(); ++i) {
        int &v = vertex_of[first[i]];
        if (v < 0) {
            v = static_cast<int>(mesh.vertices.size());
            mesh.vertices.push_back(R * soup[i] * unit_scale - origin);
        }
        corner_vertex[i] = v;
    }
    for (size_t i = 0; i + 2 < soup.size(); i += 3)
        mesh.faces.push_back({corner_vertex[i], corner_vertex[i + 1], corner_vertex[i + 2]});
    return mesh;
}

} // namespace undertow::waves
