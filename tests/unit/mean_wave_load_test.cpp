// The mean second-order load on a body held in waves against what no one here
// wrote: a small body deep down feels the mean of the force of a weakly
// non-uniform unsteady flow (Taylor 1928; Auton, Hunt and Prud'homme 1988),
// which for deep-water waves is
//
//   F̄z = (ρV + Ā) k ω² A² e^{-2kf},   Ā = (A_h + A33)/2,
//
// A_h the added mass along the waves' horizontal direction (docs/waves.md,
// "Second-order loads", derives it); a sphere gives 2πρg a³k²A²e^{-2kf}. The
// added masses of a prolate spheroid are Lamb's (1932, §373).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "circle_panels.hpp"
#include "mesh/builtin_meshes.hpp"
#include "strip/section_mean_load.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/phasor_cross.hpp"

using namespace undertow::waves;
using undertow::waves::testing::circle_panels;
namespace meshes = undertow::meshes;

namespace {

constexpr double kRho = 1025.0, kG = 9.81, kPi = std::numbers::pi;

struct Spheroid {
    double half_length, radius;
    double volume() const { return 4.0 / 3.0 * kPi * half_length * radius * radius; }
    // Lamb's coefficients k₁ (along the axis) and k₂ (across it).
    std::pair<double, double> coefficients() const {
        const double e = std::sqrt(1 - radius * radius / (half_length * half_length));
        const double log = std::log((1 + e) / (1 - e));
        const double alpha = 2 * (1 - e * e) / (e * e * e) * (0.5 * log - e);
        const double beta = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * log;
        return {alpha / (2 - alpha), beta / (2 - beta)};
    }
};

// (ρV + Ā) k ω² e^{-2kf} per m² of amplitude, ω² = g k.
double deep_limit(double inertia, double k, double depth) {
    return inertia * k * kG * k * std::exp(-2 * k * depth);
}

double sphere_limit(double a, double k, double depth) {
    return deep_limit(1.5 * kRho * 4.0 / 3.0 * kPi * a * a * a, k, depth);
}

// The generator splits each quad of a body of revolution along the same
// diagonal, which leaves the mesh without fore-aft mirror symmetry: the front
// half mirrored, so that the mesh has the symmetry whose zero moment is
// checked.
meshes::Soup fore_aft_mirrored(const meshes::Soup &s) {
    meshes::Soup out;
    for (const auto &t : s.tris) {
        if (t[0][0] + t[1][0] + t[2][0] < 0) continue;
        auto mirror = [](meshes::P3 p) {
            p[0] = -p[0];
            return p;
        };
        out.tris.push_back(t);
        out.add(mirror(t[0]), mirror(t[2]), mirror(t[1]));
    }
    return out;
}

// The sphere of reference_near_surface.json, its top 0.3 m under the
// surface, five times as dense as the water: a body light enough to move but
// heavy enough to scatter (one that rides with the water sends out almost
// nothing, and its drift is a small difference of the two fields, 0.2-2 N/m²
// against the held body's 45-74).
struct DenseSphereNearTheSurface {
    double a = 0.5;
    MeanWaveLoad load{mesh_from_soup(meshes::sphere(0.5, 96, 64)), {}, Water{kRho, kG}, 0.8, 1200};
    RigidBody body;
    DenseSphereNearTheSurface() {
        body.mass = 5 * kRho * load.volume();
        body.inertia = 0.4 * body.mass * a * a * Eigen::Matrix3d::Identity();
    }
    // The deep-water frequency of waves of wavenumber ka / a.
    double omega_at(double ka) const { return std::sqrt(kG * ka / a); }
};

} // namespace

