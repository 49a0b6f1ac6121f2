// WAMIT numeric output (WAMIT user manual, chapter 4): whitespace-separated
// rows without a header, values made dimensionless by ρ, g and ULEN, phases
// for e^{+iωt}, β in degrees. Pairs and modes a file leaves out are zero.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/hydro_database.hpp"

namespace undertow::waves {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// The files print PER with 7 significant digits.
constexpr double kFrequencyMatch = 1e-5;

struct Row {
    size_t line;
    std::vector<double> v;
};

std::vector<Row> rows(const std::string &path, size_t min_cols, size_t max_cols) {
    const std::string text = read_regular_file(path, "WAMIT file");
    std::vector<Row> out;
    std::istringstream in(text);
    std::string line;
    size_t n = 0;
    while (std::getline(in, line)) {
        ++n;
        std::vector<double> v;
        const char *p = line.c_str();
        while (true) {
            while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
            if (!*p) break;
            char *end = nullptr;
            const double x = std::strtod(p, &end);
            if (end == p)
                throw Error(ENV_ERROR, path + ": line " + std::to_string(n) + ": not a number");
            if (!std::isfinite(x))
                throw Error(ENV_ERROR,
                            path + ": line " + std::to_string(n) + ": a value that is not finite");
            v.push_back(x);
            p = end;
        }
        if (v.empty()) continue;
        if (v.size() < min_cols || v.size() > max_cols)
            throw Error(ENV_ERROR,
                        path + ": line " + std::to_string(n) + ": " + std::to_string(v.size()) +
                            " columns, expected " + std::to_string(min_cols) +
                            (max_cols != min_cols ? "-" + std::to_string(max_cols) : ""));
        out.push_back({n, std::move(v)});
    }
    if (out.empty()) throw Error(ENV_ERROR, path + ": no rows");
    return out;
}

int mode_index(const std::string &path, const Row &r, double x) {
    if (x != std::floor(x) || x < 1 || x > 6)
        throw Error(ENV_ERROR, path + ": line " + std::to_string(r.line) + ": mode " +
                                   std::to_string(x) + " is not one of 1-6 (a 6x6 rigid body)");
    return static_cast<int>(x) - 1;
}

bool rotational(int i) { return i >= 3; }

// The frequencies of a file, ascending, matched with a tolerance.
size_t frequency_slot(std::vector<double> &grid, double omega) {
    for (size_t i = 0; i < grid.size(); ++i)
        if (std::fabs(grid[i] - omega) <= kFrequencyMatch * omega) return i;
    grid.push_back(omega);
    return grid.size() - 1;
}

std::string stem_of(const std::string &path) {
    for (const char *ext : {".1", ".3", ".3fk", ".3sc", ".hst"}) {
        const std::string e = ext;
        if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0)
            return path.substr(0, path.size() - e.size());
    }
    return path;
}

// One exciting-force file, on the grid of the .1 file.
std::vector<ModeVector> read_exciting(const std::string &path, const std::vector<double> &omega,
                                      std::vector<double> &headings_deg, double scale_force,
                                      double ulen) {
    const auto r = rows(path, 7, 7);
    std::map<std::pair<size_t, size_t>, ModeVector> at;
    std::vector<double> betas;
    for (const Row &row : r) {
        const double per = row.v[0];
        if (!(per > 0))
            throw Error(ENV_ERROR, path + ": line " + std::to_string(row.line) +
                                       ": period must be positive for an exciting force");
        const double w = kTwoPi / per;
        size_t wi = omega.size();
        for (size_t i = 0; i < omega.size(); ++i)
            if (std::fabs(omega[i] - w) <= kFrequencyMatch * w) wi = i;
        if (wi == omega.size())
            throw Error(ENV_ERROR, path + ": line " + std::to_string(row.line) + ": period " +
                                       std::to_string(per) + " s is not in the .1 file");
        size_t bi = betas.size();
        for (size_t i = 0; i < betas.size(); ++i)
            if (std::fabs(betas[i] - row.v[1]) < 1e-6) bi = i;
        if (bi == betas.size()) betas.push_back(row.v[1]);
        const int j = mode_index(path, row, row.v[2]);
        const double dim = scale_force * std::pow(ulen, rotational(j) ? 3 : 2);
        at[{wi, bi}][static_cast<size_t>(j)] = cplx(row.v[5], row.v[6]) * dim;
    }
    if (headings_deg.empty()) headings_deg = betas;
    if (betas.size() != headings_deg.size())
        throw Error(ENV_ERROR, path + ": " + std::to_string(betas.size()) +
                                   " headings against the .3 file's " +
                                   std::to_string(headings_deg.size()));
    std::vector<ModeVector> out(omega.size() * headings_deg.size());
    for (size_t wi = 0; wi < omega.size(); ++wi)
        for (size_t h = 0; h < headings_deg.size(); ++h) {
            size_t bi = betas.size();
            for (size_t i = 0; i < betas.size(); ++i)
                if (std::fabs(betas[i] - headings_deg[h]) < 1e-6) bi = i;
            const auto it = at.find({wi, bi});
            if (bi == betas.size() || it == at.end())
                throw Error(ENV_ERROR, path + ": no rows for " + std::to_string(omega[wi]) +
                                           " rad/s at heading " + std::to_string(headings_deg[h]) +
                                           " deg (a missing frequency or heading)");
            out[wi * headings_deg.size() + h] = it->second;
        }
    return out;
}

} // namespace

