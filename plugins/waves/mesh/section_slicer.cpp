#include "undertow/waves/section_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "undertow/sdk/error.hpp"

namespace undertow::waves {

namespace {

double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
    return a.x() * b.y() - a.y() * b.x();
}

// Signed area and centroid of a closed polygon (shoelace).
void polygon_area(const std::vector<Eigen::Vector2d> &p, double &area, Eigen::Vector2d &centroid) {
    double a = 0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (size_t i = 0, n = p.size(); i < n; ++i) {
        const auto &u = p[i], &v = p[(i + 1) % n];
        const double w = cross2(u, v);
        a += w;
        c += w * (u + v);
    }
    area = 0.5 * a;
    centroid = std::fabs(a) > 0 ? Eigen::Vector2d(c / (3.0 * a))
                                : Eigen::Vector2d(p.empty() ? Eigen::Vector2d::Zero() : p[0]);
}

// Drops repeated points and points on the straight line through their
// neighbours: a cut through a quad's diagonal, or a vertex on the plane,
// leaves them, and the panel method wants no needle panels.
void simplify_loop(std::vector<Eigen::Vector2d> &p) {
    double extent = 0;
    for (const auto &q : p) extent = std::max(extent, q.cwiseAbs().maxCoeff());
    const double tiny = 1e-12 * (1.0 + extent);
    std::vector<Eigen::Vector2d> q;
    q.reserve(p.size());
    for (const auto &v : p)
        if (q.empty() || (v - q.back()).norm() > tiny) q.push_back(v);
    while (q.size() > 1 && (q.front() - q.back()).norm() <= tiny) q.pop_back();
    // Points on a straight run lie on the line of their kept neighbours, so
    // all of them can go in one pass. Mesh files store single precision, so
    // "straight" allows a turn of 1e-6 rad.
    const size_t n = q.size();
    p.clear();
    for (size_t i = 0; i < n && n >= 3; ++i) {
        const Eigen::Vector2d &a = q[(i + n - 1) % n], &b = q[i], &c = q[(i + 1) % n];
        if (std::fabs(cross2(b - a, c - b)) > 1e-6 * (b - a).norm() * (c - b).norm())
            p.push_back(b);
    }
}

// The node of each cut edge, keyed by the edge's two vertex indices: an
// open-addressing table sized for one section's edges (a node map per
// section was a fifth of a slice's time in allocation and hashing).
class EdgeNodes {
  public:
    explicit EdgeNodes(size_t edges) {
        size_t n = 16;
        while (n < 2 * edges) n *= 2;
        slots_.assign(n, Slot{kEmpty, -1});
        mask_ = n - 1;
    }
    // The node of edge (lo, hi), or `fresh` after storing it as that.
    std::pair<int, bool> find_or_add(int lo, int hi, int fresh) {
        const uint64_t key = (uint64_t(uint32_t(lo)) << 32) | uint32_t(hi);
        for (size_t i = (key * 0x9E3779B97F4A7C15ull) >> 20 & mask_;; i = (i + 1) & mask_) {
            if (slots_[i].key == key) return {slots_[i].node, false};
            if (slots_[i].key == kEmpty) {
                slots_[i] = {key, fresh};
                return {fresh, true};
            }
        }
    }

