#include "undertow/waves/mean_wave_load.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "panel/free_surface_patches.hpp"
#include "panel/gmres.hpp"
#include "panel/panel_refinement.hpp"
#include "panel/surface_gradient.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/phasor_cross.hpp"

namespace undertow::waves {

namespace {

using cplx = std::complex<double>;
using MatrixXc = Eigen::MatrixXcd;

// The incident flow at the given points (body frame) for each heading: x, y
// and z (points × headings each).
std::array<MatrixXc, 3> incident_flow(const RegularWave &wave, const std::vector<double> &headings,
                                      const std::vector<Eigen::Vector3d> &points,
                                      double submergence) {
    const Eigen::Index n = static_cast<Eigen::Index>(points.size());
    const Eigen::Index m = static_cast<Eigen::Index>(headings.size());
    std::array<MatrixXc, 3> out;
    for (MatrixXc &v : out) v.resize(n, m);
    for (Eigen::Index c = 0; c < m; ++c)
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Vector3d &x = points[static_cast<size_t>(i)];
            const double z = std::clamp(x.z() - submergence, -wave.depth, 0.0);
            const auto v =
                incident_velocity(wave, headings[static_cast<size_t>(c)], x.x(), x.y(), z);
            for (size_t d = 0; d < 3; ++d) out[d](i, c) = v[d];
        }
    return out;
}

} // namespace

struct MeanWaveLoad::Scattering {
    double k = 0;
    RegularWave wave{};
    MatrixXc sigma;     // source strength per patch and heading, m/s per m of amplitude
    MatrixXc corrected; // the same less its area-weighted mean per heading (below)
    FreeSurfacePatches::Influence influence; // its potential: at the collocation points
    MatrixXc radiation;                      // per patch and mode, per unit velocity (when asked)
};

struct MeanWaveLoad::FreeSolution {
    std::vector<Vector6d> load;
    std::vector<Eigen::Matrix<cplx, 6, 1>> motion;
};

MeanWaveLoad::~MeanWaveLoad() = default;

MeanWaveLoad::MeanWaveLoad(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                           const Water &water, double submergence, size_t max_panels,
                           bool free_surface, bool port_starboard)
    : water_(water), submergence_(submergence), port_starboard_(port_starboard) {
    // The hull's volume and centre of buoyancy over the faces that bound it
    // (tetrahedra from the origin: the divergence theorem on flat faces).
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        if (f < skip_face.size() && skip_face[f]) continue;
        const auto &[i, j, l] = mesh.faces[f];
        const Eigen::Vector3d &a = mesh.vertices[static_cast<size_t>(i)],
                              &b = mesh.vertices[static_cast<size_t>(j)],
                              &c = mesh.vertices[static_cast<size_t>(l)];
        const double v = a.dot(b.cross(c)) / 6;
        volume_ += v;
        moment += v * (a + b + c) / 4;
    }
    if (volume_ > 0) buoyancy_centre_ = moment / volume_;
    const PanelFaces pf = panel_faces(mesh, skip_face, max_panels);
    std::vector<Patch> grouped = group_patches(pf.refined.mesh, pf.faces, pf.panels);
    report_.panels = grouped.size();
    report_.free_surface = free_surface && !std::isfinite(water.depth);
    patches_ = std::make_unique<const FreeSurfacePatches>(pf.refined.mesh, std::move(grouped),
                                                          submergence);
}

MeanLoadReport MeanWaveLoad::report() const {
    std::lock_guard lock(mutex_);
    return report_;
}

