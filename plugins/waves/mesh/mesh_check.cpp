#include "undertow/waves/mesh_check.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>

namespace undertow::waves {

namespace {

using Edge = std::pair<int, int>;

struct EdgeUse {
    int face;
    int dir; // +1 if the face runs the edge from the smaller index to the larger
};

std::map<Edge, std::vector<EdgeUse>> edge_map(const TriangleMesh &m) {
    std::map<Edge, std::vector<EdgeUse>> e;
    for (size_t f = 0; f < m.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = m.faces[f][static_cast<size_t>(k)],
                      b = m.faces[f][static_cast<size_t>((k + 1) % 3)];
            e[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), a < b ? 1 : -1});
        }
    return e;
}

int find(std::vector<int> &p, int x) {
    while (p[static_cast<size_t>(x)] != x)
        x = p[static_cast<size_t>(x)] = p[static_cast<size_t>(p[static_cast<size_t>(x)])];
    return x;
}

// Ray parity: is p inside the closed shell made of these faces? The ray's
// direction is skewed so that it does not run along the axis-aligned edges of
// box-like meshes.
bool contains(const TriangleMesh &m, const std::vector<int> &shell, const Eigen::Vector3d &p) {
    const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.3137, 0.1723).normalized();
    int crossings = 0;
    for (int fi : shell) {
        const auto &f = m.faces[static_cast<size_t>(fi)];
        const Eigen::Vector3d &a = m.vertices[static_cast<size_t>(f[0])],
                              &b = m.vertices[static_cast<size_t>(f[1])],
                              &c = m.vertices[static_cast<size_t>(f[2])];
        const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
        const double det = e1.dot(h);
        if (std::fabs(det) < 1e-300) continue;
        const Eigen::Vector3d s = p - a;
        const double u = s.dot(h) / det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        if (e2.dot(q) / det > 0) ++crossings;
    }
    return crossings % 2 == 1;
}

