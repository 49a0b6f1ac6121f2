// Slicing and the strip terms against the oracles of physics.md section 4:
// the meshed circular cylinder's Froude-Krylov force (closed form with I1),
// the circle's added mass, the long-wave C_m = 2, the Haskind damping of a
// submerged circle, and Lamb's spheroid coefficients.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "body_profiles.hpp"
#include "circle_panels.hpp"
#include "mesh_writer.hpp"
#include "strip/section_added_mass.hpp"
#include "strip/section_free_surface.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;
using undertow::waves::testing::circle_panels;
namespace meshes = undertow::meshes;

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kMeshes = UNDERTOW_MESHES;

std::string temp_stl(const meshes::Soup &s, const std::string &name) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("undertow_strip_" + name + ".stl")).string();
    meshes::write_binary_stl(s, path, name);
    return path;
}

// Strip theory alone unless a test asks for the 3-D corrections: this file
// tests the strips (potential_flow_3d_test and bem_reference_test the rest).
StripOptions strips_alone() {
    StripOptions o;
    o.corrections_3d = false;
    return o;
}

VehicleBody build(const std::string &path, int strips, Water water = {},
                  StripOptions o = strips_alone()) {
    // Cutting and the panel solve are what the tests time: the panel solve
    // only where a test asks for diffraction.
    FinOptions fins;
    return build_vehicle(path, MeshFrame{}, strips, fins, water, o);
}

// The closed form of physics.md section 4 for a circle of radius r centred at
// depth f on a cylinder of length L centred at the origin, per m of amplitude.
struct CylinderOracle {
    double sway, heave;
};
CylinderOracle cylinder_fk(double rho, double r, double L, double f, double omega, double beta,
                           double depth) {
    const RegularWave w = RegularWave::make(1.0, omega, 0.0, depth);
    const double k = w.k, kappa = k * std::fabs(std::cos(beta));
    const double ring =
        kappa > 0 ? 2 * kPi * r * std::cyl_bessel_i(1.0, kappa * r) / kappa : kPi * r * r;
    const double along = kappa > 0 ? std::fabs(2 * std::sin(kappa * L / 2) / kappa) : L;
    return {rho * 9.81 * k * std::fabs(std::sin(beta)) * w.C(-f) * ring * along,
            rho * 9.81 * k * w.S(-f) * ring * along};
}

double phase_deg(std::complex<double> z) { return std::arg(z) * 180.0 / kPi; }

} // namespace

TEST(Slicing, CylinderSectionsAreCirclesWithOutwardNormals) {
    VehicleBody v = build(kMeshes + "/cylinder.stl", 40);
    ASSERT_EQ(v.sliced.sections.size(), 40u);
    const double r = 0.0955, polygon = 96 / (2 * kPi) * std::sin(2 * kPi / 96); // area ratio
    for (const Section &s : v.sliced.sections) {
        ASSERT_EQ(s.contours.size(), 1u);
        EXPECT_NEAR(s.area, kPi * r * r * polygon, 1e-9);
        EXPECT_NEAR(s.centroid.norm(), 0.0, 1e-9);
        for (const Panel &p : s.panels)
            EXPECT_GT(p.normal.dot(p.midpoint()), 0.99 * p.midpoint().norm());
    }
    EXPECT_NEAR(v.sliced.x_max - v.sliced.x_min, 2.0, 1e-9);
}

