#include "panel/patch_influence.hpp"

#include <cmath>
#include <numbers>

#include "panel/two_halves.hpp"

namespace undertow::waves {

PatchInfluence rankine_patch_influence(const TriangleMesh &mesh, const std::vector<Patch> &patches,
                                       std::optional<double> mirror_z, bool with_potential) {
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    // The collocation points and their normals in flat arrays for the n² loop.
    std::vector<double> px(patches.size()), py(px), pz(px), nx(px), ny(px), nz(px);
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        px[i] = p.collocation.x(), py[i] = p.collocation.y(), pz[i] = p.collocation.z();
        nx[i] = p.normal.x(), ny[i] = p.normal.y(), nz[i] = p.normal.z();
    }
    const bool image = mirror_z.has_value();
    const double plane = image ? *mirror_z : 0.0;
    auto mirrored = [&](const Eigen::Vector3d &v) {
        return Eigen::Vector3d(v.x(), v.y(), 2 * plane - v.z());
    };
    PatchInfluence out;
    out.normal_velocity.resize(n, n);
    if (with_potential) out.potential.resize(n, n);
    auto columns = [&](Eigen::Index j0, Eigen::Index j1) {
        for (Eigen::Index j = j0; j < j1; ++j) {
            const Patch &pj = patches[static_cast<size_t>(j)];
            const double far2 = kPatchFarRadii * kPatchFarRadii * pj.radius * pj.radius,
                         a = pj.area / (4.0 * std::numbers::pi);
            const Eigen::Vector3d c = image ? mirrored(pj.centroid) : pj.centroid;
            const double cx = c.x(), cy = c.y(), cz = c.z();
            double *normal = out.normal_velocity.col(j).data();
            double *potential = with_potential ? out.potential.col(j).data() : nullptr;
            for (Eigen::Index i = 0; i < n; ++i) {
                const size_t u = static_cast<size_t>(i);
                const double rx = px[u] - cx, ry = py[u] - cy, rz = pz[u] - cz;
                const double d2 = rx * rx + ry * ry + rz * rz;
                const bool self = !image && i == j;
                if (!self && d2 > far2) {
                    const double d = std::sqrt(d2);
                    normal[i] = a * (nx[u] * rx + ny[u] * ry + nz[u] * rz) / (d2 * d);
                    if (potential) potential[i] = -a / d;
                    continue;
                }
                const Patch &pi = patches[u];
                const SourceInfluence s = pj.tree.source_at(
                    mesh, pi.collocation, image ? -1 : pi.collocation_face, mirror_z);
                const Eigen::Vector3d &velocity = s.velocity;
                const double phi = s.potential;
                normal[i] = pi.normal.dot(velocity) + (self ? 0.5 : 0.0);
                if (potential) potential[i] = phi;
            }
        }
    };
    in_two_halves(n / 2, n, columns);
    return out;
}

} // namespace undertow::waves
