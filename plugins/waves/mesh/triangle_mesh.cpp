#include "undertow/waves/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <numeric>

namespace undertow::waves {

namespace {

int find_root(std::vector<int> &parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

} // namespace

std::vector<int> face_parts(const TriangleMesh &mesh) {
    std::vector<int> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto &f : mesh.faces) {
        const int a = find_root(parent, f[0]);
        parent[find_root(parent, f[1])] = a;
        parent[find_root(parent, f[2])] = a;
    }
    std::map<int, int> id;
    std::vector<int> part(mesh.faces.size());
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        const int r = find_root(parent, mesh.faces[i][0]);
        part[i] = id.emplace(r, static_cast<int>(id.size())).first->second;
    }
    return part;
}

double TriangleMesh::area() const {
    double a = 0;
    for (const auto &f : faces)
        a += 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
    return a;
}

double TriangleMesh::signed_volume() const {
    double v = 0;
    for (const auto &f : faces) v += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]]));
    return v / 6.0;
}

Eigen::Vector3d TriangleMesh::volume_centroid() const {
    // Tetrahedra from the origin: centroid (a + b + c)/4, signed volume a·(b×c)/6.
    double v = 0;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const auto &f : faces) {
        const Eigen::Vector3d &a = vertices[f[0]], &b = vertices[f[1]], &c = vertices[f[2]];
        const double dv = a.dot(b.cross(c)) / 6.0;
        v += dv;
        m += dv * (a + b + c) / 4.0;
    }
    return v != 0 ? Eigen::Vector3d(m / v) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d TriangleMesh::min_corner() const {
    Eigen::Vector3d m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    for (const auto &p : vertices) m = m.cwiseMin(p);
    return m;
}

Eigen::Vector3d TriangleMesh::max_corner() const {
    Eigen::Vector3d m = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
    for (const auto &p : vertices) m = m.cwiseMax(p);
    return m;
}

} // namespace undertow::waves
