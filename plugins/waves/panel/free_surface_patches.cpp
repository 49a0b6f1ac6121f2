#include "panel/free_surface_patches.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "panel/gmres.hpp"
#include "panel/patch_influence.hpp"
#include "panel/two_halves.hpp"
#include "panel/wave_green_function.hpp"

namespace undertow::waves {

namespace {
using cplx = std::complex<double>;
} // namespace

FreeSurfacePatches::FreeSurfacePatches(const TriangleMesh &mesh, std::vector<Patch> patches,
                                       double submergence, double depth)
    : patches_(std::move(patches)), submergence_(submergence), depth_(depth) {
    for (const Patch &p : patches_) {
        px_.push_back(p.collocation.x()), py_.push_back(p.collocation.y());
        pz_.push_back(p.collocation.z());
        nx_.push_back(p.normal.x()), ny_.push_back(p.normal.y()), nz_.push_back(p.normal.z());
        cx_.push_back(p.centroid.x()), cy_.push_back(p.centroid.y());
        cz_.push_back(p.centroid.z()), area_.push_back(p.area);
    }
    if (patches_.empty()) return;
    Eigen::AlignedBox3d box;
    for (const Patch &p : patches_) box.extend(p.collocation), box.extend(p.centroid);
    reach_ = (box.max() - box.min()).head<2>().norm();
    z_low_ = box.min().z() - submergence_, z_high_ = box.max().z() - submergence_;
    PatchInfluence own = rankine_patch_influence(mesh, patches_, std::nullopt, true);
    PatchInfluence image = rankine_patch_influence(mesh, patches_, submergence_, true);
    rankine_k_ = std::move(own.normal_velocity), rankine_s_ = std::move(own.potential);
    // In place: at 3000 patches each of these is 72 MB.
    image.normal_velocity += rankine_k_, image.potential += rankine_s_;
    if (std::isfinite(depth_)) {
        PatchInfluence floor = rankine_patch_influence(mesh, patches_, submergence_ - depth_, true);
        floor_k_ = std::move(floor.normal_velocity), floor_s_ = std::move(floor.potential);
        image.normal_velocity += floor_k_, image.potential += floor_s_;
    }
    with_image_k_ = std::make_shared<const Eigen::MatrixXd>(std::move(image.normal_velocity));
    with_image_s_ = std::make_shared<const Eigen::MatrixXd>(std::move(image.potential));
}

FreeSurfacePatches::MatrixXc
FreeSurfacePatches::Influence::normal_velocity(const MatrixXc &sigma) const {
    MatrixXc out = stream_product(*real_normal_, sigma);
    if (imaginary_normal_) out += cplx(0, 1) * imaginary_normal_->times(sigma);
    return out;
}

FreeSurfacePatches::MatrixXc FreeSurfacePatches::Influence::potential(const MatrixXc &sigma) const {
    MatrixXc out = stream_product(*real_potential_, sigma);
    if (imaginary_potential_) out += cplx(0, 1) * imaginary_potential_->times(sigma);
    return out;
}

std::array<Eigen::Index, 2> FreeSurfacePatches::Influence::imaginary_rank() const {
    return {imaginary_normal_ ? imaginary_normal_->rank() : 0,
            imaginary_potential_ ? imaginary_potential_->rank() : 0};
}

FreeSurfacePatches::Influence FreeSurfacePatches::unbounded_influence() const {
    Influence out;
    // Views of this object's matrices, not copies: the influence lives no
    // longer than the patches it was made from.
    out.real_normal_ = std::shared_ptr<const Eigen::MatrixXd>(std::shared_ptr<void>(), &rankine_k_);
    out.real_potential_ =
        std::shared_ptr<const Eigen::MatrixXd>(std::shared_ptr<void>(), &rankine_s_);
    return out;
}

// The wave part of the Green function between a point and patch j's
// centroid at wave number k (finite, positive in deep water): its potential
// per unit strength, and its gradient in the point per unit f (the patch's
// strength factor), radial along the horizontal from the source and vertical.
FreeSurfacePatches::WavePart
FreeSurfacePatches::wave_part(double k, double x, double y, double z, size_t j, Parts parts,
                              const FiniteDepthGreenFunction *finite) const {
    constexpr double pi = std::numbers::pi;
    WavePart out;
    out.dx = x - cx_[j], out.dy = y - cy_[j];
    out.r = std::sqrt(out.dx * out.dx + out.dy * out.dy); // a body's size: no overflow
    if (finite) {
        const double zp = z - submergence_, zs = cz_[j] - submergence_;
        const FiniteDepthValue g = parts == Parts::imaginary
                                       ? finite->waves(out.r, zp, zs)
                                       : (*finite)(out.r, zp, zs, parts == Parts::both);
        out.f = -area_[j] / (4 * pi);
        out.potential = out.f * cplx(g.real, g.imag);
        out.radial = cplx(g.real_r, g.imag_r);
        out.vertical = cplx(g.real_z, g.imag_z);
        return out;
    }
    const double p = k * (2 * submergence_ - z - cz_[j]);
    const WaveTerm w = parts != Parts::real ? deep_water_wave_term(k * out.r, p)
                                            : deep_water_principal_value(k * out.r, p);
    // -(1/4π) 2k × area: the wave part of the patch as one source.
    out.f = -k * area_[j] / (2 * pi);
    out.potential = out.f * cplx(w.l, -pi * w.j0);
    // ∇ in the point: ∂/∂R = k ∂_X, ∂/∂z = -k ∂_p.
    out.radial = k * cplx(w.l_x, -pi * w.j0_x);
    out.vertical = -k * cplx(w.l_p, -pi * w.j0_p);
    return out;
}

namespace {

// `recycled`'s matrix when it alone holds one of the right size, else a new
// one; either way to be overwritten whole.
std::shared_ptr<Eigen::MatrixXd> reuse(std::shared_ptr<const Eigen::MatrixXd> &&recycled,
                                       const std::shared_ptr<const Eigen::MatrixXd> &shared,
                                       Eigen::Index n) {
    if (recycled && recycled != shared && recycled.use_count() == 1 && recycled->rows() == n &&
        recycled->cols() == n)
        // Made non-const by this file (below): writing it again is allowed.
        return std::const_pointer_cast<Eigen::MatrixXd>(std::move(recycled));
    return std::make_shared<Eigen::MatrixXd>(n, n);
}

} // namespace

std::optional<FiniteDepthGreenFunction> FreeSurfacePatches::finite_depth_at(double k) const {
    if (!std::isfinite(depth_) || patches_.empty()) return std::nullopt;
    return FiniteDepthGreenFunction(k, depth_, reach_, z_low_, z_high_);
}

FreeSurfacePatches::Influence FreeSurfacePatches::influence(double k, double tolerance,
                                                            Influence recycled) const {
    const Eigen::Index n = static_cast<Eigen::Index>(patches_.size());
    Influence out;
    const std::optional<FiniteDepthGreenFunction> finite = finite_depth_at(k);
    const FiniteDepthGreenFunction *fd = finite ? &*finite : nullptr;
    // k → ∞: φ = 0 on the surface, the image of the opposite sign; k → 0 and
    // every finite k: the image of the same sign, and the wave part. In deep
    // water the limits have no wave part; in finite depth every k has.
    if (std::isinf(k) && !fd) {
        std::shared_ptr<Eigen::MatrixXd> real_k =
            reuse(std::move(recycled.real_normal_), with_image_k_, n);
        std::shared_ptr<Eigen::MatrixXd> real_s =
            reuse(std::move(recycled.real_potential_), with_image_s_, n);
        *real_k = 2 * rankine_k_ - *with_image_k_;
        *real_s = 2 * rankine_s_ - *with_image_s_;
        out.real_normal_ = std::move(real_k), out.real_potential_ = std::move(real_s);
        return out;
    }

    out.real_normal_ = with_image_k_, out.real_potential_ = with_image_s_;
    if (!(k > 0 || fd) || n == 0) return out;
    auto normal = [&](Eigen::Index i, Eigen::Index j) {
        const size_t u = static_cast<size_t>(i);
        const WavePart w =
            wave_part(k, px_[u], py_[u], pz_[u], static_cast<size_t>(j), Parts::imaginary, fd);
        const double along = w.r > 0 ? (nx_[u] * w.dx + ny_[u] * w.dy) / w.r : 0.0;
        return w.f * (w.radial * along + w.vertical * nz_[u]);
    };
    auto potential = [&](Eigen::Index i, Eigen::Index j) {
        const size_t u = static_cast<size_t>(i);
        return wave_part(k, px_[u], py_[u], pz_[u], static_cast<size_t>(j), Parts::imaginary, fd)
            .potential;
    };
    // The real parts whole, column by column on two threads, each entry
    // written once. In finite depth at k → ∞ the Rankine part is the source
    // and its floor image less its surface image.
    std::shared_ptr<Eigen::MatrixXd> real_k =
        reuse(std::move(recycled.real_normal_), with_image_k_, n);
    std::shared_ptr<Eigen::MatrixXd> real_s =
        reuse(std::move(recycled.real_potential_), with_image_s_, n);
    const bool opposite = std::isinf(k);
    in_two_halves(n / 2, n, [&](Eigen::Index j0, Eigen::Index j1) {
        for (Eigen::Index j = j0; j < j1; ++j) {
            double *kcol = real_k->col(j).data(), *scol = real_s->col(j).data();
            const double *kbase = with_image_k_->col(j).data(),
                         *sbase = with_image_s_->col(j).data();
            const double *kown = rankine_k_.col(j).data(), *sown = rankine_s_.col(j).data();
            const double *kfloor = opposite ? floor_k_.col(j).data() : nullptr,
                         *sfloor = opposite ? floor_s_.col(j).data() : nullptr;
            for (Eigen::Index i = 0; i < n; ++i) {
                const size_t u = static_cast<size_t>(i);
                const WavePart w =
                    wave_part(k, px_[u], py_[u], pz_[u], static_cast<size_t>(j), Parts::real, fd);
                if (opposite) {
                    const double kb = 2 * (kown[i] + kfloor[i]) - kbase[i],
                                 sb = 2 * (sown[i] + sfloor[i]) - sbase[i];
                    const double along = w.r > 0 ? (nx_[u] * w.dx + ny_[u] * w.dy) / w.r : 0.0;
                    scol[i] = sb + w.potential.real();
                    kcol[i] = kb + (w.f * (w.radial * along + w.vertical * nz_[u])).real();
                    continue;
                }
                const double along = w.r > 0 ? (nx_[u] * w.dx + ny_[u] * w.dy) / w.r : 0.0;
                scol[i] = sbase[i] + w.potential.real();
                kcol[i] = kbase[i] + (w.f * (w.radial * along + w.vertical * nz_[u])).real();
            }
        }
    });
    out.real_normal_ = std::move(real_k), out.real_potential_ = std::move(real_s);
    // The limits radiate no waves.
    if (!(k > 0 && std::isfinite(k))) return out;
    // The imaginary parts from their rows and columns, the two on their own
    // threads: each is built the same way on either, whatever the count.
    auto imaginary = [&](auto entry) {
        auto row = [&](Eigen::Index i) {
            Eigen::VectorXd r(n);
            for (Eigen::Index j = 0; j < n; ++j) r(j) = entry(i, j).imag();
            return r;
        };
        auto column = [&](Eigen::Index j) {
            Eigen::VectorXd c(n);
            for (Eigen::Index i = 0; i < n; ++i) c(i) = entry(i, j).imag();
            return c;
        };
        // A tolerance of 0 never converges: the matrix whole, from its rows.
        return LowRankMatrix::approximate(n, n, row, column, tolerance, tolerance > 0 ? n / 8 : 0);
    };
    in_two_halves(1, 2, [&](int first, int) {
        if (first == 0)
            out.imaginary_normal_ = imaginary(normal);
        else
            out.imaginary_potential_ = imaginary(potential);
    });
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
