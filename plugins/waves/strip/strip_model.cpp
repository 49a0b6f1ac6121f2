#include "undertow/waves/strip_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sea/radiation_kernel.hpp"
#include "strip/far_field_damping.hpp"
#include "strip/section_added_mass.hpp"
#include "strip/section_free_surface.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/waves/embree_solid.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/phasor_cross.hpp"

namespace undertow::waves {

namespace {

constexpr cplx I(0.0, 1.0);

cplx expi(double phase) { return {std::cos(phase), std::sin(phase)}; }

// Section displacement (y, z) per unit body mode: sway + x yaw, heave - x pitch.
Eigen::Matrix<double, 2, 6> section_map(double x) {
    Eigen::Matrix<double, 2, 6> t = Eigen::Matrix<double, 2, 6>::Zero();
    t(0, 1) = 1.0;
    t(0, 5) = x;
    t(1, 2) = 1.0;
    t(1, 4) = -x;
    return t;
}

// Linear extrapolation of a sectional value to the body's end, kept from
// overshooting below zero on the diagonal (a coefficient of a vanishing end).
Eigen::Matrix2d extrapolate_end(const Eigen::Matrix2d &end, const Eigen::Matrix2d &next) {
    Eigen::Matrix2d e = 1.5 * end - 0.5 * next;
    for (int i = 0; i < 2; ++i)
        if (e(i, i) < 0) e(i, i) = 0;
    return e;
}

} // namespace

// Depths outside the water column (above the mean surface, below the bottom)
// are taken at its edge: the incident wave is not defined there, and cosh of
// a depth far below the bottom overflows (found by fuzz_eval). The validity
// warnings say when the body is out of the water or in the seabed.
// A unit wave with the caller's k: the dispersion relation is solved once
// per frequency, in the model's own gravity.
RegularWave StripModel::unit_wave(double omega, double k) const {
    return RegularWave{1.0, omega, 0.0, water_.depth, 0.0, water_.gravity, k};
}

StripModel::~StripModel() = default;

StripModel::StripModel(const SlicedBody &body, const TriangleMesh &mesh, std::vector<Fin> fins,
                       Water water, StripOptions options, const EmbreeSolid *solid)
    : sections_(body.sections), fins_(std::move(fins)), water_(water), options_(options),
      x_min_(body.x_min), x_max_(body.x_max) {
    // Two Gauss points per panel: exact for the linear part of the pressure
    // along a panel, which is far shorter than a wavelength.
    const double g = 0.5 / std::sqrt(3.0);
    for (const auto &s : sections_) {
        std::vector<Quad> q;
        q.reserve(2 * s.panels.size());
        for (const auto &p : s.panels) {
            for (double t : {0.5 - g, 0.5 + g}) {
                const Eigen::Vector2d r = p.a + t * (p.b - p.a);
                q.push_back(
                    {r.x(), r.y(), 0.5 * p.length * p.normal.x(), 0.5 * p.length * p.normal.y()});
            }
        }
        quad_.push_back(std::move(q));
        // The panel solve is the costly part of a model; a Froude-Krylov-only
        // model skips it.
        added_mass_.push_back(
            options_.diffraction
                ? waves::section_added_mass(s.panels, water_.density, options_.max_panels)
                : Eigen::Matrix2d::Zero());
        max_radius_ = std::max(max_radius_, s.max_radius);
    }
    z_min_ = mesh.min_corner().z();
    z_max_ = mesh.max_corner().z();
    // Only the 3-D solve needs to know the faces that touch no water.
    const bool solve_3d = options_.diffraction && options_.corrections_3d;
    whole_mesh_quadrature(mesh, solve_3d ? solid : nullptr);
    if (!solve_3d) return;
    std::vector<bool> skip(mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f) skip[f] = face_side_[f] == 0;
    flow_ =
        shared_potential_flow(mesh, skip, water_.density, options_.flow_panels, &flow_cache_note_);
    mesh_ = mesh;
    skip_ = std::move(skip);
    const Eigen::Vector3d extent = mesh.max_corner() - mesh.min_corner();
    cross_size_ = std::max(extent.y(), extent.z());
}

bool StripModel::free_surface_applies(double submergence) const {
    if (!flow_ || mesh_.faces.empty() ||
        options_.free_surface_3d == StripOptions::FreeSurface3d::off)
        return false;
    const double top = submergence - z_max_;
    if (!(top > 0)) return false; // the body breaches: strip theory's warnings say so
    // The floor as near as the surface matters as much (its image is a wall's).
    const double clearance = water_.depth - (submergence - z_min_);
    if (!(clearance > 0)) return false; // the body is in the floor: the same
    return options_.free_surface_3d == StripOptions::FreeSurface3d::on ||
           std::min(top, clearance) < 2 * cross_size_;
}

std::shared_ptr<const FreeSurfaceFlow> StripModel::free_surface(double submergence) const {
    if (!free_surface_applies(submergence)) return nullptr;
    std::lock_guard lock(free_surface_mutex_);
    for (const auto &f : free_surfaces_)
        if (f->submergence() == submergence) return f;
    auto f = std::make_shared<const FreeSurfaceFlow>(mesh_, skip_, water_, submergence,
                                                     options_.free_surface_panels, *flow_);
    if (free_surfaces_.size() >= 4) free_surfaces_.erase(free_surfaces_.begin());
    free_surfaces_.push_back(f);
    return f;
}

std::vector<Vector6d> StripModel::mean_load(double omega, const std::vector<double> &headings,
                                            double submergence) const {
    const std::shared_ptr<const MeanWaveLoad> m = mean_wave_load(submergence);
    if (!options_.free_body) return m->held(omega, headings);
    RigidBody body = *options_.free_body;
    if (!(body.mass > 0)) body.mass = water_.density * m->volume();
    if (!body.centre_of_gravity.allFinite()) body.centre_of_gravity = m->centre_of_buoyancy();
    return m->free(omega, headings, body);
}

std::shared_ptr<const MeanWaveLoad> StripModel::mean_wave_load(double submergence) const {
    if (!flow_)
        throw undertow::Error(ENV_ERROR,
                              "the mean second-order load comes from the 3-D solution, which "
                              "'corrections_3d': false (or no diffraction) leaves out");
    if (!(submergence - z_max_ > 0))
        throw undertow::Error(
            ENV_ERROR, "the mean second-order load is for a body under the surface; "
                       "with its origin " +
                           std::to_string(submergence) + " m down the body's top breaches it");
    std::lock_guard lock(free_surface_mutex_);
    for (const auto &m : mean_loads_)
        if (m->submergence() == submergence) return m;
    auto m = std::make_shared<const MeanWaveLoad>(
        mesh_, skip_, water_, submergence, options_.free_surface_panels,
        options_.free_surface_3d != StripOptions::FreeSurface3d::off,
        flow_->report().port_starboard);
    if (mean_loads_.size() >= 4) mean_loads_.erase(mean_loads_.begin());
    mean_loads_.push_back(m);
    return m;
}

void StripModel::whole_mesh_quadrature(const TriangleMesh &mesh, const EmbreeSolid *solid) {
    // The whole-mesh integrals are over every face as check_and_repair left
    // it: on a mesh of overlapping parts they count the overlap twice, and
    // the cross-check says so (validity.cpp). A face whose outer side lies
    // inside the solid (a fin's root within the hull) touches no water: the
    // 3-D solve leaves it out (face_side_ 0).
    const double offset = 1e-4 * (mesh.max_corner() - mesh.min_corner()).norm();
    face_side_.assign(mesh.faces.size(), 1);
    for (size_t fi = 0; fi < mesh.faces.size(); ++fi) {
        const auto &f = mesh.faces[fi];
        const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]],
                              &c = mesh.vertices[f[2]];
        mesh_point_.push_back((a + b + c) / 3.0);
        mesh_normal_area_.push_back(0.5 * (b - a).cross(c - a));
        mesh_moment_area_.push_back(mesh_point_.back().cross(mesh_normal_area_.back()));
        mesh_x_extent_.emplace_back(std::min({a.x(), b.x(), c.x()}),
                                    std::max({a.x(), b.x(), c.x()}));
        const double area = mesh_normal_area_.back().norm();
        if (solid && area > 0 &&
            solid->inside(mesh_point_.back() + offset / area * mesh_normal_area_.back()))
            face_side_[fi] = 0;
    }
}

