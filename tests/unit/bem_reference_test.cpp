// The corrected strip theory against the 3-D BEM of ../shared/bem
// (Capytaine, README there): the goals of issue 13, held on its three cases.
// Loads: surge, sway and heave within 3 % and 2° wherever the BEM's load is
// not negligible; pitch and yaw with a median within 3 %, and within 10 %
// and 4° wherever the moment is at least a fifth of its largest for that
// body, and in the REMUS hull's beam seas. Radiation: A22, A33, A55, A66 within 3 %; B22, B33, B55
// within 25 % wherever B > 1e-3 A ω. And Newman's relation with the BEM's own exciting loads gives
// the BEM's damping.
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mesh/builtin_meshes.hpp"
#include "strip/far_field_damping.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;
using cplx = std::complex<double>;

namespace {

const std::string kBem = UNDERTOW_SHARED_BEM;
constexpr double kDeg = std::numbers::pi / 180;

nlohmann::json reference(const std::string &file = "reference.json") {
    std::ifstream in(kBem + "/" + file);
    EXPECT_TRUE(in.good()) << kBem << "/" << file << " (../shared beside the repository)";
    return nlohmann::json::parse(in);
}

cplx z(const nlohmann::json &v) { return {v[0].get<double>(), v[1].get<double>()}; }

VehicleBody body_of(const nlohmann::json &c, const StripOptions &options = {}) {
    const std::string mesh = c["undertow_mesh"].get<std::string>();
    Water water{c["rho"].get<double>(), c["g"].get<double>()};
    if (c.contains("water_depth_m") && c["water_depth_m"].is_number())
        water.depth = c["water_depth_m"].get<double>();
    if (mesh.rfind("builtin:", 0) == 0)
        return build_vehicle(builtin_mesh(mesh.substr(8)), mesh, 40, FinOptions{}, water, options);
    return build_vehicle(kBem + "/" + mesh, MeshFrame{}, 40, FinOptions{}, water, options);
}

double phase_deg(cplx a, cplx b) { return std::abs(std::arg(a / b)) / kDeg; }

} // namespace

class BemCase : public ::testing::TestWithParam<const char *> {};

