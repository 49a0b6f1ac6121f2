/*
 * Undertow environment plugin interface (C99 and C++).
 *
 * Every Undertow plugin library (libundertow_<name>.so) exports the same
 * fixed set of entry points declared here, so a host can dlopen any plugin
 * and call it. A capability a plugin lacks is answered with ENV_ERROR.
 *
 * Frames and units (SI throughout):
 *   world  ENU: x east, y north, z up; z = 0 is the mean free surface and
 *          water lies at z < 0. Positions in m.
 *   body   FLU: x forward, y left, z up, origin at the body reference point.
 *   time   t in s since the model epoch (configuration key "epoch").
 *   orientation: unit quaternion (w, x, y, z) rotating body vectors into the
 *          world frame.
 * See docs/abi.md for the threading and ownership rule of every function.
 */
#ifndef UNDERTOW_ENV_H
#define UNDERTOW_ENV_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#define ENV_EXPORT __declspec(dllexport)
#else
#define ENV_EXPORT __attribute__((visibility("default")))
#endif

/* ---- Versions --------------------------------------------------------- */

/* An interface version is (major << 16) | minor. A minor version only adds
 * entry points, capability bits or struct fields at the end; a major version
 * may break. A plugin that implements 1.N also serves every 1.M with M < N. */
#define ENV_MAKE_VERSION(major, minor) ((uint32_t)(((uint32_t)(major) << 16) | (uint32_t)(minor)))
#define ENV_VERSION_MAJOR(v) ((uint32_t)(v) >> 16)
#define ENV_VERSION_MINOR(v) ((uint32_t)(v)&0xFFFFu)

#define ENV_INTERFACE_VERSION_MAJOR 1
#define ENV_INTERFACE_VERSION_MINOR 3
#define ENV_INTERFACE_VERSION                                                                      \
    ENV_MAKE_VERSION(ENV_INTERFACE_VERSION_MAJOR, ENV_INTERFACE_VERSION_MINOR)

/* ---- Status ----------------------------------------------------------- */

/* Ordered by severity, as in FMI 3. */
typedef int32_t env_status;
#define ENV_OK 0      /* all results valid */
#define ENV_WARNING 1 /* results valid; a message explains a concern */
#define ENV_DISCARD 2 /* some results are NaN (documented per function) */
#define ENV_ERROR 3   /* call failed; outputs untouched or NaN; model usable */
#define ENV_FATAL 4   /* model unusable; only env_destroy is allowed */

/* The name of a status ("ENV_OK" ... "ENV_FATAL"; "ENV_UNKNOWN_STATUS" for
 * any other value), for log lines. Static storage, never NULL. Inline, so
 * that it adds nothing to any library's symbols. */
static inline const char *env_status_string(env_status status) {
    switch (status) {
    case ENV_OK:
        return "ENV_OK";
    case ENV_WARNING:
        return "ENV_WARNING";
    case ENV_DISCARD:
        return "ENV_DISCARD";
    case ENV_ERROR:
        return "ENV_ERROR";
    case ENV_FATAL:
        return "ENV_FATAL";
    default:
        return "ENV_UNKNOWN_STATUS";
    }
}

/* Capability bits reported in env_plugin_info.capabilities. */
#define ENV_CAP_CURRENTS 0x1u         /* env_current_eval works (1.0) */
#define ENV_CAP_WAVES 0x2u            /* env_wave_eval works (1.0) */
#define ENV_CAP_CURRENT_GRADIENT 0x4u /* env_current_gradient works (1.1) */
#define ENV_CAP_WAVE_KINEMATICS 0x8u  /* env_wave_kinematics works (1.2) */
#define ENV_CAP_WAVE_TRANSFER                                                                      \
    0x10u                            /* env_wave_transfer, env_wave_radiation and                  \
                                        env_wave_impulse_response work (1.2) */
#define ENV_CAP_WAVE_MEAN_LOAD 0x20u /* env_wave_mean_load works (1.3) */