std::vector<double> StripModel::strip_volumes_from_mesh() const {
    std::vector<double> v(sections_.size(), 0.0);
    for (size_t f = 0; f < mesh_point_.size(); ++f) {
        const double dv = mesh_point_[f].z() * mesh_normal_area_[f].z();
        const auto [lo, hi] = mesh_x_extent_[f];
        for (size_t i = 0; i < sections_.size(); ++i) {
            const double a = sections_[i].x - 0.5 * sections_[i].width;
            const double b = sections_[i].x + 0.5 * sections_[i].width;
            if (hi <= a || lo >= b) continue;
            const double share = hi > lo ? (std::min(hi, b) - std::max(lo, a)) / (hi - lo) : 1.0;
            v[i] += share * dv;
        }
    }
    return v;
}

Matrix6d StripModel::damping_3d(double omega_e, double submergence) const {
    if (!flow_ || !(omega_e > 1e-9)) return Matrix6d::Zero();
    const auto key = std::make_pair(omega_e, submergence);
    {
        std::lock_guard lock(cache_mutex_);
        if (auto it = damping_3d_cache_.find(key); it != damping_3d_cache_.end()) return it->second;
    }
    const auto fs = free_surface(submergence);
    const std::vector<FreeSurfacePanel> change =
        fs ? fs->panels_at(omega_e) : std::vector<FreeSurfacePanel>{};
    const Matrix6d b = far_field_damping(flow_->panels(), water_, omega_e, submergence,
                                         flow_->report().port_starboard, fs ? &change : nullptr);
    std::lock_guard lock(cache_mutex_);
    if (damping_3d_cache_.size() > 4096) damping_3d_cache_.clear();
    damping_3d_cache_.emplace(key, b);
    return b;
}

