/*
 * Frame conversions between Undertow's ENU/FLU convention and the NED/FRD
 * convention of Fossen-style hosts. Header-only, C99 and C++.
 *
 *   ENU (x east, y north, z up)      <-> NED (x north, y east, z down)
 *   FLU (x forward, y left, z up)    <-> FRD (x forward, y right, z down)
 *
 * Both changes of axes are proper rotations (180 degrees about (1,1,0)/sqrt2
 * for ENU<->NED, about x for FLU<->FRD), so they apply unchanged to
 * velocities, angular velocities, forces and moments. Each map is its own
 * inverse. Quaternions are (w, x, y, z) and rotate body vectors into the
 * world frame.
 */
#ifndef UNDERTOW_FRAMES_H
#define UNDERTOW_FRAMES_H

#ifdef __cplusplus
extern "C" {
#endif

/* out may alias in. */
static inline void env_enu_to_ned(const double in[3], double out[3]) {
    const double e = in[0], n = in[1], u = in[2];
    out[0] = n;
    out[1] = e;
    out[2] = -u;
}

static inline void env_ned_to_enu(const double in[3], double out[3]) { env_enu_to_ned(in, out); }

static inline void env_flu_to_frd(const double in[3], double out[3]) {
    const double f = in[0], l = in[1], u = in[2];
    out[0] = f;
    out[1] = -l;
    out[2] = -u;
}

static inline void env_frd_to_flu(const double in[3], double out[3]) { env_flu_to_frd(in, out); }

/* Hamilton product r = a * b, quaternions (w, x, y, z); r may alias. */
static inline void env_quat_mul(const double a[4], const double b[4], double r[4]) {
    const double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    const double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    const double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    const double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    r[0] = w;
    r[1] = x;
    r[2] = y;
    r[3] = z;
}

/* q_ned_frd = q(NED<-ENU) * q_enu_flu * q(FLU<-FRD). */
static inline void env_quat_enu_flu_to_ned_frd(const double q_enu_flu[4], double q_ned_frd[4]) {
    const double h = 0.70710678118654752440;
    const double q_ned_enu[4] = {0.0, h, h, 0.0};
    const double q_flu_frd[4] = {0.0, 1.0, 0.0, 0.0};
    double tmp[4];
    env_quat_mul(q_ned_enu, q_enu_flu, tmp);
    env_quat_mul(tmp, q_flu_frd, q_ned_frd);
}

/* The same map read backwards: q_enu_flu = q(ENU<-NED) * q_ned_frd * q(FRD<-FLU). */
static inline void env_quat_ned_frd_to_enu_flu(const double q_ned_frd[4], double q_enu_flu[4]) {
    env_quat_enu_flu_to_ned_frd(q_ned_frd, q_enu_flu);
}

#ifdef __cplusplus
}
#endif

#endif /* UNDERTOW_FRAMES_H */
