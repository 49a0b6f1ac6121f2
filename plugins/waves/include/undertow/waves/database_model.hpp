// A BEM database as the wave model (`"model": "database"`): the exciting
// load, the added mass and the damping interpolated from the file's table,
// behind the same entry points as strip theory. What it does beyond the
// table, each said by a warning where it applies (docs/waves.md):
//  - frequency: a not-a-knot cubic spline of X e^{k d}, and a monotone
//    cubic (PCHIP, which keeps B positive) of A and of B e^{2 k d}, d the
//    database's submergence: the incident wave's decay with depth is carried
//    exactly and only the body's response is interpolated. Below the table,
//    X falls with k (the long-wave limit) and B to 0 at ω = 0; above it,
//    X e^{k d}, B e^{2 k d} and A are held.
//  - heading: a periodic cubic spline over the circle when the table
//    covers it, given or by the port-starboard mirror of a symmetric body;
//    otherwise a not-a-knot spline held at the ends.
//  - depth: a submergence other than the database's scales the exciting load
//    by the incident wave's decay; the coefficients are not changed.
//  - speed: none in a zero-speed database. The radiation coefficients are
//    taken at the encounter frequency, the exciting load at the wave's.
//  - A(∞): the file's when it holds ω = ∞, else A at the table's top
//    frequency. The Cummins kernel integrates B up to that frequency.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "undertow/waves/hydro_database.hpp"
#include "undertow/waves/wave_model.hpp"

namespace undertow::waves {

class CubicSpline;

class DatabaseModel final : public WaveModel {
  public:
    explicit DatabaseModel(HydroDatabase db);
    ~DatabaseModel() override;

    TransferTerms transfer(const WaveCondition &c) const override;
    SpeedSplit speed_split(double omega, double heading, double submergence,
                           double nominal_speed) const override;
    Radiation radiation(const WaveCondition &c) const override;
    Matrix6d added_mass_infinite(double submergence) const override;
    std::vector<Matrix6d> impulse_response(double submergence, double dt, size_t n) const override;
    // A database's first-order coefficients hold no mean load: throws.
    std::vector<Vector6d> mean_load(double omega, const std::vector<double> &headings,
                                    double submergence) const override;
    const Water &water() const override { return db_.water; }
    int heading_harmonics(double k) const override;

    const HydroDatabase &database() const { return db_; }
    // How the table was read: the mirror, the A(∞), the heading coverage.
    const std::vector<std::string> &notes() const { return notes_; }
    // Where a condition leaves what the table holds: empty when it does not.
    std::vector<std::string> condition_warnings(const WaveCondition &c) const;
    bool covers_every_heading() const { return periodic_; }

  private:
    ModeVector excitation_at(const std::vector<ModeVector> &table, double omega, double heading,
                             double submergence) const;
    double depth_factor(double k, double submergence, int mode) const;

    HydroDatabase db_;
    // Headings of the interpolation, the mirror images included, and for
    // each its row in the table and the sign each mode takes.
    std::vector<double> heading_;
    std::vector<size_t> source_row_;
    std::vector<bool> mirrored_;
    bool periodic_ = false;
    std::unique_ptr<const CubicSpline> heading_spline_, omega_spline_;
    std::vector<double> k_; // wave number of each table frequency
    Matrix6d added_mass_inf_;
    std::vector<std::string> notes_;
};

} // namespace undertow::waves
