#include "against_database.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace undertow::mesh2forces {

using namespace waves;

namespace {

constexpr double kDeg = 180 / std::numbers::pi;
const char *kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char *kTerms[3] = {"froude_krylov", "diffraction", "total"};

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

HydroDatabase load_against(const std::string &path, const Water &water, double submergence) {
    WamitSettings s;
    s.water = water;
    s.submergence = submergence;
    return read_database_file(path, s);
}

nlohmann::json against_database(const StripModel &strips, const HydroDatabase &db) {
    const size_t nb = db.heading.size();
    struct Row {
        int term, mode;
        double omega, heading, ratio, dphase, size;
    };
    std::vector<Row> rows;
    double largest[3][2] = {};
    nlohmann::json points = nlohmann::json::array();
    for (size_t wi = 0; wi < db.omega.size(); ++wi)
        for (size_t h = 0; h < nb; ++h) {
            const size_t n = wi * nb + h;
            const TransferTerms t =
                strips.transfer({db.omega[wi], db.heading[h], 0.0, db.submergence});
            const ModeVector *ours[3] = {&t.froude_krylov, &t.diffraction, &t.total};
            const ModeVector *theirs[3] = {db.split ? &db.froude_krylov[n] : nullptr,
                                           db.split ? &db.diffraction[n] : nullptr,
                                           &db.excitation[n]};
            nlohmann::json modes = nlohmann::json::array();
            for (int j = 0; j < 6; ++j) {
                nlohmann::json m = {{"mode", kModes[j]}};
                for (int k = 0; k < 3; ++k) {
                    if (!theirs[k]) continue;
                    const cplx a = (*ours[k])[j], b = (*theirs[k])[j];
                    largest[k][j / 3] = std::max(largest[k][j / 3], std::abs(b));
                    const double ratio = std::abs(b) > 0 ? std::abs(a) / std::abs(b) : NAN;
                    const double dph =
                        std::abs(a) > 0 && std::abs(b) > 0
                            ? std::remainder(std::arg(a) - std::arg(b), 2 * std::numbers::pi) * kDeg
                            : NAN;
                    rows.push_back(
                        {k, j, db.omega[wi], db.heading[h] * kDeg, ratio, dph, std::abs(b)});
                    m[kTerms[k]] = {{"strips", {a.real(), a.imag()}},
                                    {"database", {b.real(), b.imag()}},
                                    {"ratio", std::isfinite(ratio) ? nlohmann::json(ratio)
                                                                   : nlohmann::json(nullptr)},
                                    {"dphase_deg", std::isfinite(dph) ? nlohmann::json(dph)
                                                                      : nlohmann::json(nullptr)}};
                }
                modes.push_back(m);
            }
            points.push_back({{"omega_rad_s", db.omega[wi]},
                              {"heading_deg", db.heading[h] * kDeg},
                              {"modes", modes}});
        }
    nlohmann::json summary = nlohmann::json::array();
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 6; ++j) {
            std::vector<double> r;
            const Row *worst = nullptr, *worst_phase = nullptr;
            for (const Row &x : rows) {
                if (x.term != k || x.mode != j || x.size < 0.01 * largest[k][j / 3]) continue;
                r.push_back(x.ratio);
                if (!worst || std::fabs(x.ratio - 1) > std::fabs(worst->ratio - 1)) worst = &x;
                if (std::isfinite(x.dphase) &&
                    (!worst_phase || std::fabs(x.dphase) > std::fabs(worst_phase->dphase)))
                    worst_phase = &x;
            }
            if (r.empty()) continue;
            summary.push_back(
                {{"term", kTerms[k]},
                 {"mode", kModes[j]},
                 {"points", r.size()},
                 {"median_ratio", median(r)},
                 {"worst_ratio", worst->ratio},
                 {"worst_at", {{"omega_rad_s", worst->omega}, {"heading_deg", worst->heading}}},
                 {"worst_dphase_deg", worst_phase ? worst_phase->dphase : 0.0}});
        }
    nlohmann::json radiation = nlohmann::json::array();
    for (size_t wi = 0; wi < db.omega.size(); ++wi) {
        const Radiation r = strips.radiation({db.omega[wi], 0.0, 0.0, db.submergence});
        nlohmann::json a = nlohmann::json::array(), b = nlohmann::json::array();
        for (int i = 0; i < 6; ++i) {
            const double ad = db.added_mass[wi](i, i), bd = db.damping[wi](i, i);
            a.push_back(std::fabs(ad) > 0 ? nlohmann::json(r.added_mass(i, i) / ad) : nullptr);
            b.push_back(std::fabs(bd) > 0 ? nlohmann::json(r.damping(i, i) / bd) : nullptr);
        }
        radiation.push_back({{"omega_rad_s", db.omega[wi]},
                             {"added_mass_ratio_diagonal", a},
                             {"damping_ratio_diagonal", b}});
    }
    return {{"database", db.source},
            {"submergence_m", db.submergence},
            {"speed_m_s", 0.0},
            {"about", "ratio = |strips| / |database|, dphase = strips minus database (deg); "
                      "the summary keeps loads at least 1 % of their term's largest force or "
                      "moment"},
            {"summary", summary},
            {"radiation", radiation},
            {"points", points}};
}

void print_against(const nlohmann::json &j) {
    std::printf("\nagainst %s (%g m down, zero speed, at its own nodes)\n",
                j["database"].get<std::string>().c_str(), j["submergence_m"].get<double>());
    std::printf("%-14s %-6s %6s %8s %8s %22s %9s\n", "term", "mode", "points", "median", "worst",
                "worst at (rad/s, deg)", "worst dph");
    for (const auto &s : j["summary"])
        std::printf("%-14s %-6s %6zu %8.3f %8.3f %12.3g %9.4g %9.2f\n",
                    s["term"].get<std::string>().c_str(), s["mode"].get<std::string>().c_str(),
                    s["points"].get<size_t>(), s["median_ratio"].get<double>(),
                    s["worst_ratio"].get<double>(), s["worst_at"]["omega_rad_s"].get<double>(),
                    s["worst_at"]["heading_deg"].get<double>(),
                    s["worst_dphase_deg"].get<double>());
    std::printf("%-10s", "omega");
    for (const char *m : {"A11", "A22", "A33", "A55", "A66", "B22", "B33", "B55"})
        std::printf(" %7s", m);
    std::printf("   (strips / database)\n");
    for (const auto &r : j["radiation"]) {
        std::printf("%-10.4g", r["omega_rad_s"].get<double>());
        auto cell = [](const nlohmann::json &x) {
            if (x.is_null())
                std::printf(" %7s", "-");
            else
                std::printf(" %7.3f", x.get<double>());
        };
        for (int i : {0, 1, 2, 4, 5}) cell(r["added_mass_ratio_diagonal"][i]);
        for (int i : {1, 2, 4}) cell(r["damping_ratio_diagonal"][i]);
        std::printf("\n");
    }
}

} // namespace undertow::mesh2forces
