// The 3-D flow about the body that strip theory approximates section by
// section: constant-strength Rankine source panels (Hess and Smith 1964) on
// the body's own mesh, fins included, in unbounded fluid. Solved once per
// mesh for the six rigid-body radiation potentials; from them follow the
// added mass, the diffraction load by Haskind's relation and, with the
// exciting load over all headings, the wave damping (far_field_damping.hpp).
//
// Unbounded fluid: the free surface and the bottom are left out of the
// potentials. For a body two diameters or more below the surface the BEM's
// added mass varies with frequency by under 1 % (docs/waves.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "undertow/waves/triangle_mesh.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

struct FlowPanel {
    Eigen::Vector3d point;       // area centroid, body FLU, m
    Eigen::Vector3d area_normal; // Σ n dS over the panel, outward, m²
    Eigen::Vector3d area_moment; // Σ r × n dS about the body origin, m³
    // ∫ φ_j n dS over the panel's faces, each face with its own potential
    // and normal: column j per unit velocity of mode j, m³ (rotations: m⁴
    // per rad/s). A flow whose velocity u is nearly uniform over the panel
    // has ∫ φ_j (u · n) dS = u · potential_flux.col(j).
    Eigen::Matrix<double, 3, 6> potential_flux;
};

struct FlowSolveReport {
    size_t faces = 0, panels = 0, faces_inside = 0; // of the mesh as given
    size_t faces_solved = 0;                        // the faces in water after refinement
    int refinement_levels = 0; // times each face was split in four (panel_refinement.hpp)
    double length = 0;         // the mesh's bounding-box diagonal, m
    int iterations = 0;        // GMRES iterations, summed over the six modes
    double residual = 0;       // largest relative residual of the six
    double asymmetry = 0;      // |A - Aᵀ| / |A|: the discretisation's own error estimate
    // The mesh is its own mirror image in y = 0 (every vertex has its
    // mirror): its loads must be too, and are made so (mirror_symmetric()).
    bool port_starboard = false;
    // The same faces solved in half as many panels (none: 0).
    size_t coarse_panels = 0;
    Matrix6d coarse_added_mass = Matrix6d::Zero();
};

// The added mass at the two panel sizes: the largest relative change of a
// diagonal term between them (the rotations a body's size makes negligible
// left out) and the Richardson estimate A_fine + (A_fine - A_coarse)/(√2 - 1)
// (flat constant panels err to first order in their size, √2 times larger).
struct FlowConvergence {
    bool solved = false;
    double largest_change = 0;
    int mode = -1;
    Matrix6d richardson = Matrix6d::Zero();
};

class PotentialFlow3d {
  public:
    // `skip_face[f]` leaves face f out (a fin's root inside the hull: it
    // bounds no fluid). The mesh is body FLU, outward normals. A mesh with
    // fewer than two faces per panel is refined first, and the solve is
    // repeated on half the panels to measure its convergence.
    PotentialFlow3d(const TriangleMesh &mesh, const std::vector<bool> &skip_face, double density,
                    size_t max_panels);
    // A solution as it was solved before (read back from the disk cache).
    PotentialFlow3d(std::vector<FlowPanel> panels, const Matrix6d &added_mass,
                    const FlowSolveReport &report)
        : panels_(std::move(panels)), added_mass_(added_mass), report_(report) {}

    const Matrix6d &added_mass() const { return added_mass_; } // kg, kg m, kg m²
    const std::vector<FlowPanel> &panels() const { return panels_; }
    const FlowSolveReport &report() const { return report_; }
    FlowConvergence convergence() const;

    // The projection onto a body symmetric port and starboard: sway, roll and
    // yaw (modes 1, 3, 5) change sign in the mirror, the rest do not, so a
    // load in beta is the mean of itself and its mirror's in -beta, and a
    // matrix loses its couplings between the two groups. The panels' own
    // grouping is not symmetric, and without this it couples sway with pitch
    // by its error (A25 = 0.021 kg m on the REMUS hull: 4° in its beam-sea
    // pitch).
    static constexpr int kMirrorSign[6] = {1, -1, 1, -1, 1, -1};
    static Matrix6d mirror_symmetric(const Matrix6d &m);

  private:
    std::vector<FlowPanel> panels_;
    Matrix6d added_mass_ = Matrix6d::Zero();
    FlowSolveReport report_;
};

} // namespace undertow::waves

namespace undertow::waves {

// The solution for this mesh, skip list, density and panel count, solved once
// per process: models built again for the same mesh (a sweep, undertow
// diagnose's instances, a host's reconfiguration) share it. The latest eight
// are kept. Thread-safe; the same inputs give the same bits whoever solved them.
// Solutions are also kept on disk, one file per input, and read back by later
// processes (an ensemble's workers, a test suite, the next run): the same bits
// again. The folder is UNDERTOW_FLOW_CACHE ("off": none), else
// $XDG_CACHE_HOME/undertow, else ~/.cache/undertow; it is made private (0700)
// and must be this user's, and holds at most UNDERTOW_FLOW_CACHE_MAX_MB
// (default 2048) of solutions, the least recently written going first. A file
// that is not exactly what was written (truncated, another version, another
// mesh behind a colliding name, numbers that fail its checksum, not a regular
// file of this user's) is ignored and the body solved. Files are created
// exclusively and renamed into place. A cache that cannot be used or written
// sets *note, once per process.
std::shared_ptr<const PotentialFlow3d> shared_potential_flow(const TriangleMesh &mesh,
                                                             const std::vector<bool> &skip_face,
                                                             double density, size_t max_panels,
                                                             std::string *note = nullptr);

// The cache's reader on one file, with every check above; null when the file
// is not a solution for these inputs. For the fuzzer and the tests.
std::shared_ptr<const PotentialFlow3d> read_flow_cache_file(const std::string &path,
                                                            const TriangleMesh &mesh,
                                                            const std::vector<bool> &skip_face,
                                                            double density, size_t max_panels);
// The name ("flow-<hash>.bin") the cache gives the solution for these inputs.
std::string flow_cache_file_name(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                                 double density, size_t max_panels);

} // namespace undertow::waves