std::string count(size_t n, const char *one, const char *many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace

namespace {

// Faces with a repeated vertex or next to no area.
void drop_degenerate(TriangleMesh &m, MeshReport &r) {
    const Eigen::Vector3d span = m.vertices.empty()
                                     ? Eigen::Vector3d::Zero()
                                     : Eigen::Vector3d(m.max_corner() - m.min_corner());
    const double tiny = 1e-20 * std::max(1e-300, span.squaredNorm());
    std::vector<std::array<int, 3>> kept;
    for (const auto &f : m.faces) {
        const double a2 = (m.vertices[f[1]] - m.vertices[f[0]])
                              .cross(m.vertices[f[2]] - m.vertices[f[0]])
                              .squaredNorm();
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || !(a2 > tiny)) {
            ++r.degenerate;
            continue;
        }
        kept.push_back(f);
    }
    m.faces = std::move(kept);
}

// Duplicates and opposite pairs, by vertex set: a duplicate is dropped, an
// opposite pair is a zero-thickness sheet (no volume, no wetted side) and
// both go.
void drop_duplicates(TriangleMesh &m, MeshReport &r) {
    std::map<std::array<int, 3>, std::pair<std::vector<size_t>, std::vector<size_t>>> groups;
    for (size_t i = 0; i < m.faces.size(); ++i) {
        std::array<int, 3> key = m.faces[i];
        std::sort(key.begin(), key.end());
        // Even permutations of the sorted triple keep the orientation.
        const auto &f = m.faces[i];
        const bool even = (f[0] == key[0] && f[1] == key[1]) ||
                          (f[0] == key[1] && f[1] == key[2]) || (f[0] == key[2] && f[1] == key[0]);
        (even ? groups[key].first : groups[key].second).push_back(i);
    }
    std::vector<std::array<int, 3>> unique;
    for (const auto &[key, g] : groups) {
        const auto &[plus, minus] = g;
        r.duplicates +=
            (plus.empty() ? 0 : plus.size() - 1) + (minus.empty() ? 0 : minus.size() - 1);
        if (!plus.empty() && !minus.empty()) {
            ++r.opposite_pairs;
            continue;
        }
        unique.push_back(m.faces[plus.empty() ? minus[0] : plus[0]]);
    }
    m.faces = std::move(unique);
}

struct Parts {
    std::vector<int> parent;            // union-find over faces
    std::map<int, std::vector<int>> of; // root -> faces
};

// Parts, by shared edges.
Parts connected_parts(const TriangleMesh &m, const std::map<Edge, std::vector<EdgeUse>> &edges) {
    Parts p;
    p.parent.resize(m.faces.size());
    std::iota(p.parent.begin(), p.parent.end(), 0);
    for (const auto &[e, uses] : edges)
        for (size_t k = 1; k < uses.size(); ++k)
            p.parent[static_cast<size_t>(find(p.parent, uses[k].face))] =
                find(p.parent, uses[0].face);
    for (size_t f = 0; f < m.faces.size(); ++f)
        p.of[find(p.parent, static_cast<int>(f))].push_back(static_cast<int>(f));
    return p;
}

// Consistent orientation inside each part, across edges with two faces: a
// breadth-first walk flips each neighbour that runs a shared edge the same way.
void orient_consistently(TriangleMesh &m, const std::map<Edge, std::vector<EdgeUse>> &edges,
                         const Parts &parts, MeshReport &r) {
    std::vector<std::vector<std::pair<int, Edge>>> neighbours(m.faces.size());
    for (const auto &[e, uses] : edges)
        if (uses.size() == 2) {
            neighbours[static_cast<size_t>(uses[0].face)].push_back({uses[1].face, e});
            neighbours[static_cast<size_t>(uses[1].face)].push_back({uses[0].face, e});
        }
    auto direction = [&](int f, const Edge &e) {
        const auto &t = m.faces[static_cast<size_t>(f)];
        for (int k = 0; k < 3; ++k) {
            const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
            if (std::min(a, b) == e.first && std::max(a, b) == e.second) return a < b ? 1 : -1;
        }
        return 0;
    };
    std::vector<char> seen(m.faces.size(), 0);
    for (const auto &[root, faces] : parts.of) {
        bool flipped_any = false;
        std::queue<int> q;
        q.push(faces[0]);
        seen[static_cast<size_t>(faces[0])] = 1;
        while (!q.empty()) {
            const int f = q.front();
            q.pop();
            for (const auto &[g, e] : neighbours[static_cast<size_t>(f)]) {
                if (seen[static_cast<size_t>(g)]) continue;
                seen[static_cast<size_t>(g)] = 1;
                if (direction(f, e) == direction(g, e)) {
                    std::swap(m.faces[static_cast<size_t>(g)][1],
                              m.faces[static_cast<size_t>(g)][2]);
                    flipped_any = true;
                }
                q.push(g);
            }
        }
        if (flipped_any) ++r.parts_reoriented;
    }
}

// Open and non-manifold edges, and which parts are closed.
// Re-orienting swaps vertices within faces: each edge keeps its faces, so
// the edge map made before it still holds.
std::map<int, bool> closed_parts_of(const std::map<Edge, std::vector<EdgeUse>> &edges, Parts &parts,
                                    MeshReport &r) {
    std::map<int, bool> closed;
    for (const auto &[e, uses] : edges) {
        if (uses.size() == 1) ++r.open_edges;
        if (uses.size() > 2) ++r.non_manifold_edges;
        for (const auto &u : uses) {
            const int p = find(parts.parent, u.face);
            if (!closed.count(p)) closed[p] = true;
            if (uses.size() != 2) closed[p] = false;
        }
    }
    return closed;
}

// A closed part's integrals and extent, from its faces alone: a copy of the
// vertices per part made loading quadratic in the number of parts (20000
// small boxes took 7.6 GB).
struct ClosedPart {
    int root = 0;
    const std::vector<int> *faces = nullptr;
    double volume = 0;                                // signed, by the divergence theorem
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); // volume times centroid
    Eigen::AlignedBox3d box;
};

ClosedPart measure(const TriangleMesh &m, int root, const std::vector<int> &faces) {
    ClosedPart c;
    c.root = root;
    c.faces = &faces;
    for (int fi : faces) {
        const auto &f = m.faces[static_cast<size_t>(fi)];
        const Eigen::Vector3d &a = m.vertices[static_cast<size_t>(f[0])],
                              &b = m.vertices[static_cast<size_t>(f[1])],
                              &d = m.vertices[static_cast<size_t>(f[2])];
        const double dv = a.dot(b.cross(d)) / 6.0;
        c.volume += dv;
        c.moment += dv * (a + b + d) / 4.0;
        c.box.extend(a), c.box.extend(b), c.box.extend(d);
    }
    return c;
}