MeanWaveLoad::Scattering MeanWaveLoad::scatter(double omega, const std::vector<double> &headings,
                                               bool radiation) const {
    const std::vector<Patch> &patches = patches_->patches();
    const Eigen::Index n = static_cast<Eigen::Index>(patches.size());
    Scattering s;
    s.k = wave_number(omega, water_.depth, water_.gravity);
    s.wave = RegularWave{1.0, omega, 0.0, water_.depth, 0.0, water_.gravity, s.k};
    // The Green function: the free surface's at k in deep water; in finite
    // depth the Rankine part alone (the unbounded fluid).
    FreeSurfacePatches::Influence influence =
        report_.free_surface ? patches_->influence(s.k) : patches_->unbounded_influence();
    // The strengths that cancel the incident flow's normal part at the
    // collocation points: ∂Φ_D/∂n = -∂Φ_I/∂n.
    std::vector<Eigen::Vector3d> points;
    for (const Patch &p : patches) points.push_back(p.collocation);
    const auto incident = incident_flow(s.wave, headings, points, submergence_);
    // And, when asked, the radiation sources of the six modes' unit
    // velocities, ∂φ_j/∂n = n_j, (r × n)_j, in the same solve.
    const Eigen::Index m = static_cast<Eigen::Index>(headings.size());
    MatrixXc rhs(n, m + (radiation ? 6 : 0));
    for (Eigen::Index i = 0; i < n; ++i) {
        const Patch &p = patches[static_cast<size_t>(i)];
        const Eigen::Vector3d &nn = p.normal;
        rhs.row(i).head(m) = -(nn.x() * incident[0].row(i) + nn.y() * incident[1].row(i) +
                               nn.z() * incident[2].row(i));
        if (radiation)
            for (int j = 0; j < 3; ++j) {
                rhs(i, m + j) = p.area_normal[j] / p.area;
                rhs(i, m + 3 + j) = p.area_moment[j] / p.area;
            }
    }
    const GmresResult<cplx> g =
        gmres(rhs, 1e-10, 400, [&](const MatrixXc &v) { return influence.normal_velocity(v); });
    {
        std::lock_guard lock(mutex_);
        report_.iterations = std::max(report_.iterations, g.iterations);
        report_.residual = std::max(report_.residual, g.residual);
    }
    s.sigma = g.x.leftCols(m);
    if (radiation) s.radiation = g.x.rightCols(6);
    s.influence = std::move(influence);
    s.corrected = without_net_source(s.sigma);
    return s;
}

MatrixXc MeanWaveLoad::without_net_source(const MatrixXc &sigma) const {
    // A closed rigid body sends out no net flow (held, ∫ ∂Φ_D/∂n dS = -∫
    // ∂Φ_I/∂n dS = 0; moving, ∫ V·n dS = 0); the patches' sum is not quite
    // zero, and that residue in the incident flow, whose size does not shrink
    // with k as the mean load does, is taken out, spread over the hull by area.
    const std::vector<Patch> &patches = patches_->patches();
    double total_area = 0;
    for (const Patch &p : patches) total_area += p.area;
    Eigen::RowVectorXcd net = Eigen::RowVectorXcd::Zero(sigma.cols());
    for (size_t i = 0; i < patches.size(); ++i)
        net += patches[i].area * sigma.row(static_cast<Eigen::Index>(i));
    return sigma.rowwise() - net / total_area;
}

template <class Load>
std::vector<Vector6d> MeanWaveLoad::symmetric(const std::vector<double> &headings,
                                              Load load) const {
    if (!port_starboard_) return load(headings);
    std::vector<double> both = headings;
    for (double b : headings) both.push_back(-b);
    const std::vector<Vector6d> r = load(both);
    std::vector<Vector6d> out(headings.size());
    const Vector6d sign = (Vector6d() << 1, -1, 1, -1, 1, -1).finished();
    for (size_t i = 0; i < headings.size(); ++i)
        out[i] = 0.5 * (r[i] + sign.cwiseProduct(r[i + headings.size()]));
    return out;
}

std::vector<Vector6d> MeanWaveLoad::held(double omega, const std::vector<double> &headings) const {
    return symmetric(headings, [&](const std::vector<double> &h) {
        if (patches_->size() == 0 || h.empty() || !(omega > 0))
            return std::vector<Vector6d>(h.size(), Vector6d::Zero());
        const Scattering s = scatter(omega, h);
        std::vector<Vector6d> out = lagally(s, h);
        // The horizontal force by the far field, where there is one: it is
        // the scattered waves' momentum, never against the waves, where the
        // near field's is a small difference of the hull's large terms (a
        // sphere 1.5 m down at ka 2: -0.005 near, +0.0002 far, N/m²).
        const std::vector<FarField> far = far_field(s, h);
        if (report_.free_surface)
            for (size_t i = 0; i < h.size(); ++i) out[i][0] = far[i].fx, out[i][1] = far[i].fy;
        return out;
    });
}