  private:
    static constexpr uint64_t kEmpty = ~uint64_t(0);
    struct Slot {
        uint64_t key;
        int node;
    };
    std::vector<Slot> slots_;
    size_t mask_ = 0;
};

struct Seg {
    int n0, n1, part;
};
// The plane's cut through the faces: crossings on edges, and one segment
// per cut face between two of them.
struct Cut {
    std::vector<Eigen::Vector2d> nodes; // (y, z) of each crossing
    std::vector<Seg> segs;
};
struct Chain {
    std::vector<int> nodes;
    int part;
    bool closed;
};

Cut cut_faces(const TriangleMesh &mesh, const std::vector<int> &part_of_face,
              const std::vector<int> &faces, double x) {
    // Each cut triangle gives one segment between two edge crossings. A
    // crossing is named by its edge, and computed from the edge's ordered
    // ends, so the two faces sharing an edge agree on it bit for bit.
    // Vertices on the plane count as in front of it (a symbolic
    // perturbation): the cut stays a set of closed loops.
    Cut cut;
    EdgeNodes node_of_edge(faces.size());
    std::vector<Eigen::Vector2d> &nodes = cut.nodes;
    nodes.reserve(faces.size());
    std::vector<Seg> &segs = cut.segs;
    auto node = [&](int i, int j) {
        const int lo = std::min(i, j), hi = std::max(i, j);
        const auto [n, fresh] = node_of_edge.find_or_add(lo, hi, static_cast<int>(nodes.size()));
        if (fresh) {
            const Eigen::Vector3d &p = mesh.vertices[lo], &q = mesh.vertices[hi];
            const double t = (x - p.x()) / (q.x() - p.x());
            nodes.emplace_back(p.y() + t * (q.y() - p.y()), p.z() + t * (q.z() - p.z()));
        }
        return n;
    };
    for (int fi : faces) {
        const auto &f = mesh.faces[fi];
        bool front[3];
        for (int k = 0; k < 3; ++k) front[k] = mesh.vertices[f[k]].x() >= x;
        if (front[0] == front[1] && front[1] == front[2]) continue;
        int ends[2], m = 0;
        for (int k = 0; k < 3; ++k) {
            const int a = f[k], b = f[(k + 1) % 3];
            if (front[k] != front[(k + 1) % 3]) ends[m++] = node(a, b);
        }
        segs.push_back({ends[0], ends[1], part_of_face[fi]});
    }
    return cut;
}

// Chain segments into loops through the shared crossings.
std::vector<Chain> chain_segments(const Cut &cut) {
    const std::vector<Seg> &segs = cut.segs;
    // The segments at each node, in segment order, as one array.
    std::vector<int> first(cut.nodes.size() + 1, 0), at(2 * segs.size());
    for (const Seg &s : segs) ++first[s.n0 + 1], ++first[s.n1 + 1];
    for (size_t n = 0; n < cut.nodes.size(); ++n) first[n + 1] += first[n];
    {
        std::vector<int> fill(first.begin(), first.end() - 1);
        for (size_t i = 0; i < segs.size(); ++i) {
            at[fill[segs[i].n0]++] = static_cast<int>(i);
            at[fill[segs[i].n1]++] = static_cast<int>(i);
        }
    }
    std::vector<char> used(segs.size(), 0);
    std::vector<Chain> chains;
    auto next_segment = [&](int n) {
        for (int k = first[n]; k < first[n + 1]; ++k)
            if (!used[at[k]]) return at[k];
        return -1;
    };
    for (size_t start = 0; start < segs.size(); ++start) {
        if (used[start]) continue;
        // Walk one way, then the other, so an open chain is found whole.
        used[start] = 1;
        std::vector<int> fwd{segs[start].n0, segs[start].n1};
        for (int si; (si = next_segment(fwd.back())) >= 0;) {
            used[si] = 1;
            fwd.push_back(segs[si].n0 == fwd.back() ? segs[si].n1 : segs[si].n0);
            if (fwd.back() == fwd.front()) break;
        }
        bool closed = fwd.back() == fwd.front();
        if (!closed) {
            std::vector<int> back{fwd.front()};
            for (int si; (si = next_segment(back.back())) >= 0;) {
                used[si] = 1;
                back.push_back(segs[si].n0 == back.back() ? segs[si].n1 : segs[si].n0);
            }
            std::reverse(back.begin(), back.end());
            back.pop_back();
            back.insert(back.end(), fwd.begin(), fwd.end());
            fwd.swap(back);
            closed = fwd.back() == fwd.front();
        }
        if (closed) fwd.pop_back();
        chains.push_back({std::move(fwd), segs[start].part, closed});
    }

    return chains;
}

// Open chains (open mesh edges) are joined end to nearest end, then
// closed: a gap in a cut is bridged by a straight line and said.
std::vector<Chain> close_chains(std::vector<Chain> chains,
                                const std::vector<Eigen::Vector2d> &nodes, SliceReport &report) {
    std::vector<Chain> open;
    std::vector<Chain> loops;
    for (auto &c : chains) (c.closed ? loops : open).push_back(std::move(c));
    while (!open.empty()) {
        Chain c = std::move(open.back());
        open.pop_back();
        for (;;) {
            const Eigen::Vector2d tail = nodes[c.nodes.back()];
            double best = (nodes[c.nodes.front()] - tail).norm();
            int best_i = -1;
            bool reverse = false;
            for (size_t i = 0; i < open.size(); ++i) {
                // Another part's end counts four times as far: a chain is
                // closed across its own gap before it is joined to a fin or
                // a mast that happens to be nearer.
                const double w = open[i].part == c.part ? 1.0 : 4.0;
                const double d0 = w * (nodes[open[i].nodes.front()] - tail).norm();
                const double d1 = w * (nodes[open[i].nodes.back()] - tail).norm();
                if (d0 < best) best = d0, best_i = static_cast<int>(i), reverse = false;
                if (d1 < best) best = d1, best_i = static_cast<int>(i), reverse = true;
            }
            report.largest_gap_m = std::max(report.largest_gap_m, best);
            if (best_i < 0) break;
            Chain o = std::move(open[best_i]);
            open.erase(open.begin() + best_i);
            if (reverse) std::reverse(o.nodes.begin(), o.nodes.end());
            c.nodes.insert(c.nodes.end(), o.nodes.begin(), o.nodes.end());
        }
        ++report.open_cuts_closed;
        c.closed = false;
        loops.push_back(std::move(c));
    }

    return loops;
}

// Orient each loop counter-clockwise and ask Embree which side is solid:
// a loop around no solid is a cavity or a tunnel, not displaced water.
std::vector<Contour> solid_contours(const std::vector<Chain> &loops,
                                    const std::vector<std::vector<Eigen::Vector2d>> &outlines,
                                    int hull_part, const EmbreeSolid &solid, double x,
                                    SliceReport &report) {
    std::vector<Contour> contours;
    for (size_t li = 0; li < loops.size(); ++li) {
        const Chain &c = loops[li];
        if (outlines[li].size() < 3) continue;
        Contour k;
        k.part = c.part;
        k.appendage = c.part != hull_part;
        k.closed_by_gap = !c.closed;
        k.points = outlines[li];
        double area;
        polygon_area(k.points, area, k.centroid);
        if (area == 0) continue;
        if (area < 0) std::reverse(k.points.begin(), k.points.end());
        k.area = std::fabs(area);
        // Probe just inside the longest edge.
        size_t longest = 0;
        double len = -1;
        for (size_t i = 0; i < k.points.size(); ++i) {
            const double l = (k.points[(i + 1) % k.points.size()] - k.points[i]).norm();
            if (l > len) len = l, longest = i;
        }
        const Eigen::Vector2d a = k.points[longest], b = k.points[(longest + 1) % k.points.size()];
        const Eigen::Vector2d d = (b - a) / len;
        const Eigen::Vector2d inward(-d.y(), d.x());
        const double eps = std::min(0.05 * len, 0.05 * std::sqrt(k.area));
        const Eigen::Vector2d probe = 0.5 * (a + b) + eps * inward;
        if (!solid.inside(Eigen::Vector3d(x, probe.x(), probe.y()))) {
            ++report.hole_contours;
            continue;
        }
        contours.push_back(std::move(k));
    }
    return contours;
}

// The union's boundary, from every piece of every cut loop (bridged gaps
// included): a piece bounds the solid when the solid lies on one side of it
// and water on the other, which the Embree solid (the union of the mesh's
// parts) decides just off its middle. So a fin root inside the hull, a
// sheet with water on both sides and a second copy of a piece all drop out,
// whatever the contours' own orientation, overlap or duplication; the
// normal points to the water side.
std::vector<Panel> union_boundary(const std::vector<Chain> &loops,
                                  const std::vector<std::vector<Eigen::Vector2d>> &outlines,
                                  const std::vector<Eigen::Vector2d> &nodes,
                                  const EmbreeSolid &solid, double x, double size) {
    // Every piece once, with its loop, then each cut where another crosses
    // it: where two parts overlap, their contours cross, and the union's
    // boundary turns there.
    struct Piece {
        Eigen::Vector2d a, b;
        int loop;
        int n0, n1; // the cut's nodes at a and b
    };
    std::vector<Piece> pieces;
    std::set<std::pair<int, int>> seen;
    std::vector<Panel> panels;
    // The side of a to b the solid is on, from a probe just off its middle
    // on each side (0: on both sides or neither).
    enum Side : signed char { kUnknown = -2, kNone = 0, kLeft = 1, kRight = -1 };
    const double reach = 1e-4 * size;
    auto side_of = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b) -> signed char {
        const double len = (b - a).norm();
        if (!(len > 0)) return kNone; // a piece of no length has no sides
        const Eigen::Vector2d t = (b - a) / len, right(t.y(), -t.x());
        const double eps = std::min(0.05 * len, reach);
        const Eigen::Vector2d m = 0.5 * (a + b);
        const bool in_right =
            solid.inside(Eigen::Vector3d(x, m.x() + eps * right.x(), m.y() + eps * right.y()));
        const bool in_left =
            solid.inside(Eigen::Vector3d(x, m.x() - eps * right.x(), m.y() - eps * right.y()));
        return in_right == in_left ? kNone : (in_left ? kLeft : kRight);
    };
    // A section that is one closed loop (most sections of most bodies: the
    // hull alone) has the solid on one side all round: its straight runs are
    // merged as the contours' are, and seven of its pieces vote on the side,
    // which spares the queries per piece (they made a slice of 1e5 faces
    // into 200 strips 25 times slower). Tried on every loop that no other
    // loop's box touches, it changed the ECA A9's fins and was not kept.
    std::vector<Eigen::AlignedBox2d> loop_box(loops.size());
    for (size_t li = 0; li < loops.size(); ++li)
        for (int n : loops[li].nodes) loop_box[li].extend(nodes[n]);
    std::vector<bool> alone(loops.size(), false);
    for (size_t li = 0; li < loops.size(); ++li) {
        bool a = loops.size() == 1 && loops[li].closed && !loop_box[li].isEmpty();
        for (size_t lj = 0; lj < loops.size() && a; ++lj)
            a = lj == li || !loop_box[li].intersects(loop_box[lj]);
        alone[li] = a;
        if (!a) continue;
        const std::vector<Eigen::Vector2d> &pts = outlines[li];
        if (pts.size() < 3) continue;
        int vote = 0;
        const size_t step = std::max<size_t>(1, pts.size() / 7);
        for (size_t i = 0; i < pts.size(); i += step)
            vote += side_of(pts[i], pts[(i + 1) % pts.size()]);
        if (vote == 0) continue;
        for (size_t i = 0; i < pts.size(); ++i) {
            Panel p;
            p.a = pts[i];
            p.b = pts[(i + 1) % pts.size()];
            if (vote < 0) std::swap(p.a, p.b);
            p.length = (p.b - p.a).norm();
            if (p.length == 0) continue;
            const Eigen::Vector2d e = (p.b - p.a) / p.length;
            p.normal = Eigen::Vector2d(e.y(), -e.x());
            p.contour = static_cast<int>(li);
            panels.push_back(p);
        }
    }
    for (size_t li = 0; li < loops.size(); ++li) {
        if (alone[li]) continue;
        const auto &n = loops[li].nodes;
        for (size_t i = 0; i < n.size(); ++i) {
            const int i0 = n[i], i1 = n[(i + 1) % n.size()];
            if (i0 == i1 || nodes[i0] == nodes[i1] ||
                !seen.insert({std::min(i0, i1), std::max(i0, i1)}).second)
                continue;
            pieces.push_back({nodes[i0], nodes[i1], static_cast<int>(li), i0, i1});
        }
    }
    if (pieces.empty()) return panels;
    std::vector<Eigen::AlignedBox2d> box(pieces.size());
    Eigen::AlignedBox2d all;
    for (size_t i = 0; i < pieces.size(); ++i) {
        box[i].extend(pieces[i].a).extend(pieces[i].b);
        all.extend(box[i]);
    }
    // The pieces whose boxes may meet a piece's, from a uniform grid over the
    // section: every pair tested was a third of a slice. The cuts are sorted
    // below, so the order candidates come in changes no bit.
    const int grid =
        std::clamp(static_cast<int>(std::sqrt(static_cast<double>(pieces.size()))), 1, 256);
    const Eigen::Vector2d span =
        (all.max() - all.min()).cwiseMax(Eigen::Vector2d::Constant(1e-300));
    auto cell_range = [&](const Eigen::AlignedBox2d &bx, int k) {
        // Clamped before the cast: a probe's box reaches past a section that
        // is flat in one axis by far more cells than an int holds.
        auto at = [&](double v) {
            const double cell = (v - all.min()[k]) / span[k] * grid;
            return !(cell >= 1) ? 0 : cell >= grid - 1 ? grid - 1 : static_cast<int>(cell);
        };
        return std::pair{at(bx.min()[k]), at(bx.max()[k])};
    };
    std::vector<std::vector<int>> cells(static_cast<size_t>(grid * grid));
    if (!pieces.empty())
        for (size_t i = 0; i < pieces.size(); ++i) {
            const auto [x0, x1] = cell_range(box[i], 0);
            const auto [y0, y1] = cell_range(box[i], 1);
            for (int cy = y0; cy <= y1; ++cy)
                for (int cx = x0; cx <= x1; ++cx)
                    cells[static_cast<size_t>(cy * grid + cx)].push_back(static_cast<int>(i));
        }
    // The panels so far by the cell of their midpoint, cells 4 `same` wide.
    const double same = 1e-6 * size;
    auto midpoint_cell = [&](const Panel &q) {
        const Eigen::Vector2d m = 0.5 * (q.a + q.b) / (4 * same);
        return std::pair<int64_t, int64_t>{static_cast<int64_t>(std::floor(m.x())),
                                           static_cast<int64_t>(std::floor(m.y()))};
    };
    std::map<std::pair<int64_t, int64_t>, std::vector<size_t>> by_midpoint;
    for (size_t k = 0; k < panels.size(); ++k) by_midpoint[midpoint_cell(panels[k])].push_back(k);
    // Every piece's cuts, and whether anything but its neighbours along its
    // own loop comes within a probe's reach of it.
    std::vector<std::pair<size_t, size_t>> loop_pieces(loops.size(), {SIZE_MAX, 0});
    for (size_t i = 0; i < pieces.size(); ++i) {
        auto &[lo, hi] = loop_pieces[static_cast<size_t>(pieces[i].loop)];
        lo = std::min(lo, i), hi = i;
    }
    auto neighbours = [&](size_t i, size_t j) {
        if (pieces[i].loop != pieces[j].loop) return false;
        const auto [lo, hi] = loop_pieces[static_cast<size_t>(pieces[i].loop)];
        const bool next = j == i + 1 || (i == hi && j == lo);
        const bool prev = i == j + 1 || (j == hi && i == lo);
        return (next && pieces[i].n1 == pieces[j].n0) || (prev && pieces[i].n0 == pieces[j].n1);
    };
    std::vector<size_t> visited(pieces.size(), SIZE_MAX);
    std::vector<size_t> near;
    std::vector<std::vector<double>> cuts(pieces.size());
    std::vector<char> contested(pieces.size(), 0);
    for (size_t i = 0; i < pieces.size(); ++i) {
        const Eigen::Vector2d a = pieces[i].a, d = pieces[i].b - pieces[i].a;
        cuts[i].assign({0.0, 1.0});
        near.clear();
        Eigen::AlignedBox2d reached = box[i];
        reached.min().array() -= reach;
        reached.max().array() += reach;
        {
            const auto [x0, x1] = cell_range(reached, 0);
            const auto [y0, y1] = cell_range(reached, 1);
            for (int cy = y0; cy <= y1; ++cy)
                for (int cx = x0; cx <= x1; ++cx)
                    for (int j : cells[static_cast<size_t>(cy * grid + cx)])
                        if (visited[static_cast<size_t>(j)] != i) {
                            visited[static_cast<size_t>(j)] = i;
                            near.push_back(static_cast<size_t>(j));
                        }
        }
        for (const size_t j : near) {
            if (j == i || !reached.intersects(box[j])) continue;
            if (!neighbours(i, j)) contested[i] = 1;
            if (!box[i].intersects(box[j])) continue;
            const Eigen::Vector2d c = pieces[j].a, e = pieces[j].b - pieces[j].a;
            const double den = cross2(d, e);
            if (std::fabs(den) <= 1e-6 * d.norm() * e.norm()) {
                // Parallel: on one line (a second part's copy of a piece, a
                // sheet), cut at the other's ends so that the copies share
                // their pieces and one of them is dropped below.
                if (std::fabs(cross2(c - a, d)) > 1e-7 * d.norm() * size) continue;
                for (const Eigen::Vector2d &q : {c, Eigen::Vector2d(c + e)}) {
                    const double t = (q - a).dot(d) / d.squaredNorm();
                    if (t > 1e-9 && t < 1 - 1e-9) cuts[i].push_back(t);
                }
                continue;
            }
            const double t = cross2(c - a, e) / den, u = cross2(c - a, d) / den;
            if (t > 1e-9 && t < 1 - 1e-9 && u >= -1e-12 && u <= 1 + 1e-12) cuts[i].push_back(t);
        }
        std::sort(cuts[i].begin(), cuts[i].end());
        if (cuts[i].size() > 2) contested[i] = 1;
    }
    // A run of uncut, uncontested pieces along one loop has the solid on the
    // same side all along: nothing else comes near it, so nothing can change
    // the side. Its first, middle and last pieces are asked; when they
    // agree, the run takes their answer, otherwise each piece is asked (the
    // queries per piece made a section through fins 60 times as slow as
    // one through the hull alone).
    std::vector<signed char> run_side(pieces.size(), kUnknown);
    for (size_t first = 0; first < pieces.size();) {
        size_t last = first;
        if (!contested[first])
            while (last + 1 < pieces.size() && !contested[last + 1] &&
                   pieces[last + 1].loop == pieces[first].loop &&
                   pieces[last + 1].n0 == pieces[last].n1)
                ++last;
        if (!contested[first] && last - first >= 2) {
            const signed char s0 = side_of(pieces[first].a, pieces[first].b);
            const size_t mid = (first + last) / 2;
            if (side_of(pieces[mid].a, pieces[mid].b) == s0 &&
                side_of(pieces[last].a, pieces[last].b) == s0)
                std::fill(run_side.begin() + static_cast<std::ptrdiff_t>(first),
                          run_side.begin() + static_cast<std::ptrdiff_t>(last) + 1, s0);
        }
        first = last + 1;
    }
    for (size_t i = 0; i < pieces.size(); ++i) {
        const Eigen::Vector2d a = pieces[i].a, d = pieces[i].b - pieces[i].a;
        for (size_t k = 0; k + 1 < cuts[i].size(); ++k) {
            Panel p;
            p.a = a + cuts[i][k] * d;
            p.b = a + cuts[i][k + 1] * d;
            p.length = (p.b - p.a).norm();
            if (p.length == 0) continue;
            const signed char side = run_side[i] != kUnknown ? run_side[i] : side_of(p.a, p.b);
            if (side == kNone) continue;
            // One copy of a piece that two parts share: a copy's midpoint is
            // within `same` of the original's, so in the same or a
            // neighbouring cell of the index.
            bool copy = false;
            const auto [mx, my] = midpoint_cell(p);
            for (int64_t cy = my - 1; cy <= my + 1 && !copy; ++cy)
                for (int64_t cx = mx - 1; cx <= mx + 1 && !copy; ++cx) {
                    const auto it = by_midpoint.find({cx, cy});
                    if (it == by_midpoint.end()) continue;
                    for (const size_t other : it->second) {
                        const Panel &q = panels[other];
                        if (((q.a - p.a).norm() < same && (q.b - p.b).norm() < same) ||
                            ((q.a - p.b).norm() < same && (q.b - p.a).norm() < same)) {
                            copy = true;
                            break;
                        }
                    }
                }
            if (copy) continue;
            if (side == kRight) std::swap(p.a, p.b); // the solid on the left of a to b
            const Eigen::Vector2d e = (p.b - p.a) / p.length;
            p.normal = Eigen::Vector2d(e.y(), -e.x());
            p.contour = pieces[i].loop;
            panels.push_back(p);
            by_midpoint[{mx, my}].push_back(panels.size() - 1);
        }
    }
    return panels;
}

} // namespace