// A sphere of radius 0.5 m with its centre 5 m down, in any heading: the mean
// force is vertical, upward, the closed form's, with no moment; the pressure
// integrated on the hull gives the same.
TEST(MeanWaveLoad, SmallSphereDeepDownIsTheClosedForm) {
    const double a = 0.5, f = 5.0;
    const TriangleMesh mesh = mesh_from_soup(meshes::sphere(a, 96, 64));
    const MeanWaveLoad load(mesh, {}, Water{kRho, kG}, f, 1200);
    for (double ka : {0.05, 0.1}) {
        const double k = ka / a, omega = std::sqrt(kG * k);
        const std::vector<double> headings{0.0, kPi / 2, 2.3};
        const auto lagally = load.held(omega, headings);
        const auto pressure = load.held_by_pressure(omega, headings);
        const double limit = sphere_limit(a, k, f);
        for (size_t h = 0; h < headings.size(); ++h) {
            const Vector6d &m = lagally[h];
            EXPECT_NEAR(m[2] / limit, 1.0, 0.02) << "ka " << ka;
            EXPECT_LT(m.head<2>().norm(), 0.01 * m[2]) << "ka " << ka;
            // The moment a uniform orbital flow would exert through an
            // added mass not quite isotropic, the discretisation's, is what
            // is left: against its own scale, (ρV + Ā) ω² a e^{-2kf}.
            EXPECT_LT(m.tail<3>().norm(), 5e-3 * a * limit / k) << "ka " << ka;
            EXPECT_NEAR(pressure[h][2] / m[2], 1.0, 0.02) << "ka " << ka;
        }
    }
    EXPECT_EQ(load.report().panels, 1200u);
    EXPECT_TRUE(load.report().free_surface);
    EXPECT_LT(load.report().residual, 1e-9);
}

// A slender spheroid (length 2 m, diameter 0.25 m) 3 m down: in beam seas Ā
// is A33, in head seas (A11 + A33)/2; level and fore-aft symmetric, it has no
// mean pitch moment.
TEST(MeanWaveLoad, SlenderSpheroidDeepDownIsTheClosedForm) {
    const Spheroid s{1.0, 0.125};
    const double f = 3.0;
    const TriangleMesh mesh = mesh_from_soup(
        fore_aft_mirrored(meshes::prolate_spheroid(s.half_length, s.radius, 32, 36)));
    const MeanWaveLoad load(mesh, {}, Water{kRho, kG}, f, 1200);
    const auto [k1, k2] = s.coefficients();
    const double v = s.volume();
    for (double k : {0.05, 0.1, 0.2}) {
        const auto r = load.held(std::sqrt(kG * k), {kPi / 2, kPi});
        const double beam = deep_limit(kRho * v * (1 + k2), k, f);
        const double head = deep_limit(kRho * v * (1 + 0.5 * (k1 + k2)), k, f);
        EXPECT_NEAR(r[0][2] / beam, 1.0, 0.02) << "beam, k " << k;
        EXPECT_NEAR(r[1][2] / head, 1.0, 0.02) << "head, k " << k;
        for (const Vector6d &m : r)
            EXPECT_LT(std::fabs(m[4]), 2e-3 * s.half_length * m[2]) << "k " << k;
    }
}

// The sphere of ../shared/bem/reference_near_surface.json, its top 0.3 m
// under the surface: the free surface's own images and waves pull it up
// well beyond the deep-water limit, which the unbounded fluid's solution,
// the incident wave alone carrying the surface, stays near.
TEST(MeanWaveLoad, SphereNearTheSurfaceIsPulledBeyondTheDeepLimit) {
    const double a = 0.5, f = 0.8;
    const TriangleMesh mesh = mesh_from_soup(meshes::sphere(a, 96, 64));
    const MeanWaveLoad with(mesh, {}, Water{kRho, kG}, f, 1200);
    const MeanWaveLoad without(mesh, {}, Water{kRho, kG}, f, 1200, false);
    EXPECT_FALSE(without.report().free_surface);
    for (double ka : {0.1, 0.2, 0.5, 1.0}) {
        const double k = ka / a, omega = std::sqrt(kG * k), limit = sphere_limit(a, k, f);
        const double fz = with.held(omega, {0.0})[0][2];
        EXPECT_GT(fz / limit, 1.3) << "ka " << ka;
        if (ka <= 0.5) {
            EXPECT_LT(without.held(omega, {0.0})[0][2] / limit, 1.15) << "ka " << ka;
        }
    }
}