std::vector<Vector6d> MeanWaveLoad::held_near_field(double omega,
                                                    const std::vector<double> &headings) const {
    return symmetric(headings, [&](const std::vector<double> &h) {
        if (patches_->size() == 0 || h.empty() || !(omega > 0))
            return std::vector<Vector6d>(h.size(), Vector6d::Zero());
        return lagally(scatter(omega, h), h);
    });
}

std::vector<Vector6d> MeanWaveLoad::held_by_pressure(double omega,
                                                     const std::vector<double> &headings) const {
    return symmetric(headings, [&](const std::vector<double> &h) { return pressure(omega, h); });
}

MeanWaveLoad::FreeSolution MeanWaveLoad::free_solution(double omega,
                                                       const std::vector<double> &headings,
                                                       const RigidBody &body, FreePath path) const {
    FreeSolution out;
    const size_t m = headings.size();
    out.load.assign(m, Vector6d::Zero());
    out.motion.assign(m, Eigen::Matrix<cplx, 6, 1>::Zero());
    if (patches_->size() == 0 || headings.empty() || !(omega > 0)) return out;
    const std::vector<Patch> &patches = patches_->patches();
    const double rho = water_.density, g = water_.gravity;
    Scattering s = scatter(omega, headings, true);
    // A_ij = -ρ Re ∫ φ_j n_i dS, B_ij = ρω Im ∫ φ_j n_i dS (e^{iωt}), and the
    // exciting load X_i = -∫ (p_I + p_D) n_i dS, p_I = ρ g C(z) e^{-ik·x} and
    // p_D = -iωρ Φ_D, on the same patches.
    const MatrixXc phi_r = s.influence.potential(s.radiation),
                   phi_d = s.influence.potential(s.sigma);
    Eigen::Matrix<cplx, 6, 6> flux = Eigen::Matrix<cplx, 6, 6>::Zero();
    Eigen::Matrix<cplx, 6, Eigen::Dynamic> exciting =
        Eigen::Matrix<cplx, 6, Eigen::Dynamic>::Zero(6, static_cast<Eigen::Index>(m));
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        Vector6d normal;
        normal << p.area_normal, p.area_moment;
        flux += normal.cast<cplx>() * phi_r.row(row);
        const Eigen::Vector3d &x = p.collocation;
        const double z = std::clamp(x.z() - submergence_, -s.wave.depth, 0.0);
        for (size_t c = 0; c < m; ++c) {
            const double cb = std::cos(headings[c]), sb = std::sin(headings[c]);
            const IncidentWaveAt a = incident_wave_at(s.wave, cb, sb, x.x(), x.y(), z);
            const cplx pressure = rho * g * a.e * a.c -
                                  cplx(0, omega * rho) * phi_d(row, static_cast<Eigen::Index>(c));
            exciting.col(static_cast<Eigen::Index>(c)) -= pressure * normal.cast<cplx>();
        }
    }
    const Matrix6d added = -rho * flux.real(), damping = rho * omega * flux.imag();
    // The rigid body about the origin, and the restoring moment of buoyancy
    // ρgV at the centre of buoyancy and gravity mg at the centre of gravity
    // turned by α: α_z (ρgV r_B - mg r_G) - α (ρgV z_B - mg z_G).
    const Eigen::Vector3d &rg = body.centre_of_gravity;
    Eigen::Matrix3d cross;
    cross << 0, -rg.z(), rg.y(), rg.z(), 0, -rg.x(), -rg.y(), rg.x(), 0;
    Matrix6d mass = Matrix6d::Zero();
    mass.topLeftCorner<3, 3>() = body.mass * Eigen::Matrix3d::Identity();
    mass.topRightCorner<3, 3>() = -body.mass * cross;
    mass.bottomLeftCorner<3, 3>() = body.mass * cross;
    mass.bottomRightCorner<3, 3>() = body.inertia - body.mass * cross * cross;
    const double weight = body.mass * g, buoyancy = rho * g * volume_;
    const Eigen::Vector3d w = buoyancy * buoyancy_centre_ - weight * rg;
    Matrix6d restoring = Matrix6d::Zero();
    restoring.bottomRightCorner<3, 3>() =
        (buoyancy * buoyancy_centre_.z() - weight * rg.z()) * Eigen::Matrix3d::Identity() -
        w * Eigen::RowVector3d::UnitZ();
    const Eigen::Matrix<cplx, 6, 6> impedance =
        (-omega * omega * (mass + added) + restoring).cast<cplx>() +
        cplx(0, omega) * damping.cast<cplx>();
    const Eigen::PartialPivLU<Eigen::Matrix<cplx, 6, 6>> lu(impedance);
    const Eigen::Matrix<cplx, 6, Eigen::Dynamic> xi = lu.solve(exciting);
    for (size_t c = 0; c < m; ++c) out.motion[c] = xi.col(static_cast<Eigen::Index>(c));
    // The total flow's sources: the scattering ones and the radiation ones
    // at the body's velocity iωξ.
    s.sigma += s.radiation * (cplx(0, omega) * xi);
    s.corrected = without_net_source(s.sigma);
    if (path == FreePath::pressure) {
        out.load = free_pressure(s, headings, xi);
        return out;
    }
    out.load = lagally(s, headings);
    if (path == FreePath::far_field && report_.free_surface) {
        const std::vector<FarField> momentum = far_field(s, headings);
        for (size_t c = 0; c < m; ++c)
            out.load[c][0] = momentum[c].fx, out.load[c][1] = momentum[c].fy;
    }
    return out;
}