TEST(Slicing, RemusHullRadiiFollowMyringAndFinsAreTheirOwnContours) {
    StripOptions cut_only;
    cut_only.diffraction = false;
    VehicleBody v = build(kMeshes + "/remus100.stl", 200, Water{}, cut_only);
    const double cb = 0.6058; // the body origin, m aft of the nose face (meshes.md)
    int fin_sections = 0;
    for (const Section &s : v.sliced.sections) {
        double hull_area = 0;
        int fins = 0;
        for (const Contour &c : s.contours) {
            if (c.appendage)
                ++fins;
            else
                hull_area += c.area;
        }
        const double xi = cb - s.x;
        const double r = meshes::Remus100::radius(xi);
        // A 72-gon inscribed in the circle has 0.13 % less area; compare radii.
        EXPECT_NEAR(std::sqrt(hull_area / kPi), r, 0.005 * r) << "at xi = " << xi;
        if (fins) {
            EXPECT_EQ(fins, 4) << "at xi = " << xi;
            ++fin_sections;
        }
    }
    EXPECT_GT(fin_sections, 5);
    const auto &fins = v.model->fins();
    ASSERT_EQ(fins.size(), 4u);
    for (const Fin &f : fins) {
        EXPECT_NEAR(f.position.x(), -0.66, 0.03);
        // Stern planes lift vertically, rudders sideways.
        const bool plane = std::fabs(f.position.y()) > std::fabs(f.position.z());
        EXPECT_NEAR(std::fabs(plane ? f.normal.z() : f.normal.y()), 1.0, 1e-3);
    }
}

// A fin's lift acts at the fin: in seas along the body the stern planes' pitch moment
// is their heave force times their arm, and in beam seas the rudders' yaw
// moment their sway force times theirs, phase and all (a moment taken with
// Eigen's complex cross product comes out conjugated: phasor_cross.hpp).
TEST(Fins, LiftMomentsAreTheForceAtTheFinPhaseAndAll) {
    StripOptions fins_only = strips_alone();
    fins_only.diffraction = false;
    fins_only.froude_krylov = false;
    VehicleBody v = build(kMeshes + "/remus100.stl", 60, Water{}, fins_only);
    double plane_x = 0, rudder_x = 0;
    for (const Fin &f : v.model->fins())
        (std::fabs(f.normal.z()) > 0.9 ? plane_x : rudder_x) += 0.5 * f.position.x();
    const auto head = v.model->transfer({1.2, 0.0, 1.5, 2.0}).fins;
    ASSERT_GT(std::abs(head[2]), 1.0); // N per m of amplitude at 1.5 m/s
    EXPECT_GT(std::fabs(head[2].imag()), 0.1 * std::abs(head[2])); // a phase to get wrong
    EXPECT_NEAR(head[4].real(), -plane_x * head[2].real(), 1e-9 * std::abs(head[2]));
    EXPECT_NEAR(head[4].imag(), -plane_x * head[2].imag(), 1e-9 * std::abs(head[2]));
    const auto beam = v.model->transfer({1.2, kPi / 2, 1.5, 2.0}).fins;
    ASSERT_GT(std::abs(beam[1]), 1.0);
    EXPECT_NEAR(beam[5].real(), rudder_x * beam[1].real(), 1e-9 * std::abs(beam[1]));
    EXPECT_NEAR(beam[5].imag(), rudder_x * beam[1].imag(), 1e-9 * std::abs(beam[1]));
}

TEST(AddedMass, CircleInInfiniteFluidIsRhoPiRSquared) {
    VehicleBody v = build(kMeshes + "/cylinder.stl", 10);
    const Eigen::Matrix2d a = v.model->section_added_mass()[5];
    const double expect = 1025.0 * kPi * 0.0955 * 0.0955;
    EXPECT_NEAR(a(0, 0), expect, 0.01 * expect);
    EXPECT_NEAR(a(1, 1), expect, 0.01 * expect);
    EXPECT_NEAR(a(0, 1), 0.0, 1e-6 * expect);
}

