// The 3-D radiation problem of a submerged body with the free surface, in
// deep water or over a flat floor: constant-strength source patches with the
// free-surface Green function (panel/wave_green_function.hpp, and
// panel/finite_depth_green_function.hpp in finite depth), solved for the six rigid-body
// modes at a set of wave numbers and interpolated between them. It gives the
// frequency-dependent added mass and damping, and by Haskind's relation the
// diffraction load, which an unbounded-fluid solution cannot: near the
// surface they are what waves do to a vehicle (a sphere with its top 0.3 m
// under the surface: A33 from 295 to 197 kg between ω 0.5 and 6).
//
// What is solved here is the change the free surface makes: the same patches
// solved in an unbounded fluid are subtracted and the infinite-fluid solution
// on the finer panels (PotentialFlow3d) added, so that the coarser patches'
// own discretisation error cancels to first order. A fully submerged body has
// no irregular frequencies (the interior problem is never a free-surface
// one), so none are removed.
//
// Wave numbers (the depth's: k tanh kh = ω²/g): nodes uniform in q = kℓ/(1 +
// kℓ), ℓ the depth of the body's top, from q = 0 (k → 0: the surface a rigid wall, the image source
// of the same sign) to q = 1 (k → ∞: the surface at constant pressure, the image of the opposite
// sign), each limit solved as such; cubic Lagrange in q between.
#pragma once

#include <array>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/triangle_mesh.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

struct FreeSurfaceReport {
    size_t panels = 0;              // patches of the free-surface solve
    int wave_numbers = 0;           // solved, the two limits included
    int iterations = 0;             // GMRES iterations, summed over every solve
    double residual = 0;            // the largest relative residual of every solve
    double top_depth = 0;           // ℓ, m
    double seconds = 0;             // wall time of the solves, or of reading them back
    double wave_number_seconds = 0; // the wave numbers' solves alone, setup left out
    bool from_cache = false;        // read from the disk cache (potential_flow_3d.hpp's folder)
};

// A patch of the free-surface solve, as panel_exciting_load reads it: the
// change in ∫ φ_j n dS the free surface makes, complex, m³ per unit velocity.
struct FreeSurfacePanel {
    Eigen::Vector3d point, area_normal, area_moment;
    Eigen::Matrix<std::complex<double>, 3, 6> potential_flux;
};

class FreeSurfaceFlow {
  public:
    // The body level with its origin `submergence` m down, every face below
    // the surface; `infinite_fluid` the same mesh's unbounded solution.
    FreeSurfaceFlow(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                    const Water &water, double submergence, size_t max_panels,
                    const PotentialFlow3d &infinite_fluid);
    ~FreeSurfaceFlow();

    // At wave frequency ω (rad/s; 0: the rigid-wall limit), interpolated. The
    // damping here is the radiation potentials' own (StripModel takes it by
    // Newman's relation from the exciting load instead: far_field_damping.hpp).
    Matrix6d added_mass(double omega) const;
    Matrix6d damping(double omega) const;
    Matrix6d added_mass_infinite() const;
    // What the free surface adds to the infinite fluid's zero-speed
    // diffraction by Haskind's relation, per metre of wave amplitude.
    std::array<std::complex<double>, 6> diffraction_change(double omega, double heading) const;
    // The patches with their change in ∫ φ_j n dS at ω, interpolated.
    std::vector<FreeSurfacePanel> panels_at(double omega) const;

    // One wave number solved directly, not interpolated: the check of the
    // interpolation (tests).
    struct Solution {
        Matrix6d added_mass, damping;
        std::vector<FreeSurfacePanel> panels;
        int iterations = 0;  // GMRES's
        double residual = 0; // relative, the largest of the six modes'
    };
    Solution solve(double omega) const;

    double submergence() const { return submergence_; }
    const FreeSurfaceReport &report() const { return report_; }

  private:
    struct Impl;
    // The patches, their unbounded solution and the right-hand sides: once,
    // before the first solve.
    void prepare() const;
    // What one wave number's solve hands the next: its source strengths (the
    // first guess) and its matrices' memory. Empty: neither.
    struct Neighbour;
    Solution solve_wave_number(double k, double omega, Neighbour &neighbour) const;
    // The interpolation's variable, and its nodes and weights at ω.
    double q_of(double omega) const;
    // ω of wave number k in the water's depth.
    double frequency(double k) const;
    std::array<std::pair<int, double>, 4> stencil(double omega) const;
    // B's low-frequency power and high-frequency decay, and B over them at
    // a node inside (0, 1).
    double damping_scale(double q) const;
    Matrix6d scaled_damping(int node) const;

    Water water_;
    double submergence_;
    FreeSurfaceReport report_;
    std::unique_ptr<Impl> impl_;
    std::vector<Solution> nodes_;
};

} // namespace undertow::waves