std::vector<Eigen::Matrix2d> StripModel::damping_at(double omega_e, double submergence) const {
    const size_t n = sections_.size();
    if (!(omega_e > 1e-9)) return std::vector<Eigen::Matrix2d>(n, Eigen::Matrix2d::Zero());
    const auto key = std::make_pair(omega_e, submergence);
    {
        std::lock_guard lock(cache_mutex_);
        if (auto it = damping_cache_.find(key); it != damping_cache_.end()) return it->second;
    }
    // The 2-D section in beam waves at the encounter frequency: its exciting
    // force X (Froude-Krylov plus added mass times the incident acceleration)
    // for waves from either side gives the wave damping by the Haskind
    // (energy) relation b_jk = Re Σ± X_j X_k* / (4 ρ g c_g).
    const RegularWave w = unit_wave(omega_e, wave_number(omega_e, water_.depth, water_.gravity));
    const double k = w.k, rho = water_.density, gr = water_.gravity;
    const double cg = group_velocity(omega_e, k, water_.depth);
    const double amp = gr * k / omega_e;
    std::vector<Eigen::Matrix2d> b(n, Eigen::Matrix2d::Zero());
    for (size_t i = 0; i < n; ++i) {
        for (double side : {1.0, -1.0}) {
            cplx fy = 0, fz = 0;
            for (const Quad &q : quad_[i]) {
                const cplx p = rho * gr * w.C(in_water(q.z - submergence)) * expi(-side * k * q.y);
                fy -= p * q.wy;
                fz -= p * q.wz;
            }
            const Eigen::Vector2d &c = sections_[i].centroid;
            const double zc = in_water(c.y() - submergence);
            const cplx e = expi(-side * k * c.x());
            const cplx vy = side * amp * w.C(zc) * e, vz = I * amp * w.S(zc) * e;
            const Eigen::Matrix2d &a = added_mass_[i];
            const cplx xy = fy + I * omega_e * (a(0, 0) * vy + a(0, 1) * vz);
            const cplx xz = fz + I * omega_e * (a(1, 0) * vy + a(1, 1) * vz);
            const cplx x[2] = {xy, xz};
            for (int r = 0; r < 2; ++r)
                for (int s = 0; s < 2; ++s) b[i](r, s) += std::real(x[r] * std::conj(x[s]));
        }
        b[i] /= 4.0 * rho * gr * cg;
    }
    std::lock_guard lock(cache_mutex_);
    if (damping_cache_.size() > 4096) damping_cache_.clear();
    damping_cache_.emplace(key, b);
    return b;
}

Eigen::Matrix2d StripModel::section_damping(size_t i, double omega_e, double submergence) const {
    return damping_at(omega_e, submergence).at(i);
}

