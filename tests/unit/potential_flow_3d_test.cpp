// The 3-D source-panel solution against closed forms: the sphere's added
// mass ½ ρ V in translation and none in rotation, and Lamb's coefficients of
// prolate spheroids (longitudinal k1, transverse k2, rotational k').
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/potential_flow_3d.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;
namespace meshes = undertow::meshes;

namespace {

constexpr double kRho = 1025.0;

TriangleMesh mesh_of(const meshes::Soup &s) {
    std::vector<Eigen::Vector3d> corners;
    for (const auto &t : s.tris)
        for (const auto &p : t) corners.emplace_back(p[0], p[1], p[2]);
    return weld_soup(corners);
}

struct Lamb {
    double k1, k2, k_rot;
};
// Lamb (1932, §373) for a prolate spheroid of semi-axes a > b.
Lamb lamb(double a, double b) {
    const double e = std::sqrt(1 - b * b / (a * a));
    const double l = std::log((1 + e) / (1 - e));
    const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * l - e);
    const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * l;
    const double e2 = e * e, d = beta0 - alpha0;
    return {alpha0 / (2 - alpha0), beta0 / (2 - beta0),
            e2 * e2 * d / ((2 - e2) * (2 * e2 - (2 - e2) * d))};
}

// Lamb (1932, §114) for an ellipsoid of semi-axes a, b, c moving along the
// axis of semi-axis s: k = α/(2 - α), α = abc ∫₀^∞ dλ / ((s² + λ) Δ),
// Δ = √((a² + λ)(b² + λ)(c² + λ)); the integral in ln λ (smooth there).
double ellipsoid_coefficient(double a, double b, double c, double s) {
    double sum = 0;
    const double dx = 1e-3;
    for (double x = -50; x < 50; x += dx) {
        const double l = std::exp(x);
        sum += l / ((s * s + l) * std::sqrt((a * a + l) * (b * b + l) * (c * c + l))) * dx;
    }
    const double alpha = a * b * c * sum;
    return alpha / (2 - alpha);
}

} // namespace

TEST(PotentialFlow3d, SphereAddedMassIsHalfTheDisplacedMass) {
    const double r = 0.1;
    const TriangleMesh mesh = mesh_of(meshes::sphere(r, 96, 64));
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const PotentialFlow3d flow(mesh, {}, kRho, 3000);
    const Matrix6d &a = flow.added_mass();
    // Flat constant-strength panels err to first order in their size, high:
    // this mesh with every face its own panel (12096) gives 1.0121, and
    // icospheres 1.0140 at 5120 faces and 1.0074 at 20000 (docs/waves.md).
    // The 3000 patches, each integrated face by face, give 1.0101.
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(j, j) / (0.5 * kRho * volume), 1.0, 0.015) << j;
    // A sphere turning moves no fluid; couplings vanish by symmetry.
    for (int j = 3; j < 6; ++j) EXPECT_LT(std::fabs(a(j, j)), 1e-3 * kRho * volume * r * r) << j;
    EXPECT_LT(std::fabs(a(0, 1)) + std::fabs(a(1, 2)) + std::fabs(a(2, 4)), 1e-3 * kRho * volume);
    EXPECT_LT(flow.report().residual, 1e-9);
    EXPECT_LT(flow.report().asymmetry, 0.01);
}

TEST(PotentialFlow3d, ProlateSpheroidsMatchLamb) {
    for (double ratio : {5.0, 10.0}) {
        const double b = 0.1, a = ratio * b;
        const TriangleMesh mesh = mesh_of(meshes::prolate_spheroid(a, b, 96, 160));
        const PotentialFlow3d flow(mesh, {}, kRho, 3000);
        const Matrix6d &m = flow.added_mass();
        const double mass = kRho * 4.0 / 3.0 * std::numbers::pi * a * b * b;
        const double inertia = mass * (a * a + b * b) / 5.0;
        const Lamb k = lamb(a, b);
        EXPECT_NEAR(m(0, 0) / mass / k.k1, 1.0, 0.03) << ratio;
        EXPECT_NEAR(m(1, 1) / mass / k.k2, 1.0, 0.01) << ratio;
        EXPECT_NEAR(m(2, 2) / mass / k.k2, 1.0, 0.01) << ratio;
        EXPECT_NEAR(m(4, 4) / inertia / k.k_rot, 1.0, 0.02) << ratio;
        EXPECT_NEAR(m(5, 5) / inertia / k.k_rot, 1.0, 0.02) << ratio;
    }
}