Section cut_section(const TriangleMesh &mesh, const std::vector<int> &part_of_face,
                    const std::vector<int> &faces, int hull_part, const EmbreeSolid &solid,
                    double x, double width, double mesh_size, SliceReport &report) {
    Section s;
    s.x = x;
    s.width = width;
    const Cut cut = cut_faces(mesh, part_of_face, faces, x);
    if (cut.segs.empty()) {
        ++report.empty_sections;
        return s;
    }
    const std::vector<Chain> loops = close_chains(chain_segments(cut), cut.nodes, report);
    // Each loop's points without repeats and straight runs, for the contours
    // and for a lone loop's panels.
    std::vector<std::vector<Eigen::Vector2d>> outlines(loops.size());
    for (size_t li = 0; li < loops.size(); ++li) {
        for (int n : loops[li].nodes) outlines[li].push_back(cut.nodes[n]);
        simplify_loop(outlines[li]);
    }
    s.contours = solid_contours(loops, outlines, hull_part, solid, x, report);
    report.contours += s.contours.size();
    for (const auto &k : s.contours) report.appendage_contours += k.appendage;
    s.panels = union_boundary(loops, outlines, cut.nodes, solid, x, mesh_size);
    // Area and centroid of the union from its boundary (divergence theorem).
    double a2 = 0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto &p : s.panels) {
        const double w = cross2(p.a, p.b);
        a2 += w;
        c += w * (p.a + p.b);
    }
    s.area = 0.5 * a2;
    if (a2 > 0) s.centroid = c / (3.0 * a2);
    for (const auto &p : s.panels)
        s.max_radius =
            std::max({s.max_radius, (p.a - s.centroid).norm(), (p.b - s.centroid).norm()});
    return s;
}

