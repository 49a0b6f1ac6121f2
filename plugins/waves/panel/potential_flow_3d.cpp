#include "undertow/waves/potential_flow_3d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <thread>

#include <Eigen/Dense>

#include "panel/panel_patches.hpp"
#include "panel/source_triangle.hpp"

namespace undertow::waves {

namespace {

// A patch farther than this many of its radii from a point acts as one
// source at its centroid: about its area centroid the patch has no dipole
// moment, so the error falls like (radius / distance)².
constexpr double kFarRadii = 4.0;
constexpr size_t kFacesPerPanel = 4;

// The normal velocity at each collocation point per unit source strength of
// each patch (K: row i, column j, with the jump ½ on the diagonal). Column
// by column, so that the column-major matrix is written in order, and the
// columns split between two threads: each entry is computed the same way on
// any count.
Eigen::MatrixXd normal_velocity_influence(const TriangleMesh &mesh,
                                          const std::vector<Patch> &patches) {
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    Eigen::MatrixXd k(n, n);
    auto columns = [&](Eigen::Index j0, Eigen::Index j1) {
        for (Eigen::Index j = j0; j < j1; ++j) {
            const Patch &pj = patches[static_cast<size_t>(j)];
            const double far = kFarRadii * pj.radius, a = pj.area / (4.0 * std::numbers::pi);
            double *normal = k.col(j).data();
            for (Eigen::Index i = 0; i < n; ++i) {
                const Patch &pi = patches[static_cast<size_t>(i)];
                const Eigen::Vector3d r = pi.collocation - pj.centroid;
                const double d2 = r.squaredNorm();
                if (i != j && d2 > far * far) {
                    const double d = std::sqrt(d2);
                    normal[i] = a * pi.normal.dot(r) / (d2 * d);
                    continue;
                }
                Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
                for (int f : pj.faces) {
                    const auto &t = mesh.faces[static_cast<size_t>(f)];
                    velocity += source_triangle(mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                mesh.vertices[t[2]], pi.collocation,
                                                f == pi.collocation_face)
                                    .velocity;
                }
                normal[i] = pi.normal.dot(velocity) + (i == j ? 0.5 : 0.0);
            }
        }
    };
    const Eigen::Index half = n / 2;
    std::thread other(columns, half, n);
    columns(0, half);
    other.join();
    return k;
}

// The potentials of the solved sources at the centroid of every face, summed
// face by face into each patch's ∫ φ_j n dS and ∫ φ_j (r × n) dS. A patch's
// potential varies across it, and its normal too (four faces of a 72-around
// hull span 20° of its circumference): the one value at its collocation face
// puts the REMUS hull's A35 at 0.288 kg m at 3000 patches and 0.287 at
// 3924, where this sum gives 0.276 and 0.265 and the solve with every face
// its own panel 0.267 (docs/waves.md). Targets split between two threads;
// each sum runs in one order on any count.
struct PatchFluxes {
    std::vector<Eigen::Matrix<double, 3, 6>> force, moment;
};

PatchFluxes potential_fluxes(const TriangleMesh &mesh, const std::vector<Patch> &patches,
                             const Eigen::MatrixXd &strength) {
    const size_t n = patches.size();
    std::vector<Vector6d> sigma(n);
    for (size_t j = 0; j < n; ++j)
        sigma[j] = strength.row(static_cast<Eigen::Index>(j)).transpose();
    PatchFluxes out{std::vector<Eigen::Matrix<double, 3, 6>>(n),
                    std::vector<Eigen::Matrix<double, 3, 6>>(n)};
    auto targets = [&](size_t i0, size_t i1) {
        for (size_t i = i0; i < i1; ++i) {
            out.force[i].setZero();
            out.moment[i].setZero();
            for (int f : patches[i].faces) {
                const auto &t = mesh.faces[static_cast<size_t>(f)];
                const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                                      &c = mesh.vertices[t[2]];
                const Eigen::Vector3d x = (a + b + c) / 3.0,
                                      area_normal = 0.5 * (b - a).cross(c - a);
                Vector6d phi = Vector6d::Zero();
                for (size_t j = 0; j < n; ++j) {
                    const Patch &pj = patches[j];
                    const double far = kFarRadii * pj.radius;
                    const double d2 = (x - pj.centroid).squaredNorm();
                    double s = 0;
                    if (d2 > far * far) {
                        s = -pj.area / (4.0 * std::numbers::pi * std::sqrt(d2));
                    } else {
                        for (int g : pj.faces) {
                            const auto &u = mesh.faces[static_cast<size_t>(g)];
                            s += source_triangle(mesh.vertices[u[0]], mesh.vertices[u[1]],
                                                 mesh.vertices[u[2]], x, g == f)
                                     .potential;
                        }
                    }
                    phi += s * sigma[j];
                }
                out.force[i] += area_normal * phi.transpose();
                out.moment[i] += x.cross(area_normal) * phi.transpose();
            }
        }
    };
    std::thread other(targets, n / 2, n);
    targets(0, n / 2);
    other.join();
    return out;
}

// a v for a dense column-major a and a few columns v, reading a once: rows in
// blocks small enough for their part of the product to stay in the first-level
// cache while a's columns stream past, the blocks split between two threads.
// (A general matrix product first copies a into its own blocked layout,
// which for one pass over a costs about as much as the pass.) Each entry sums
// over a's columns in order, so the bits do not depend on the thread count.
Eigen::MatrixXd stream_product(const Eigen::MatrixXd &a, const Eigen::MatrixXd &v) {
    const Eigen::Index n = a.rows(), m = v.cols();
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, m);
    constexpr Eigen::Index kBlock = 512;
    auto rows = [&](Eigen::Index b0, Eigen::Index b1) {
        for (Eigen::Index i0 = b0 * kBlock; i0 < std::min(n, b1 * kBlock); i0 += kBlock) {
            const Eigen::Index len = std::min(kBlock, n - i0);
            for (Eigen::Index j = 0; j < a.cols(); ++j) {
                const auto column = a.col(j).segment(i0, len);
                for (Eigen::Index c = 0; c < m; ++c) w.col(c).segment(i0, len) += v(j, c) * column;
            }
        }
    };
    const Eigen::Index blocks = (n + kBlock - 1) / kBlock, half = blocks / 2;
    std::thread other(rows, half, blocks);
    rows(0, half);
    other.join();
    return w;
}

// GMRES for the six right-hand sides at once, in lockstep, so that each
// iteration reads the dense matrix once for all six (a matrix-vector product
// of 3000 panels is bound by memory, not arithmetic). The exterior Neumann
// problem is a second-kind equation whose eigenvalues cluster about ½: a few
// tens of iterations reach 1e-10, where a dense factorisation of 3000 panels
// would take seconds.
struct GmresResult {
    Eigen::MatrixXd x;
    int iterations = 0;
    double residual = 0; // the largest of the columns', relative
};

GmresResult gmres(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b, double tolerance,
                  int max_iterations) {
    const Eigen::Index n = b.rows(), m = b.cols();
    GmresResult out{Eigen::MatrixXd::Zero(n, m), 0, 0};
    const int depth = static_cast<int>(std::min<Eigen::Index>(max_iterations, n));
    std::vector<Eigen::MatrixXd> basis; // basis[k]: column c is the k-th vector of system c
    basis.reserve(static_cast<size_t>(depth) + 1);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(depth) + 1, depth * m);
    Eigen::MatrixXd cs = Eigen::MatrixXd::Zero(depth, m), sn = Eigen::MatrixXd::Zero(depth, m);
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(depth) + 1, m);
    Eigen::VectorXd b_norm = b.colwise().norm().transpose();
    std::vector<int> steps(static_cast<size_t>(m), 0); // Krylov dimension reached per system
    std::vector<bool> done(static_cast<size_t>(m), false);
    Eigen::MatrixXd v0(n, m);
    for (Eigen::Index c = 0; c < m; ++c) {
        done[static_cast<size_t>(c)] = !(b_norm(c) > 0);
        v0.col(c) = done[static_cast<size_t>(c)] ? Eigen::VectorXd::Zero(n)
                                                 : Eigen::VectorXd(b.col(c) / b_norm(c));
        g(0, c) = b_norm(c);
    }
    basis.push_back(std::move(v0));
    for (int k = 0; k < depth; ++k) {
        if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) break;
        Eigen::MatrixXd w = stream_product(a, basis[static_cast<size_t>(k)]);
        ++out.iterations;
        for (Eigen::Index c = 0; c < m; ++c) {
            if (done[static_cast<size_t>(c)]) {
                w.col(c).setZero();
                continue;
            }
            auto hc = h.col(k * m + c);
            for (int i = 0; i <= k; ++i) {
                hc(i) = w.col(c).dot(basis[static_cast<size_t>(i)].col(c));
                w.col(c) -= hc(i) * basis[static_cast<size_t>(i)].col(c);
            }
            hc(k + 1) = w.col(c).norm();
            if (hc(k + 1) > 0) w.col(c) /= hc(k + 1);
            for (int i = 0; i < k; ++i) {
                const double t = cs(i, c) * hc(i) + sn(i, c) * hc(i + 1);
                hc(i + 1) = -sn(i, c) * hc(i) + cs(i, c) * hc(i + 1);
                hc(i) = t;
            }
            const double rho = std::hypot(hc(k), hc(k + 1));
            cs(k, c) = hc(k) / rho;
            sn(k, c) = hc(k + 1) / rho;
            hc(k) = rho;
            hc(k + 1) = 0;
            g(k + 1, c) = -sn(k, c) * g(k, c);
            g(k, c) = cs(k, c) * g(k, c);
            steps[static_cast<size_t>(c)] = k + 1;
            if (std::fabs(g(k + 1, c)) < tolerance * b_norm(c)) done[static_cast<size_t>(c)] = true;
        }
        basis.push_back(std::move(w));
    }
    for (Eigen::Index c = 0; c < m; ++c) {
        const int kc = steps[static_cast<size_t>(c)];
        if (kc == 0) continue;
        Eigen::MatrixXd r(kc, kc);
        for (int j = 0; j < kc; ++j) r.col(j) = h.col(j * m + c).head(kc);
        const Eigen::VectorXd y = r.triangularView<Eigen::Upper>().solve(g.col(c).head(kc));
        for (int j = 0; j < kc; ++j) out.x.col(c) += y(j) * basis[static_cast<size_t>(j)].col(c);
        if (b_norm(c) > 0)
            out.residual = std::max(out.residual, (b.col(c) - a * out.x.col(c)).norm() / b_norm(c));
    }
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