// The horizontal drift two ways from one solution, on the sphere 0.3 m under
// (the surface makes it scatter): the pressure on the hull by Lagally's
// theorem, and the momentum its scattered waves carry away (Maruo), whose
// power the optical theorem balances against the forward-scattered wave.
// Deeper and shorter, where the drift is ten thousand times smaller than the
// heave force, the far field stays along the waves as it must (the near
// field there was -0.005 N/m² against +0.0002): what held() reports is the
// far field's.
TEST(MeanWaveLoad, NearAndFarFieldDriftAgreeWhereThereIsDrift) {
    const TriangleMesh mesh = mesh_from_soup(meshes::sphere(0.5, 96, 64));
    const MeanWaveLoad near_surface(mesh, {}, Water{kRho, kG}, 0.8, 1200);
    for (double ka : {0.5, 1.0}) {
        const double omega = std::sqrt(kG * ka / 0.5);
        const std::vector<double> headings{0.0, kPi / 4};
        const auto near = near_surface.held_near_field(omega, headings);
        const auto far = near_surface.far_field(omega, headings);
        const auto reported = near_surface.held(omega, headings);
        for (size_t h = 0; h < headings.size(); ++h) {
            EXPECT_NEAR(near[h][0] / far[h].fx, 1.0, 0.03) << "ka " << ka;
            EXPECT_NEAR(near[h][1] / far[h].fy, 1.0, 0.03) << "ka " << ka;
            EXPECT_LT(std::fabs(far[h].optical_balance), 0.01) << "ka " << ka;
            EXPECT_EQ(reported[h][0], far[h].fx);
            EXPECT_NEAR(reported[h][2], near[h][2], 1e-9 * near[h][2]);
        }
    }
    const MeanWaveLoad deeper(mesh, {}, Water{kRho, kG}, 1.5, 1200);
    const double omega = std::sqrt(kG * 2.0 / 0.5);
    const auto far = deeper.far_field(omega, {0.0});
    EXPECT_GT(far[0].fx, 0.0);
}

// The 2-D solution (section_mean_load: the sections' own free-surface Green
// function, nothing of the 3-D code) on a circle: deep down, the 2-D
// small-body limit (ρS + Ā) k ω² e^{-2kf} = 2πρg a²k²e^{-2kf} (Ā = ρπa²);
// at any depth no horizontal mean force, as a submerged circle reflects no
// wave (Dean 1948; Ogilvie 1963).
TEST(SectionMeanLoad, DeepCircleIsTheTwoDimensionalLimitAndFeelsNoDrift) {
    const double a = 0.1;
    for (double ka : {0.05, 0.1}) {
        const double k = ka / a, omega = std::sqrt(kG * k);
        const Eigen::Vector2d f =
            section_mean_load(circle_panels(a, 256), kRho, kG, omega, 2.0, 320, 256);
        const double limit = 2 * kPi * kRho * kG * a * a * k * k * std::exp(-2 * k * 2.0);
        EXPECT_NEAR(f.y() / limit, 1.0, 0.015) << "ka " << ka;
    }
    for (double depth : {0.15, 0.3})
        for (double ka : {0.2, 0.8}) {
            const double omega = std::sqrt(kG * ka / a);
            const Eigen::Vector2d f =
                section_mean_load(circle_panels(a, 128), kRho, kG, omega, depth);
            EXPECT_LT(std::fabs(f.x()), 1e-9 * f.y()) << depth << " " << ka;
        }
}

// A cylinder 4 m long, radius 0.1 m, in beam seas with its axis 1.5 to 3
// radii down: its 3-D mean heave force per metre against the 2-D solution
// (end effects in it: the ends are a twentieth of its length).
TEST(MeanWaveLoad, LongCylinderNearTheSurfaceIsTheTwoDimensionalSolution) {
    const double a = 0.1, length = 4.0;
    const TriangleMesh mesh = mesh_from_soup(meshes::cylinder(a, length, 32, 60));
    for (double depth : {0.15, 0.3}) {
        const MeanWaveLoad load(mesh, {}, Water{kRho, kG}, depth, 1200);
        for (double ka : {0.2, 0.8}) {
            const double omega = std::sqrt(kG * ka / a);
            const double three = load.held(omega, {kPi / 2})[0][2] / length;
            const double two = section_mean_load(circle_panels(a, 128), kRho, kG, omega, depth).y();
            EXPECT_NEAR(three / two, 1.0, 0.04) << "f/a " << depth / a << " ka " << ka;
        }
    }
}