// One test per case, so that the 3-D solve is done once (seconds under ASan).
TEST_P(BemCase, ExcitingLoadsAndRadiationMeetTheGoals) {
    const nlohmann::json ref = reference();
    const nlohmann::json &c = ref["cases"][GetParam()];
    VehicleBody v = body_of(c);
    const double sub = c["submergence_m"].get<double>();
    std::array<double, 6> largest{};
    for (const auto &p : c["points"])
        for (int j = 0; j < 6; ++j)
            largest[j] =
                std::max(largest[j], std::abs(z(p["froude_krylov"][j]) + z(p["diffraction"][j])));
    std::array<std::vector<double>, 6> ratios;
    for (const auto &p : c["points"]) {
        const double w = p["omega"].get<double>(), beta = p["heading_deg"].get<double>() * kDeg;
        const TransferTerms t = v.model->transfer({w, beta, 0.0, sub});
        for (int j : {0, 1, 2, 4, 5}) {
            const cplx bem = z(p["froude_krylov"][j]) + z(p["diffraction"][j]);
            const cplx ours = t.total[j];
            const std::string where = std::string(GetParam()) + " mode " + std::to_string(j) +
                                      " omega " + std::to_string(w) + " heading " +
                                      std::to_string(p["heading_deg"].get<double>());
            if (j < 3) {
                if (std::abs(bem) < 1e-3 * largest[j]) continue;
                EXPECT_NEAR(std::abs(ours) / std::abs(bem), 1.0, 0.03) << where;
                EXPECT_LT(phase_deg(ours, bem), 2.0) << where;
                continue;
            }
            if (std::abs(bem) < 1e-3 * largest[j]) continue;
            ratios[j].push_back(std::abs(ours) / std::abs(bem));
            // The issue names the REMUS hull's beam-sea pitch, far below a
            // fifth of its largest: the heave added mass's aft offset (A35)
            // makes it.
            const bool beam_pitch = std::string(GetParam()) == "remus_d2" && j == 4 &&
                                    p["heading_deg"].get<double>() == 90.0;
            if (std::abs(bem) >= 0.2 * largest[j] || beam_pitch) {
                EXPECT_NEAR(std::abs(ours) / std::abs(bem), 1.0, 0.10) << where;
                EXPECT_LT(phase_deg(ours, bem), 4.0) << where;
            }
        }
    }
    for (int j : {4, 5}) {
        ASSERT_FALSE(ratios[j].empty());
        std::nth_element(ratios[j].begin(), ratios[j].begin() + ratios[j].size() / 2,
                         ratios[j].end());
        EXPECT_NEAR(ratios[j][ratios[j].size() / 2], 1.0, 0.03) << GetParam() << " mode " << j;
    }

    // Radiation.
    for (const auto &r : c["radiation"]) {
        const double w = r["omega"].get<double>();
        const Radiation ours = v.model->radiation({w, 0.0, 0.0, sub});
        for (int j : {1, 2, 4, 5}) {
            const double a = r["added_mass"][j][j].get<double>();
            EXPECT_NEAR(ours.added_mass(j, j) / a, 1.0, 0.03)
                << GetParam() << " A" << j + 1 << j + 1 << " omega " << w;
        }
        for (int j : {1, 2, 4}) {
            const double a = r["added_mass"][j][j].get<double>();
            const double b = r["damping"][j][j].get<double>();
            if (!(b > 1e-3 * a * w)) continue;
            EXPECT_NEAR(ours.damping(j, j) / b, 1.0, 0.25)
                << GetParam() << " B" << j + 1 << j + 1 << " omega " << w;
        }
    }
}

// The constant of Newman's relation, checked on the BEM's own numbers: its
// exciting loads at headings 0-180° (the bodies are symmetric port and
// starboard, so |X(-β)| = |X(β)|) give its damping.
TEST_P(BemCase, NewmanRelationWithTheBemsLoadsGivesTheBemsDamping) {
    const nlohmann::json ref = reference();
    const nlohmann::json &c = ref["cases"][GetParam()];
    Water water{c["rho"].get<double>(), c["g"].get<double>()};
    for (const auto &r : c["radiation"]) {
        const double w = r["omega"].get<double>();
        if (w > 3.0) continue; // X(β) varies too fast for five headings beyond
        std::vector<std::array<cplx, 6>> x;
        for (const auto &p : c["points"])
            if (p["omega"].get<double>() == w) {
                std::array<cplx, 6> xb{};
                for (int j = 0; j < 6; ++j)
                    xb[j] = z(p["froude_krylov"][j]) + z(p["diffraction"][j]);
                x.push_back(xb);
            }
        ASSERT_EQ(x.size(), 5u);
        // The circle's eight headings 0, 45, ..., 315°: |X_j(360° - β)| =
        // |X_j(β)|, and the trapezoidal rule is spectrally accurate on a period.
        const std::vector<std::array<cplx, 6>> circle = {x[0], x[1], x[2], x[3],
                                                         x[4], x[3], x[2], x[1]};
        const Matrix6d b = newman_damping(circle, water, w);
        for (int j : {1, 2, 4}) {
            const double bem = r["damping"][j][j].get<double>();
            EXPECT_NEAR(b(j, j) / bem, 1.0, 0.03) << GetParam() << " B" << j + 1 << " omega " << w;
        }
    }
}

