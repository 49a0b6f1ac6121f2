// What the wave plugin asks of a frequency-domain model of the body's wave
// loads, whichever computes it: strip theory on the body's mesh
// (strip_model.hpp) or a BEM code's tabulated coefficients
// (hydro_database.hpp). The time-domain tables, the calibration and the
// entry points are written once against this.
//
// Phases (physics.md section 1): a load is Re{X e^{i ω_e t}} when the
// elevation at the body origin is Re{e^{i ω_e t}}. Modes, body FLU, about the
// body origin: 0 surge, 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw (N and N m
// per m of wave amplitude).
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace undertow::waves {

using cplx = std::complex<double>;
using ModeVector = std::array<cplx, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Water {
    double density = 1025.0;                                // kg/m³
    double gravity = 9.81;                                  // m/s²
    double depth = std::numeric_limits<double>::infinity(); // m; infinite: deep water
};

struct WaveCondition {
    double omega = 1.0;       // absolute wave frequency, rad/s
    double heading = 0.0;     // β, rad: 0 following, π/2 waves towards the body's left, π head
    double speed = 0.0;       // U, m/s, forward along body x
    double submergence = 1.0; // depth of the body origin below the mean surface, m
};

struct TransferTerms {
    double k = 0, omega_e = 0;
    // Strips for sway and heave; the whole mesh for surge and roll, and with
    // the 3-D corrections for pitch and yaw too. A database: its own split.
    ModeVector froude_krylov{};
    ModeVector froude_krylov_3d{}; // incident pressure over the whole mesh, every mode
    // Zero speed: the 3-D potentials by Haskind's relation (corrections on),
    // or the sectional added mass and damping times the incident flow. The
    // forward-speed part is STF's, from the sections, in both.
    ModeVector diffraction{};
    ModeVector fins{};
    ModeVector total{};
};

struct Radiation {
    Matrix6d added_mass = Matrix6d::Zero(); // kg, kg m, kg m²
    Matrix6d damping = Matrix6d::Zero();    // kg/s, kg m/s, kg m²/s
};

class WaveModel {
  public:
    virtual ~WaveModel() = default;

    virtual TransferTerms transfer(const WaveCondition &c) const = 0;

    // The exciting load split by how it depends on the speed, for the
    // time-domain tables: hull(U) = hull0 + U·hull1 and fins(U) = |U|·fins1,
    // with any frequency-dependent coefficient taken at the encounter
    // frequency of `nominal_speed`.
    struct SpeedSplit {
        ModeVector hull0{}, hull1{}, fins1{};
    };
    virtual SpeedSplit speed_split(double omega, double heading, double submergence,
                                   double nominal_speed) const = 0;

    // Added mass and damping at the encounter frequency of c.
    virtual Radiation radiation(const WaveCondition &c) const = 0;
    // Cummins: the infinite-frequency added mass with the body origin
    // `submergence` m down, and the radiation impulse response K(t) = (2/π)
    // ∫ B(ω) cos ωt dω at t = i·dt, zero speed.
    virtual Matrix6d added_mass_infinite(double submergence) const = 0;
    virtual std::vector<Matrix6d> impulse_response(double submergence, double dt,
                                                   size_t n) const = 0;

    // The mean second-order load on the body held level in a regular wave of
    // frequency ω and each heading, with its origin `submergence` m down,
    // per square metre of wave amplitude (N/m², N m/m²), at zero speed.
    // Throws undertow::Error where the model has none.
    virtual std::vector<Vector6d> mean_load(double omega, const std::vector<double> &headings,
                                            double submergence) const = 0;

    virtual const Water &water() const = 0;
    // How many harmonics in heading the exciting load holds at wave number
    // k (1/m): the time-domain tables sample 2M+1 headings.
    virtual int heading_harmonics(double k) const = 0;
};

} // namespace undertow::waves