std::vector<Vector6d> MeanWaveLoad::free(double omega, const std::vector<double> &headings,
                                         const RigidBody &body) const {
    // A hull that is its own mirror image carries a body that need not be
    // (the centre of gravity off the middle, beyond rounding).
    if (std::fabs(body.centre_of_gravity.y()) > 1e-9)
        return free_solution(omega, headings, body).load;
    return symmetric(
        headings, [&](const std::vector<double> &h) { return free_solution(omega, h, body).load; });
}

std::vector<Vector6d> MeanWaveLoad::free_near_field(double omega,
                                                    const std::vector<double> &headings,
                                                    const RigidBody &body) const {
    if (std::fabs(body.centre_of_gravity.y()) > 1e-9)
        return free_solution(omega, headings, body, FreePath::near_field).load;
    return symmetric(headings, [&](const std::vector<double> &h) {
        return free_solution(omega, h, body, FreePath::near_field).load;
    });
}

std::vector<Vector6d> MeanWaveLoad::free_by_pressure(double omega,
                                                     const std::vector<double> &headings,
                                                     const RigidBody &body) const {
    return free_solution(omega, headings, body, FreePath::pressure).load;
}

std::vector<Vector6d> MeanWaveLoad::free_pressure(const Scattering &s,
                                                  const std::vector<double> &headings,
                                                  const Eigen::MatrixXcd &xi) const {
    // In the body's axes the hull's normals stay as they are, and the
    // pressure at a hull point y that has moved by X = ξ + α × y is p(y) +
    // X·∇p: the mean load is −∫ [p̄₂ + mean(X·∇p₁)] n dS, p₂ = −½ρ|∇Φ|² and
    // ∇p₁ = −iωρ∇Φ for the total flow, whose normal part on the hull is the
    // hull's own velocity iωX·n (buoyancy's share, −ρg X₂_z, the host's).
    std::vector<Vector6d> out(headings.size(), Vector6d::Zero());
    const std::vector<Patch> &patches = patches_->patches();
    std::vector<Eigen::Vector3d> points;
    for (const Patch &p : patches) points.push_back(p.collocation);
    const SurfaceGradient gradient(patches);
    const std::array<MatrixXc, 3> fitted = gradient(s.influence.potential(s.sigma));
    const auto incident = incident_flow(s.wave, headings, points, submergence_);
    const double rho = water_.density, omega = s.wave.omega;
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (size_t c = 0; c < headings.size(); ++c) {
            const Eigen::Index col = static_cast<Eigen::Index>(c);
            const Eigen::Vector3cd ui(incident[0](row, col), incident[1](row, col),
                                      incident[2](row, col));
            const Eigen::Vector3cd shift = xi.col(col).head<3>(), turn = xi.col(col).tail<3>();
            const Eigen::Vector3cd moved = shift + phasor_cross(turn, p.collocation.cast<cplx>());
            const Eigen::Vector3cd n = p.normal.cast<cplx>();
            Eigen::Vector3cd u(fitted[0](row, col), fitted[1](row, col), fitted[2](row, col));
            u += ui - n * n.dot(ui);                  // tangential: fitted and incident
            u += n * (cplx(0, omega) * n.dot(moved)); // the hull's own
            const double quadratic = 0.25 * rho * u.squaredNorm();
            const double motion = -0.5 * std::real(cplx(0, omega * rho) * u.dot(moved));
            out[c].head<3>() += (quadratic + motion) * p.area_normal;
            out[c].tail<3>() += (quadratic + motion) * p.area_moment;
        }
    }
    return out;
}

