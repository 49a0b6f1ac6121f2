#include "undertow/waves/free_surface_flow.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include <Eigen/Dense>

#include "panel/free_surface_cache.hpp"
#include "panel/free_surface_patches.hpp"
#include "panel/gmres.hpp"
#include "panel/panel_patches.hpp"
#include "panel/panel_refinement.hpp"
#include "strip/far_field_damping.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

namespace {

using cplx = std::complex<double>;
using MatrixXc = Eigen::MatrixXcd;
// Intervals in q between the limits: A(ω), B(ω) and X(ω) of the bodies in
// tests/unit/free_surface_flow_test.cpp interpolate to 0.5 % with them.
constexpr int kIntervals = 24;

} // namespace

struct FreeSurfaceFlow::Neighbour {
    MatrixXc strengths;
    FreeSurfacePatches::Influence influence;
};

struct FreeSurfaceFlow::Impl {
    // The inputs, kept: a solution read from the disk cache builds its
    // patch system only when a direct solve is asked for (the tests' check).
    TriangleMesh given;
    std::vector<bool> given_skip;
    size_t max_panels = 0;
    std::once_flag prepared;
    std::optional<FreeSurfacePatches> system;
    Eigen::MatrixXd rhs;
    Matrix6d unbounded_added_mass = Matrix6d::Zero();        // these patches', unbounded fluid
    std::vector<Eigen::Matrix<double, 3, 6>> unbounded_flux; // per patch
    Matrix6d fine_added_mass = Matrix6d::Zero();             // the infinite-fluid solution's
    bool port_starboard = false;
    double top_depth = 0, middle_depth = 0; // of the body's top and of its middle, m
    int unbounded_iterations = 0;
    double unbounded_residual = 0;
};

FreeSurfaceFlow::~FreeSurfaceFlow() = default;

FreeSurfaceFlow::FreeSurfaceFlow(const TriangleMesh &given, const std::vector<bool> &given_skip,
                                 const Water &water, double submergence, size_t max_panels,
                                 const PotentialFlow3d &infinite_fluid)
    : water_(water), submergence_(submergence), impl_(std::make_unique<Impl>()) {
    const auto start = std::chrono::steady_clock::now();
    auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    Impl &m = *impl_;
    m.given = given, m.given_skip = given_skip, m.max_panels = max_panels;
    m.fine_added_mass = infinite_fluid.added_mass();
    m.port_starboard = infinite_fluid.report().port_starboard;
    const uint64_t key =
        free_surface_cache_key(given, given_skip, water, submergence, max_panels, infinite_fluid);
    const cache_files::Folder folder;
    if (const int fd = folder.open_for_reading(free_surface_cache_name(key)); fd >= 0)
        if (auto stored = read_free_surface_cache(fd, key, kIntervals + 1)) {
            report_ = stored->report;
            report_.from_cache = true;
            report_.seconds = seconds();
            m.top_depth = stored->top_depth, m.middle_depth = stored->middle_depth;
            nodes_ = std::move(stored->nodes);
            return;
        }
    std::call_once(m.prepared, [&] { prepare(); });
    report_.top_depth = m.top_depth;
    report_.panels = m.system ? m.system->patches().size() : 0;
    if (report_.panels == 0) return;
    report_.iterations = m.unbounded_iterations;
    report_.residual = m.unbounded_residual;
    // Each wave number starts from its neighbour's sources, which differ from
    // its own only by what the change in k makes (209 GMRES iterations for
    // the 25 instead of 250 on the sphere of tests/benchmarks/waves_bench.cpp
    // at 1200 patches), and takes over its matrices' memory.
    Neighbour neighbour;
    const double setup = seconds();
    for (int q = 0; q <= kIntervals; ++q) {
        const double t = static_cast<double>(q) / kIntervals;
        const double k = q == kIntervals ? INFINITY : t / (m.top_depth * (1 - t));
        nodes_.push_back(solve_wave_number(k, frequency(k), neighbour));
        ++report_.wave_numbers;
        report_.iterations += nodes_.back().iterations;
        report_.residual = std::max(report_.residual, nodes_.back().residual);
    }
    report_.seconds = seconds();
    report_.wave_number_seconds = report_.seconds - setup;
    // A cache that cannot be written costs only the next process's solve
    // (the unbounded flow's cache, in the same folder, says so in the model's
    // messages).
    if (folder.usable())
        write_free_surface_cache(
            folder, key,
            {report_, m.fine_added_mass, m.port_starboard, m.top_depth, m.middle_depth, nodes_});
}