// Closed parts: normals outwards (positive volume), except for a shell
// that lies inside another closed part, whose inward normals make it a
// cavity (RexROV has one). Their signed volumes add up to the volume and
// its centroid. Only shells whose box holds the probe are ray-tested, found
// by a sweep over the boxes sorted by their lower x.
void orient_outwards(TriangleMesh &m, const Parts &parts, const std::map<int, bool> &closed,
                     MeshReport &r) {
    std::vector<ClosedPart> closed_parts;
    for (const auto &[root, faces] : parts.of)
        if (closed.at(root)) closed_parts.push_back(measure(m, root, faces));
    std::vector<size_t> by_low_x(closed_parts.size());
    std::iota(by_low_x.begin(), by_low_x.end(), size_t{0});
    std::sort(by_low_x.begin(), by_low_x.end(), [&](size_t a, size_t b) {
        return closed_parts[a].box.min().x() < closed_parts[b].box.min().x();
    });
    auto inside_another = [&](const ClosedPart &part) {
        const Eigen::Vector3d probe =
            m.vertices[static_cast<size_t>(m.faces[static_cast<size_t>((*part.faces)[0])][0])];
        for (size_t k : by_low_x) {
            const ClosedPart &other = closed_parts[k];
            if (other.box.min().x() > probe.x()) break;
            if (other.root != part.root && other.box.contains(probe) &&
                contains(m, *other.faces, probe))
                return true;
        }
        return false;
    };
    double vol = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (auto &part : closed_parts) {
        ++r.closed_parts;
        if (part.volume < 0 && inside_another(part)) {
            ++r.cavities;
        } else if (part.volume < 0) {
            for (int f : *part.faces)
                std::swap(m.faces[static_cast<size_t>(f)][1], m.faces[static_cast<size_t>(f)][2]);
            part.volume = -part.volume;
            part.moment = -part.moment;
            ++r.parts_inverted;
        }
        vol += part.volume;
        moment += part.moment;
    }
    r.volume_m3 = vol;
    r.centre_of_buoyancy = vol > 0 ? Eigen::Vector3d(moment / vol) : Eigen::Vector3d::Zero();
}

// What was repaired and what remains, in sentences.
void describe(MeshReport &r) {
    auto say = [&](size_t n, const std::string &s) {
        if (n) r.messages.push_back(s);
    };
    say(r.degenerate, "removed " + count(r.degenerate, "degenerate face", "degenerate faces") +
                          " (repeated vertex or zero area)");
    say(r.duplicates, "removed " + count(r.duplicates, "duplicate face", "duplicate faces"));
    say(r.opposite_pairs,
        "removed " + count(r.opposite_pairs, "pair", "pairs") +
            " of coincident faces with opposite orientation (zero-thickness sheets)");
    say(r.cavities, count(r.cavities, "closed shell lies", "closed shells lie") +
                        " inside another with inward normals: kept as cavities");
    say(r.parts_reoriented, "re-oriented faces in " + count(r.parts_reoriented, "part", "parts") +
                                " for consistent normals");
    say(r.parts_inverted,
        "flipped " + count(r.parts_inverted, "part", "parts") + " whose normals pointed inwards");
    say(r.open_edges,
        count(r.open_edges, "open edge remains", "open edges remain") + " (holes: not repaired)");
    say(r.non_manifold_edges,
        count(r.non_manifold_edges, "non-manifold edge remains", "non-manifold edges remain") +
            " (shared by more than two faces: not repaired)");
    say(r.parts > 1, count(r.parts, "disconnected part", "disconnected parts") + ", " +
                         std::to_string(r.closed_parts) + " closed");
    if (r.messages.empty())
        r.messages.push_back("clean: closed, manifold, consistently oriented outwards");
}

} // namespace

MeshReport check_and_repair(TriangleMesh &m) {
    MeshReport r;
    r.faces_in = m.faces.size();
    drop_degenerate(m, r);
    drop_duplicates(m, r);
    const auto edges = edge_map(m);
    Parts parts = connected_parts(m, edges);
    r.parts = parts.of.size();
    orient_consistently(m, edges, parts, r);
    const std::map<int, bool> closed = closed_parts_of(edges, parts, r);
    orient_outwards(m, parts, closed, r);
    describe(r);
    r.faces_out = m.faces.size();
    r.wetted_area_m2 = m.area();
    r.watertight =
        r.open_edges == 0 && r.non_manifold_edges == 0 && r.closed_parts == r.parts && r.parts > 0;
    return r;
}

} // namespace undertow::waves
