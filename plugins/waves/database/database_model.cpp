#include "undertow/waves/database_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "database/cubic_spline.hpp"
#include "database/monotone_cubic.hpp"
#include "sea/radiation_kernel.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// The interpolation works on X e^{kd} and B e^{2kd}; past e^{600} (short
// waves deep down, where the loads are nil) the factor is held, so that it
// never overflows to inf and gives inf times 0.
double decay_undone(double exponent) { return std::exp(std::min(exponent, 600.0)); }

// Modes that change sign in the port-starboard mirror: sway, roll, yaw.
constexpr bool kOdd[6] = {false, true, false, true, false, true};

std::string degrees(double rad) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", rad * 180 / std::numbers::pi);
    return buf;
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return buf;
}

// Rounding noise stands where symmetry makes an entry zero (FORMATS.md: under
// 5e-13 SI); a real coupling is far above a millionth of the largest entry.
constexpr double kSymmetryNoise = 1e-6;

bool port_starboard_symmetric(const HydroDatabase &db) {
    double amax = 0, cross = 0;
    for (const auto *v : {&db.added_mass, &db.damping})
        for (const Matrix6d &m : *v)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) {
                    const double x = std::fabs(m(i, j));
                    if (kOdd[i] == kOdd[j])
                        amax = std::max(amax, x);
                    else
                        cross = std::max(cross, x);
                }
    if (cross > kSymmetryNoise * amax) return false;
    // In waves along the body's axis the odd modes feel nothing.
    double xmax = 0, odd = 0;
    bool axial = false;
    const size_t nb = db.heading.size();
    for (size_t n = 0; n < db.excitation.size(); ++n) {
        const double b = db.heading[n % nb];
        const bool along = std::fabs(b) < 1e-9 || std::fabs(b - std::numbers::pi) < 1e-9;
        axial = axial || along;
        for (int j = 0; j < 6; ++j) {
            xmax = std::max(xmax, std::abs(db.excitation[n][j]));
            if (along && kOdd[j]) odd = std::max(odd, std::abs(db.excitation[n][j]));
        }
    }
    return axial && odd <= kSymmetryNoise * xmax;
}

} // namespace

DatabaseModel::DatabaseModel(HydroDatabase db) : db_(std::move(db)) {
    for (double w : db_.omega) k_.push_back(wave_number(w, db_.water.depth, db_.water.gravity));
    const size_t nb = db_.heading.size();
    for (size_t h = 0; h < nb; ++h) {
        heading_.push_back(db_.heading[h]);
        source_row_.push_back(h);
        mirrored_.push_back(false);
    }
    if (port_starboard_symmetric(db_)) {
        size_t added = 0;
        for (size_t h = 0; h < nb; ++h) {
            const double m = std::fmod(kTwoPi - db_.heading[h], kTwoPi);
            const bool present = std::any_of(heading_.begin(), heading_.end(), [&](double x) {
                return std::fabs(std::remainder(x - m, kTwoPi)) < 1e-9;
            });
            if (present) continue;
            heading_.push_back(m);
            source_row_.push_back(h);
            mirrored_.push_back(true);
            ++added;
        }
        std::vector<size_t> order(heading_.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](size_t a, size_t b) { return heading_[a] < heading_[b]; });
        std::vector<double> h2;
        std::vector<size_t> r2;
        std::vector<bool> m2;
        for (size_t i : order) {
            h2.push_back(heading_[i]);
            r2.push_back(source_row_[i]);
            m2.push_back(mirrored_[i]);
        }
        heading_ = h2;
        source_row_ = r2;
        mirrored_ = m2;
        if (added)
            notes_.push_back("the body is symmetric port and starboard (its couplings and its "
                             "sway, roll and yaw in waves along its axis vanish): " +
                             std::to_string(added) + " headings added by the mirror");
    }
    // Periodic when the gap across 360 deg is no wider than the widest
    // inside the table.
    if (heading_.size() >= 3) {
        double widest = 0;
        for (size_t i = 1; i < heading_.size(); ++i)
            widest = std::max(widest, heading_[i] - heading_[i - 1]);
        const double wrap = heading_.front() + kTwoPi - heading_.back();
        periodic_ = wrap <= widest * (1 + 1e-9);
    }
    heading_spline_ = std::make_unique<const CubicSpline>(heading_, periodic_ ? kTwoPi : 0.0);
    omega_spline_ = std::make_unique<const CubicSpline>(db_.omega);
    if (!periodic_)
        notes_.push_back("the headings cover " + degrees(heading_.front()) + " to " +
                         degrees(heading_.back()) +
                         " deg only: loads outside are held at the nearest end");
    if (db_.added_mass_infinite) {
        added_mass_inf_ = *db_.added_mass_infinite;
        notes_.push_back("A(inf) from the file's infinite-frequency rows");
    } else {
        added_mass_inf_ = db_.added_mass.back();
        double bmax = 0, btop = 0;
        for (const Matrix6d &b : db_.damping)
            bmax = std::max(bmax, b.diagonal().cwiseAbs().maxCoeff());
        btop = db_.damping.back().diagonal().cwiseAbs().maxCoeff();
        notes_.push_back("A(inf) taken as A at the top frequency, " + number(db_.omega.back()) +
                         " rad/s, where the damping is " + number(bmax > 0 ? btop / bmax : 0.0) +
                         " of its largest");
    }
}

