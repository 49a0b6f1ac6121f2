#include "panel/panel_refinement.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include <Eigen/Geometry>

namespace undertow::waves {

RefinedMesh refine_for_panels(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                              size_t min_faces) {
    RefinedMesh out{mesh, skip_face, 0};
    out.skip_face.resize(mesh.faces.size(), false);
    auto wet = [&] {
        size_t n = 0;
        for (size_t f = 0; f < out.mesh.faces.size(); ++f) n += out.skip_face[f] ? 0 : 1;
        return n;
    };
    while (wet() > 0 && wet() < min_faces && out.levels < 6) {
        TriangleMesh finer;
        finer.vertices = out.mesh.vertices;
        std::vector<bool> skip;
        // One midpoint per edge, shared by the two faces on it, so that the
        // finer mesh stays as closed as the coarse one.
        std::map<std::pair<int, int>, int> midpoint;
        auto middle = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto [it, fresh] = midpoint.emplace(key, static_cast<int>(finer.vertices.size()));
            if (fresh)
                finer.vertices.push_back(0.5 * (out.mesh.vertices[static_cast<size_t>(a)] +
                                                out.mesh.vertices[static_cast<size_t>(b)]));
            return it->second;
        };
        for (size_t f = 0; f < out.mesh.faces.size(); ++f) {
            const auto &t = out.mesh.faces[f];
            const int a = t[0], b = t[1], c = t[2];
            const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            for (const std::array<int, 3> &child :
                 {std::array<int, 3>{a, ab, ca}, std::array<int, 3>{ab, b, bc},
                  std::array<int, 3>{ca, bc, c}, std::array<int, 3>{ab, bc, ca}}) {
                finer.faces.push_back(child);
                skip.push_back(out.skip_face[f]);
            }
        }
        out.mesh = std::move(finer);
        out.skip_face = std::move(skip);
        ++out.levels;
    }
    return out;
}

PanelFaces panel_faces(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                       size_t max_panels) {
    constexpr size_t kFacesPerPanel = 4;
    PanelFaces out{refine_for_panels(mesh, skip_face, kRefinedFacesPerPanel * max_panels), {}, 0};
    for (size_t f = 0; f < out.refined.mesh.faces.size(); ++f)
        if (!out.refined.skip_face[f]) out.faces.push_back(static_cast<int>(f));
    const size_t wanted =
        std::max(out.faces.size() / kFacesPerPanel, std::min<size_t>(out.faces.size(), 500));
    out.panels = std::min(wanted, max_panels);
    return out;
}

} // namespace undertow::waves