// On a body slender enough for its ends not to matter, the corrections
// change little: the corrected model reduces to strips (Lamb's k2 of an L/D
// 20 spheroid is 0.9946). And at zero speed no speed term is left: the fins
// carry no load and the radiation is the 3-D solution's own.
TEST(Corrections, ReduceToStripsOnASlenderBodyAndLeaveNoSpeedTermAtRest) {
    const TriangleMesh mesh = mesh_of(meshes::prolate_spheroid(2.0, 0.1, 64, 240));
    StripOptions strips;
    strips.corrections_3d = false;
    FinOptions fins;
    fins.extra.push_back(Fin{{-1.5, 0, 0}, {0, 0, 1}, 0.01, 3.0});
    VehicleBody corrected = build_vehicle(mesh, "spheroid L/D 20", 80, fins, Water{}, {});
    VehicleBody strip = build_vehicle(mesh, "spheroid L/D 20", 80, fins, Water{}, strips);
    const WaveCondition rest{1.0, std::numbers::pi / 2, 0.0, 3.0};
    const TransferTerms c = corrected.model->transfer(rest), s = strip.model->transfer(rest);
    for (int j : {1, 2}) {
        EXPECT_NEAR(std::abs(c.total[j]) / std::abs(s.total[j]), 1.0, 0.015) << j;
        EXPECT_EQ(c.fins[j], std::complex<double>(0.0));
    }
    const Radiation r = corrected.model->radiation(rest);
    EXPECT_EQ(r.added_mass, corrected.model->added_mass_infinite(rest.submergence));
    // 0.978 measured: the 3-D added mass of this long body at 3000 panels is
    // low by about 2 % against Lamb's 0.9946 (panels about a third of the
    // radius wide), within the 3 % goal of issue 13.
    EXPECT_NEAR(r.added_mass(2, 2) / strip.model->radiation(rest).added_mass(2, 2), 1.0, 0.03);
    // Moving, the speed terms are there, from the sections.
    const WaveCondition moving{1.0, std::numbers::pi / 2, 1.5, 3.0};
    EXPECT_NE(corrected.model->radiation(moving).added_mass, r.added_mass);
    EXPECT_GT(std::abs(corrected.model->transfer(moving).fins[2]), 0.0);
}

// A body small against the wave feels the incident flow's acceleration with
// its displaced mass plus its added mass (G. I. Taylor's long-wave limit), so
// its exciting heave load is (ρV + A33) g k e^{-kf} per metre of amplitude in
// deep water, the same in every heading, and its sway load that times sin β.
// Newman's far-field relation then gives B33 = (ρV + A33)² ω k³ e^{-2kf} / (2ρ)
// and B22 = B33 / 2: for the sphere, (3/2 ρV)², the small-sphere limit of the
// submerged sphere's damping (Havelock's and Wang's series start there). A
// test of the whole chain (panels, Haskind, Newman) where the BEM has no case:
// the sphere with its closed-form A33 = ½ ρV, and a flat-ended cylinder
// (L/D 10.5), which has none, with the 3-D solution's own.
TEST(FarField, SmallBodiesDampLikeTheirDisplacedPlusAddedMass) {
    const Water water;
    const double rho = water.density, g = water.gravity;
    struct Case {
        const char *name;
        TriangleMesh mesh;
        double volume, submergence;
        std::vector<double> omegas;
        bool closed_form_added_mass;
    };
    const double r = 0.1;
    const Case cases[] = {
        {"sphere r 0.1 m, 1 m down",
         mesh_of(meshes::sphere(r, 96, 64)),
         4.0 / 3.0 * std::numbers::pi * r * r * r,
         1.0,
         {1.0, 2.0, 3.0},
         true},
        {"cylinder 2 m x 0.191 m, flat ends, 3 m down",
         mesh_of(meshes::cylinder(0.0955, 2.0, 96, 40)),
         std::numbers::pi * 0.0955 * 0.0955 * 2.0,
         3.0,
         {0.5, 0.7},
         false},
    };
    for (const Case &c : cases) {
        VehicleBody body = build_vehicle(c.mesh, c.name, 40, FinOptions{}, water, {});
        for (double w : c.omegas) {
            const Radiation rad = body.model->radiation({w, 0.0, 0.0, c.submergence});
            const double k = w * w / g, decay = std::exp(-2 * k * c.submergence);
            const double a33 =
                c.closed_form_added_mass ? 0.5 * rho * c.volume : rad.added_mass(2, 2);
            const double mass = rho * c.volume + a33;
            const double b33 = mass * mass * w * k * k * k * decay / (2 * rho);
            // Measured: sphere 1.0035-1.0038 in heave and sway at k r
            // 0.01-0.09; cylinder 0.993-0.994 at k L 0.05-0.1 (the limit's
            // next terms are of order (k L)²).
            EXPECT_NEAR(rad.damping(2, 2) / b33, 1.0, 0.03) << c.name << " omega " << w;
            EXPECT_NEAR(rad.damping(1, 1) / (0.5 * b33), 1.0, 0.03) << c.name << " omega " << w;
        }
    }
}