TEST(AddedMass, ConvergesWithPanelCount) {
    // One 32-gon solved with more and more panels per side: successive
    // results close in at least 1.6 times faster each doubling.
    double last_a = 0, last_step = 1e9;
    for (size_t total : {32u, 64u, 128u, 256u, 512u}) {
        std::vector<Panel> panels;
        const int n = 32;
        for (int i = 0; i < n; ++i) {
            Panel p;
            p.a = {std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)};
            p.b = {std::cos(2 * kPi * (i + 1) / n), std::sin(2 * kPi * (i + 1) / n)};
            p.length = (p.b - p.a).norm();
            p.normal = Eigen::Vector2d((p.b - p.a).y(), -(p.b - p.a).x()) / p.length;
            p.contour = 0;
            panels.push_back(p);
        }
        const double a = section_added_mass(panels, 1.0, 100000, total)(0, 0);
        if (total > 32) {
            const double step = std::fabs(a - last_a);
            EXPECT_LT(step, last_step / 1.6) << total;
            last_step = step;
        }
        last_a = a;
    }
    // The 32-gon's added mass lies within its area's shortfall of ρπr².
    EXPECT_NEAR(last_a / kPi, 1.0, 0.007);
}

struct FkCase {
    double depth, f, omega, beta_deg;
};

class CylinderFroudeKrylov : public ::testing::TestWithParam<FkCase> {};

TEST_P(CylinderFroudeKrylov, MatchesClosedFormInAmplitudeAndPhase) {
    const FkCase c = GetParam();
    StripOptions fk_only;
    fk_only.diffraction = false;
    static VehicleBody v = build(kMeshes + "/cylinder.stl", 200, Water{}, fk_only);
    Water water{1025.0, 9.81, c.depth};
    StripModel model(v.sliced, v.mesh, {}, water, fk_only);
    WaveCondition w{c.omega, c.beta_deg * kPi / 180.0, 0.0, c.f};
    const TransferTerms t = model.transfer(w);
    const CylinderOracle o = cylinder_fk(1025.0, 0.0955, 2.0, c.f, c.omega, w.heading, c.depth);
    const double polygon = 96 / (2 * kPi) * std::sin(2 * kPi / 96);
    const double sway = std::abs(t.froude_krylov[1]) / polygon,
                 heave = std::abs(t.froude_krylov[2]) / polygon;
    EXPECT_NEAR(heave, o.heave, 0.01 * o.heave);
    if (o.sway > 1e-9) {
        EXPECT_NEAR(sway, o.sway, 0.01 * o.sway);
    }
    // The crest is over the origin: heave lags by 180°, sway leads by 90°.
    // When 2 sin(κL/2)/κ changes sign the phase turns by 180°.
    const double kappa = t.k * std::fabs(std::cos(w.heading));
    const double flip = (kappa > 0 && std::sin(kappa * 1.0) < 0) ? 180.0 : 0.0;
    EXPECT_NEAR(std::remainder(phase_deg(t.froude_krylov[2]) - 180.0 - flip, 360.0), 0.0, 0.5);
    if (o.sway > 1e-9) {
        EXPECT_NEAR(std::remainder(phase_deg(t.froude_krylov[1]) - 90.0 - flip, 360.0), 0.0, 0.5);
    }
    // The whole-mesh pressure integral agrees with the strips.
    EXPECT_NEAR(std::abs(t.froude_krylov_3d[2] - t.froude_krylov[2]), 0.0,
                0.01 * std::abs(t.froude_krylov[2]));
}

INSTANTIATE_TEST_SUITE_P(
    DeepFiniteHeadings, CylinderFroudeKrylov,
    ::testing::Values(FkCase{INFINITY, 0.5, 2.0, 90}, FkCase{INFINITY, 0.5, 4.0, 90},
                      FkCase{3.0, 1.0, 2.0, 90}, FkCase{1.5, 0.5, 2.0, 90},
                      FkCase{INFINITY, 0.5, 2.0, 30}, FkCase{INFINITY, 1.0, 3.0, 135},
                      FkCase{3.0, 1.0, 2.0, 60}, FkCase{INFINITY, 0.5, 2.0, 180},
                      FkCase{10.0, 2.0, 1.0, 0}));