// The goals can be missed: strip theory alone misses them on every case
// (its pitch added mass 13-29 % high, its damping 3-70 times the BEM's).
TEST_P(BemCase, StripsAloneMissTheRadiationGoals) {
    const nlohmann::json ref = reference();
    const nlohmann::json &c = ref["cases"][GetParam()];
    StripOptions strips;
    strips.corrections_3d = false;
    VehicleBody v = body_of(c, strips);
    const auto &r = c["radiation"][0];
    const Radiation ours =
        v.model->radiation({r["omega"].get<double>(), 0.0, 0.0, c["submergence_m"].get<double>()});
    EXPECT_GT(std::fabs(ours.added_mass(4, 4) / r["added_mass"][4][4].get<double>() - 1), 0.03);
    EXPECT_GT(ours.damping(2, 2) / r["damping"][2][2].get<double>(), 1.25);
}

INSTANTIATE_TEST_SUITE_P(Bem, BemCase, ::testing::Values("spheroid_d1", "spheroid_d3", "remus_d2"));

// Issue 26's goals on the cases near the surface, near the floor and not
// slender (reference_near_surface.json): surge, sway and heave totals within
// 5 % and 5° wherever not negligible, and within 2 % and 2° wherever at least
// a tenth of their largest; roll, pitch and yaw with a median within 2 %, and
// within 5 % and 3° wherever at least a fifth of their largest; the diagonal
// added mass within 3 % and the damping within 10 % wherever B > 10⁻³ A ω.
// A moment or a rotational added mass the body's size makes negligible (a
// sphere's, from its facets) is not compared.
namespace {

void expect_near_surface_goals(const std::string &name, const VehicleBody &v) {
    const nlohmann::json ref = reference("reference_near_surface.json");
    const nlohmann::json &c = ref["cases"][name];
    const double sub = c["submergence_m"].get<double>();
    const double size = std::cbrt(c["volume_m3"].get<double>());
    std::array<double, 6> largest{};
    for (const auto &p : c["points"])
        for (int j = 0; j < 6; ++j) largest[j] = std::max(largest[j], std::abs(z(p["total"][j])));
    const double force = std::max({largest[0], largest[1], largest[2]});
    std::array<std::vector<double>, 6> ratios;
    for (const auto &p : c["points"]) {
        const double w = p["omega"].get<double>(), beta = p["heading_deg"].get<double>() * kDeg;
        const TransferTerms t = v.model->transfer({w, beta, 0.0, sub});
        for (int j = 0; j < 6; ++j) {
            const cplx bem = z(p["total"][j]), ours = t.total[j];
            const std::string where = name + " mode " + std::to_string(j) + " omega " +
                                      std::to_string(w) + " heading " +
                                      std::to_string(p["heading_deg"].get<double>());
            const double negligible = j < 3 ? 1e-3 * largest[j] : 1e-3 * force * size;
            if (std::abs(bem) < std::max(negligible, 1e-3 * largest[j])) continue;
            const double ratio = std::abs(ours) / std::abs(bem);
            if (j < 3) {
                const bool large = std::abs(bem) >= 0.1 * largest[j];
                EXPECT_NEAR(ratio, 1.0, large ? 0.02 : 0.05) << where;
                EXPECT_LT(phase_deg(ours, bem), large ? 2.0 : 5.0) << where;
                continue;
            }
            ratios[j].push_back(ratio);
            if (std::abs(bem) >= 0.2 * largest[j]) {
                EXPECT_NEAR(ratio, 1.0, 0.05) << where;
                EXPECT_LT(phase_deg(ours, bem), 3.0) << where;
            }
        }
    }
    for (int j : {3, 4, 5}) {
        if (ratios[j].empty()) continue;
        std::nth_element(ratios[j].begin(), ratios[j].begin() + ratios[j].size() / 2,
                         ratios[j].end());
        EXPECT_NEAR(ratios[j][ratios[j].size() / 2], 1.0, 0.02) << name << " mode " << j;
    }
    double a_translation = 0;
    for (const auto &r : c["radiation"])
        for (int j = 0; j < 3; ++j)
            a_translation = std::max(a_translation, r["added_mass"][j][j].get<double>());
    for (const auto &r : c["radiation"]) {
        const double w = r["omega"].get<double>();
        const Radiation ours = v.model->radiation({w, 0.0, 0.0, sub});
        for (int j = 0; j < 6; ++j) {
            const double a = r["added_mass"][j][j].get<double>();
            if (j >= 3 && a < 1e-4 * a_translation * size * size) continue;
            EXPECT_NEAR(ours.added_mass(j, j) / a, 1.0, 0.03)
                << name << " A" << j + 1 << j + 1 << " omega " << w;
            const double b = r["damping"][j][j].get<double>();
            if (!(b > 1e-3 * a * w)) continue;
            EXPECT_NEAR(ours.damping(j, j) / b, 1.0, 0.10)
                << name << " B" << j + 1 << j + 1 << " omega " << w;
        }
    }
}

} // namespace