std::vector<Eigen::Matrix<cplx, 6, 1>>
MeanWaveLoad::free_motion(double omega, const std::vector<double> &headings,
                          const RigidBody &body) const {
    return free_solution(omega, headings, body).motion;
}

std::vector<Vector6d> MeanWaveLoad::lagally(const Scattering &s,
                                            const std::vector<double> &headings) const {
    std::vector<Vector6d> out(headings.size(), Vector6d::Zero());
    const std::vector<Patch> &patches = patches_->patches();
    // Lagally's theorem: the force on sources m_j in a flow is -ρ Σ m_j u_j,
    // u_j the velocity at source j from everything but the body's own
    // Rankine sources, whose pull on one another cancels in pairs (so does
    // their moment, -ρ Σ x_j × m_j u_j); the mean of the product of two
    // amplitudes is half the real part of one times the other's conjugate.
    std::vector<Eigen::Vector3d> sources;
    for (const Patch &p : patches) sources.push_back(p.centroid);
    std::array<MatrixXc, 3> u = incident_flow(s.wave, headings, sources, submergence_);
    if (report_.free_surface) {
        const auto surface = patches_->surface_velocity_at_sources(s.k, s.corrected);
        for (size_t d = 0; d < 3; ++d) u[d] += surface[d];
    }
    const double half_rho = 0.5 * water_.density;
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (size_t c = 0; c < headings.size(); ++c) {
            const Eigen::Index col = static_cast<Eigen::Index>(c);
            const cplx m = s.corrected(row, col) * p.area;
            const Eigen::Vector3d f(std::real(m * std::conj(u[0](row, col))),
                                    std::real(m * std::conj(u[1](row, col))),
                                    std::real(m * std::conj(u[2](row, col))));
            out[c].head<3>() -= half_rho * f;
            out[c].tail<3>() -= half_rho * p.centroid.cross(f);
        }
    }
    return out;
}

std::vector<MeanWaveLoad::FarField>
MeanWaveLoad::far_field(double omega, const std::vector<double> &headings) const {
    if (!report_.free_surface || patches_->size() == 0 || headings.empty() || !(omega > 0))
        return std::vector<FarField>(headings.size());
    return far_field(scatter(omega, headings), headings);
}