TEST(CylinderFroudeKrylov, ReproducesThePhysicsNotesTable) {
    // physics.md section 4, N per m length per m amplitude, beam seas.
    struct Row {
        double depth, f, omega, sway, heave;
    } rows[] = {{INFINITY, 0.5, 2, 95.81, 95.81},
                {INFINITY, 0.5, 4, 207.89, 207.89},
                {3, 1, 2, 91.37, 66.51},
                {1.5, 0.5, 2, 139.85, 73.18}};
    StripOptions fk_only;
    fk_only.diffraction = false;
    VehicleBody v = build(kMeshes + "/cylinder.stl", 100, Water{}, fk_only);
    const double polygon = 96 / (2 * kPi) * std::sin(2 * kPi / 96);
    for (const Row &r : rows) {
        StripModel m(v.sliced, v.mesh, {}, Water{1025.0, 9.81, r.depth}, fk_only);
        const TransferTerms t = m.transfer({r.omega, kPi / 2, 0.0, r.f});
        EXPECT_NEAR(std::abs(t.froude_krylov[1]) / polygon / 2.0, r.sway, 0.005 * r.sway);
        EXPECT_NEAR(std::abs(t.froude_krylov[2]) / polygon / 2.0, r.heave, 0.005 * r.heave);
    }
}

TEST(CylinderFroudeKrylov, ConvergesWithMeshResolution) {
    const CylinderOracle o = cylinder_fk(1025.0, 0.0955, 2.0, 0.5, 4.0, kPi / 2, INFINITY);
    double last = 1;
    for (int around : {8, 16, 32, 64}) {
        StripOptions fk_only;
        fk_only.diffraction = false;
        VehicleBody v = build(
            temp_stl(meshes::cylinder(0.0955, 2.0, around, 10), "fk" + std::to_string(around)), 20,
            Water{}, fk_only);
        const double err = std::fabs(
            std::abs(v.model->transfer({4.0, kPi / 2, 0, 0.5}).froude_krylov[2]) / o.heave - 1);
        EXPECT_LT(err, 0.6 * last) << around;
        last = err;
    }
    EXPECT_LT(last, 0.002);
}

TEST(Diffraction, LongWaveLimitGivesInertiaCoefficientTwo) {
    // Strips alone: each section a circle with C_a = 1 (the 3-D flow about
    // the cylinder's flat ends lowers it, potential_flow_3d_test).
    StripOptions strips;
    strips.corrections_3d = false;
    VehicleBody v = build(kMeshes + "/cylinder.stl", 40, Water{}, strips);
    const TransferTerms t = v.model->transfer({0.3, kPi / 2, 0.0, 20.0}); // k r = 9e-4
    for (int j : {1, 2}) {
        const double cm =
            std::abs(t.froude_krylov[j] + t.diffraction[j]) / std::abs(t.froude_krylov[j]);
        EXPECT_NEAR(cm, 2.0, 0.01) << "mode " << j;
        EXPECT_NEAR(std::remainder(std::arg(t.diffraction[j] / t.froude_krylov[j]), 2 * kPi), 0.0,
                    0.01);
    }
}

TEST(Diffraction, SubmergedCircleDampingMatchesTheLongWaveOracle) {
    // physics.md: ρ = 1000, r = 1, f = 2, ω = 1: b = 272.9 N s/m², and in
    // deep water a22 = a33, b22 = b33.
    VehicleBody v =
        build(temp_stl(meshes::cylinder(1.0, 40.0, 128, 4), "haskind"), 4, Water{1000.0});
    const Eigen::Matrix2d b = v.model->section_damping(1, 1.0, 2.0);
    EXPECT_NEAR(b(0, 0), b(1, 1), 1e-9 * b(0, 0));
    EXPECT_NEAR(b(1, 1), 272.9, 0.03 * 272.9); // k r = 0.1: the long-wave form is 1-2 % off
    const Eigen::Matrix2d a = v.model->section_added_mass()[1];
    EXPECT_NEAR(a(0, 0), a(1, 1), 1e-6 * a(0, 0));
    // In finite depth the equalities fail.
    StripModel shallow(v.sliced, v.mesh, {}, Water{1000.0, 9.81, 4.0}, StripOptions{});
    const Eigen::Matrix2d bs = shallow.section_damping(1, 1.0, 2.0);
    EXPECT_GT(std::fabs(bs(0, 0) - bs(1, 1)), 0.05 * bs(1, 1));
}

