// Strip theory for a submerged slender body in linear waves of finite depth
// (Salvesen-Tuck-Faltinsen; Milgram's submerged-body form, as in the seed's
// section 4.5), on sections cut from the body's own mesh. Every term is kept
// apart and reported as a complex amplitude per mode, per metre of wave
// amplitude, with the phases and modes of wave_model.hpp.
#pragma once

#include <algorithm>
#include <array>
#include <complex>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "undertow/waves/free_surface_flow.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/rigid_body.hpp"
#include "undertow/waves/section_slicer.hpp"
#include "undertow/waves/triangle_mesh.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

// A lifting surface: force ½ ρ |U| area C_Lα (n·v) along n, v the incident
// orbital velocity at the fin's position.
struct Fin {
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); // body FLU, m
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, body FLU
    double area = 0;                                    // m²
    double lift_slope = 0;                              // 1/rad
};

struct StripOptions {
    bool froude_krylov = true, diffraction = true, fins = true;
    bool forward_speed_terms = true; // STF's U terms and the end terms
    size_t max_panels = 256;         // per section, for the 2-D radiation problem
    // Section coefficients: the infinite-fluid added mass with Haskind wave
    // damping (default), or the 2-D radiation problem with the deep-water free
    // surface, solved per encounter frequency and submergence (frequency
    // domain only: transfer() and radiation(); the time-domain tables and the
    // Cummins kernel keep the infinite-fluid coefficients).
    bool deep_free_surface = false;
    // Calibration of the exciting load (the `calibration` block; undertow
    // diagnose fits them): the sectional added mass and wave damping in the
    // diffraction term, and the fins' lift, each times its scale. The
    // radiation matrices and the Cummins kernel keep the computed values.
    double added_mass_scale = 1, wave_damping_scale = 1, fin_lift_scale = 1;
    // The 3-D corrections (`"corrections": "3d"`, the default): the body's
    // potential flow on its own mesh gives the zero-speed diffraction, the
    // added mass and, through Newman's far-field relation, the damping and
    // the Cummins kernel; Froude-Krylov pitch and yaw come from the whole
    // mesh. Off, the model is strip theory alone.
    bool corrections_3d = true;
    size_t flow_panels = 3000; // most panels of the 3-D solve
    // The free surface in the 3-D solution (deep water; free_surface_flow.hpp):
    // `automatic` where the body's top is less than two of its cross-section
    // sizes under the surface (deeper, the unbounded solution is within 1 % of
    // a BEM's), `on` at every depth, `off` never. With it, the added mass, the
    // damping, the Cummins kernel and the zero-speed diffraction come from the
    // free-surface solution at the condition's submergence.
    enum class FreeSurface3d { automatic, on, off };
    FreeSurface3d free_surface_3d = FreeSurface3d::automatic;
    size_t free_surface_panels = 1200; // most patches of the free-surface solve
    // The body of the mean second-order load (`"body"`): held still (none),
    // or free at the wave frequency with these mass properties; a mass of 0
    // is neutral buoyancy (ρV) and a non-finite centre of gravity the centre
    // of buoyancy.
    std::optional<RigidBody> free_body;
};

class EmbreeSolid;
class MeanWaveLoad;

class StripModel final : public WaveModel {
  public:
    // `solid`, when given, finds the faces that bound no fluid (a fin's root
    // inside the hull) for the 3-D solve to leave out.
    StripModel(const SlicedBody &body, const TriangleMesh &mesh, std::vector<Fin> fins, Water water,
               StripOptions options, const EmbreeSolid *solid = nullptr);
    ~StripModel() override;

    TransferTerms transfer(const WaveCondition &c) const override;
    // The Froude-Krylov load alone, the strips' and the whole mesh's integral
    // (TransferTerms::froude_krylov, froude_krylov_3d), with nothing solved:
    // the cross-check's, which must not start a free-surface solve.
    std::pair<ModeVector, ModeVector> froude_krylov(const WaveCondition &c) const;
    // The sectional damping is taken at the encounter frequency of the
    // nominal speed.
    SpeedSplit speed_split(double omega, double heading, double submergence,
                           double nominal_speed) const override;

    // The 3-D matrices, or strip sums of sectional added mass and damping
    // (surge and roll rows zero), with STF's forward-speed terms, at the
    // encounter frequency of c. allow_free_surface false keeps the
    // infinite-fluid coefficients.
    Radiation radiation(const WaveCondition &c) const override { return radiation(c, true); }
    Radiation radiation(const WaveCondition &c, bool allow_free_surface) const;
    Matrix6d added_mass_infinite(double submergence) const override;
    std::vector<Matrix6d> impulse_response(double submergence, double dt, size_t n) const override;

