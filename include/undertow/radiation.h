/*
 * Radiation memory as a state-space model, for hosts that step vehicles in
 * time (libundertow, with loader.h).
 *
 * The Cummins memory load F(t) = -integral_0^t K(s) vel(t - s) ds of
 * env_wave_impulse_response costs a convolution over the whole kernel per
 * step. undertow_radiation_fit replaces it by a sum of first- and
 * second-order filters on each velocity component:
 *   K(t) ~= sum_k P_k g_k(t),  g_k(t) = e^(-a t)  or  e^(-s t)(cos(w t) +- (s/w) sin(w t)),
 * with every P_k a symmetric positive semidefinite 6 x 6 matrix. Each g_k has a
 * transfer function with a non-negative real part at every frequency, so the
 * fitted damping matrix Re K(i omega) is positive semidefinite: the model is
 * stable and passive by construction (it never gives energy to the body).
 *
 * Frames and units are env.h's: body FLU, modes surge sway heave roll pitch
 * yaw, velocities m/s and rad/s, loads N and N m about the body origin.
 */
#ifndef UNDERTOW_RADIATION_H
#define UNDERTOW_RADIATION_H

#include <stddef.h>

#include "undertow/loader.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct undertow_radiation undertow_radiation; /* a fitted model; immutable */

typedef struct undertow_radiation_report {
    uint32_t struct_size; /* sizeof(undertow_radiation_report) */
    uint32_t terms;       /* filters kept (first- and second-order) */
    size_t state_size;    /* doubles of state per vehicle */
    double dt;            /* s, the step the model advances by */
    double kernel_length; /* s, the span of the kernel fitted */
    double fit_error;     /* the larger of ||K - K_fit|| / ||K|| over the kernel's samples
                             (Frobenius) and the largest error of a diagonal transfer
                             function K_ii(iw) = int K_ii(t) e^(-iwt) dt over the band,
                             relative to its size there (floored at 1 % of its largest):
                             the relative error a motion in the band sees in its load */
} undertow_radiation_report;

/* Fits the radiation memory of a waves model at `submergence` (m below the
 * mean surface, > 0) for steps of dt (s, in [1e-4, 1]), to a relative error
 * of at most `tolerance` (in [1e-4, 0.5]; the order grows until it is met,
 * or the fit with the most terms tried is kept and a WARNING says so). A
 * kernel that is zero gives a model with no state. On ENV_ERROR *out is NULL
 * and undertow_radiation_last_error(NULL) tells why. The error is measured on
 * the kernel scaled by 1 / sqrt(K_ii K_jj) per entry (each mode counts alike,
 * whatever its unit). Thread-safe; the same inputs give the same model to
 * the bit. */
ENV_EXPORT env_status undertow_radiation_fit(undertow_env *env, double submergence, double dt,
                                             double tolerance, undertow_radiation **out);

/* What was fitted. ENV_ERROR for a NULL argument or a report too small. */
ENV_EXPORT env_status undertow_radiation_get_report(const undertow_radiation *model,
                                                    undertow_radiation_report *out);

/* Advances n vehicles by one dt. velocity: 6 n doubles, each vehicle's body
 * velocity at the end of the step; state: state_size n doubles, zero for a
 * vehicle at rest since ever, kept by the host between calls; force: 6 n
 * doubles, the memory load at the end of the step (the infinite-frequency
 * added mass is the host's, as with the kernel). The velocity is taken as
 * linear over the step. Vehicles are independent: one call for n vehicles
 * gives the same bits as n calls. A non-finite velocity is ENV_ERROR and
 * leaves that vehicle's state as it was. Thread-safe for disjoint states. */
ENV_EXPORT env_status undertow_radiation_step(const undertow_radiation *model, size_t n,
                                              const double *velocity, double *state, double *force);

/* The fitted kernel at t (s >= 0): 36 doubles, row-major 6 x 6, the same
 * units as env_wave_impulse_response's; for checks and figures. */
ENV_EXPORT env_status undertow_radiation_kernel(const undertow_radiation *model, double t,
                                                double *kernel);

ENV_EXPORT void undertow_radiation_destroy(undertow_radiation *model);

/* The message of the last failed call on a model (NULL model: on none),
 * on this thread. */
ENV_EXPORT const char *undertow_radiation_last_error(const undertow_radiation *model);

#ifdef __cplusplus
}
#endif

#endif /* UNDERTOW_RADIATION_H */