/* ---- Handshake -------------------------------------------------------- */

/* Filled by the host. struct_size = sizeof(env_loader_info). */
typedef struct env_loader_info {
    uint32_t struct_size;
    uint32_t min_version;  /* oldest interface version the host accepts */
    uint32_t max_version;  /* newest interface version the host knows */
    uint32_t reserved0;    /* zero */
    const char *host_name; /* may be NULL; used in log messages only */
} env_loader_info;

/* Filled by the plugin. The host sets struct_size = sizeof(env_plugin_info)
 * before the call; the plugin writes no more than struct_size bytes. The
 * strings are static and live as long as the library stays loaded. */
typedef struct env_plugin_info {
    uint32_t struct_size;
    uint32_t version;      /* chosen interface version, within the offered range */
    uint32_t capabilities; /* ENV_CAP_* bits */
    uint32_t reserved0;
    const char *plugin_id;      /* e.g. "undertow.vortex" */
    const char *plugin_version; /* e.g. "0.3.0" */
    const char *description;    /* one line */
} env_plugin_info;

/* ---- Host callbacks --------------------------------------------------- */

typedef void (*env_log_fn)(void *user, env_status level, const char *message);

/* Optional, borrowed for the duration of env_create and kept by pointer
 * value only: the plugin copies the fields it needs. */
typedef struct env_host_callbacks {
    uint32_t struct_size; /* sizeof(env_host_callbacks) */
    uint32_t reserved0;
    void *user;     /* passed back to log unchanged */
    env_log_fn log; /* may be NULL; may be called from any thread that
                       calls into the model */
} env_host_callbacks;

/* ---- Body state for wave loads ---------------------------------------- */

typedef struct env_body_state {
    uint32_t struct_size; /* sizeof(env_body_state) */
    uint32_t reserved0;
    double position[3];         /* body origin, world ENU, m */
    double orientation[4];      /* unit quaternion w x y z, body FLU -> world ENU */
    double linear_velocity[3];  /* body FLU, m/s, relative to the ground */
    double angular_velocity[3]; /* body FLU, rad/s */
} env_body_state;

/* ---- Entry points (interface 1.0) ------------------------------------- */

/* Each signature is written once, as a function type, in the way of FMI 3:
 * env_X_FN is the type of entry point env_X, and env_X_TYPE a pointer to it
 * (what dlsym gives a host). */

typedef struct env_model env_model; /* opaque, one per env_create */

/* Negotiate the interface. Returns ENV_OK and fills info, or ENV_ERROR when
 * no version in [loader->min_version, loader->max_version] is served.
 * Thread-safe; no model needed. */
typedef env_status env_get_info_FN(const env_loader_info *loader, env_plugin_info *info);
ENV_EXPORT env_get_info_FN env_get_info;
typedef env_get_info_FN *env_get_info_TYPE;

/* Build a model from a configuration: a JSON object, or an SDF <plugin>
 * element (a string whose first non-blank character is '<'). "{}" gives
 * every documented default. On failure *out_model is NULL and
 * env_last_error(NULL) tells why. Thread-safe. */
typedef env_status env_create_FN(const char *config, const env_host_callbacks *host,
                                 env_model **out_model);
ENV_EXPORT env_create_FN env_create;
typedef env_create_FN *env_create_TYPE;

/* Free a model. NULL is a no-op. No other call on the model may be running. */
typedef void env_destroy_FN(env_model *model);
ENV_EXPORT env_destroy_FN env_destroy;
typedef env_destroy_FN *env_destroy_TYPE;

/* The message of the calling thread's most recent failed or warned call on
 * model (model NULL: the calling thread's last env_create failure). Never
 * NULL; "" when there is none. Valid until this thread's next call on the
 * same model; a thread keeps the messages of the 64 models it used most
 * recently (a call that fails or warns, or this function, is a use). */
typedef const char *env_last_error_FN(const env_model *model);
ENV_EXPORT env_last_error_FN env_last_error;
typedef env_last_error_FN *env_last_error_TYPE;