SlicedBody slice_body(const TriangleMesh &mesh, const EmbreeSolid &solid, int strips) {
    if (strips < 1)
        throw Error(ENV_ERROR, "strips must be at least 1, got " + std::to_string(strips));
    if (mesh.faces.empty()) throw Error(ENV_ERROR, "the mesh has no faces to slice");
    SlicedBody body;
    const std::vector<int> part = face_parts(mesh);
    {
        // The hull is the part of the largest volume.
        std::vector<double> vol;
        for (size_t i = 0; i < mesh.faces.size(); ++i) {
            if (part[i] >= static_cast<int>(vol.size())) vol.resize(part[i] + 1, 0.0);
            const auto &f = mesh.faces[i];
            vol[part[i]] +=
                mesh.vertices[f[0]].dot(mesh.vertices[f[1]].cross(mesh.vertices[f[2]])) / 6.0;
        }
        body.hull_part = static_cast<int>(
            std::max_element(vol.begin(), vol.end(),
                             [](double a, double b) { return std::fabs(a) < std::fabs(b); }) -
            vol.begin());
    }
    const Eigen::Vector3d lo = mesh.min_corner(), hi_corner = mesh.max_corner();
    const double mesh_size = (hi_corner - lo).norm();
    body.x_min = lo.x();
    body.x_max = hi_corner.x();
    const double dx = (body.x_max - body.x_min) / strips;

    // Planes are parallel and visited in order, so a sweep over faces sorted
    // by their smallest x finds every face a plane cuts without a search.
    std::vector<double> hi(mesh.faces.size());
    std::vector<std::pair<double, int>> by_lo(mesh.faces.size());
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        const auto &f = mesh.faces[i];
        const double a = mesh.vertices[f[0]].x(), b = mesh.vertices[f[1]].x(),
                     c = mesh.vertices[f[2]].x();
        by_lo[i] = {std::min({a, b, c}), static_cast<int>(i)};
        hi[i] = std::max({a, b, c});
    }
    std::stable_sort(by_lo.begin(), by_lo.end(),
                     [](const auto &a, const auto &b) { return a.first < b.first; });
    std::vector<int> active;
    size_t next = 0;
    for (int i = 0; i < strips; ++i) {
        const double x = body.x_min + (i + 0.5) * dx;
        while (next < by_lo.size() && by_lo[next].first <= x)
            active.push_back(by_lo[next++].second);
        std::erase_if(active, [&](int f) { return hi[f] < x; });
        body.sections.push_back(
            cut_section(mesh, part, active, body.hull_part, solid, x, dx, mesh_size, body.report));
    }
    auto &r = body.report;
    if (r.open_cuts_closed)
        r.messages.push_back("closed " + std::to_string(r.open_cuts_closed) +
                             " open cut(s) left by open mesh edges; widest gap bridged " +
                             std::to_string(r.largest_gap_m * 1000.0) + " mm");
    if (r.hole_contours)
        r.messages.push_back("dropped " + std::to_string(r.hole_contours) +
                             " contour(s) around no solid (a cavity or a tunnel): a section is "
                             "the displaced area inside its outer contours");
    if (r.empty_sections)
        r.messages.push_back(std::to_string(r.empty_sections) +
                             " plane(s) cut nothing (the body has a gap along x)");
    return body;
}

} // namespace undertow::waves