std::pair<Eigen::Matrix2d, Eigen::Matrix2d>
StripModel::section_free_surface(size_t i, double omega, double submergence) const {
    const SectionCoefficients c = section_coefficients_deep_free_surface(
        sections_.at(i).panels, water_.density, water_.gravity, omega, submergence);
    return {c.added_mass, c.damping};
}

StripModel::Coefficients StripModel::coefficients_at(double omega_e, double submergence,
                                                     bool allow_free_surface) const {
    if (!options_.deep_free_surface || !allow_free_surface || !(omega_e > 1e-9))
        return {added_mass_, damping_at(omega_e, submergence)};
    const auto key = std::make_pair(omega_e, submergence);
    {
        std::lock_guard lock(cache_mutex_);
        if (auto it = free_surface_cache_.find(key); it != free_surface_cache_.end())
            return it->second;
    }
    Coefficients c;
    for (const auto &s : sections_) {
        const SectionCoefficients f = section_coefficients_deep_free_surface(
            s.panels, water_.density, water_.gravity, omega_e, submergence);
        c.a.push_back(f.added_mass);
        c.b.push_back(f.damping);
    }
    std::lock_guard lock(cache_mutex_);
    if (free_surface_cache_.size() > 1024) free_surface_cache_.clear();
    free_surface_cache_.emplace(key, c);
    return c;
}