// A body free at the wave frequency, against its two limits. Neutrally
// buoyant and small, it rides with the water: its motion is the water's
// orbit, (ρV + A)(-ω²ξ) = (ρV + A) × the water's acceleration, and a body
// that moves with the water sends out no disturbance, so its mean load
// vanishes with ka (the orbit is closed: no mean force moves a water
// particle up or down). Ten thousand times heavier it barely moves, and its
// mean load is the held body's.
TEST(MeanWaveLoad, AFreeSmallNeutralBodyRidesWithTheWaterAndAHeavyOneIsHeld) {
    const double a = 0.5, f = 5.0;
    const TriangleMesh mesh = mesh_from_soup(meshes::sphere(a, 96, 64));
    const MeanWaveLoad load(mesh, {}, Water{kRho, kG}, f, 1200);
    EXPECT_NEAR(load.volume() / (4.0 / 3.0 * kPi * a * a * a), 1.0, 0.002); // the faceting
    EXPECT_LT(load.centre_of_buoyancy().norm(), 1e-12);
    RigidBody neutral;
    neutral.mass = kRho * load.volume();
    neutral.inertia = 0.4 * neutral.mass * a * a * Eigen::Matrix3d::Identity();
    RigidBody heavy = neutral;
    heavy.mass *= 1e4, heavy.inertia *= 1e4;
    for (double ka : {0.05, 0.1}) {
        const double k = ka / a, omega = std::sqrt(kG * k), orbit = std::exp(-k * f);
        const Vector6d held = load.held(omega, {0.0}).front();
        const Vector6d free = load.free(omega, {0.0}, neutral).front();
        const auto xi = load.free_motion(omega, {0.0}, neutral).front();
        // The water's displacement at the centre: -i e^{-kf} along the waves,
        // e^{-kf} up, per metre of amplitude.
        EXPECT_NEAR(std::abs(xi[0]) / orbit, 1.0, 0.005) << ka;
        EXPECT_NEAR(std::abs(xi[2]) / orbit, 1.0, 0.005) << ka;
        EXPECT_NEAR(std::arg(xi[0]), -kPi / 2, 0.01) << ka;
        EXPECT_NEAR(std::arg(xi[2]), 0.0, 0.01) << ka;
        EXPECT_LT(free.head<3>().norm(), 0.01 * held[2]) << ka << ": " << free.transpose();
        // Moments as small as the held sphere's test asks: 0.5 % of (ρV + Ā)ω²a e^{-2kf}.
        EXPECT_LT(free.tail<3>().norm(),
                  0.005 * 1.5 * neutral.mass * omega * omega * a * std::exp(-2 * k * f))
            << ka;
        const Vector6d still = load.free(omega, {0.0}, heavy).front();
        EXPECT_NEAR(still[2] / held[2], 1.0, 5e-4) << ka;
        std::printf("ka %.2f: held %.4g N/m², free and neutral %.3g (%.2f %%), 10^4 times heavier "
                    "%.6g\n",
                    ka, held[2], free[2], 100 * free[2] / held[2], still[2]);
    }
}

// Near the surface a free body's drift by the near field equals the far
// field's momentum flux of its scattered and radiated waves together.
TEST(MeanWaveLoad, AFreeBodysDriftIsTheFarFieldsOfItsScatteredAndRadiatedWaves) {
    const DenseSphereNearTheSurface sphere;
    for (double ka : {0.5, 1.0}) {
        const double omega = sphere.omega_at(ka);
        const Vector6d far = sphere.load.free(omega, {0.0}, sphere.body).front();
        const Vector6d near = sphere.load.free_near_field(omega, {0.0}, sphere.body).front();
        const Vector6d held = sphere.load.held(omega, {0.0}).front();
        std::printf("ka %.1f: drift near %.4g far %.4g N/m² (held %.4g); Fz free %.4g held %.4g\n",
                    ka, near[0], far[0], held[0], far[2], held[2]);
        EXPECT_NEAR(near[0] / far[0], 1.0, 0.03) << ka;
        // Along the waves, and less than the held body's, which scatters all.
        EXPECT_GT(far[0], 0) << ka;
        EXPECT_LT(far[0], held[0]) << ka;
        EXPECT_EQ(near[2], far[2]);
    }
}