PotentialFlow3d::PotentialFlow3d(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                                 double density, size_t max_panels) {
    std::vector<int> faces;
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        if (f >= skip_face.size() || !skip_face[f]) faces.push_back(static_cast<int>(f));
    report_.faces = mesh.faces.size();
    report_.faces_inside = mesh.faces.size() - faces.size();
    // A panel of several faces carries the mesh's own curvature into its
    // near field; a panel of one flat face does not, and the error of flat
    // panels on a curved body falls only like their size (the sphere's
    // added mass: 1.1-1.6 % high with one face per panel, 0.2-0.6 % with
    // four to eight). Coarse meshes keep one face per panel up to 500.
    const size_t wanted =
        std::max(faces.size() / kFacesPerPanel, std::min<size_t>(faces.size(), 500));
    const std::vector<Patch> patches = group_patches(mesh, faces, std::min(wanted, max_panels));
    report_.panels = patches.size();
    if (patches.empty()) return;

    const Eigen::MatrixXd k = normal_velocity_influence(mesh, patches);
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    Eigen::MatrixXd rhs(n, 6);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Patch &p = patches[static_cast<size_t>(i)];
        rhs.row(i) << p.area_normal.transpose() / p.area, p.area_moment.transpose() / p.area;
    }
    const GmresResult s = gmres(k, rhs, 1e-10, 400);
    report_.iterations = s.iterations;
    report_.residual = s.residual;
    const PatchFluxes flux = potential_fluxes(mesh, patches, s.x);

    panels_.resize(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        FlowPanel &out = panels_[i];
        out.point = p.centroid;
        out.area_normal = p.area_normal;
        out.area_moment = p.area_moment;
        out.potential_flux = flux.force[i];
        // A_ij = -ρ ∫ φ_j n_i dS: the load in mode i per acceleration of mode j.
        added_mass_.topRows<3>() -= density * flux.force[i];
        added_mass_.bottomRows<3>() -= density * flux.moment[i];
    }
    const double size = added_mass_.norm();
    report_.asymmetry = size > 0 ? (added_mass_ - added_mass_.transpose()).norm() / size : 0;
    added_mass_ = 0.5 * (added_mass_ + added_mass_.transpose()).eval();
    report_.port_starboard = mirror_symmetric_vertices(mesh);
    if (report_.port_starboard) added_mass_ = mirror_symmetric(added_mass_);
}

} // namespace undertow::waves
