#include "panel/patch_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace undertow::waves {

namespace {

struct Corners {
    Eigen::Vector3d a, b, c;
};
Corners corners(const TriangleMesh &mesh, int f) {
    const auto &t = mesh.faces[static_cast<size_t>(f)];
    return {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
}

} // namespace

PatchTree::PatchTree(const TriangleMesh &mesh, std::vector<int> faces) : faces_(std::move(faces)) {
    if (faces_.empty()) return;
    nodes_.reserve(2 * faces_.size());
    build(mesh, 0, static_cast<int>(faces_.size()));
    // The samples: the widest cluster split in two until there are kSamples
    // of them or every one is a face.
    std::vector<int> cut{0};
    while (cut.size() < static_cast<size_t>(kSamples)) {
        int widest = -1;
        for (size_t k = 0; k < cut.size(); ++k) {
            const Node &n = nodes_[static_cast<size_t>(cut[k])];
            // Radii within 1e-9 of each other tie (the first goes), as above.
            if (n.left >= 0 &&
                (widest < 0 ||
                 n.radius > nodes_[static_cast<size_t>(cut[static_cast<size_t>(widest)])].radius *
                                (1 + 1e-9)))
                widest = static_cast<int>(k);
        }
        if (widest < 0) break;
        const Node &n = nodes_[static_cast<size_t>(cut[static_cast<size_t>(widest)])];
        cut[static_cast<size_t>(widest)] = n.left;
        cut.insert(cut.begin() + widest + 1, n.right);
    }
    for (int index : cut) {
        const Node &n = nodes_[static_cast<size_t>(index)];
        Sample s;
        s.area_normal = s.area_moment = Eigen::Vector3d::Zero();
        for (int k = n.begin; k < n.end; ++k) {
            const Corners t = corners(mesh, faces_[static_cast<size_t>(k)]);
            const Eigen::Vector3d x = (t.a + t.b + t.c) / 3.0,
                                  area_normal = 0.5 * (t.b - t.a).cross(t.c - t.a);
            s.area_normal += area_normal;
            s.area_moment += x.cross(area_normal);
            s.point = x;
        }
        if (n.end - n.begin == 1)
            s.face = faces_[static_cast<size_t>(n.begin)];
        else
            s.point = n.centroid;
        samples_.push_back(s);
    }
}

int PatchTree::build(const TriangleMesh &mesh, int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(), lo, hi;
    lo.setConstant(std::numeric_limits<double>::infinity());
    hi = -lo;
    double area = 0;
    std::vector<Eigen::Vector3d> centre(static_cast<size_t>(end - begin));
    for (int k = begin; k < end; ++k) {
        const Corners t = corners(mesh, faces_[static_cast<size_t>(k)]);
        const Eigen::Vector3d x = (t.a + t.b + t.c) / 3.0;
        const double a = 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
        area += a;
        moment += a * x;
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
        centre[static_cast<size_t>(k - begin)] = x;
    }
    Node node;
    node.begin = begin, node.end = end, node.area = area;
    node.centroid = area > 0 ? Eigen::Vector3d(moment / area) : centre.front();
    // As a patch's radius is (panel_patches): each face's centroid's distance
    // plus the face's own radius, so that the root is far exactly where the
    // patch is.
    for (int k = begin; k < end; ++k) {
        const Corners t = corners(mesh, faces_[static_cast<size_t>(k)]);
        const Eigen::Vector3d &x = centre[static_cast<size_t>(k - begin)];
        const double own = std::max({(t.a - x).norm(), (t.b - x).norm(), (t.c - x).norm()});
        node.radius = std::max(node.radius, (x - node.centroid).norm() + own);
    }
    if (end - begin > 1) {
        // Halves at the median of the face centroids along their widest
        // spread. Spreads and positions are compared on a grid of about 1e-9
        // of the spread, so that the same geometry with its last bits
        // rounded otherwise (a fin posed by a rotation of 90°) is split
        // the same way; ties go by face index.
        const Eigen::Vector3d spread = hi - lo;
        const double widest = spread.maxCoeff();
        int axis = 0;
        while (spread[axis] < widest * (1 - 1e-9)) ++axis;
        const double quantum = std::exp2(std::ceil(std::log2(widest > 0 ? widest : 1.0)) - 30);
        const int middle = begin + (end - begin) / 2;
        auto key = [&](int f) {
            const Corners t = corners(mesh, f);
            return std::round((t.a[axis] + t.b[axis] + t.c[axis]) / 3.0 / quantum);
        };
        std::nth_element(faces_.begin() + begin, faces_.begin() + middle, faces_.begin() + end,
                         [&](int a, int b) {
                             const double ka = key(a), kb = key(b);
                             return ka < kb || (ka == kb && a < b);
                         });
        node.left = build(mesh, begin, middle);
        node.right = build(mesh, middle, end);
    }
    nodes_[static_cast<size_t>(index)] = node;
    return index;
}

SourceInfluence PatchTree::source_at(const TriangleMesh &mesh, const Eigen::Vector3d &x,
                                     int on_face, std::optional<double> mirror_z) const {
    SourceInfluence out;
    if (nodes_.empty()) return out;
    const bool image = mirror_z.has_value();
    const double plane = image ? *mirror_z : 0.0;
    auto mirrored = [&](const Eigen::Vector3d &v) {
        return image ? Eigen::Vector3d(v.x(), v.y(), 2 * plane - v.z()) : v;
    };
    constexpr double kInv4Pi = 0.25 / std::numbers::pi;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node &n = nodes_[static_cast<size_t>(stack[--top])];
        const Eigen::Vector3d r = x - mirrored(n.centroid);
        const double d2 = r.squaredNorm();
        // A point on one of the cluster's faces is within its radius, so the
        // cluster holding `on_face` is always opened.
        if (d2 > kPatchFarRadii * kPatchFarRadii * n.radius * n.radius) {
            const double d = std::sqrt(d2);
            out.potential -= kInv4Pi * n.area / d;
            out.velocity += (kInv4Pi * n.area / (d2 * d)) * r;
            continue;
        }
        if (n.left < 0) {
            const int f = faces_[static_cast<size_t>(n.begin)];
            const Corners t = corners(mesh, f);
            // The image of a face, wound the other way so that its normal
            // stays outward from the image body.
            const SourceInfluence s =
                image ? source_triangle(mirrored(t.a), mirrored(t.c), mirrored(t.b), x, false)
                      : source_triangle(t.a, t.b, t.c, x, f == on_face);
            out.potential += s.potential;
            out.velocity += s.velocity;
            continue;
        }
        stack[top++] = n.right; // the left half first
        stack[top++] = n.left;
    }
    return out;
}

} // namespace undertow::waves