DatabaseModel::~DatabaseModel() = default;

double DatabaseModel::depth_factor(double k, double submergence, int mode) const {
    const double z = -submergence, z0 = -db_.submergence, h = db_.water.depth;
    if (z == z0) return 1;
    if (!std::isfinite(h) || k * h > 20) return decay_undone(k * (z - z0));
    // Heave and pitch follow the vertical orbital motion, the rest the
    // horizontal (as the time-domain table scales them).
    if (mode == 2 || mode == 4) return std::sinh(k * (z + h)) / std::sinh(k * (z0 + h));
    return std::cosh(k * (z + h)) / std::cosh(k * (z0 + h));
}

ModeVector DatabaseModel::excitation_at(const std::vector<ModeVector> &table, double omega,
                                        double heading, double submergence) const {
    const size_t nw = db_.omega.size(), nb = db_.heading.size(), nh = heading_.size();
    double beta = std::fmod(heading, kTwoPi);
    if (beta < 0) beta += kTwoPi;
    // Not periodic: a heading just below 360 may be nearer the table's start.
    if (!periodic_ && beta > heading_.back() &&
        beta - kTwoPi >= heading_.front() - (beta - heading_.back()))
        beta -= kTwoPi;
    std::vector<double> wh, ww;
    heading_spline_->weights(beta, wh);
    omega_spline_->weights(omega, ww);
    const double d = db_.submergence;
    const double k = wave_number(omega, db_.water.depth, db_.water.gravity);
    ModeVector out{};
    for (size_t j = 0; j < 6; ++j) {
        cplx x = 0;
        for (size_t wi = 0; wi < nw; ++wi) {
            if (ww[wi] == 0) continue;
            cplx at = 0;
            for (size_t h = 0; h < nh; ++h) {
                if (wh[h] == 0) continue;
                const cplx v = table[wi * nb + source_row_[h]][j];
                at += wh[h] * (mirrored_[h] && kOdd[j] ? -v : v);
            }
            x += ww[wi] * decay_undone(k_[wi] * d) * at;
        }
        // Long waves: every exciting load goes with the wave's slope, k.
        if (omega < db_.omega.front()) x *= k / k_.front();
        out[j] = x / decay_undone(k * d) * depth_factor(k, submergence, static_cast<int>(j));
    }
    return out;
}

TransferTerms DatabaseModel::transfer(const WaveCondition &c) const {
    TransferTerms t;
    t.k = wave_number(c.omega, db_.water.depth, db_.water.gravity);
    t.omega_e = encounter_frequency(c.omega, t.k, c.speed, c.heading);
    t.total = excitation_at(db_.excitation, c.omega, c.heading, c.submergence);
    if (db_.split) {
        t.froude_krylov = excitation_at(db_.froude_krylov, c.omega, c.heading, c.submergence);
        t.diffraction = excitation_at(db_.diffraction, c.omega, c.heading, c.submergence);
        t.froude_krylov_3d = t.froude_krylov;
    }
    return t;
}

