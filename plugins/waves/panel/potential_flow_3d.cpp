#include "undertow/waves/potential_flow_3d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <Eigen/Dense>

#include "panel/gmres.hpp"
#include "panel/panel_patches.hpp"
#include "panel/panel_refinement.hpp"
#include "panel/patch_influence.hpp"
#include "panel/two_halves.hpp"

namespace undertow::waves {

namespace {

// The potentials of the solved sources at each patch's samples (its faces'
// centroids, or up to PatchTree::kSamples clusters of its faces), summed into
// each patch's ∫ φ_j n dS and ∫ φ_j (r × n) dS. A patch's potential varies
// across it, and its normal too (four faces of a 72-around hull span 20° of
// its circumference): the one value at its collocation face puts the REMUS
// hull's A35 at 0.288 kg m at 3000 patches and 0.287 at 3924, where the sum
// over its faces gives 0.276 and 0.265 and the solve with every face its own
// panel 0.267 (docs/waves.md). Targets split between two threads; each sum
// runs in one order on any count.
struct PatchFluxes {
    std::vector<Eigen::Matrix<double, 3, 6>> force, moment;
};

PatchFluxes potential_fluxes(const TriangleMesh &mesh, const std::vector<Patch> &patches,
                             const Eigen::MatrixXd &strength) {
    const size_t n = patches.size();
    // The far-field test and term for every source patch in flat arrays: the
    // inner loop below runs samples × patches times.
    std::vector<double> cx(n), cy(n), cz(n), far2(n), weight(n), sigma(6 * n);
    for (size_t j = 0; j < n; ++j) {
        const Patch &p = patches[j];
        cx[j] = p.centroid.x(), cy[j] = p.centroid.y(), cz[j] = p.centroid.z();
        far2[j] = kPatchFarRadii * kPatchFarRadii * p.radius * p.radius;
        weight[j] = -p.area / (4.0 * std::numbers::pi);
        for (int c = 0; c < 6; ++c) sigma[6 * j + c] = strength(static_cast<Eigen::Index>(j), c);
    }
    PatchFluxes out{std::vector<Eigen::Matrix<double, 3, 6>>(n),
                    std::vector<Eigen::Matrix<double, 3, 6>>(n)};
    auto targets = [&](size_t i0, size_t i1) {
        for (size_t i = i0; i < i1; ++i) {
            out.force[i].setZero();
            out.moment[i].setZero();
            for (const PatchTree::Sample &at : patches[i].tree.samples()) {
                const Eigen::Vector3d &x = at.point;
                double phi[6] = {};
                for (size_t j = 0; j < n; ++j) {
                    const double dx = x.x() - cx[j], dy = x.y() - cy[j], dz = x.z() - cz[j];
                    const double d2 = dx * dx + dy * dy + dz * dz;
                    const double s =
                        d2 > far2[j]
                            ? weight[j] / std::sqrt(d2)
                            : patches[j].tree.source_at(mesh, x, at.face, std::nullopt).potential;
                    const double *sj = sigma.data() + 6 * j;
                    for (int m = 0; m < 6; ++m) phi[m] += s * sj[m];
                }
                const Eigen::Map<const Vector6d> p(phi);
                out.force[i] += at.area_normal * p.transpose();
                out.moment[i] += at.area_moment * p.transpose();
            }
        }
    };
    in_two_halves(n / 2, n, targets);
    return out;
}

// Every vertex has its mirror image in y = 0, to a millionth of the mesh's
// size (a neighbour cell is searched too, so rounding cannot split a pair).
bool mirror_symmetric_vertices(const TriangleMesh &mesh) {
    if (mesh.vertices.empty()) return false;
    const double q = 1e-6 * (mesh.max_corner() - mesh.min_corner()).norm();
    if (!(q > 0)) return false;
    std::set<std::array<long long, 3>> at;
    for (const auto &v : mesh.vertices)
        at.insert({std::llround(v.x() / q), std::llround(v.y() / q), std::llround(v.z() / q)});
    for (const auto &v : mesh.vertices) {
        const std::array<long long, 3> k = {std::llround(v.x() / q), std::llround(-v.y() / q),
                                            std::llround(v.z() / q)};
        bool found = false;
        for (long long dx = -1; dx <= 1 && !found; ++dx)
            for (long long dy = -1; dy <= 1 && !found; ++dy)
                for (long long dz = -1; dz <= 1 && !found; ++dz)
                    found = at.count({k[0] + dx, k[1] + dy, k[2] + dz}) > 0;
        if (!found) return false;
    }
    return true;
}

} // namespace

Matrix6d PotentialFlow3d::mirror_symmetric(const Matrix6d &m) {
    Matrix6d out = m;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            if (kMirrorSign[i] != kMirrorSign[j]) out(i, j) = 0;
    return out;
}

namespace {

struct PatchSolution {
    std::vector<FlowPanel> panels;
    Matrix6d added_mass = Matrix6d::Zero(); // made symmetric
    int iterations = 0;
    double residual = 0, asymmetry = 0;
};

PatchSolution solve_patches(const TriangleMesh &mesh, const std::vector<int> &faces,
                            size_t n_patches, double density) {
    PatchSolution out;
    const std::vector<Patch> patches = group_patches(mesh, faces, n_patches);
    if (patches.empty()) return out;
    const Eigen::MatrixXd k =
        rankine_patch_influence(mesh, patches, std::nullopt, false).normal_velocity;
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    Eigen::MatrixXd rhs(n, 6);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Patch &p = patches[static_cast<size_t>(i)];
        rhs.row(i) << p.area_normal.transpose() / p.area, p.area_moment.transpose() / p.area;
    }
    const GmresResult<double> s =
        gmres(rhs, 1e-10, 400, [&](const Eigen::MatrixXd &v) { return stream_product(k, v); });
    out.iterations = s.iterations;
    out.residual = s.residual;
    const PatchFluxes flux = potential_fluxes(mesh, patches, s.x);
    out.panels.resize(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        FlowPanel &f = out.panels[i];
        f.point = p.centroid;
        f.area_normal = p.area_normal;
        f.area_moment = p.area_moment;
        f.potential_flux = flux.force[i];
        // A_ij = -ρ ∫ φ_j n_i dS: the load in mode i per acceleration of mode j.
        out.added_mass.topRows<3>() -= density * flux.force[i];
        out.added_mass.bottomRows<3>() -= density * flux.moment[i];
    }
    const double size = out.added_mass.norm();
    out.asymmetry = size > 0 ? (out.added_mass - out.added_mass.transpose()).norm() / size : 0;
    out.added_mass = 0.5 * (out.added_mass + out.added_mass.transpose()).eval();
    return out;
}

} // namespace

