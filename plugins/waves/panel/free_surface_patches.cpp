#include "panel/free_surface_patches.hpp"

#include <cmath>
#include <numbers>

#include "panel/patch_influence.hpp"
#include "panel/two_halves.hpp"
#include "panel/wave_green_function.hpp"

namespace undertow::waves {

namespace {
using cplx = std::complex<double>;
} // namespace

FreeSurfacePatches::FreeSurfacePatches(const TriangleMesh &mesh, std::vector<Patch> patches,
                                       double submergence)
    : patches_(std::move(patches)), submergence_(submergence) {
    for (const Patch &p : patches_) {
        px_.push_back(p.collocation.x()), py_.push_back(p.collocation.y());
        pz_.push_back(p.collocation.z());
        nx_.push_back(p.normal.x()), ny_.push_back(p.normal.y()), nz_.push_back(p.normal.z());
        cx_.push_back(p.centroid.x()), cy_.push_back(p.centroid.y());
        cz_.push_back(p.centroid.z()), area_.push_back(p.area);
    }
    if (patches_.empty()) return;
    PatchInfluence own = rankine_patch_influence(mesh, patches_, std::nullopt, true);
    PatchInfluence image = rankine_patch_influence(mesh, patches_, submergence_, true);
    rankine_k_ = std::move(own.normal_velocity), rankine_s_ = std::move(own.potential);
    image_k_ = std::move(image.normal_velocity), image_s_ = std::move(image.potential);
}

// The wave part of the Green function between a point and patch j's
// centroid at wave number k (finite, positive): its potential per unit
// strength, and its gradient in the point per unit f (the patch's strength
// factor), radial along the horizontal from the source and vertical.
FreeSurfacePatches::WavePart FreeSurfacePatches::wave_part(double k, double x, double y, double z,
                                                           size_t j) const {
    constexpr double pi = std::numbers::pi;
    WavePart out;
    out.dx = x - cx_[j], out.dy = y - cy_[j];
    out.r = std::hypot(out.dx, out.dy);
    const double p = k * (2 * submergence_ - z - cz_[j]);
    const WaveTerm w = deep_water_wave_term(k * out.r, p);
    // -(1/4π) 2k × area: the wave part of the patch as one source.
    out.f = -k * area_[j] / (2 * pi);
    out.potential = out.f * cplx(w.l, -pi * w.j0);
    // ∇ in the point: ∂/∂R = k ∂_X, ∂/∂z = -k ∂_p.
    out.radial = k * cplx(w.l_x, -pi * w.j0_x);
    out.vertical = -k * cplx(w.l_p, -pi * w.j0_p);
    return out;
}

FreeSurfacePatches::Influence FreeSurfacePatches::influence(double k) const {
    const Eigen::Index n = static_cast<Eigen::Index>(patches_.size());
    // k → ∞: φ = 0 on the surface, the image of the opposite sign; k → 0 and
    // every finite k: the image of the same sign, and the wave part.
    const double image_sign = std::isinf(k) ? -1.0 : 1.0;
    Influence out{(rankine_k_ + image_sign * image_k_).cast<cplx>(),
                  (rankine_s_ + image_sign * image_s_).cast<cplx>()};
    if (!(k > 0 && std::isfinite(k)) || n == 0) return out;
    auto columns = [&](Eigen::Index j0, Eigen::Index j1) {
        for (Eigen::Index j = j0; j < j1; ++j) {
            const size_t v = static_cast<size_t>(j);
            cplx *kcol = out.normal_velocity.col(j).data(), *scol = out.potential.col(j).data();
            for (Eigen::Index i = 0; i < n; ++i) {
                const size_t u = static_cast<size_t>(i);
                const WavePart w = wave_part(k, px_[u], py_[u], pz_[u], v);
                scol[i] += w.potential;
                const double along = w.r > 0 ? (nx_[u] * w.dx + ny_[u] * w.dy) / w.r : 0.0;
                kcol[i] += w.f * (w.radial * along + w.vertical * nz_[u]);
            }
        }
    };
    in_two_halves(n / 2, n, columns);
    return out;
}

std::array<FreeSurfacePatches::MatrixXc, 3>
FreeSurfacePatches::surface_velocity_at_sources(double k, const MatrixXc &sigma) const {
    const Eigen::Index n = static_cast<Eigen::Index>(patches_.size()), m = sigma.cols();
    std::array<MatrixXc, 3> out;
    for (MatrixXc &o : out) o = MatrixXc::Zero(n, m);
    if (!(k > 0 && std::isfinite(k))) return out;
    // By rows, each point's sum over the sources in the same order on any
    // thread count. The image as a point source: it is at least twice the
    // body's top depth away, many patch sizes.
    auto rows = [&](Eigen::Index i0, Eigen::Index i1) {
        for (Eigen::Index i = i0; i < i1; ++i) {
            const size_t u = static_cast<size_t>(i);
            for (Eigen::Index j = 0; j < n; ++j) {
                const size_t v = static_cast<size_t>(j);
                const WavePart w = wave_part(k, cx_[u], cy_[u], cz_[u], v);
                const double ix = cx_[u] - cx_[v], iy = cy_[u] - cy_[v],
                             iz = cz_[u] - (2 * submergence_ - cz_[v]);
                const double d2 = ix * ix + iy * iy + iz * iz;
                const double image = area_[v] / (4 * std::numbers::pi * d2 * std::sqrt(d2));
                const cplx radial = w.r > 0 ? w.f * w.radial / w.r : cplx(0.0);
                const auto strength = sigma.row(j);
                out[0].row(i) += (radial * w.dx + image * ix) * strength;
                out[1].row(i) += (radial * w.dy + image * iy) * strength;
                out[2].row(i) += (w.f * w.vertical + image * iz) * strength;
            }
        }
    };
    in_two_halves(n / 2, n, rows);
    return out;
}

} // namespace undertow::waves