StripModel::HullTerms StripModel::hull_terms(double k, double omega, double heading,
                                             double submergence, double omega_e_for_damping,
                                             bool allow_free_surface, bool with_diffraction) const {
    HullTerms h;
    const bool diffraction = options_.diffraction && with_diffraction;
    const RegularWave w = unit_wave(omega, k);
    const double rho = water_.density, gr = water_.gravity;
    const double cb = std::cos(heading), sb = std::sin(heading);
    const double amp = gr * k / omega;

    // Whole-mesh Froude-Krylov: -∫ p n dS and -∫ p (r × n) dS.
    for (size_t f = 0; f < mesh_point_.size(); ++f) {
        const Eigen::Vector3d &r = mesh_point_[f], &na = mesh_normal_area_[f],
                              &m = mesh_moment_area_[f];
        const cplx p =
            rho * gr * w.C(in_water(r.z() - submergence)) * expi(-k * (r.x() * cb + r.y() * sb));
        for (int j = 0; j < 3; ++j) {
            h.fk3d[j] -= p * na[j];
            h.fk3d[3 + j] -= p * m[j];
        }
    }
    // With the 3-D solution, the zero-speed diffraction by Haskind's relation.
    const bool haskind = flow_ && diffraction;
    std::array<cplx, 6> haskind_d{};
    if (haskind) {
        haskind_d = symmetric_exciting_load(*flow_, water_, omega, heading, submergence, false);
        if (const auto fs = free_surface(submergence)) {
            const auto change = fs->diffraction_change(omega, heading);
            for (int j = 0; j < 6; ++j) haskind_d[j] += change[j];
        }
    }

    const size_t n = sections_.size();
    Coefficients co;
    if (diffraction) co = coefficients_at(omega_e_for_damping, submergence, allow_free_surface);
    const std::vector<Eigen::Matrix2d> &b = co.b, &am = co.a;
    const double we = omega_e_for_damping > 1e-9 ? omega_e_for_damping : 0.0;
    // Sectional coefficient c = a - i b / ω_e, so that (i ω_e) c = i ω_e a + b.
    const double scale_a = options_.added_mass_scale, scale_b = options_.wave_damping_scale;
    auto coefficient = [&](size_t i) -> Eigen::Matrix2cd {
        Eigen::Matrix2cd c = scale_a * am[i].cast<cplx>();
        if (we > 0) c -= I * scale_b * b[i].cast<cplx>() / we;
        return c;
    };
    auto incident = [&](double x, const Eigen::Vector2d &c) -> Eigen::Vector2cd {
        const double zc = in_water(c.y() - submergence);
        const cplx e = expi(-k * (x * cb + c.x() * sb));
        return {amp * w.C(zc) * e * sb, I * amp * w.S(zc) * e};
    };
    for (size_t i = 0; i < n; ++i) {
        const Section &s = sections_[i];
        if (s.panels.empty()) continue;
        const double x = s.x, dx = s.width;
        const cplx ex = expi(-k * x * cb);
        cplx fy = 0, fz = 0;
        for (const Quad &q : quad_[i]) {
            const cplx p = rho * gr * w.C(in_water(q.z - submergence)) * expi(-k * q.y * sb);
            fy -= p * q.wy;
            fz -= p * q.wz;
        }
        fy *= ex * dx;
        fz *= ex * dx;
        h.fk[1] += fy;
        h.fk[2] += fz;
        h.fk[4] -= x * fz;
        h.fk[5] += x * fy;

        if (!diffraction) continue;
        // Momentum of the fluid the section carries, (iω_e - U ∂x)(c v):
        // the iω part at zero speed, and per unit U the -ik cos β part and,
        // with the forward-speed terms, the moment of -U ∂x integrated by parts.
        const Eigen::Vector2cd m = coefficient(i) * incident(x, s.centroid) * dx;
        if (!haskind) {
            h.d0[1] += I * omega * m[0];
            h.d0[2] += I * omega * m[1];
            h.d0[4] -= x * I * omega * m[1];
            h.d0[5] += x * I * omega * m[0];
        }
        const cplx conv = -I * k * cb;
        h.d1[1] += conv * m[0];
        h.d1[2] += conv * m[1];
        h.d1[4] -= x * conv * m[1];
        h.d1[5] += x * conv * m[0];
        if (options_.forward_speed_terms) {
            h.d1[4] -= m[1];
            h.d1[5] += m[0];
        }
    }
    if (diffraction && options_.forward_speed_terms && n >= 2) {
        // End terms: -U [c v]_aft^fore for the forces, and its moments.
        auto end = [&](size_t e, size_t next, double xe) -> Eigen::Vector2cd {
            Eigen::Matrix2cd c = scale_a * extrapolate_end(am[e], am[next]).cast<cplx>();
            if (we > 0) c -= I * scale_b * extrapolate_end(b[e], b[next]).cast<cplx>() / we;
            return c * incident(xe, sections_[e].centroid);
        };
        const Eigen::Vector2cd ma = end(0, 1, x_min_), mf = end(n - 1, n - 2, x_max_);
        h.d1[1] -= mf[0] - ma[0];
        h.d1[2] -= mf[1] - ma[1];
        h.d1[4] += x_max_ * mf[1] - x_min_ * ma[1];
        h.d1[5] -= x_max_ * mf[0] - x_min_ * ma[0];
    }
    if (haskind)
        for (int j = 0; j < 6; ++j) h.d0[j] = scale_a * haskind_d[j];
    if (!options_.froude_krylov) {
        h.fk = {};
    } else {
        h.fk[0] = h.fk3d[0];
        h.fk[3] = h.fk3d[3];
        if (options_.corrections_3d) {
            h.fk[4] = h.fk3d[4];
            h.fk[5] = h.fk3d[5];
        }
    }
    return h;
}

ModeVector StripModel::fin_terms(double k, double omega, double heading, double submergence) const {
    ModeVector out{};
    if (!options_.fins) return out;
    const RegularWave w = unit_wave(omega, k);
    const double amp = water_.gravity * k / omega;
    const double cb = std::cos(heading), sb = std::sin(heading);
    for (const Fin &f : fins_) {
        const Eigen::Vector3d &r = f.position;
        const double z = in_water(r.z() - submergence);
        const cplx e = expi(-k * (r.x() * cb + r.y() * sb));
        const Eigen::Vector3cd v(amp * w.C(z) * e * cb, amp * w.C(z) * e * sb,
                                 I * amp * w.S(z) * e);
        const cplx vn = f.normal.cast<cplx>().dot(v);
        const Eigen::Vector3cd force = 0.5 * water_.density * f.area * f.lift_slope *
                                       options_.fin_lift_scale * vn * f.normal.cast<cplx>();
        const Eigen::Vector3cd moment = phasor_cross(r.cast<cplx>(), force);
        for (int j = 0; j < 3; ++j) {
            out[j] += force[j];
            out[3 + j] += moment[j];
        }
    }
    return out;
}