/* Current velocity at n points.
 *   xyz: 3n doubles, interleaved x0 y0 z0 x1 ..., world ENU, m (borrowed).
 *   uvw: 3n doubles, caller-owned, written with velocity in world ENU, m/s.
 * n = 0 with NULL buffers is ENV_OK. A point above the surface (z > 0) gets
 * the surface value, status ENV_OK. A non-finite coordinate gives NaN for
 * that point and ENV_DISCARD, the other points are evaluated. Non-finite t,
 * or |t| > 1e15 s, is ENV_ERROR. Safe to call from many threads on one model
 * at once. */
typedef env_status env_current_eval_FN(env_model *model, double t, size_t n, const double *xyz,
                                       double *uvw);
ENV_EXPORT env_current_eval_FN env_current_eval;
typedef env_current_eval_FN *env_current_eval_TYPE;

/* Wave load on a body at time t.
 *   body: the waves plugin reads position (all three), the heading (yaw)
 *   taken from orientation, and the surge speed linear_velocity[0]; roll,
 *   pitch, sway and heave velocities and angular_velocity are not read: the
 *   load is that on the level body moving ahead (strip theory's captive
 *   load; the body's own motion enters through env_wave_radiation).
 *   wrench: Fx Fy Fz Mx My Mz written in body FLU, N and N m, moments about
 *   the body origin.
 * Safe to call from many threads on one model at once. */
typedef env_status env_wave_eval_FN(env_model *model, double t, const env_body_state *body,
                                    double wrench[6]);
ENV_EXPORT env_wave_eval_FN env_wave_eval;
typedef env_wave_eval_FN *env_wave_eval_TYPE;

/* ---- Entry points added in interface 1.1 ------------------------------- */

/* Horizontal velocity gradient at n points, analytic.
 *   grad: 4n doubles, caller-owned: du/dx du/dy dv/dx dv/dy per point, world
 *   ENU, 1/s. Same point rules as env_current_eval. Thread-safe. */
typedef env_status env_current_gradient_FN(env_model *model, double t, size_t n, const double *xyz,
                                           double *grad);
ENV_EXPORT env_current_gradient_FN env_current_gradient;
typedef env_current_gradient_FN *env_current_gradient_TYPE;

/* ---- Entry points added in interface 1.2 ------------------------------- */

/* Incident wave orbital velocity and acceleration at n points, for hosts to
 * add to the current and for bodies near the vehicle.
 *   xyz: 3n doubles, world ENU, m. vel, acc: 3n doubles each, caller-owned,
 *   world ENU, m/s and m/s². Points above the mean surface get the value at
 *   z = 0 (linear theory). Same point rules as env_current_eval. Thread-safe. */
typedef env_status env_wave_kinematics_FN(env_model *model, double t, size_t n, const double *xyz,
                                          double *vel, double *acc);
ENV_EXPORT env_wave_kinematics_FN env_wave_kinematics;
typedef env_wave_kinematics_FN *env_wave_kinematics_TYPE;

/* One regular wave meeting the body, for the frequency-domain entry points.
 * The body is level, at rest in the waves but for its forward speed. */
typedef struct env_wave_condition {
    uint32_t struct_size; /* sizeof(env_wave_condition) */
    uint32_t reserved0;
    double omega;       /* absolute wave frequency, rad/s, in [1e-6, 1000] */
    double heading;     /* beta, rad: the direction the waves travel, from body +x
                           about +z: 0 following seas, pi/2 waves travelling to
                           the body's left, pi head seas */
    double speed;       /* forward speed U along body +x, m/s */
    double submergence; /* depth of the body origin below the mean surface, m, > 0 */
} env_wave_condition;

/* Terms of env_wave_transfer, each reported alone. */
#define ENV_WAVE_TERM_FROUDE_KRYLOV 0 /* incident pressure on the hull */
#define ENV_WAVE_TERM_DIFFRACTION 1   /* sectional added mass and damping x incident flow */
#define ENV_WAVE_TERM_FINS 2          /* fin lift at forward speed */
#define ENV_WAVE_TERM_TOTAL 3         /* the sum: the captive (restrained body) load */
#define ENV_WAVE_TERM_COUNT 4