class NearSurfaceBemCase : public ::testing::TestWithParam<const char *> {};

TEST_P(NearSurfaceBemCase, MeetsTheFreeSurfaceGoals) {
    const nlohmann::json ref = reference("reference_near_surface.json");
    expect_near_surface_goals(GetParam(), body_of(ref["cases"][GetParam()]));
}

INSTANTIATE_TEST_SUITE_P(Bem, NearSurfaceBemCase,
                         ::testing::Values("sphere_d0.8", "remus_d1_h2.5", "rov_box_d3"));

// The hull 1 m down in 2.5 m of water with the surface and the floor in its
// potentials (\"free_surface_3d\": \"on\"; \"auto\" leaves this case, 0.9 m
// from the surface and 1.4 m from the floor, to the unbounded ones): the same
// goals, and A(ω) follows the BEM's frequency dependence, its ratio to it
// within 0.1 % of one value over every ω where the unbounded fluid's spreads
// over 1 % (A33, 0.997-1.007) and 3 % (A11, 0.977-1.006).
TEST(NearSurfaceBem, HullInFiniteDepthMeetsThemWithTheFloorInItsPotentials) {
    StripOptions options;
    options.free_surface_3d = StripOptions::FreeSurface3d::on;
    const nlohmann::json ref = reference("reference_near_surface.json");
    const nlohmann::json &c = ref["cases"]["remus_d1_h2.5"];
    const VehicleBody v = body_of(c, options);
    ASSERT_TRUE(v.model->free_surface(c["submergence_m"].get<double>()));
    expect_near_surface_goals("remus_d1_h2.5", v);
    const double sub = c["submergence_m"].get<double>();
    for (int j : {0, 2}) {
        double lo = INFINITY, hi = -INFINITY;
        for (const auto &r : c["radiation"]) {
            const Radiation ours = v.model->radiation({r["omega"].get<double>(), 0.0, 0.0, sub});
            const double ratio = ours.added_mass(j, j) / r["added_mass"][j][j].get<double>();
            lo = std::min(lo, ratio), hi = std::max(hi, ratio);
        }
        EXPECT_LT(hi - lo, 1e-3) << "A" << j + 1 << j + 1;
    }
}

// The goals can be missed: without the free surface in its potentials, the
// sphere 0.3 m under keeps one added mass at every frequency (270 kg where
// the BEM's goes from 295 to 197 kg).
TEST(NearSurfaceBem, SphereWithoutTheFreeSurfaceMissesTheGoals) {
    const nlohmann::json ref = reference("reference_near_surface.json");
    const nlohmann::json &c = ref["cases"]["sphere_d0.8"];
    StripOptions options;
    options.free_surface_3d = StripOptions::FreeSurface3d::off;
    VehicleBody v = body_of(c, options);
    const auto &r = c["radiation"].back();
    const Radiation ours =
        v.model->radiation({r["omega"].get<double>(), 0.0, 0.0, c["submergence_m"].get<double>()});
    EXPECT_GT(ours.added_mass(2, 2) / r["added_mass"][2][2].get<double>(), 1.3);
}
