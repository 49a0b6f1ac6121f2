// The free-surface solution in water of finite depth against what no one
// here wrote: a sphere between the surface and the floor in both limits
// against the first-order image lattice (Lamb 1932, §98, each image a dipole
// of the sphere's strength); its damping against the energy its exciting
// load carries away at the depth's group velocity (Newman 1962); and the
// interpolation between the solved wave numbers against direct solves.
#include <cmath>

#include <gtest/gtest.h>

#include "free_surface_checks.hpp"
#include "undertow/waves/free_surface_flow.hpp"

using namespace undertow::waves;

namespace {

constexpr double kRho = 1025.0, kG = 9.81;

using checks::sphere_mesh;

Water water_of_depth(double h) {
    Water w{kRho, kG};
    w.depth = h;
    return w;
}

// A/A∞ - 1 of a sphere of radius a, centre f down in water h deep, to first
// order in (a/D)³ over its images D away: the surface a rigid lid
// (`lid_sign` +1, k → 0) or at constant pressure (-1, k → ∞), the floor a
// wall. The images of the sphere's source repeat every 4h: at ζ + 4hm and
// -2h - ζ + 4hm of the same sign, at -ζ + 4hm and 2h + ζ + 4hm of the lid's
// sign; a reflection turns a vertical dipole over. One image dipole adds
// -3 m (a/D)³ to heave (m = ±1, aligned or opposed) and (3/2) m (a/D)³ along.
struct Lattice {
    double heave = 0, along = 0;
};
Lattice image_lattice(double a, double f, double h, double lid_sign) {
    const double zeta = -f;
    Lattice out;
    for (int m = -2000; m <= 2000; ++m) {
        const double s = 4 * h * m;
        const struct {
            double at, sign;
            bool odd;
        } images[4] = {{zeta + s, 1, false},
                       {-2 * h - zeta + s, 1, true},
                       {-zeta + s, lid_sign, true},
                       {2 * h + zeta + s, lid_sign, false}};
        for (const auto &im : images) {
            const double d = std::fabs(im.at - zeta);
            if (d < 1e-9) continue; // the sphere itself
            const double c = std::pow(a / d, 3);
            const double vertical = im.sign * (im.odd ? -1.0 : 1.0);
            out.heave -= 3 * vertical * c;
            out.along += 1.5 * im.sign * c;
        }
    }
    return out;
}

} // namespace

TEST(FiniteDepthFlow, SphereBetweenSurfaceAndFloorLimitsAreTheImageLattice) {
    // Three radii from the surface and from the floor: the first images'
    // corrections ±1.39 % (heave) and ±0.69 % (along) each.
    const double a = 0.5, f = 1.5, h = 3.0;
    const TriangleMesh mesh = sphere_mesh(a);
    const PotentialFlow3d unbounded(mesh, {}, kRho, 1500);
    const FreeSurfaceFlow flow(mesh, {}, water_of_depth(h), f, 500, unbounded);
    const Matrix6d &a0 = unbounded.added_mass();
    const Lattice wall = image_lattice(a, f, h, 1), pressure = image_lattice(a, f, h, -1);
    const Matrix6d rigid = flow.added_mass(0.0), zero = flow.added_mass_infinite();
    EXPECT_NEAR(rigid(2, 2) / a0(2, 2), 1 + wall.heave, 6e-4);
    EXPECT_NEAR(zero(2, 2) / a0(2, 2), 1 + pressure.heave, 6e-4);
    for (int j : {0, 1}) {
        EXPECT_NEAR(rigid(j, j) / a0(j, j), 1 + wall.along, 6e-4) << j;
        EXPECT_NEAR(zero(j, j) / a0(j, j), 1 + pressure.along, 6e-4) << j;
    }
    // Deep water's would be 1 - 1.39 % in heave at k → ∞: the floor's
    // images take it above 1 (1.0034 on this mesh).
    EXPECT_GT(zero(2, 2) / a0(2, 2), 1.002);
}

// As in deep water (free_surface_flow_test): the radiation potentials' own
// damping against Newman's relation with the depth's group velocity and the
// exciting loads of every heading in the finite-depth incident wave (the
// water 2 m deep, the sphere 0.8 m down, kh from 0.86 to 7.3), and the
// interpolation against direct solves with the sphere's bottom 0.7 m above
// the floor.
TEST(FiniteDepthFlow, DampingIsTheEnergyItsExcitingLoadCarries) {
    checks::expect_damping_is_the_energy_its_exciting_load_carries(water_of_depth(2.0));
}

TEST(FiniteDepthFlow, InterpolatesBetweenItsWaveNumbersToHalfAPercent) {
    checks::expect_interpolation_within_half_a_percent(water_of_depth(2.0));
}
