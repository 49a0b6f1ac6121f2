// A massless drifter carried by a current: x' = V(x, t). RK4 for the real
// path, and forward Euler, which the seed report used, to show its drift.
#pragma once

#include <array>
#include <functional>

namespace undertow {

using Vec3 = std::array<double, 3>;
using VelocityFn = std::function<Vec3(const Vec3 &x, double t)>;

inline Vec3 axpy(const Vec3 &x, double a, const Vec3 &v) {
    return {x[0] + a * v[0], x[1] + a * v[1], x[2] + a * v[2]};
}

inline Vec3 rk4_step(const VelocityFn &V, const Vec3 &x, double t, double dt) {
    const Vec3 k1 = V(x, t);
    const Vec3 k2 = V(axpy(x, dt / 2, k1), t + dt / 2);
    const Vec3 k3 = V(axpy(x, dt / 2, k2), t + dt / 2);
    const Vec3 k4 = V(axpy(x, dt, k3), t + dt);
    Vec3 out;
    for (int i = 0; i < 3; ++i) out[i] = x[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    return out;
}

inline Vec3 euler_step(const VelocityFn &V, const Vec3 &x, double t, double dt) {
    return axpy(x, dt, V(x, t));
}

} // namespace undertow
