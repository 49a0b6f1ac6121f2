#include "undertow/waves/hydro_database.hpp"

#include <cmath>
#include <numbers>

#include "undertow/sdk/error.hpp"

namespace undertow::waves {

namespace {

[[noreturn]] void fail(const HydroDatabase &db, const std::string &what) {
    throw Error(ENV_ERROR, db.source + ": " + what);
}

double largest(const std::vector<ModeVector> &v) {
    double m = 0;
    for (const auto &x : v)
        for (const auto &c : x) m = std::max(m, std::abs(c));
    return m;
}

} // namespace

void check_database(const HydroDatabase &db) {
    const size_t nw = db.omega.size(), nb = db.heading.size();
    if (nw == 0) fail(db, "no frequencies");
    if (nb == 0) fail(db, "no wave directions");
    for (size_t i = 0; i < nw; ++i) {
        if (!(db.omega[i] > 0) || !std::isfinite(db.omega[i]))
            fail(db,
                 "frequency " + std::to_string(db.omega[i]) + " rad/s is not finite and positive");
        if (i && !(db.omega[i] > db.omega[i - 1]))
            fail(db, "frequency " + std::to_string(db.omega[i]) + " rad/s given twice");
    }
    for (size_t i = 0; i < nb; ++i) {
        if (!(db.heading[i] >= 0 && db.heading[i] < 2 * std::numbers::pi))
            fail(db, "wave direction outside [0, 360) deg after conversion");
        if (i && !(db.heading[i] - db.heading[i - 1] > 1e-9))
            fail(db, "wave direction " + std::to_string(db.heading[i] * 180 / std::numbers::pi) +
                         " deg given twice");
    }
    if (db.added_mass.size() != nw || db.damping.size() != nw)
        fail(db, "added mass or damping not given at every frequency");
    if (db.excitation.size() != nw * nb ||
        (db.split && (db.froude_krylov.size() != nw * nb || db.diffraction.size() != nw * nb)))
        fail(db, "exciting force not given at every frequency and direction");
    // The strips model's ranges (waves_config.cpp): a depth of a nanometre or
    // a body 10^9 m down gave loads of 10^195 with status OK.
    auto outside = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
    if (outside(db.water.density, 1.0, 1e5))
        fail(db,
             "water density " + std::to_string(db.water.density) + " kg/m3 is outside 1 to 1e5");
    if (outside(db.water.gravity, 0.1, 100.0))
        fail(db, "gravity " + std::to_string(db.water.gravity) + " m/s2 is outside 0.1 to 100");
    if (!std::isinf(db.water.depth) && outside(db.water.depth, 0.01, 1e5))
        fail(db, "water depth " + std::to_string(db.water.depth) +
                     " m is outside 0.01 to 1e5 (or infinite: deep water)");
    if (outside(db.submergence, 1e-3, 1e5))
        fail(db, "the body origin must be below the surface, 1e-3 to 1e5 m down (it is " +
                     std::to_string(db.submergence) + " m)");
    if (db.submergence >= db.water.depth)
        fail(db, "the body origin (" + std::to_string(db.submergence) +
                     " m down) is at or below the sea floor (" + std::to_string(db.water.depth) +
                     " m)");
    for (double w : db.omega)
        if (outside(w, 1e-3, 1000.0))
            fail(db, "frequency " + std::to_string(w) +
                         " rad/s is outside 0.001 to 1000 rad/s (a table in periods, or in Hz?)");
    // Headings in radians written where degrees belong: several directions
    // that all lie within 2 pi degrees.
    if (nb > 1 && db.heading.back() - db.heading.front() < 6.3 * std::numbers::pi / 180)
        fail(db,
             "the " + std::to_string(nb) + " wave directions span only " +
                 std::to_string((db.heading.back() - db.heading.front()) * 180 / std::numbers::pi) +
                 " deg: were radians written where the file's unit is degrees?");
    for (size_t i = 0; i < nw; ++i)
        if (!db.added_mass[i].allFinite() || !db.damping[i].allFinite())
            fail(db,
                 "added mass or damping not finite at " + std::to_string(db.omega[i]) + " rad/s");
    if (db.added_mass_infinite && !db.added_mass_infinite->allFinite())
        fail(db, "infinite-frequency added mass not finite");
    if (!db.hydrostatics.allFinite()) fail(db, "hydrostatics not finite");
    for (const auto *v : {&db.excitation, &db.froude_krylov, &db.diffraction})
        for (const auto &x : *v)
            for (const auto &c : x)
                if (!std::isfinite(c.real()) || !std::isfinite(c.imag()))
                    fail(db, "an exciting force that is not finite");
    // The total against its parts: both are printed to 7 digits (WAMIT) or
    // stored as doubles (Capytaine), so a gap above 1e-4 of the largest is
    // a file that does not hold one solution.
    if (db.split) {
        const double scale = std::max(largest(db.excitation), 1e-300);
        for (size_t n = 0; n < db.excitation.size(); ++n)
            for (int j = 0; j < 6; ++j)
                if (std::abs(db.excitation[n][j] - db.froude_krylov[n][j] - db.diffraction[n][j]) >
                    1e-4 * scale)
                    fail(db, "the excitation is not Froude-Krylov plus diffraction at " +
                                 std::to_string(db.omega[n / nb]) + " rad/s, " +
                                 std::to_string(db.heading[n % nb] * 180 / std::numbers::pi) +
                                 " deg, mode " + std::to_string(j + 1));
    }
}

HydroDatabase read_database_file(const std::string &path, const WamitSettings &wamit) {
    return path.ends_with(".nc") ? read_capytaine(path) : read_wamit(path, wamit);
}

} // namespace undertow::waves
