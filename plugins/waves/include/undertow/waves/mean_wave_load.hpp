// The second-order mean wave load on a submerged body held fixed (or free at
// the wave frequency: free() below) in a regular wave, by near-field pressure integration (Pinkster
// 1980; Ogilvie 1983, §4). To second order the pressure holds -(ρ/2)|∇φ|², whose mean over a period
// is -(ρ/4)|∇Φ|² for the complex amplitude Φ = Φ_I + Φ_D of the incident and scattered flow; on a
// fixed, fully submerged hull that is the whole mean load (no waterline, no motion):
//
//   F̄ = (ρ/4) ∫ |∇Φ|² n dS,   M̄ = (ρ/4) ∫ |∇Φ|² (r × n) dS,
//
// n outward from the body, r from the body origin. The flow is the
// scattering problem's, ∂Φ/∂n = 0 on the hull, solved with constant-strength
// source patches (free_surface_patches); in deep water with the free-surface
// Green function, so that the surface's own effect on the scattered flow is
// in, in finite depth (or when asked) in the unbounded fluid (the surface and
// the floor then only in the incident wave: the report says so).
//
// The integral itself is evaluated by Lagally's theorem (Milne-Thomson 1968,
// §19.7; Landweber and Yih 1956), which is the same integral transformed: the
// force on a body represented by sources m_j is -ρ Σ m_j u_j with u_j the
// flow at source j from everything else, the Rankine sources' pull on one
// another cancelling in pairs. What is left, the incident flow and the free
// surface's images and waves at the sources, is smooth, and the sources'
// strengths are what the added mass is made of, where the pressure on the
// hull needs its tangential flow to a fraction of kb (b the body's height),
// which a slender body in long waves does not get.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "undertow/waves/rigid_body.hpp"
#include "undertow/waves/triangle_mesh.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

struct MeanLoadReport {
    size_t panels = 0;         // patches of the scattering solve
    bool free_surface = false; // its Green function the free surface's (deep water)
    int iterations = 0;        // GMRES's, the most of any solve so far
    double residual = 0;       // relative, the largest of any solve so far
};

class FreeSurfacePatches;

class MeanWaveLoad {
  public:
    // The body level with its origin `submergence` m down, every face below
    // the surface; at most `max_panels` patches. `free_surface` false: the
    // unbounded fluid's Green function in deep water too. `port_starboard`:
    // the body is its own mirror image in y (PotentialFlow3d's report), and
    // its loads are made so, the mean of heading β and of -β mirrored (the
    // patches are not quite symmetric, and a uniform orbital flow through an
    // added mass not quite diagonal gives a moment of their asymmetry's size).
    MeanWaveLoad(const TriangleMesh &mesh, const std::vector<bool> &skip_face, const Water &water,
                 double submergence, size_t max_panels, bool free_surface = true,
                 bool port_starboard = false);
    ~MeanWaveLoad();

    // At wave frequency ω (rad/s) for each heading β (rad, as WaveCondition),
    // per square metre of wave amplitude, body FLU about the body origin:
    // force N/m², moment N m/m². The vertical force and the moments are the
    // pressure integral by Lagally's theorem (below); the horizontal force is
    // the far field's (far_field) with the free surface, the near field's
    // without. held_near_field gives all six by Lagally's theorem, and
    // held_by_pressure integrates the pressure on the patches instead: the
    // checks.
    std::vector<Vector6d> held(double omega, const std::vector<double> &headings) const;
    std::vector<Vector6d> held_near_field(double omega, const std::vector<double> &headings) const;
    std::vector<Vector6d> held_by_pressure(double omega, const std::vector<double> &headings) const;