HydroDatabase read_wamit(const std::string &path, const WamitSettings &s) {
    const std::string stem = stem_of(path);
    const double rho = s.water.density, g = s.water.gravity, L = s.ulen;
    HydroDatabase db;
    db.source = stem + ".{1,3}";
    db.water = s.water;
    db.submergence = s.submergence;

    // .1: PER I J A [B]; PER = 0 is ω = ∞ (A only), PER = -1 is ω = 0.
    const std::string f1 = stem + ".1";
    const auto r1 = rows(f1, 4, 5);
    std::vector<double> omega;
    for (const Row &r : r1)
        if (r.v[0] > 0) frequency_slot(omega, kTwoPi / r.v[0]);
    std::sort(omega.begin(), omega.end());
    if (omega.empty()) throw Error(ENV_ERROR, f1 + ": no row at a finite, nonzero frequency");
    db.omega = omega;
    db.added_mass.assign(omega.size(), Matrix6d::Zero());
    db.damping.assign(omega.size(), Matrix6d::Zero());
    std::vector<std::vector<bool>> seen(omega.size(), std::vector<bool>(36, false));
    for (const Row &r : r1) {
        int i = mode_index(f1, r, r.v[1]), j = mode_index(f1, r, r.v[2]);
        if (s.motion_first) std::swap(i, j);
        const double k = 3 + (rotational(i) ? 1 : 0) + (rotational(j) ? 1 : 0);
        const double a = r.v[3] * rho * std::pow(L, k);
        if (r.v[0] == 0) {
            if (!db.added_mass_infinite) db.added_mass_infinite = Matrix6d::Zero();
            (*db.added_mass_infinite)(i, j) = a;
            continue;
        }
        if (r.v[0] < 0) continue; // ω = 0: the zero-frequency limit is not used
        if (r.v.size() != 5)
            throw Error(ENV_ERROR, f1 + ": line " + std::to_string(r.line) +
                                       ": a finite frequency needs A and B (5 columns)");
        const double w = kTwoPi / r.v[0];
        const size_t wi = frequency_slot(omega, w);
        if (seen[wi][static_cast<size_t>(6 * i + j)])
            throw Error(ENV_ERROR, f1 + ": line " + std::to_string(r.line) + ": pair " +
                                       std::to_string(i + 1) + " " + std::to_string(j + 1) +
                                       " twice at one period");
        seen[wi][static_cast<size_t>(6 * i + j)] = true;
        db.added_mass[wi](i, j) = a;
        db.damping[wi](i, j) = r.v[4] * rho * w * std::pow(L, k);
    }

    // A pair one period has and another lacks: a truncated file, not
    // symmetry (which leaves a pair out at every period).
    for (size_t e = 0; e < 36; ++e)
        for (size_t wi = 0; wi < omega.size(); ++wi)
            if (seen[wi][e] != seen[0][e])
                throw Error(ENV_ERROR, f1 + ": pair " + std::to_string(e / 6 + 1) + " " +
                                           std::to_string(e % 6 + 1) + " missing at period " +
                                           std::to_string(kTwoPi / omega[seen[wi][e] ? 0 : wi]) +
                                           " s but not at others (a truncated file?)");

    // .3 and its parts: X = X̄ ρ g A L^m, A = 1 m.
    std::vector<double> headings_deg;
    db.excitation = read_exciting(stem + ".3", omega, headings_deg, rho * g, L);
    namespace fs = std::filesystem;
    const bool fk = fs::exists(stem + ".3fk"), sc = fs::exists(stem + ".3sc");
    db.split = fk && sc;
    if (db.split) {
        db.froude_krylov = read_exciting(stem + ".3fk", omega, headings_deg, rho * g, L);
        db.diffraction = read_exciting(stem + ".3sc", omega, headings_deg, rho * g, L);
    }
    // Headings to radians in [0, 2π), ascending, the loads reordered alike.
    std::vector<size_t> order(headings_deg.size());
    std::vector<double> rad(headings_deg.size());
    for (size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
        const double r = std::remainder(headings_deg[i] * std::numbers::pi / 180, kTwoPi);
        rad[i] = r < 0 ? r + kTwoPi : r;
    }
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rad[a] < rad[b]; });
    for (size_t i : order) db.heading.push_back(rad[i]);
    auto reorder = [&](std::vector<ModeVector> &v) {
        if (v.empty()) return;
        std::vector<ModeVector> out(v.size());
        const size_t nb = order.size();
        for (size_t wi = 0; wi < omega.size(); ++wi)
            for (size_t h = 0; h < nb; ++h) out[wi * nb + h] = v[wi * nb + order[h]];
        v = std::move(out);
    };
    reorder(db.excitation);
    reorder(db.froude_krylov);
    reorder(db.diffraction);

    if (fs::exists(stem + ".hst")) {
        const std::string fh = stem + ".hst";
        for (const Row &r : rows(fh, 3, 3)) {
            const int i = mode_index(fh, r, r.v[0]), j = mode_index(fh, r, r.v[1]);
            const double k = 2 + (rotational(i) ? 1 : 0) + (rotational(j) ? 1 : 0);
            db.hydrostatics(i, j) = r.v[2] * rho * g * std::pow(L, k);
        }
    }
    check_database(db);
    return db;
}

} // namespace undertow::waves