// The same free body by the pressure on its hull, in its own axes, with the
// pressure's products with the motion: the momentum flux's load within what
// the held body's two paths differ by (1.7-2.5 % here).
TEST(MeanWaveLoad, AFreeBodysHullPressureIsItsMomentumFluxWhereItTranslates) {
    const DenseSphereNearTheSurface sphere;
    for (double ka : {0.5, 1.0}) {
        const double omega = sphere.omega_at(ka);
        const Vector6d flux = sphere.load.free_near_field(omega, {0.0}, sphere.body).front();
        const Vector6d hull = sphere.load.free_by_pressure(omega, {0.0}, sphere.body).front();
        std::printf("ka %.1f: Fz momentum flux %.5g, hull pressure %.5g N/m²\n", ka, flux[2],
                    hull[2]);
        EXPECT_NEAR(hull[2] / flux[2], 1.0, 0.04) << ka;
    }
}

// A body that turns: a neutral sphere 5 m down with its centre of gravity
// 0.15 m below its centre pitches with the surge it is pushed by. The hull's
// pressure is in the body's axes, the momentum flux in the earth's: they
// differ by the first-order force turned by the pitch, mean(α × F₁) =
// ½Re(α × F₁*), F₁ = −ω²m(ξ + α × r_G) (Pinkster's fourth term), which here
// is twenty times the load itself (the sphere's pitch moves nothing in the
// water, so the flux is the translating sphere's).
TEST(MeanWaveLoad, AFreeBodysHullPressureIsItsMomentumFluxWhereItTurns) {
    const double a = 0.5, f = 5.0;
    const MeanWaveLoad load(mesh_from_soup(meshes::sphere(a, 96, 64)), {}, Water{kRho, kG}, f,
                            1200);
    RigidBody body;
    body.mass = kRho * load.volume();
    body.inertia = 0.4 * body.mass * a * a * Eigen::Matrix3d::Identity();
    body.centre_of_gravity = Eigen::Vector3d(0, 0, -0.15);
    for (double ka : {0.1, 0.3}) {
        const double omega = std::sqrt(kG * ka / a);
        const Vector6d flux = load.free_near_field(omega, {0.0}, body).front();
        const Vector6d hull = load.free_by_pressure(omega, {0.0}, body).front();
        const auto xi = load.free_motion(omega, {0.0}, body).front();
        const Eigen::Vector3cd shift = xi.head<3>(), turn = xi.tail<3>();
        EXPECT_GT(std::abs(turn[1]), 0.05) << ka; // it pitches (0.086 and 0.052 rad per m)
        const Eigen::Vector3cd force =
            -omega * omega * body.mass *
            (shift + phasor_cross(turn, body.centre_of_gravity.cast<cplx>()));
        const Eigen::Vector3d turned = 0.5 * phasor_cross(turn, force.conjugate()).real();
        std::printf("ka %.1f: Fz hull (body axes) %.5g + turned force %.5g = %.5g; momentum "
                    "flux %.5g N/m²\n",
                    ka, hull[2], turned[2], hull[2] + turned[2], flux[2]);
        // Measured 0.9 % and 1.6 % of the flux, 0.04 % and 0.2 % of the turned force.
        EXPECT_NEAR((hull[2] + turned[2]) / flux[2], 1.0, 0.03) << ka;
        EXPECT_GT(std::fabs(turned[2]), 4 * std::fabs(flux[2])) << ka;
        // Nothing along or across the waves but what the paths part by (measured
        // 2 % of the vertical force).
        for (int j : {0, 1})
            EXPECT_LT(std::fabs(hull[j] + turned[j] - flux[j]), 0.03 * std::fabs(flux[2]))
                << ka << " " << j;
    }
}
