// Checks of the free-surface solution that hold in deep water and in finite
// depth alike, on the sphere of radius 0.5 m with its centre 0.8 m down:
// free_surface_flow_test runs them in deep water, finite_depth_flow_test over
// a floor.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "mesh/builtin_meshes.hpp"
#include "strip/far_field_damping.hpp"
#include "undertow/waves/free_surface_flow.hpp"
#include "undertow/waves/mesh_loader.hpp"
#include "undertow/waves/vehicle_body.hpp"

namespace undertow::waves::checks {

inline TriangleMesh sphere_mesh(double r, int around = 48, int along = 32) {
    return mesh_from_soup(undertow::meshes::sphere(r, around, along));
}

// The damping is the imaginary part of the radiation potentials on the hull;
// the energy the exciting load of every heading carries (Newman's relation,
// from Froude-Krylov and Haskind's diffraction with the same potentials, at
// the water's group velocity) is computed another way. They agree when the
// potentials radiate correctly. Below ω 2 the potentials' imaginary part is a
// difference of terms far larger than itself (B ~ ω k³ while the Green
// function's imaginary part is of order k) and is off by 3 % at ω 1 in deep
// water: the model takes Newman's. The agreement is the patches' resolution:
// on a 12 288-face sphere 2.0 % with 500 patches and within 2 % with 900; on a
// 3072-face one, 2.6 % with 900.
inline void expect_damping_is_the_energy_its_exciting_load_carries(const Water &water) {
    using cplx = std::complex<double>;
    StripOptions options;
    options.free_surface_3d = StripOptions::FreeSurface3d::on;
    options.flow_panels = 1500;
    options.free_surface_panels = 900;
    VehicleBody v =
        build_vehicle(sphere_mesh(0.5, 96, 64), "sphere", 20, FinOptions{}, water, options);
    const double sub = 0.8;
    const auto fs = v.model->free_surface(sub);
    ASSERT_TRUE(fs);
    for (double w : {2.0, 3.0, 4.5, 6.0}) {
        std::vector<std::array<cplx, 6>> x;
        for (int i = 0; i < 16; ++i) {
            const TransferTerms t = v.model->transfer({w, 2 * std::numbers::pi * i / 16, 0.0, sub});
            std::array<cplx, 6> xb{};
            for (int j = 0; j < 6; ++j) xb[j] = t.froude_krylov_3d[j] + t.diffraction[j];
            x.push_back(xb);
        }
        const Matrix6d newman = newman_damping(x, water, w);
        const Matrix6d b = fs->damping(w);
        for (int j : {0, 1, 2})
            EXPECT_NEAR(b(j, j) / newman(j, j), 1.0, 0.02) << "mode " << j << " omega " << w;
    }
}

// Against direct solves between the nodes: A, B and the diffraction change
// within 0.5 %.
inline void expect_interpolation_within_half_a_percent(const Water &water) {
    const TriangleMesh mesh = sphere_mesh(0.5);
    const PotentialFlow3d unbounded(mesh, {}, water.density, 1000);
    const FreeSurfaceFlow flow(mesh, {}, water, 0.8, 400, unbounded);
    double b_max = 0;
    for (double w = 0.5; w <= 8; w += 0.25) b_max = std::max(b_max, flow.damping(w)(2, 2));
    for (double w : {0.37, 0.81, 1.55, 2.2, 3.1, 3.9, 5.3, 7.7}) {
        const FreeSurfaceFlow::Solution s = flow.solve(w);
        for (int j : {0, 2}) {
            EXPECT_NEAR(flow.added_mass(w)(j, j) / s.added_mass(j, j), 1.0, 0.005) << w;
            EXPECT_NEAR(flow.damping(w)(j, j), s.damping(j, j), 0.005 * b_max) << w;
            // Relative, wherever the damping is not negligible.
            if (s.damping(j, j) > 1e-3 * s.added_mass(j, j) * w) {
                EXPECT_NEAR(flow.damping(w)(j, j) / s.damping(j, j), 1.0, 0.005) << w;
            }
        }
        // The diffraction change against the heave Froude-Krylov load's size.
        const auto direct = panel_exciting_load(s.panels, water, w, 0.0, 0.8, false);
        const auto interpolated = flow.diffraction_change(w, 0.0);
        const auto with_fk = panel_exciting_load(s.panels, water, w, 0.0, 0.8, true);
        const double fk = std::abs(with_fk[2] - direct[2]);
        EXPECT_LT(std::abs(interpolated[2] - direct[2]), 0.005 * fk) << w;
    }
}

} // namespace undertow::waves::checks
