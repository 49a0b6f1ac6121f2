// The free-surface solution against what no one here wrote: the wave term of
// the Green function against its defining integral and, on the axis, the
// exponential integral; a sphere's rigid-wall and zero-pressure limits
// against the image series (Lamb 1932, §98); its damping against the energy
// its exciting load carries away (Newman 1962); and the interpolation
// between the solved wave numbers against direct solves.
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "free_surface_checks.hpp"
#include "panel/wave_green_function.hpp"
#include "undertow/waves/free_surface_flow.hpp"

using namespace undertow::waves;

namespace {

constexpr double kRho = 1025.0, kG = 9.81;

using checks::sphere_mesh;

} // namespace

TEST(WaveGreenFunction, TheTableIsTheDefiningIntegral) {
    // Off the table's nodes, inside it and beyond (X > 50 or p > 24: the
    // asymptotic series), near the surface and deep.
    for (double x : {0.0, 0.013, 0.37, 1.93, 4.44, 9.71, 23.1, 47.3, 61.7})
        for (double p : {0.011, 0.093, 0.52, 2.31, 7.13, 19.4, 31.0}) {
            const double ours = deep_water_wave_term(x, p).l;
            const double exact = deep_water_wave_term_by_quadrature(x, p);
            EXPECT_NEAR(ours, exact, 3e-5 + 1e-6 * std::fabs(exact)) << "X " << x << " p " << p;
        }
}

TEST(WaveGreenFunction, OnTheAxisItIsTheExponentialIntegral) {
    // PV ∫ e^{-up}/(u - 1) du = -e^{-p} Ei(p), and L's p-derivative from it.
    for (double p : {0.004, 0.03, 0.2, 0.9, 3.3, 11.0, 23.0, 26.0, 40.0}) {
        const WaveTerm w = deep_water_wave_term(0.0, p);
        const double l = -std::exp(-p) * std::expint(p);
        EXPECT_NEAR(w.l, l, 3e-6 * (1 + std::fabs(l))) << p;
        EXPECT_NEAR(w.l_p, -l - 1 / p, 3e-6 * (1 + std::fabs(l) + 1 / p)) << p;
        EXPECT_NEAR(w.l_x, 0.0, 2e-4) << p;
        EXPECT_NEAR(w.j0, std::exp(-p), 1e-12) << p;
    }
}

TEST(WaveGreenFunction, ItsXDerivativeIsTheIntegralsDifferenceQuotient) {
    const double h = 1e-4;
    for (double x : {0.21, 1.37, 5.9, 30.3, 55.0})
        for (double p : {0.07, 0.8, 4.1, 27.0}) {
            const double fd = (deep_water_wave_term_by_quadrature(x + h, p) -
                               deep_water_wave_term_by_quadrature(x - h, p)) /
                              (2 * h);
            const WaveTerm w = deep_water_wave_term(x, p);
            EXPECT_NEAR(w.l_x, fd, 2e-5 + 1e-5 * std::fabs(fd)) << "X " << x << " p " << p;
            EXPECT_NEAR(w.j0_x, -std::exp(-p) * std::cyl_bessel_j(1.0, x), 1e-9);
        }
}

// A sphere of radius a with its centre f down: with the surface a rigid wall
// (k → 0) the image doubles the flow's blocking, with the surface at constant
// pressure (k → ∞) it relieves it. To first order in (a/f)³ the added mass
// is ½ ρ V (1 ± (3/8)(a/f)³) in heave and ½ ρ V (1 ± (3/16)(a/f)³) along the
// surface (Lamb §98, the image dipole's velocity at the centre times three);
// the next term is of order (a/f)⁶, 2·10⁻⁴ here.
TEST(FreeSurfaceFlow, SphereLimitsAreTheImageSeries) {
    const double a = 0.5, f = 1.5;
    const TriangleMesh mesh = sphere_mesh(a);
    const PotentialFlow3d unbounded(mesh, {}, kRho, 1500);
    const FreeSurfaceFlow flow(mesh, {}, Water{kRho, kG}, f, 500, unbounded);
    const double c = std::pow(a / f, 3);
    const Matrix6d wall = flow.added_mass(0.0), lid = flow.added_mass_infinite();
    const Matrix6d &a0 = unbounded.added_mass();
    EXPECT_NEAR(wall(2, 2) / a0(2, 2), 1 + 3.0 / 8 * c, 6e-4);
    EXPECT_NEAR(lid(2, 2) / a0(2, 2), 1 - 3.0 / 8 * c, 6e-4);
    for (int j : {0, 1}) {
        EXPECT_NEAR(wall(j, j) / a0(j, j), 1 + 3.0 / 16 * c, 6e-4) << j;
        EXPECT_NEAR(lid(j, j) / a0(j, j), 1 - 3.0 / 16 * c, 6e-4) << j;
    }
    EXPECT_EQ(flow.damping(0.0), Matrix6d::Zero());
}

