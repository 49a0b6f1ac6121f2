// The finite-depth Green function (finite_depth_green_function) against
// John's eigenfunction series (John 1950; Wehausen and Laitone 1960, 13.18),
// which sums the same function a different way: by the water's vertical
// modes, one propagating and the rest evanescent, each a closed form in
// Bessel functions. Its limits against the image series of a wall and a
// surface at constant pressure, and against the series' own limit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "panel/finite_depth_green_function.hpp"

using namespace undertow::waves;

namespace {

using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// The evanescent modes' wave numbers: k_n tan(k_n h) = -ν, one in each
// ((n - ½)π/h, nπ/h).
std::vector<double> evanescent_roots(double nu, double h, int count) {
    std::vector<double> k;
    for (int n = 1; n <= count; ++n) {
        double a = (n - 0.5) * kPi / h + 1e-14, b = n * kPi / h;
        for (int it = 0; it < 200; ++it) {
            const double c = 0.5 * (a + b);
            (c * std::tan(c * h) + nu < 0 ? a : b) = c;
        }
        k.push_back(0.5 * (a + b));
    }
    return k;
}

// -4π G by the eigenfunction series at wave number k (k tanh kh = ν).
cplx john_series(double k, double h, double r, double z, double zeta) {
    const double nu = k * std::tanh(k * h);
    const double c = 2 * kPi * (k * k - nu * nu) / (k * k * h - nu * nu * h + nu) *
                     std::cosh(k * (z + h)) * std::cosh(k * (zeta + h));
    cplx g = -c * cplx(std::cyl_neumann(0.0, k * r), std::cyl_bessel_j(0.0, k * r));
    const int count = static_cast<int>(40 * h / (kPi * r)) + 4;
    for (double kn : evanescent_roots(nu, h, count))
        g += 4 * (kn * kn + nu * nu) / (kn * kn * h + nu * nu * h - nu) * std::cos(kn * (z + h)) *
             std::cos(kn * (zeta + h)) * std::cyl_bessel_k(0.0, kn * r);
    return g;
}

// The three Rankine sources the function leaves out.
double rankine(double r, double z, double zeta, double h, double surface_sign) {
    auto inv = [&](double dz) { return 1 / std::sqrt(r * r + dz * dz); };
    return inv(z - zeta) + inv(z + zeta + 2 * h) + surface_sign * inv(z + zeta);
}

struct Point {
    double r, z, zeta;
};

// Points and sources of a body 0.3-2.5 m down in 3 m of water.
const std::vector<Point> kPoints = {{0.2, -0.3, -0.5},  {0.7, -1.2, -0.4}, {1.5, -2.5, -2.2},
                                    {0.35, -0.9, -2.4}, {2.0, -0.6, -0.6}, {0.9, -2.0, -1.0}};

} // namespace