/* Modes, body FLU, about the body origin: 0 surge, 1 sway, 2 heave (N),
 * 3 roll, 4 pitch, 5 yaw (N m). */
#define ENV_WAVE_MODE_COUNT 6

/* Frequency-domain transfer functions per metre of wave amplitude.
 *   out: ENV_WAVE_TERM_COUNT * ENV_WAVE_MODE_COUNT * 2 doubles, caller-owned:
 *   out[(term * 6 + mode) * 2 + 0] real, + 1 imaginary part. The load of a
 *   term is Re{X e^{i w_e t}} when the incident elevation at the body origin
 *   is cos(w_e t), w_e the encounter frequency: |X| is the amplitude and
 *   arg X the phase lead over the crest. Thread-safe. */
typedef env_status env_wave_transfer_FN(env_model *model, const env_wave_condition *condition,
                                        double *out);
ENV_EXPORT env_wave_transfer_FN env_wave_transfer;
typedef env_wave_transfer_FN *env_wave_transfer_TYPE;

/* Radiation: the load that the body's own oscillation causes,
 * F = -A(w_e) accel - B(w_e) vel, at the condition's encounter frequency.
 *   added_mass, damping: 36 doubles each, row-major 6 x 6 over the modes
 *   above (kg, kg m, kg m^2; kg/s, kg m/s, kg m^2/s). Thread-safe. */
typedef env_status env_wave_radiation_FN(env_model *model, const env_wave_condition *condition,
                                         double *added_mass, double *damping);
ENV_EXPORT env_wave_radiation_FN env_wave_radiation;
typedef env_wave_radiation_FN *env_wave_radiation_TYPE;

/* Cummins form for hosts that step in time, at zero speed:
 *   F(t) = -A_inf accel(t) - integral_0^t K(s) vel(t - s) ds.
 *   added_mass_inf: 36 doubles (row-major 6 x 6); kernel: 36 n doubles, K at
 *   t = i dt for i = 0 .. n-1 (kg/s^2 and the like). submergence in m > 0,
 *   dt in s > 0, n <= 1e6. Thread-safe. */
typedef env_status env_wave_impulse_response_FN(env_model *model, double submergence, double dt,
                                                size_t n, double *added_mass_inf, double *kernel);
ENV_EXPORT env_wave_impulse_response_FN env_wave_impulse_response;
typedef env_wave_impulse_response_FN *env_wave_impulse_response_TYPE;

/* Interface 1.3. The mean second-order load on the body held level and
 * still (or, where the plugin's configuration says so, free at the wave
 * frequency and held only in the mean) in a regular wave of unit
 * amplitude, the condition's frequency and
 * heading, its origin condition->submergence m down: the steady pull towards
 * the surface and the steady moment that a depth controller meets, which
 * grow as the square of the wave amplitude.
 *   out: 6 doubles, caller-owned, body FLU about the body origin, per square
 *   metre of wave amplitude: force N/m^2 (out[0..2]), moment N m/m^2
 *   (out[3..5]). At zero speed: condition->speed is not used, and a nonzero
 *   one gives ENV_WARNING saying so. Thread-safe. The first call at a depth
 *   builds that depth's solver (about a second, tens of MB; the latest four
 *   depths are kept): a host whose body changes depth asks at a few depths,
 *   or sets "second_order" for env_wave_eval, which tabulates it once. */
typedef env_status env_wave_mean_load_FN(env_model *model, const env_wave_condition *condition,
                                         double *out);
ENV_EXPORT env_wave_mean_load_FN env_wave_mean_load;
typedef env_wave_mean_load_FN *env_wave_mean_load_TYPE;

#ifdef __cplusplus
}
#endif

#endif /* UNDERTOW_ENV_H */