void FreeSurfaceFlow::prepare() const {
    Impl &m = *impl_;
    // The patches from the faces as the unbounded solve refines them.
    const PanelFaces pf = panel_faces(m.given, m.given_skip, m.max_panels);
    const TriangleMesh &mesh = pf.refined.mesh;
    m.top_depth = std::max(submergence_ - mesh.max_corner().z(), 1e-3);
    m.middle_depth =
        std::max(submergence_ - 0.5 * (mesh.max_corner().z() + mesh.min_corner().z()), m.top_depth);
    std::vector<Patch> grouped = group_patches(mesh, pf.faces, pf.panels);
    const size_t n = grouped.size();
    if (n == 0) return;
    m.system.emplace(mesh, std::move(grouped), submergence_, water_.depth);
    const std::vector<Patch> &patches = m.system->patches();
    const Eigen::MatrixXd &rankine_k = m.system->rankine_normal_velocity();
    m.rhs.resize(static_cast<Eigen::Index>(n), 6);
    for (size_t i = 0; i < n; ++i) {
        const Patch &p = patches[i];
        m.rhs.row(static_cast<Eigen::Index>(i)) << p.area_normal.transpose() / p.area,
            p.area_moment.transpose() / p.area;
    }
    // The same patches in the unbounded fluid: what the free surface changes.
    const GmresResult<double> s = gmres(
        m.rhs, 1e-10, 400, [&](const Eigen::MatrixXd &v) { return stream_product(rankine_k, v); });
    const Eigen::MatrixXd phi = m.system->rankine_potential() * s.x;
    m.unbounded_flux.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const Patch &p = patches[i];
        const Eigen::Matrix<double, 1, 6> row = phi.row(static_cast<Eigen::Index>(i));
        m.unbounded_flux[i] = p.area_normal * row;
        m.unbounded_added_mass.topRows<3>() -= water_.density * p.area_normal * row;
        m.unbounded_added_mass.bottomRows<3>() -= water_.density * p.area_moment * row;
    }
    m.unbounded_iterations = s.iterations;
    m.unbounded_residual = s.residual;
}

FreeSurfaceFlow::Solution FreeSurfaceFlow::solve_wave_number(double k, double omega,
                                                             Neighbour &neighbour) const {
    const Impl &m = *impl_;
    const std::vector<Patch> &patches = m.system->patches();
    neighbour.influence = m.system->influence(k, FreeSurfacePatches::kImaginaryTolerance,
                                              std::move(neighbour.influence));
    const FreeSurfacePatches::Influence &influence = neighbour.influence;
    const MatrixXc rhs = m.rhs.cast<cplx>();
    GmresResult<cplx> s = gmres(
        rhs, 1e-10, 400, [&](const MatrixXc &v) { return influence.normal_velocity(v); },
        neighbour.strengths);
    neighbour.strengths = std::move(s.x);
    const MatrixXc phi = influence.potential(neighbour.strengths);
    Solution out;
    Eigen::Matrix<cplx, 6, 6> load = Eigen::Matrix<cplx, 6, 6>::Zero(); // Σ [n; r × n] φ_jᵀ
    out.panels.resize(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) {
        const Patch &p = patches[i];
        const Eigen::Matrix<cplx, 1, 6> row = phi.row(static_cast<Eigen::Index>(i));
        load.topRows<3>() += p.area_normal.cast<cplx>() * row;
        load.bottomRows<3>() += p.area_moment.cast<cplx>() * row;
        FreeSurfacePanel &o = out.panels[i];
        o.point = p.centroid, o.area_normal = p.area_normal, o.area_moment = p.area_moment;
        o.potential_flux = p.area_normal.cast<cplx>() * row - m.unbounded_flux[i].cast<cplx>();
    }
    // A_ij = -ρ Re ∫ φ_j n_i dS and, with the time factor e^{iωt}, B_ij =
    // ρ ω Im ∫ φ_j n_i dS.
    const double rho = water_.density;
    Matrix6d a = -rho * load.real() - m.unbounded_added_mass + m.fine_added_mass;
    Matrix6d b = std::isfinite(k) && k > 0 ? Matrix6d(rho * omega * load.imag()) : Matrix6d::Zero();
    a = 0.5 * (a + a.transpose()).eval();
    b = 0.5 * (b + b.transpose()).eval();
    if (m.port_starboard) {
        a = PotentialFlow3d::mirror_symmetric(a);
        b = PotentialFlow3d::mirror_symmetric(b);
    }
    out.added_mass = a, out.damping = b;
    out.iterations = s.iterations;
    out.residual = s.residual;
    return out;
}

FreeSurfaceFlow::Solution FreeSurfaceFlow::solve(double omega) const {
    std::call_once(impl_->prepared, [&] { prepare(); });
    if (!impl_->system) return {};
    const double k = omega > 0 ? wave_number(omega, water_.depth, water_.gravity) : 0.0;
    Neighbour none; // no first guess: the direct check stands alone
    return solve_wave_number(k, omega, none);
}

std::array<std::pair<int, double>, 4> FreeSurfaceFlow::stencil(double omega) const {
    const double t = q_of(omega) * kIntervals;
    const int c = std::clamp(static_cast<int>(t), 1, kIntervals - 2);
    const double s = t - c;
    // Cubic Lagrange through nodes c-1 .. c+2.
    const double w[4] = {-s * (s - 1) * (s - 2) / 6, (s + 1) * (s - 1) * (s - 2) / 2,
                         -(s + 1) * s * (s - 2) / 2, (s + 1) * s * (s - 1) / 6};
    return {{{c - 1, w[0]}, {c, w[1]}, {c + 1, w[2]}, {c + 2, w[3]}}};
}