std::vector<MeanWaveLoad::FarField>
MeanWaveLoad::far_field(const Scattering &s, const std::vector<double> &headings) const {
    std::vector<FarField> out(headings.size());
    if (!report_.free_surface) return out;
    const std::vector<Patch> &patches = patches_->patches();
    const double k = s.k, omega = s.wave.omega, pi = std::numbers::pi;
    // The far field per unit amplitude, φ_s ~ a(θ) e^{kz} e^{-ikR} / √(kR) with
    // a = (ik/2) √(2/π) e^{iπ/4} H(θ) (the wave part's -(k/2π)(L - iπ e^{-p}J₀)
    // tends to (ik/2) e^{-p} H₀⁽²⁾(kR)); the incident φ_I = b e^{kz}
    // e^{-ik(x cos β + y sin β)}, b = ig/ω. Momentum through a far cylinder
    // and the surface gives F̄ = (ρ/4) ∫ |a|² (e_β - e_θ) dθ once energy
    // conservation, ∫ |a|² dθ = -2√(2π) Re{b a*(β) e^{iπ/4}}, is used.
    constexpr int kAngles = 720;
    const cplx factor = cplx(0, 0.5 * k) * std::sqrt(2 / pi) * std::polar(1.0, pi / 4);
    const cplx b(0, water_.gravity / omega);
    for (size_t c = 0; c < headings.size(); ++c) {
        const Eigen::Index col = static_cast<Eigen::Index>(c);
        auto amplitude = [&](double theta) {
            cplx h = 0;
            const double ct = std::cos(theta), st = std::sin(theta);
            for (size_t j = 0; j < patches.size(); ++j) {
                const Patch &p = patches[j];
                const cplx m = s.corrected(static_cast<Eigen::Index>(j), col) * p.area;
                const double zeta = p.centroid.z() - submergence_;
                h += m * std::exp(k * zeta) *
                     std::polar(1.0, k * (p.centroid.x() * ct + p.centroid.y() * st));
            }
            return factor * h;
        };
        const double beta = headings[c];
        double power = 0, fx = 0, fy = 0;
        for (int i = 0; i < kAngles; ++i) {
            const double theta = 2 * pi * i / kAngles;
            const double a2 = std::norm(amplitude(theta)) * 2 * pi / kAngles;
            power += a2;
            fx += a2 * (std::cos(beta) - std::cos(theta));
            fy += a2 * (std::sin(beta) - std::sin(theta));
        }
        const double forward = -2 * std::sqrt(2 * pi) *
                               std::real(b * std::conj(amplitude(beta)) * std::polar(1.0, pi / 4));
        out[c].fx = 0.25 * water_.density * fx;
        out[c].fy = 0.25 * water_.density * fy;
        out[c].optical_balance = power > 0 ? (power - forward) / power : 0.0;
    }
    return out;
}

std::vector<Vector6d> MeanWaveLoad::pressure(double omega,
                                             const std::vector<double> &headings) const {
    std::vector<Vector6d> out(headings.size(), Vector6d::Zero());
    if (patches_->size() == 0 || headings.empty() || !(omega > 0)) return out;
    const std::vector<Patch> &patches = patches_->patches();
    const Scattering s = scatter(omega, headings);
    // Along the hull the scattered flow from its potential there, the
    // incident flow exact.
    std::vector<Eigen::Vector3d> points;
    for (const Patch &p : patches) points.push_back(p.collocation);
    // Fitted here, not kept: this is the check, not the load's path.
    const SurfaceGradient gradient(patches);
    std::array<MatrixXc, 3> u = gradient(s.influence.potential(s.sigma));
    const auto incident = incident_flow(s.wave, headings, points, submergence_);
    for (size_t d = 0; d < 3; ++d) u[d] += incident[d];
    const double quarter_rho = 0.25 * water_.density;
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (size_t c = 0; c < headings.size(); ++c) {
            const Eigen::Index col = static_cast<Eigen::Index>(c);
            const cplx un = p.normal.x() * u[0](row, col) + p.normal.y() * u[1](row, col) +
                            p.normal.z() * u[2](row, col);
            // |∇Φ|² of the tangential flow: the fit has no normal part, and
            // the incident flow's is what the scattered flow cancels.
            const double speed2 = std::norm(u[0](row, col)) + std::norm(u[1](row, col)) +
                                  std::norm(u[2](row, col)) - std::norm(un);
            out[c].head<3>() += quarter_rho * speed2 * p.area_normal;
            out[c].tail<3>() += quarter_rho * speed2 * p.area_moment;
        }
    }
    return out;
}

} // namespace undertow::waves