    // The same for a body free at the wave frequency: its first-order motion
    // from (-ω²(M + A) + iωB + C) ξ = X on the same patches (A, B from the
    // radiation sources, X from the scattered ones, C the restoring of
    // buoyancy at the hull's centre of buoyancy and of gravity at the body's),
    // and the mean load of the total first-order flow, incident, scattered and
    // radiated, by Lagally's theorem with the radiation sources added to the
    // scattering ones (the far field's horizontal force likewise). That is the
    // mean momentum flux through a fixed surface around the moving body, so
    // its pressure's products with the motion are in it: the load is in the
    // body's mean axes, the moment about the origin's mean position, and
    // buoyancy's own second-order moment (the hull's centre of buoyancy
    // turned) is left to the host, which has the pose. Checked where the
    // body translates; where it turns, this and free_by_pressure disagree
    // (docs/waves.md). free_motion gives ξ per metre of amplitude (m, rad;
    // amplitude with the elevation's phase).
    std::vector<Vector6d> free(double omega, const std::vector<double> &headings,
                               const RigidBody &body) const;
    // The checks, as for the held body: all six by Lagally's theorem, and
    // the pressure of the total flow on the hull in the body's axes, with
    // its products with the motion, −∫ (½ρ|∇Φ|² ... ) : docs/waves.md.
    std::vector<Vector6d> free_near_field(double omega, const std::vector<double> &headings,
                                          const RigidBody &body) const;
    std::vector<Vector6d> free_by_pressure(double omega, const std::vector<double> &headings,
                                           const RigidBody &body) const;
    std::vector<Eigen::Matrix<std::complex<double>, 6, 1>>
    free_motion(double omega, const std::vector<double> &headings, const RigidBody &body) const;
    // The closed hull's displaced volume (m³) and centre of buoyancy (m, body FLU).
    double volume() const { return volume_; }
    const Eigen::Vector3d &centre_of_buoyancy() const { return buoyancy_centre_; }

    // The horizontal mean force the same solution gives by the far field
    // (Maruo 1960): momentum carried away by the scattered waves, F̄ =
    // (ρk²/8π) ∫ |H(θ)|² (e_β - e_θ) dθ with H(θ) = Σ m_j e^{kζ_j} e^{ik(x_j cos θ
    // + y_j sin θ)} the sources' Kochin function (ζ_j below the surface), and
    // the optical theorem's balance of the scattered power against the
    // forward-scattered interference, relative to the scattered power (zero
    // for a body that absorbs nothing): the check of the near-field force,
    // and of the solve. Deep water only (empty otherwise).
    struct FarField {
        double fx = 0, fy = 0;      // N/m² per m² of amplitude, body FLU
        double optical_balance = 0; // relative
    };
    std::vector<FarField> far_field(double omega, const std::vector<double> &headings) const;

    // The report of the solves so far.
    MeanLoadReport report() const;
    double submergence() const { return submergence_; }

  private:
    struct Scattering;
    Scattering scatter(double omega, const std::vector<double> &headings,
                       bool radiation = false) const;
    Eigen::MatrixXcd without_net_source(const Eigen::MatrixXcd &sigma) const;
    struct FreeSolution;
    enum class FreePath { far_field, near_field, pressure };
    FreeSolution free_solution(double omega, const std::vector<double> &headings,
                               const RigidBody &body, FreePath path = FreePath::far_field) const;
    std::vector<Vector6d> lagally(const Scattering &s, const std::vector<double> &headings) const;
    std::vector<FarField> far_field(const Scattering &s, const std::vector<double> &headings) const;
    std::vector<Vector6d> pressure(double omega, const std::vector<double> &headings) const;
    std::vector<Vector6d> free_pressure(const Scattering &s, const std::vector<double> &headings,
                                        const Eigen::MatrixXcd &xi) const;
    // `load` at the headings, made symmetric when the body is.
    template <class Load>
    std::vector<Vector6d> symmetric(const std::vector<double> &headings, Load load) const;

    Water water_;
    double submergence_;
    double volume_ = 0;
    Eigen::Vector3d buoyancy_centre_ = Eigen::Vector3d::Zero();
    bool port_starboard_;
    std::unique_ptr<const FreeSurfacePatches> patches_;
    mutable std::mutex mutex_; // guards report_'s solve statistics
    mutable MeanLoadReport report_;
};

} // namespace undertow::waves