Matrix6d FreeSurfaceFlow::added_mass(double omega) const {
    if (nodes_.empty()) return impl_->fine_added_mass;
    Matrix6d a = Matrix6d::Zero();
    for (auto [i, w] : stencil(omega)) a += w * nodes_[static_cast<size_t>(i)].added_mass;
    return a;
}

double FreeSurfaceFlow::q_of(double omega) const {
    if (!(omega > 0)) return 0.0;
    const double kl = std::isfinite(omega)
                          ? wave_number(omega, water_.depth, water_.gravity) * impl_->top_depth
                          : INFINITY;
    return std::isfinite(kl) ? kl / (1 + kl) : 1.0;
}

double FreeSurfaceFlow::frequency(double k) const {
    const double h = water_.depth;
    return std::sqrt(water_.gravity * k * (std::isfinite(h) ? std::tanh(k * h) : 1.0));
}

Matrix6d FreeSurfaceFlow::damping(double omega) const {
    if (nodes_.empty() || !(omega > 0)) return Matrix6d::Zero();
    // A submerged body radiates as a dipole at low frequency, B ~ k |X|²/c_g
    // with X ~ k (in deep water ω k³, q^3.5 with ω = √(gk), kℓ = q/(1 - q);
    // in shallow k³), and its waves fade as e^{-2kd} with d the depth of its
    // middle (cosh² k(h - d)/cosh² kh in finite depth): B over both is a
    // slowly varying function that cubic interpolation follows, where B
    // itself, from zero at q = 0 and falling steeply at large q, it does not
    // (10 % off at ω 1 and 1.3 % at ω 7.7 for the sphere 0.3 m under). The
    // two limits have no damping to scale: their values are extrapolated.
    const int last = kIntervals;
    auto scaled = [&](int i) {
        if (i == 0)
            return Matrix6d(3 * scaled_damping(1) - 3 * scaled_damping(2) + scaled_damping(3));
        if (i == last)
            return Matrix6d(3 * scaled_damping(last - 1) - 3 * scaled_damping(last - 2) +
                            scaled_damping(last - 3));
        return scaled_damping(i);
    };
    Matrix6d b = Matrix6d::Zero();
    for (auto [i, w] : stencil(omega)) b += w * scaled(i);
    return b * damping_scale(q_of(omega));
}

double FreeSurfaceFlow::damping_scale(double q) const {
    if (!(q < 1)) return 0.0;
    const double k = q / (impl_->top_depth * (1 - q)), d = impl_->middle_depth;
    const double h = water_.depth;
    if (!std::isfinite(h)) return std::pow(q, 3.5) * std::exp(-2 * k * d);
    // cosh k(h - d)/cosh kh, and the deep group velocity over the depth's.
    const double fade =
        std::exp(-k * d) * (1 + std::exp(-2 * k * (h - d))) / (1 + std::exp(-2 * k * h));
    const double kh = k * h;
    const double slower =
        1 / (std::sqrt(std::tanh(kh)) * (1 + (kh < 300 ? 2 * kh / std::sinh(2 * kh) : 0.0)));
    return std::pow(q, 3.5) * fade * fade * slower;
}

Matrix6d FreeSurfaceFlow::scaled_damping(int node) const {
    return nodes_[static_cast<size_t>(node)].damping /
           damping_scale(static_cast<double>(node) / kIntervals);
}

Matrix6d FreeSurfaceFlow::added_mass_infinite() const {
    return nodes_.empty() ? impl_->fine_added_mass : nodes_.back().added_mass;
}

std::vector<FreeSurfacePanel> FreeSurfaceFlow::panels_at(double omega) const {
    if (nodes_.empty()) return {};
    const auto st = stencil(omega);
    std::vector<FreeSurfacePanel> panels = nodes_[static_cast<size_t>(st[0].first)].panels;
    for (auto &p : panels) p.potential_flux *= st[0].second;
    for (int a = 1; a < 4; ++a) {
        const auto &node = nodes_[static_cast<size_t>(st[static_cast<size_t>(a)].first)].panels;
        for (size_t i = 0; i < panels.size(); ++i)
            panels[i].potential_flux += st[static_cast<size_t>(a)].second * node[i].potential_flux;
    }
    return panels;
}

std::array<cplx, 6> FreeSurfaceFlow::diffraction_change(double omega, double heading) const {
    if (nodes_.empty() || !(omega > 0)) return {};
    const std::vector<FreeSurfacePanel> panels = panels_at(omega);
    auto x = panel_exciting_load(panels, water_, omega, heading, submergence_, false);
    if (!impl_->port_starboard) return x;
    const auto mirror = panel_exciting_load(panels, water_, omega, -heading, submergence_, false);
    for (int j = 0; j < 6; ++j)
        x[j] = 0.5 * (x[j] + double(PotentialFlow3d::kMirrorSign[j]) * mirror[j]);
    return x;
}

} // namespace undertow::waves