TEST(Diffraction, StripSumsApproachLambAsSpheroidsGetSlender) {
    // Lamb's transverse added-mass coefficient k' of a prolate spheroid;
    // strip theory gives 1 (each section a circle with C_a = 1).
    auto lamb_k2 = [](double ratio) {
        const double e = std::sqrt(1 - 1 / (ratio * ratio));
        const double L = std::log((1 + e) / (1 - e));
        const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * L;
        return beta0 / (2 - beta0);
    };
    double last_gap = 1;
    for (int ratio : {4, 8, 16}) {
        StripOptions strips;
        strips.corrections_3d = false;
        VehicleBody v =
            build(kMeshes + "/spheroid_" + std::to_string(ratio) + ".stl", 80, Water{}, strips);
        const double a22 = v.model->added_mass_infinite(2.0)(1, 1);
        const double strip = a22 / (1025.0 * v.mesh_report.volume_m3);
        EXPECT_NEAR(strip, 1.0, 0.02) << ratio;
        const double gap = std::fabs(strip - lamb_k2(ratio));
        EXPECT_LT(gap, last_gap) << ratio;
        last_gap = gap;
    }
    EXPECT_LT(last_gap, 0.03);
}

TEST(FreeSurface, SubmergedCircleHasEqualSwayAndHeaveCoefficients) {
    // Ogilvie (1963): a submerged circle in deep water has a22 = a33 and
    // b22 = b33 at every frequency and depth, and no cross coupling.
    const auto panels = circle_panels(1.0, 96);
    for (double f : {1.5, 2.0, 4.0})
        for (double w : {0.5, 1.0, 2.0}) {
            const SectionCoefficients c =
                section_coefficients_deep_free_surface(panels, 1000, 9.81, w, f);
            EXPECT_NEAR(c.added_mass(0, 0), c.added_mass(1, 1), 1e-8 * c.added_mass(1, 1))
                << f << " " << w;
            EXPECT_NEAR(c.damping(0, 0), c.damping(1, 1), 1e-8 * c.damping(1, 1) + 1e-12)
                << f << " " << w;
            EXPECT_NEAR(c.added_mass(0, 1), 0.0, 1e-9 * c.added_mass(1, 1));
            EXPECT_GT(c.damping(1, 1), 0.0);
        }
}

TEST(FreeSurface, DeepCircleTendsToInfiniteFluidAndTheLongWaveDamping) {
    const auto panels = circle_panels(1.0, 96);
    const SectionCoefficients c =
        section_coefficients_deep_free_surface(panels, 1000, 9.81, 1.0, 20.0);
    EXPECT_NEAR(c.added_mass(1, 1) / (1000 * kPi), 1.0, 0.01);
    const double k = 1.0 / 9.81, b = 4 * kPi * kPi * 1000 * 1.0 * k * k * std::exp(-2 * k * 20.0);
    EXPECT_NEAR(c.damping(1, 1), b, 0.03 * b);
    // Near the surface the free surface changes the added mass (Ogilvie's curves).
    const SectionCoefficients near =
        section_coefficients_deep_free_surface(panels, 1000, 9.81, 1.0, 2.0);
    EXPECT_GT(std::fabs(near.added_mass(1, 1) / (1000 * kPi) - 1.0), 0.1);
}