WaveModel::SpeedSplit DatabaseModel::speed_split(double omega, double heading, double submergence,
                                                 double) const {
    SpeedSplit s;
    s.hull0 = excitation_at(db_.excitation, omega, heading, submergence);
    return s;
}

Radiation DatabaseModel::radiation(const WaveCondition &c) const {
    const double k = wave_number(c.omega, db_.water.depth, db_.water.gravity);
    const double we = std::fabs(encounter_frequency(c.omega, k, c.speed, c.heading));
    const double ke = we > 0 ? wave_number(we, db_.water.depth, db_.water.gravity) : 0.0;
    const size_t nw = db_.omega.size();
    // B goes to 0 with ω: a sample there keeps the interpolant honest below
    // the table.
    std::vector<double> w{0.0}, a(nw), b{0.0};
    for (double x : db_.omega) w.push_back(x);
    const std::span<const double> wa(w.data() + 1, nw);
    const double d = db_.submergence;
    Radiation r;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            b.resize(1);
            for (size_t n = 0; n < nw; ++n) {
                a[n] = db_.added_mass[n](i, j);
                b.push_back(db_.damping[n](i, j) * decay_undone(2 * k_[n] * d));
            }
            r.added_mass(i, j) = monotone_cubic(wa, a, we);
            r.damping(i, j) = monotone_cubic(w, b, we) / decay_undone(2 * ke * d);
        }
    return r;
}

Matrix6d DatabaseModel::added_mass_infinite(double) const { return added_mass_inf_; }

std::vector<Matrix6d> DatabaseModel::impulse_response(double, double dt, size_t n) const {
    const size_t m = 2000;
    const double dw = db_.omega.back() / static_cast<double>(m);
    std::vector<Matrix6d> b(m + 1, Matrix6d::Zero());
    for (size_t j = 1; j <= m; ++j) {
        WaveCondition c;
        c.omega = static_cast<double>(j) * dw;
        b[j] = radiation(c).damping;
    }
    return radiation_kernel(b, dw, dt, n);
}

int DatabaseModel::heading_harmonics(double) const {
    // The interpolant is a cubic between samples: 45 harmonics hold it to
    // about 1e-4 of its size.
    return 45;
}

std::vector<std::string> DatabaseModel::condition_warnings(const WaveCondition &c) const {
    std::vector<std::string> w;
    const double lo = db_.omega.front(), hi = db_.omega.back();
    if (c.omega < lo * (1 - 1e-9) || c.omega > hi * (1 + 1e-9))
        w.push_back("database: " + number(c.omega) + " rad/s is outside its frequencies (" +
                    number(lo) + " to " + number(hi) + " rad/s): " +
                    (c.omega < lo ? "the load is scaled down with k from the lowest"
                                  : "the load is held at the highest, times the wave's decay"));
    if (!periodic_) {
        double beta = std::fmod(c.heading, kTwoPi);
        if (beta < 0) beta += kTwoPi;
        if (beta < heading_.front() - 1e-9 || beta > heading_.back() + 1e-9)
            w.push_back("database: heading " + degrees(beta) + " deg is outside its directions (" +
                        degrees(heading_.front()) + " to " + degrees(heading_.back()) +
                        " deg): the load is held at the nearest");
    }
    if (c.speed != 0)
        w.push_back("database: a zero-speed solution at " + number(c.speed) +
                    " m/s: the radiation coefficients are taken at the encounter frequency, and "
                    "nothing else depends on the speed");
    if (std::fabs(c.submergence - db_.submergence) > 1e-6 * db_.submergence)
        w.push_back(
            "database: computed " + number(db_.submergence) + " m down, used at " +
            number(c.submergence) +
            " m: the exciting load is scaled by the wave's decay, the coefficients are not");
    return w;
}

std::vector<Vector6d> DatabaseModel::mean_load(double, const std::vector<double> &, double) const {
    throw undertow::Error(ENV_ERROR,
                          "a BEM database holds first-order coefficients only, so no mean "
                          "second-order load: use the mesh (strip) model for it");
}

} // namespace undertow::waves
