#include "panel/panel_patches.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace undertow::waves {

namespace {

struct FaceGeometry {
    Eigen::Vector3d centroid, normal, area_normal;
    double area = 0;
    double radius = 0; // largest distance of a corner from the centroid
};

class Grouper {
  public:
    Grouper(const TriangleMesh &mesh, std::vector<FaceGeometry> geometry)
        : mesh_(mesh), geo_(std::move(geometry)) {}

    void split(std::vector<int>::iterator begin, std::vector<int>::iterator end, size_t parts,
               std::vector<Patch> &out) const {
        const size_t n = static_cast<size_t>(end - begin);
        if (parts <= 1 || n <= 1) {
            out.push_back(make_patch(begin, end));
            return;
        }
        std::array<double, 6> lo, hi;
        lo.fill(std::numeric_limits<double>::infinity());
        hi.fill(-std::numeric_limits<double>::infinity());
        for (auto it = begin; it != end; ++it) {
            const auto k = key(*it);
            for (int d = 0; d < 6; ++d) {
                lo[d] = std::min(lo[d], k[d]);
                hi[d] = std::max(hi[d], k[d]);
            }
        }
        const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
        int axis = 0;
        double widest = -1;
        for (int d = 0; d < 6; ++d) {
            const double spread = (hi[d] - lo[d]) * (d < 3 ? 1.0 : 0.5 * size);
            if (spread > widest) {
                widest = spread;
                axis = d;
            }
        }
        const size_t left_parts = parts / 2;
        const size_t left = std::clamp<size_t>(n * left_parts / parts, 1, n - 1);
        std::nth_element(begin, begin + static_cast<long>(left), end, [&](int a, int b) {
            const double ka = key(a)[axis], kb = key(b)[axis];
            return ka < kb || (ka == kb && a < b);
        });
        split(begin, begin + static_cast<long>(left), left_parts, out);
        split(begin + static_cast<long>(left), end, parts - left_parts, out);
    }

  private:
    // Position and orientation; split() weighs the orientation by the group's size.
    std::array<double, 6> key(int f) const {
        const FaceGeometry &g = geo_[static_cast<size_t>(f)];
        return {g.centroid.x(), g.centroid.y(), g.centroid.z(),
                g.normal.x(),   g.normal.y(),   g.normal.z()};
    }

    Patch make_patch(std::vector<int>::iterator begin, std::vector<int>::iterator end) const {
        Patch p;
        p.faces.assign(begin, end);
        std::sort(p.faces.begin(), p.faces.end());
        Eigen::Vector3d moment_sum = Eigen::Vector3d::Zero();
        p.centroid = p.area_normal = p.area_moment = Eigen::Vector3d::Zero();
        for (int f : p.faces) {
            const FaceGeometry &g = geo_[f];
            p.area += g.area;
            moment_sum += g.area * g.centroid;
            p.area_normal += g.area_normal;
            p.area_moment += g.centroid.cross(g.area_normal);
        }
        p.centroid = p.area > 0 ? Eigen::Vector3d(moment_sum / p.area) : geo_[p.faces[0]].centroid;
        double nearest = std::numeric_limits<double>::infinity();
        for (int f : p.faces) {
            const double d = (geo_[f].centroid - p.centroid).norm();
            if (d < nearest) {
                nearest = d;
                p.collocation_face = f;
            }
            p.radius = std::max(p.radius, d + geo_[f].radius);
        }
        p.collocation = geo_[p.collocation_face].centroid;
        // A patch curved round on itself (a fin's tip) has a short area
        // normal: its collocation face's normal is the better direction.
        const double length = p.area_normal.norm();
        p.normal = length > 0.5 * p.area ? Eigen::Vector3d(p.area_normal / length)
                                         : geo_[p.collocation_face].normal;
        p.tree = PatchTree(mesh_, p.faces);
        return p;
    }

    const TriangleMesh &mesh_;
    std::vector<FaceGeometry> geo_;
};

} // namespace

std::vector<Patch> group_patches(const TriangleMesh &mesh, const std::vector<int> &faces,
                                 size_t max_patches) {
    std::vector<FaceGeometry> geo(mesh.faces.size());
    for (int f : faces) {
        const auto &t = mesh.faces[static_cast<size_t>(f)];
        const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                              &c = mesh.vertices[t[2]];
        FaceGeometry &g = geo[static_cast<size_t>(f)];
        g.centroid = (a + b + c) / 3.0;
        g.area_normal = 0.5 * (b - a).cross(c - a);
        g.area = g.area_normal.norm();
        g.normal = g.area > 0 ? Eigen::Vector3d(g.area_normal / g.area) : Eigen::Vector3d::Zero();
        g.radius =
            std::max({(a - g.centroid).norm(), (b - g.centroid).norm(), (c - g.centroid).norm()});
    }
    std::vector<int> order(faces);
    std::vector<Patch> out;
    if (order.empty() || max_patches == 0) return out;
    const size_t parts = std::min(order.size(), max_patches);
    out.reserve(parts);
    Grouper(mesh, std::move(geo)).split(order.begin(), order.end(), parts, out);
    return out;
}

} // namespace undertow::waves
