// The patches of a body under the free surface with the influence of their
// sources: the Rankine part of each patch and of its images in the surface
// and (in finite depth) the floor face by face (patch_influence), and the
// wave part of the Green function one point per patch, at any wave number:
// deep water's (wave_green_function) or finite depth's
// (finite_depth_green_function), whose further images are at least the
// water's depth less the body's height away. What the radiation solve
// (free_surface_flow) and the scattering solve (mean_wave_load, deep water)
// share.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "panel/finite_depth_green_function.hpp"
#include "panel/low_rank_matrix.hpp"
#include "panel/panel_patches.hpp"
#include "undertow/waves/triangle_mesh.hpp"

namespace undertow::waves {

class FreeSurfacePatches {
  public:
    using MatrixXc = Eigen::MatrixXcd;

    // `mesh` the faces the patches index (read here only: the near field's
    // faces go into the Rankine matrices), the body level with its origin
    // `submergence` m down in water `depth` m deep (∞: deep water), every
    // face below the surface and above the floor.
    FreeSurfacePatches(const TriangleMesh &mesh, std::vector<Patch> patches, double submergence,
                       double depth = INFINITY);

    const std::vector<Patch> &patches() const { return patches_; }
    size_t size() const { return patches_.size(); }
    // Unbounded fluid, these patches' own Rankine sources only.
    const Eigen::MatrixXd &rankine_normal_velocity() const { return rankine_k_; }
    const Eigen::MatrixXd &rankine_potential() const { return rankine_s_; }

    // At each collocation point per unit strength on each patch, at wave
    // number k (1/m, the water depth's: k tanh kh = ω²/g; 0: the surface a
    // rigid wall, ∞: at constant pressure):
    // the normal velocity, the jump ½ on the diagonal, and the potential. Held
    // as operators: the real part dense (the patches' own sources, their
    // image, the waves' principal value) and the imaginary part, the
    // outgoing waves' e^{-p} J₀, of low rank.
    class Influence {
      public:
        MatrixXc normal_velocity(const MatrixXc &sigma) const;
        MatrixXc potential(const MatrixXc &sigma) const;
        // The imaginary part's crosses (LowRankMatrix::rank), normal velocity
        // and potential; 0 where there is none.
        std::array<Eigen::Index, 2> imaginary_rank() const;

      private:
        friend class FreeSurfacePatches;
        std::shared_ptr<const Eigen::MatrixXd> real_normal_, real_potential_;
        std::optional<LowRankMatrix> imaginary_normal_, imaginary_potential_;
    };
    // `tolerance`: of the imaginary part's approximation, relative to its own
    // Frobenius norm (0: taken whole, the check of the approximation).
    // `recycled`: an influence no longer needed, whose memory the new one
    // takes over (a fresh 3000-patch pair is 144 MB of page faults).
    Influence influence(double k, double tolerance = kImaginaryTolerance,
                        Influence recycled = {}) const;
    // The unbounded fluid's: the patches' own sources alone.
    Influence unbounded_influence() const;
    static constexpr double kImaginaryTolerance = 1e-10;

    // What the free surface adds to the flow at each patch's centroid, its
    // point source, for strengths `sigma` (n × m) at wave number k (finite,
    // positive; deep water): the velocity, x, y and z (n × m each), of every
    // patch's image and wave part, its own included.
    std::array<MatrixXc, 3> surface_velocity_at_sources(double k, const MatrixXc &sigma) const;

  private:
    struct WavePart {
        double dx = 0, dy = 0, r = 0, f = 0;
        std::complex<double> potential, radial, vertical;
    };
    // At the point (x, y, z) of patch j's source: the real part (the
    // principal value; the outgoing waves' imaginary part left zero), both
    // parts, or (in finite depth; deep water gives both) the imaginary part
    // alone. In finite depth `finite` is the Green function at k (k may then
    // be 0 or ∞), and the part is everything but the source, its surface image
    // and its floor image.
    enum class Parts { real, both, imaginary };
    WavePart wave_part(double k, double x, double y, double z, size_t j, Parts parts = Parts::both,
                       const FiniteDepthGreenFunction *finite = nullptr) const;
    std::optional<FiniteDepthGreenFunction> finite_depth_at(double k) const;

    std::vector<Patch> patches_;
    double submergence_, depth_;
    // What the finite-depth table covers: horizontal distances between any
    // point and source, and their heights (m, up from the surface).
    double reach_ = 0, z_low_ = 0, z_high_ = 0;
    // Collocation points, normals and the patches' source points (area
    // centroids) and areas, in flat arrays for the n² loop of the wave part.
    std::vector<double> px_, py_, pz_, nx_, ny_, nz_, cx_, cy_, cz_, area_;
    Eigen::MatrixXd rankine_k_, rankine_s_;
    // The patches' own sources with their image of the same sign (and in
    // finite depth their image in the floor): every finite wave number's
    // Rankine part.
    std::shared_ptr<const Eigen::MatrixXd> with_image_k_, with_image_s_;
    // In finite depth, the floor's image alone (k → ∞ turns the surface's
    // sign only).
    Eigen::MatrixXd floor_k_, floor_s_;
};

} // namespace undertow::waves