PotentialFlow3d::PotentialFlow3d(const TriangleMesh &given, const std::vector<bool> &given_skip,
                                 double density, size_t max_panels) {
    report_.faces = given.faces.size();
    for (size_t f = 0; f < given.faces.size() && f < given_skip.size(); ++f)
        report_.faces_inside += given_skip[f] ? 1 : 0;
    report_.length = given.faces.empty() ? 0 : (given.max_corner() - given.min_corner()).norm();
    const PanelFaces pf = panel_faces(given, given_skip, max_panels);
    const TriangleMesh &mesh = pf.refined.mesh;
    const std::vector<int> &faces = pf.faces;
    report_.faces_solved = faces.size();
    report_.refinement_levels = pf.refined.levels;
    PatchSolution fine = solve_patches(mesh, faces, pf.panels, density);
    report_.panels = fine.panels.size();
    if (fine.panels.empty()) return;
    report_.iterations = fine.iterations;
    report_.residual = fine.residual;
    report_.asymmetry = fine.asymmetry;
    panels_ = std::move(fine.panels);
    added_mass_ = fine.added_mass;
    report_.port_starboard = mirror_symmetric_vertices(given);
    if (report_.port_starboard) added_mass_ = mirror_symmetric(added_mass_);
    // The same faces in half as many panels (√2 times their size): the
    // change between the two is the discretisation's measured error. (A
    // quarter as many, 24 faces each, is no longer the same method: the
    // REMUS's heave added mass is 6.5 % lower there, 1.7 % at half, where the
    // 3000 panels' is within 0.1 % of the BEM's.)
    const size_t coarse = report_.panels / 2;
    if (coarse >= 25) {
        const PatchSolution c = solve_patches(mesh, faces, coarse, density);
        report_.coarse_panels = c.panels.size();
        report_.coarse_added_mass =
            report_.port_starboard ? mirror_symmetric(c.added_mass) : c.added_mass;
    }
}

FlowConvergence PotentialFlow3d::convergence() const {
    FlowConvergence c;
    if (report_.coarse_panels == 0) return c;
    c.solved = true;
    // Flat constant panels err to first order in their size, and the coarse
    // panels are √2 times as large: A ≈ A_fine + (A_fine - A_coarse)/(√2 - 1).
    c.richardson =
        added_mass_ + (added_mass_ - report_.coarse_added_mass) / (std::numbers::sqrt2 - 1);
    double translation = 0;
    for (int j = 0; j < 3; ++j) translation = std::max(translation, std::fabs(added_mass_(j, j)));
    for (int j = 0; j < 6; ++j) {
        const double a = added_mass_(j, j);
        // A rotation's added mass a body's size makes negligible (a sphere's,
        // from its facets) is no measure of convergence.
        if (j >= 3 && !(std::fabs(a) > 1e-3 * translation * report_.length * report_.length))
            continue;
        if (!(std::fabs(a) > 0)) continue;
        const double change = std::fabs(a - report_.coarse_added_mass(j, j)) / std::fabs(a);
        if (change > c.largest_change) c.largest_change = change, c.mode = j;
    }
    return c;
}

} // namespace undertow::waves