// Within 3·10⁻⁷ of |G| (the tables' cubic interpolation: 1.5·10⁻⁷ at worst
// here, most points 10⁻⁸), from a long wave to one a ninth of the depth.
TEST(FiniteDepthGreenFunction, IsJohnsEigenfunctionSeriesAtEveryWaveNumber) {
    const double h = 3.0;
    for (double kh : {0.05, 0.3, 1.0, 3.0, 10.0}) {
        const double k = kh / h;
        const FiniteDepthGreenFunction g(k, h, 2.5, -2.5, -0.3);
        for (const Point &p : kPoints) {
            const FiniteDepthValue v = g(p.r, p.z, p.zeta);
            const cplx ours = cplx(v.real + rankine(p.r, p.z, p.zeta, h, 1), v.imag);
            const cplx john = john_series(k, h, p.r, p.z, p.zeta);
            EXPECT_NEAR(std::abs(ours - john) / std::abs(john), 0, 3e-7)
                << "kh " << kh << " at R " << p.r << " z " << p.z << " zeta " << p.zeta << ": "
                << ours << " against " << john;
            // Its derivatives against the series' central differences.
            const double d = 1e-5;
            const cplx by_r = (john_series(k, h, p.r + d, p.z, p.zeta) -
                               john_series(k, h, p.r - d, p.z, p.zeta)) /
                              (2 * d);
            const cplx by_z = (john_series(k, h, p.r, p.z + d, p.zeta) -
                               john_series(k, h, p.r, p.z - d, p.zeta)) /
                              (2 * d);
            auto rankine_d = [&](double dr, double dz) {
                return (rankine(p.r + dr, p.z + dz, p.zeta, h, 1) -
                        rankine(p.r - dr, p.z - dz, p.zeta, h, 1)) /
                       (2 * d);
            };
            const cplx ours_r(v.real_r + rankine_d(d, 0), v.imag_r);
            const cplx ours_z(v.real_z + rankine_d(0, d), v.imag_z);
            EXPECT_NEAR(std::abs(ours_r - by_r), 0, 1e-5 * (std::abs(by_r) + std::abs(john)))
                << "kh " << kh << " R " << p.r << ": " << ours_r << " against " << by_r;
            EXPECT_NEAR(std::abs(ours_z - by_z), 0, 1e-5 * (std::abs(by_z) + std::abs(john)))
                << "kh " << kh << " R " << p.r << ": " << ours_z << " against " << by_z;
        }
    }
}

// k → ∞: φ = 0 on the surface, ∂φ/∂n = 0 on the floor; the images repeat
// every 4h, the surface's of the opposite sign.
TEST(FiniteDepthGreenFunction, ZeroPressureLimitIsTheAlternatingImageSeries) {
    const double h = 3.0;
    const FiniteDepthGreenFunction g(INFINITY, h, 2.5, -2.5, -0.3);
    for (const Point &p : kPoints) {
        auto inv = [&](double source) {
            return 1 / std::sqrt(p.r * p.r + (p.z - source) * (p.z - source));
        };
        double images = 0;
        for (int m = -20000; m <= 20000; ++m) {
            const double s = 4 * h * m;
            images += inv(p.zeta + s) + inv(-2 * h - p.zeta + s) - inv(-p.zeta + s) -
                      inv(2 * h + p.zeta + s);
        }
        const double ours = g(p.r, p.z, p.zeta).real + rankine(p.r, p.z, p.zeta, h, -1);
        EXPECT_NEAR(ours, images, 1e-6 * std::fabs(images)) << "R " << p.r << " z " << p.z;
    }
}

// k → 0: a rigid lid over the floor. G grows as -(2/h) ln R far away, as a
// line source's, and is renormalised by a constant; the difference between
// two points is the series' limit, whose propagating mode becomes that
// logarithm and whose evanescent ones have k_n = nπ/h.
TEST(FiniteDepthGreenFunction, RigidLidLimitIsTheChannelSeriesUpToAConstant) {
    const double h = 3.0;
    const FiniteDepthGreenFunction g(0.0, h, 2.5, -2.5, -0.3);
    auto channel = [&](const Point &p) {
        double s = -(2 / h) * std::log(p.r);
        for (int n = 1; n * kPi * p.r / h < 40; ++n) {
            const double kn = n * kPi / h;
            s += (4 / h) * std::cos(kn * (p.z + h)) * std::cos(kn * (p.zeta + h)) *
                 std::cyl_bessel_k(0.0, kn * p.r);
        }
        return s;
    };
    auto ours = [&](const Point &p) {
        return g(p.r, p.z, p.zeta).real + rankine(p.r, p.z, p.zeta, h, 1);
    };
    const Point &first = kPoints.front();
    for (size_t i = 1; i < kPoints.size(); ++i) {
        const Point &p = kPoints[i];
        const double expected = channel(p) - channel(first), got = ours(p) - ours(first);
        EXPECT_NEAR(got, expected, 1e-6 * std::fabs(channel(first)))
            << "R " << p.r << " z " << p.z << " zeta " << p.zeta;
    }
}