TEST(FreeSurface, RadiationDampingAgreesWithHaskindOnTheExcitingForce) {
    // The damping from the radiation solution against the Haskind relation
    // b = ω |X|² / (ρ g²) (deep water, both sides), with the exciting force
    // X = (ρπr² + a) · acceleration + b · velocity of the long-wave form.
    const auto panels = circle_panels(1.0, 96);
    for (auto [f, w] : {std::pair{2.0, 1.0}, std::pair{3.0, 0.8}, std::pair{2.5, 1.4}}) {
        const SectionCoefficients c =
            section_coefficients_deep_free_surface(panels, 1000, 9.81, w, f);
        const double k = w * w / 9.81, acc = 9.81 * k * std::exp(-k * f), vel = acc / w;
        const double a = c.added_mass(1, 1), b = c.damping(1, 1);
        const double X2 = std::pow((1000 * kPi + a) * acc, 2) + std::pow(b * vel, 2);
        const double haskind = w * X2 / (1000 * 9.81 * 9.81);
        EXPECT_NEAR(b, haskind, 0.04 * haskind) << "f " << f << " omega " << w;
    }
}

// The sections' free surface, where the 3-D one is off.
TEST(FreeSurface, StripModelUsesTheFrequencyDependentCoefficients) {
    StripOptions fs;
    fs.deep_free_surface = true;
    fs.free_surface_3d = StripOptions::FreeSurface3d::off;
    VehicleBody v = build(kMeshes + "/cylinder.stl", 10, Water{}, fs);
    const Radiation r = v.model->radiation({2.0, kPi / 2, 0.0, 0.3});
    const Radiation inf = v.model->radiation({2.0, kPi / 2, 0.0, 0.3}, false);
    EXPECT_GT(std::fabs(r.added_mass(2, 2) / inf.added_mass(2, 2) - 1),
              0.02); // 0.2 m from the surface
    const Radiation deep = v.model->radiation({2.0, kPi / 2, 0.0, 30.0});
    EXPECT_NEAR(deep.added_mass(2, 2), inf.added_mass(2, 2), 0.01 * inf.added_mass(2, 2));
    const TransferTerms t = v.model->transfer({2.0, kPi / 2, 0.0, 0.3});
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(std::abs(t.total[j])));
}

// Issue 14: a mesh whose sections do not describe it is never used silently.
// The ECA A9 (overlapping fin and hull shells) fails the cross-check of the
// strips against the mesh's own integral and names the strips; meshes whose
// sections hold pass it.
TEST(CrossCheck, StripsAgainstTheWholeMeshWarnOnlyWhereTheyDisagree) {
    const std::string shared = UNDERTOW_SHARED_MESHES;
    StripOptions fk_only;
    fk_only.diffraction = false;
    for (const std::string name : {"lauv_body.stl", "rexrov_no_props.stl"}) {
        VehicleBody v = build(shared + "/" + name, 40, Water{}, fk_only);
        EXPECT_TRUE(cross_check_warnings(*v.model, ValidityLimits{}).empty()) << name;
    }
    VehicleBody remus = build(kMeshes + "/remus100.stl", 40, Water{}, fk_only);
    EXPECT_TRUE(cross_check_warnings(*remus.model, ValidityLimits{}).empty());
    VehicleBody eca = build(shared + "/eca_a9.stl", 40, Water{}, fk_only);
    const auto w = cross_check_warnings(*eca.model, ValidityLimits{});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("cross-check failed"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("x = "), std::string::npos) << w[0];
    // On a sound mesh each strip's area times width is the mesh's slab volume.
    const std::vector<double> v = remus.model->strip_volumes_from_mesh();
    double total = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const Section &s = remus.model->sections()[i];
        total += v[i];
        if (s.area > 0.5 * remus.model->sections()[v.size() / 2].area) {
            EXPECT_NEAR(s.area * s.width / v[i], 1.0, 0.01) << i;
        }
    }
    EXPECT_NEAR(total, remus.mesh_report.volume_m3, 1e-9);
}