    // Sectional coefficients (per metre) for tests and figures.
    const std::vector<Eigen::Matrix2d> &section_added_mass() const { return added_mass_; }
    Eigen::Matrix2d section_damping(size_t i, double omega_e, double submergence) const;
    // The free-surface coefficients of section i (deep water), for tests.
    std::pair<Eigen::Matrix2d, Eigen::Matrix2d> section_free_surface(size_t i, double omega,
                                                                     double submergence) const;
    const std::vector<Section> &sections() const { return sections_; }
    // The mesh's own volume between each strip's planes, m³, from its faces
    // (∫ z n_z dS: the cut planes add nothing), each face shared among the
    // strips its x-extent spans. On a sound mesh it is the section area
    // times the strip width.
    std::vector<double> strip_volumes_from_mesh() const;
    const std::vector<Fin> &fins() const { return fins_; }
    const Water &water() const override { return water_; }
    // Harmonics stop near k R, R the body's reach from its origin.
    int heading_harmonics(double k) const override;
    // The 3-D solution, or null when the corrections are off.
    const PotentialFlow3d *flow() const { return flow_.get(); }
    // The free-surface solution with the body origin `submergence` m down,
    // solved at the first call for that depth (seconds) and kept (the latest
    // four); null where the options, the water or the depth leave it out.
    std::shared_ptr<const FreeSurfaceFlow> free_surface(double submergence) const;
    // Whether free_surface() gives a solution at this depth, without solving.
    bool free_surface_applies(double submergence) const;
    // The mean second-order load on the body held in a regular wave
    // (mean_wave_load.hpp), at zero speed: the free surface's Green function
    // in deep water at every depth unless 'free_surface_3d' is off. The
    // solver for a depth is made at its first use and kept (the latest four).
    std::vector<Vector6d> mean_load(double omega, const std::vector<double> &headings,
                                    double submergence) const override;
    std::shared_ptr<const MeanWaveLoad> mean_wave_load(double submergence) const;
    // What went wrong with the disk cache of the 3-D solution, or "".
    const std::string &flow_cache_note() const { return flow_cache_note_; }
    double length() const { return x_max_ - x_min_; }
    double max_section_radius() const { return max_radius_; }
    double z_min() const { return z_min_; }
    double z_max() const { return z_max_; }

  private:
    struct Quad {            // a quadrature point of a section boundary
        double y, z, wy, wz; // position, and n_y dl, n_z dl weights
    };
    struct HullTerms {
        ModeVector fk{}, fk3d{}, d0{}, d1{};
    };
    // with_diffraction false: the Froude-Krylov terms alone, nothing solved.
    HullTerms hull_terms(double k, double omega, double heading, double submergence,
                         double omega_e_for_damping, bool allow_free_surface,
                         bool with_diffraction = true) const;
    ModeVector fin_terms(double k, double omega, double heading, double submergence) const;
    std::vector<Eigen::Matrix2d> damping_at(double omega_e, double submergence) const;
    Matrix6d damping_3d(double omega_e, double submergence) const;
    // Inline: the whole-mesh loop calls it per face.
    double in_water(double z) const { return std::clamp(z, -water_.depth, 0.0); }
    void whole_mesh_quadrature(const TriangleMesh &mesh, const EmbreeSolid *solid);
    RegularWave unit_wave(double omega, double k) const;
    // Added mass and damping of every section at (ω_e, submergence), from
    // whichever model the options name; the free-surface ones are cached.
    struct Coefficients {
        std::vector<Eigen::Matrix2d> a, b;
    };
    Coefficients coefficients_at(double omega_e, double submergence, bool allow_free_surface) const;

    std::vector<Section> sections_;
    std::vector<std::vector<Quad>> quad_;
    std::vector<Eigen::Matrix2d> added_mass_;
    // Whole-mesh quadrature: point, outward normal times area, and its
    // moment about the origin (r × n dS).
    std::vector<Eigen::Vector3d> mesh_point_, mesh_normal_area_, mesh_moment_area_;
    std::vector<std::pair<double, double>> mesh_x_extent_;
    std::vector<int> face_side_; // 0: the face's outer side is inside the solid
    std::shared_ptr<const PotentialFlow3d> flow_;
    std::string flow_cache_note_;
    // What the free-surface solve needs: the mesh and the faces it leaves out.
    TriangleMesh mesh_;
    std::vector<bool> skip_;
    double cross_size_ = 0; // the larger of the mesh's y and z extents, m
    mutable std::mutex free_surface_mutex_;
    mutable std::vector<std::shared_ptr<const FreeSurfaceFlow>> free_surfaces_;
    mutable std::vector<std::shared_ptr<const MeanWaveLoad>> mean_loads_;
    std::vector<Fin> fins_;
    Water water_;
    StripOptions options_;
    double x_min_ = 0, x_max_ = 0, max_radius_ = 0, z_min_ = 0, z_max_ = 0;

    // Sectional damping depends on the encounter frequency and the
    // submergence only: a sweep over headings and speeds reuses it.
    mutable std::mutex cache_mutex_;
    mutable std::map<std::pair<double, double>, std::vector<Eigen::Matrix2d>> damping_cache_;
    mutable std::map<std::pair<double, double>, Coefficients> free_surface_cache_;
    mutable std::map<std::pair<double, double>, Matrix6d> damping_3d_cache_;
};

} // namespace undertow::waves