TransferTerms StripModel::transfer(const WaveCondition &c) const {
    TransferTerms t;
    t.k = wave_number(c.omega, water_.depth, water_.gravity);
    t.omega_e = encounter_frequency(c.omega, t.k, c.speed, c.heading);
    const HullTerms h =
        hull_terms(t.k, c.omega, c.heading, c.submergence, std::fabs(t.omega_e), true);
    const ModeVector f = fin_terms(t.k, c.omega, c.heading, c.submergence);
    for (int j = 0; j < 6; ++j) {
        t.froude_krylov[j] = h.fk[j];
        t.froude_krylov_3d[j] = h.fk3d[j];
        t.diffraction[j] = h.d0[j] + c.speed * h.d1[j];
        t.fins[j] = std::fabs(c.speed) * f[j];
        t.total[j] = t.froude_krylov[j] + t.diffraction[j] + t.fins[j];
    }
    return t;
}

std::pair<ModeVector, ModeVector> StripModel::froude_krylov(const WaveCondition &c) const {
    const double k = wave_number(c.omega, water_.depth, water_.gravity);
    const HullTerms h = hull_terms(k, c.omega, c.heading, c.submergence, 0.0, false, false);
    return {h.fk, h.fk3d};
}

WaveModel::SpeedSplit StripModel::speed_split(double omega, double heading, double submergence,
                                              double nominal_speed) const {
    const double k = wave_number(omega, water_.depth, water_.gravity);
    const double we = std::fabs(encounter_frequency(omega, k, nominal_speed, heading));
    const HullTerms h = hull_terms(k, omega, heading, submergence, we, false);
    SpeedSplit s;
    s.fins1 = fin_terms(k, omega, heading, submergence);
    for (int j = 0; j < 6; ++j) {
        s.hull0[j] = h.fk[j] + h.d0[j];
        s.hull1[j] = h.d1[j];
    }
    return s;
}

Radiation StripModel::radiation(const WaveCondition &c, bool allow_free_surface) const {
    Radiation r;
    const double k = wave_number(c.omega, water_.depth, water_.gravity);
    const double we = std::fabs(encounter_frequency(c.omega, k, c.speed, c.heading));
    const Coefficients co = coefficients_at(we, c.submergence, allow_free_surface);
    const std::vector<Eigen::Matrix2d> &b = co.b, &am = co.a;
    if (const auto fs = free_surface(c.submergence)) {
        r.added_mass = fs->added_mass(we);
        r.damping = damping_3d(we, c.submergence);
    } else if (flow_) {
        r.added_mass = flow_->added_mass();
        r.damping = damping_3d(we, c.submergence);
        // The free surface's effect on the added mass, from the sections:
        // what the 2-D free-surface problem adds to each section's
        // unbounded-fluid value (an approximation: the ends' 3-D flow sees
        // the surface as the middle does).
        if (options_.deep_free_surface && allow_free_surface && we > 1e-9)
            for (size_t i = 0; i < sections_.size(); ++i) {
                const auto t = section_map(sections_[i].x);
                r.added_mass += t.transpose() * (am[i] - added_mass_[i]) * t * sections_[i].width;
            }
    } else {
        for (size_t i = 0; i < sections_.size(); ++i) {
            const auto t = section_map(sections_[i].x);
            r.added_mass += t.transpose() * am[i] * t * sections_[i].width;
            r.damping += t.transpose() * b[i] * t * sections_[i].width;
        }
    }
    const double U = c.speed;
    if (!options_.forward_speed_terms || U == 0 || sections_.size() < 2 || !(we > 1e-9)) return r;
    // STF's forward-speed terms (Salvesen, Tuck and Faltinsen 1970, table 1),
    // with the aft-end section values a_A, b_A at x_A.
    const Eigen::Matrix2d aA = extrapolate_end(am[0], am[1]);
    const Eigen::Matrix2d bA = extrapolate_end(b[0], b[1]);
    const double xA = x_min_, w2 = we * we;
    const Matrix6d A0 = r.added_mass, B0 = r.damping;
    Matrix6d &A = r.added_mass, &B = r.damping;
    // Heave and pitch (modes 2, 4 here).
    {
        const double a = aA(1, 1), bb = bA(1, 1);
        A(2, 2) = A0(2, 2) - U / w2 * bb;
        B(2, 2) = B0(2, 2) + U * a;
        A(2, 4) = A0(2, 4) - U / w2 * B0(2, 2) + U / w2 * xA * bb - U * U / w2 * a;
        B(2, 4) = B0(2, 4) + U * A0(2, 2) - U * xA * a - U * U / w2 * bb;
        A(4, 2) = A0(4, 2) + U / w2 * B0(2, 2) - U / w2 * xA * bb;
        B(4, 2) = B0(4, 2) - U * A0(2, 2) + U * xA * a;
        A(4, 4) = A0(4, 4) + U * U / w2 * A0(2, 2) - U / w2 * xA * xA * bb + U * U / w2 * xA * a;
        B(4, 4) = B0(4, 4) + U * U / w2 * B0(2, 2) + U * xA * xA * a + U * U / w2 * xA * bb;
    }
    // Sway and yaw (modes 1, 5): yaw displaces a section by +x, pitch by -x.
    {
        const double a = aA(0, 0), bb = bA(0, 0);
        A(1, 1) = A0(1, 1) - U / w2 * bb;
        B(1, 1) = B0(1, 1) + U * a;
        A(1, 5) = A0(1, 5) + U / w2 * B0(1, 1) - U / w2 * xA * bb + U * U / w2 * a;
        B(1, 5) = B0(1, 5) - U * A0(1, 1) + U * xA * a + U * U / w2 * bb;
        A(5, 1) = A0(5, 1) - U / w2 * B0(1, 1) + U / w2 * xA * bb;
        B(5, 1) = B0(5, 1) + U * A0(1, 1) - U * xA * a;
        A(5, 5) = A0(5, 5) + U * U / w2 * A0(1, 1) - U / w2 * xA * xA * bb + U * U / w2 * xA * a;
        B(5, 5) = B0(5, 5) + U * U / w2 * B0(1, 1) + U * xA * xA * a + U * U / w2 * xA * bb;
    }
    return r;
}