// Issue 14: every mesh shipped or shared settles with the strip count: the
// complex Froude-Krylov heave and sway within 1 % from 40 to 120 strips
// (docs/meshes.md; measured: RexROV 1.0 % and 0.6 %, the rest 0.06 % or
// less). The ECA A9's sway moves by 3.0 % (its open edges leave a spurious
// sway 10 degrees out of phase with the heave): it cannot get there, and
// every call of its model warns, through the cross-check.
TEST(Convergence, EveryMeshSettlesWithinOnePercentFrom40To120StripsOrWarns) {
    const std::string shared = UNDERTOW_SHARED_MESHES;
    StripOptions fk_only;
    fk_only.diffraction = false;
    fk_only.corrections_3d = false; // the strips alone are what converges
    const std::vector<std::string> meshes = {
        kMeshes + "/remus100.stl",       kMeshes + "/remus100_hull.stl",
        kMeshes + "/cylinder.stl",       kMeshes + "/spheroid_4.stl",
        kMeshes + "/spheroid_8.stl",     kMeshes + "/spheroid_16.stl",
        kMeshes + "/sphere.stl",         shared + "/lauv_body.stl",
        shared + "/rexrov_no_props.stl", shared + "/eca_a9.stl"};
    const WaveCondition quartering{1.0, std::numbers::pi / 4, 0.0, 5.0};
    for (const std::string &path : meshes) {
        std::array<cplx, 2> at40{}, at120{};
        bool warned = false;
        for (int n : {40, 120}) {
            const VehicleBody v = build(path, n, Water{}, fk_only);
            const TransferTerms t = v.model->transfer(quartering);
            (n == 40 ? at40 : at120) = {t.froude_krylov[1], t.froude_krylov[2]};
            warned = !cross_check_warnings(*v.model, ValidityLimits{}).empty();
        }
        const double sway = std::abs(at120[0] - at40[0]) / std::abs(at120[0]),
                     heave = std::abs(at120[1] - at40[1]) / std::abs(at120[1]);
        EXPECT_LT(heave, 0.01) << path;
        if (path.find("eca_a9") != std::string::npos) {
            EXPECT_TRUE(warned);
            EXPECT_GT(sway, 0.01); // should it converge, the warning's reason changes
        } else {
            EXPECT_LT(sway, 0.01) << path;
        }
    }
}

TEST(CrossCheck, OverlappingPartsAreCutAsTheirUnion) {
    // The ECA A9's 14 parts overlap (a sail and a mast stand in the hull,
    // fins meet it). Cut as the union of its parts (Embree's parity taken
    // part by part, contours split where they cross), its sections close,
    // no plane comes out empty, and the Froude-Krylov loads settle with the
    // strip count. In deep water |X_heave| = |X_surge| in following seas
    // for any body (∂p/∂z = k p, ∂p/∂x = -i k p): the strips' heave against
    // the whole-mesh surge.
    const std::string shared = UNDERTOW_SHARED_MESHES;
    StripOptions fk_only;
    fk_only.diffraction = false;
    std::vector<double> heave;
    for (int n : {40, 120}) {
        VehicleBody eca = build(shared + "/eca_a9.stl", n, Water{}, fk_only);
        size_t empty = 0;
        for (const Section &s : eca.model->sections()) {
            empty += s.panels.empty();
            Eigen::Vector2d closure = Eigen::Vector2d::Zero();
            double perimeter = 0;
            for (const Panel &p : s.panels) {
                closure += p.normal * p.length;
                perimeter += p.length;
            }
            EXPECT_LT(closure.norm(), 0.025 * perimeter) << "x = " << s.x;
        }
        EXPECT_EQ(empty, 0u);
        const TransferTerms t = eca.model->transfer({1.0, 0.0, 0.0, 10.0});
        heave.push_back(std::abs(t.froude_krylov[2]));
        EXPECT_NEAR(heave.back() / std::abs(t.froude_krylov[0]), 1.0, 0.06) << n << " strips";
        // The cross-check still fails, and says why: the mesh's integral
        // counts the overlap of its parts twice.
        const auto w = cross_check_warnings(*eca.model, ValidityLimits{});
        ASSERT_EQ(w.size(), 1u);
        EXPECT_NE(w[0].find("parts overlap"), std::string::npos) << w[0];
    }
    EXPECT_NEAR(heave[1] / heave[0], 1.0, 0.01);
}