// Issue 25, item 4: a cache file with the right header and wrong numbers was
// accepted. The reader takes back exactly what was written, and nothing with
// one byte changed.
TEST(FlowCache, TheReaderTakesBackWhatWasWrittenAndNothingAltered) {
    const TriangleMesh mesh = mesh_of(meshes::sphere(0.5, 24, 16));
    const std::vector<bool> skip(mesh.faces.size(), false);
    const std::string dir =
        testing::TempDir() + "undertow_flow_cache_unit_" + std::to_string(getpid());
    const char *before = std::getenv("UNDERTOW_FLOW_CACHE");
    const std::string kept = before ? before : "";
    setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
    std::string note;
    const auto solved = shared_potential_flow(mesh, skip, 1000.0, 300, &note);
    if (before)
        setenv("UNDERTOW_FLOW_CACHE", kept.c_str(), 1);
    else
        unsetenv("UNDERTOW_FLOW_CACHE");
    EXPECT_EQ(note, "");
    const std::string file = dir + "/" + flow_cache_file_name(mesh, skip, 1000.0, 300);
    const auto read = read_flow_cache_file(file, mesh, skip, 1000.0, 300);
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(read->added_mass(), solved->added_mass());
    ASSERT_EQ(read->panels().size(), solved->panels().size());
    EXPECT_EQ(read->panels().back().potential_flux, solved->panels().back().potential_flux);
    // Another body's inputs, and one changed byte in the numbers.
    EXPECT_EQ(read_flow_cache_file(file, mesh, skip, 1025.0, 300), nullptr);
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(-100, std::ios::end);
        f.put('\x55');
    }
    EXPECT_EQ(read_flow_cache_file(file, mesh, skip, 1000.0, 300), nullptr);
    std::filesystem::remove_all(dir);
}

// A plate-like ellipsoid, 1 × 0.6 m and 5 cm thick (a fin's proportions):
// moving in its plane the panels hold Lamb's added mass within 3 %; moving
// normal to it, where the flow is set by small differences between the two
// sides' equations (at zero thickness they coincide), they do not: 0.46 of
// Lamb's at 3000 panels and 0.20 at 1500 (0.90 and 0.84 at 10 cm thick,
// 0.012 and 0.003 at 2.5 cm; docs/waves.md, "Thin bodies", for what was
// tried). The answer must not be silent: the two resolutions differ far
// beyond the 2 % that warns (docs/waves.md, "Convergence").
TEST(PotentialFlow3d, APlateLikeEllipsoidIsRightInItsPlaneAndWarnsNormalToIt) {
    const double a = 0.5, b = 0.3, c = 0.025; // x, z and the thin y
    meshes::Soup soup = meshes::sphere(1.0, 96, 64);
    for (auto &t : soup.tris)
        for (auto &p : t) p[0] *= a, p[1] *= c, p[2] *= b;
    const PotentialFlow3d flow(mesh_of(soup), {}, kRho, 3000);
    const double mass = kRho * 4.0 / 3.0 * std::numbers::pi * a * b * c;
    const Matrix6d &m = flow.added_mass();
    EXPECT_NEAR(m(0, 0) / (mass * ellipsoid_coefficient(a, b, c, a)), 1.0, 0.03);
    EXPECT_NEAR(m(2, 2) / (mass * ellipsoid_coefficient(a, b, c, b)), 1.0, 0.03);
    const double normal = m(1, 1) / (mass * ellipsoid_coefficient(a, b, c, c));
    EXPECT_LT(normal, 0.6) << "the thin direction resolved: this test's premise is gone";
    const FlowConvergence conv = flow.convergence();
    ASSERT_TRUE(conv.solved);
    EXPECT_GT(conv.largest_change, 0.5);
    // Sway, roll or yaw: each moves the plate normal to itself.
    EXPECT_TRUE(conv.mode == 1 || conv.mode == 3 || conv.mode == 5) << conv.mode;
}
