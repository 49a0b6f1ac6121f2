// A passive drifter in a frozen field circles a vortex and closes its orbit
// with RK4; the seed's forward Euler spirals outwards.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "host/drifter.hpp"
#include "undertow/vortex/vortex_field.hpp"

using namespace undertow;
using namespace undertow::vortex;

namespace {

struct Orbit {
    double closure_m;
    double period_s;
};

// Integrates from start until the angle about centre has grown by 2π, then
// returns the distance between the start and the crossing point.
template <class Step>
Orbit orbit(const VelocityFn &V, Vec3 start, double cx, double cy, double dt, Step step) {
    Vec3 x = start;
    double angle = 0.0, prev = std::atan2(x[1] - cy, x[0] - cx), t = 0.0;
    for (int i = 0; i < 200000; ++i) {
        Vec3 next = step(V, x, t, dt);
        double a = std::atan2(next[1] - cy, next[0] - cx);
        double d = a - prev;
        if (d > M_PI) d -= 2 * M_PI;
        if (d < -M_PI) d += 2 * M_PI;
        if (std::fabs(angle + d) >= 2 * M_PI) {
            // Land on the starting ray with the integrator itself: a few
            // secant refinements of a partial step (a chord would add its
            // own error of r dθ²/8).
            const double target = std::atan2(start[1] - cy, start[0] - cx);
            auto miss = [&](double h) {
                Vec3 y = step(V, x, t, h);
                double e = std::atan2(y[1] - cy, y[0] - cx) - target;
                while (e > M_PI) e -= 2 * M_PI;
                while (e < -M_PI) e += 2 * M_PI;
                return e;
            };
            double h0 = 0.0, h1 = dt * (2 * M_PI - std::fabs(angle)) / std::fabs(d);
            double e0 = miss(h0), e1 = miss(h1);
            for (int it = 0; it < 30 && e1 != e0 && std::fabs(e1) > 1e-15; ++it) {
                const double h2 = h1 - e1 * (h1 - h0) / (e1 - e0);
                h0 = h1;
                e0 = e1;
                h1 = h2;
                e1 = miss(h1);
            }
            Vec3 end = step(V, x, t, h1);
            return {std::hypot(end[0] - start[0], end[1] - start[1]), t + h1};
        }
        angle += d;
        prev = a;
        x = next;
        t += dt;
    }
    return {INFINITY, INFINITY};
}

} // namespace

TEST(Drifter, Rk4ClosesItsOrbitAndEulerDoesNot) {
    VortexFieldParams p;
    p.seed = 42;
    p.layers = 1;
    VortexField field(p);
    // The vortex with the fastest core rotation dominates its neighbours.
    const std::vector<Vortex> vs = field.vortices_at(0, 0.0);
    const Vortex *best = &vs[0];
    for (const Vortex &v : vs)
        if (v.strength / (v.core * v.core) > best->strength / (best->core * best->core)) best = &v;
    VelocityFn V = [&](const Vec3 &x, double) {
        double uvw[3];
        field.velocity(0.0, std::span<const double>(x.data(), 3), uvw);
        return Vec3{uvw[0], uvw[1], uvw[2]};
    };
    const Vec3 start{best->x + 0.5 * best->core, best->y, 0.0};
    const double dt = 5.0;
    Orbit rk4 = orbit(V, start, best->x, best->y, dt, rk4_step);
    Orbit euler = orbit(V, start, best->x, best->y, dt, euler_step);
    ASSERT_TRUE(std::isfinite(rk4.closure_m));
    // RK4's error per orbit is O(dt^4): micrometres here. Euler gains
    // radius every step and misses by a large fraction of a metre.
    EXPECT_LT(rk4.closure_m, 1e-4) << "period " << rk4.period_s << " s";
    EXPECT_GT(euler.closure_m, 1000 * rk4.closure_m) << euler.closure_m;
    RecordProperty("rk4_closure_m", std::to_string(rk4.closure_m));
    RecordProperty("euler_closure_m", std::to_string(euler.closure_m));
    std::printf("orbit period %.1f s, closure: RK4 %.3g m, Euler %.3g m (dt = %.0f s)\n",
                rk4.period_s, rk4.closure_m, euler.closure_m, dt);
}