TEST(FreeSurfaceFlow, DampingIsTheEnergyItsExcitingLoadCarries) {
    checks::expect_damping_is_the_energy_its_exciting_load_carries(Water{kRho, kG});
}

TEST(FreeSurfaceFlow, InterpolatesBetweenItsWaveNumbersToHalfAPercent) {
    checks::expect_interpolation_within_half_a_percent(Water{kRho, kG});
}

// The solution read back from the disk cache is the one solved, to the bit,
// and a direct solve still works on it; a file with one byte changed is not
// taken, and is solved and written again.
TEST(FreeSurfaceFlow, TheDiskCacheGivesTheSameBitsAndRefusesAnAlteredFile) {
    const std::string dir =
        (std::filesystem::temp_directory_path() / "undertow_fs_cache_test").string();
    std::filesystem::remove_all(dir);
    setenv("UNDERTOW_FLOW_CACHE", dir.c_str(), 1);
    const TriangleMesh mesh = sphere_mesh(0.5, 24, 16);
    const PotentialFlow3d unbounded(mesh, {}, kRho, 400);
    const Water water{kRho, kG};
    const FreeSurfaceFlow solved(mesh, {}, water, 0.8, 200, unbounded);
    const FreeSurfaceFlow read(mesh, {}, water, 0.8, 200, unbounded);
    EXPECT_FALSE(solved.report().from_cache);
    ASSERT_TRUE(read.report().from_cache);
    EXPECT_EQ(read.report().panels, solved.report().panels);
    EXPECT_EQ(read.report().iterations, solved.report().iterations);
    auto same = [](const FreeSurfaceFlow &a, const FreeSurfaceFlow &b) {
        for (double omega : {0.0, 0.7, 2.3, 6.0}) {
            EXPECT_EQ(a.added_mass(omega), b.added_mass(omega)) << omega;
            EXPECT_EQ(a.damping(omega), b.damping(omega)) << omega;
            const auto x = a.diffraction_change(omega, 0.4), y = b.diffraction_change(omega, 0.4);
            for (int j = 0; j < 6; ++j) EXPECT_EQ(x[j], y[j]) << omega << " " << j;
        }
        EXPECT_EQ(a.added_mass_infinite(), b.added_mass_infinite());
    };
    same(solved, read);
    const auto direct = solved.solve(1.9), again = read.solve(1.9);
    EXPECT_EQ(direct.added_mass, again.added_mass);
    EXPECT_EQ(direct.damping, again.damping);
    // One byte changed in the middle of the numbers.
    std::string file;
    for (const auto &e : std::filesystem::directory_iterator(dir))
        if (e.path().filename().string().rfind("flow-fs-", 0) == 0) file = e.path().string();
    ASSERT_FALSE(file.empty());
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(file) / 2));
        f.put('\x5a');
    }
    const FreeSurfaceFlow altered(mesh, {}, water, 0.8, 200, unbounded);
    EXPECT_FALSE(altered.report().from_cache);
    same(solved, altered);
    EXPECT_TRUE(FreeSurfaceFlow(mesh, {}, water, 0.8, 200, unbounded).report().from_cache);
    // Another depth is another solution.
    EXPECT_FALSE(FreeSurfaceFlow(mesh, {}, water, 0.9, 200, unbounded).report().from_cache);
    unsetenv("UNDERTOW_FLOW_CACHE");
    std::filesystem::remove_all(dir);
}