Matrix6d StripModel::added_mass_infinite(double submergence) const {
    // Infinite-fluid added mass does not depend on frequency, and the wave
    // damping vanishes as ω grows, so A(∞) is the zero-speed 3-D added mass
    // or strip sum; with the free surface, its own k → ∞ limit.
    if (const auto fs = free_surface(submergence)) return fs->added_mass_infinite();
    if (flow_) return flow_->added_mass();
    Matrix6d a = Matrix6d::Zero();
    for (size_t i = 0; i < sections_.size(); ++i) {
        const auto t = section_map(sections_[i].x);
        a += t.transpose() * added_mass_[i] * t * sections_[i].width;
    }
    return a;
}

std::vector<Matrix6d> StripModel::impulse_response(double submergence, double dt, size_t n) const {
    // B(ω) falls like exp(-2 k f) with f the depth of the body's top, so the
    // integral stops where that is e^-30; 2000 trapezoids resolve it.
    const double top = std::max(submergence - z_max_, 0.02);
    const double omega_max = std::min(std::sqrt(15.0 * water_.gravity / top), 60.0);
    const size_t m = 2000;
    const double dw = omega_max / static_cast<double>(m);
    std::vector<Matrix6d> b(m + 1, Matrix6d::Zero());
    // The 3-D damping costs a sum over headings per frequency: it is taken
    // every tenth frequency and interpolated between (B is smooth on that
    // scale: its narrowest peak spans a tenth of ω_max).
    const size_t stride = flow_ ? 10 : 1;
    for (size_t j = stride; j <= m; j += stride) {
        WaveCondition c;
        c.omega = static_cast<double>(j) * dw;
        c.submergence = submergence;
        b[j] = radiation(c, false).damping;
    }
    for (size_t j = 1; j <= m; ++j) {
        if (j % stride == 0) continue;
        const size_t j0 = j - j % stride, j1 = std::min(m, j0 + stride);
        const double t = static_cast<double>(j - j0) / static_cast<double>(j1 - j0);
        b[j] = (1 - t) * b[j0] + t * b[j1];
    }
    return radiation_kernel(b, dw, dt, n);
}

int StripModel::heading_harmonics(double k) const {
    double reach = 0;
    for (const auto &s : sections_)
        reach = std::max(reach, std::hypot(std::fabs(s.x) + s.max_radius, s.centroid.norm()));
    for (const auto &f : fins_) reach = std::max(reach, f.position.norm());
    return static_cast<int>(std::ceil(k * reach)) + 6;
}

} // namespace undertow::waves
