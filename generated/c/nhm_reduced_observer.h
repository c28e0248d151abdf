/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     observer reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_REDUCED_OBSERVER_H
#define NHM_REDUCED_OBSERVER_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_REDUCED_OBSERVER_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* xhat_prev[3]: observer state at the previous sample: positions, velocities, disturbance forces per body */
#define NHM_REDUCED_OBSERVER_XHAT_PREV_SIZE 3
#define NHM_REDUCED_OBSERVER_XHAT_PREV_y1_hat_prev  0 /* [m] */
#define NHM_REDUCED_OBSERVER_XHAT_PREV_v1_hat_prev  1 /* [m/s] */
#define NHM_REDUCED_OBSERVER_XHAT_PREV_F_y1_hat_prev  2 /* [N] */

/* y_prev[1]: measured positions at the previous sample */
#define NHM_REDUCED_OBSERVER_Y_PREV_SIZE 1
#define NHM_REDUCED_OBSERVER_Y_PREV_y1_prev  0 /* [m] */

/* pr_prev[2]: measured chamber pressures at the previous sample */
#define NHM_REDUCED_OBSERVER_PR_PREV_SIZE 2
#define NHM_REDUCED_OBSERVER_PR_PREV_p3_prev  0 /* [Pa] */
#define NHM_REDUCED_OBSERVER_PR_PREV_p1_prev  1 /* [Pa] */

/* y[1]: measured positions at the current sample */
#define NHM_REDUCED_OBSERVER_Y_SIZE 1
#define NHM_REDUCED_OBSERVER_Y_y1       0 /* [m] */

/* pr[2]: measured chamber pressures at the current sample */
#define NHM_REDUCED_OBSERVER_PR_SIZE 2
#define NHM_REDUCED_OBSERVER_PR_p3      0 /* [Pa] */
#define NHM_REDUCED_OBSERVER_PR_p1      1 /* [Pa] */

/* dt[1]: time from the previous sample to this one */
#define NHM_REDUCED_OBSERVER_DT_SIZE 1
#define NHM_REDUCED_OBSERVER_DT_dt      0 /* [s] */

/* p[10]: parameters, SI; defaults in the header's initializer */
#define NHM_REDUCED_OBSERVER_P_SIZE 10
#define NHM_REDUCED_OBSERVER_P_k1       0 /* [N/m] */
#define NHM_REDUCED_OBSERVER_P_d1       1 /* [N s/m] */
#define NHM_REDUCED_OBSERVER_P_m1       2 /* [kg] */
#define NHM_REDUCED_OBSERVER_P_A1       3 /* [m^2] */
#define NHM_REDUCED_OBSERVER_P_phi1     4 /* [1] */
#define NHM_REDUCED_OBSERVER_P_y01      5 /* [m] */
#define NHM_REDUCED_OBSERVER_P_ps       6 /* [Pa] */
#define NHM_REDUCED_OBSERVER_P_D1       7 /* [N s/m] */
#define NHM_REDUCED_OBSERVER_P_t_obs    8 /* [s] */
#define NHM_REDUCED_OBSERVER_P_zeta_obs  9 /* [1] */

/* xhat[3]: observer state at this sample (its velocities are the estimates) */
#define NHM_REDUCED_OBSERVER_XHAT_SIZE 3
#define NHM_REDUCED_OBSERVER_XHAT_y1_hat  0 /* [m] */
#define NHM_REDUCED_OBSERVER_XHAT_v1_hat  1 /* [m/s] */
#define NHM_REDUCED_OBSERVER_XHAT_F_y1_hat  2 /* [N] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_REDUCED_OBSERVER_P_SIZE] = NHM_REDUCED_OBSERVER_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_REDUCED_OBSERVER_P_DEFAULT \
    { \
        1000.0, /* 0 k1 [N/m] */ \
        1000.0, /* 1 d1 [N s/m] */ \
        6.0, /* 2 m1 [kg] */ \
        0.00145, /* 3 A1 [m^2] */ \
        0.5, /* 4 phi1 [1] */ \
        0.1, /* 5 y01 [m] */ \
        8000000.0, /* 6 ps [Pa] */ \
        100.0, /* 7 D1 [N s/m] */ \
        0.0031830988618379067, /* 8 t_obs [s] */ \
        0.7, /* 9 zeta_obs [1] */ \
    }

/* nhm_reduced_observer: Velocity observer of the reduced plant: the estimate at this sample.
 *
 * Source: observer reduced.
 * xhat_prev: in, observer state at the previous sample: positions, velocities, disturbance forces per body
 * y_prev: in, measured positions at the previous sample
 * pr_prev: in, measured chamber pressures at the previous sample
 * y: in, measured positions at the current sample
 * pr: in, measured chamber pressures at the current sample
 * dt: in, time from the previous sample to this one
 * p: in, parameters, SI; defaults in the header's initializer
 * xhat: out, observer state at this sample (its velocities are the estimates)
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     k1 > 0, d1 >= 0, m1 > 0, A1 > 0, phi1 in (0, 1], y01 > 0, ps > 0, D1 >= 0,
 *     t_obs > 0, zeta_obs in (0, 1]
 *     (t_obs > 0: the observer's gains divide by its time constant)
 *     (zeta_obs in (0, 1]: the observer's error poles all have modulus 1/t_obs only
 *     for damping in (0, 1], which its dt bound relies on);
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01), previous sample;
 *     pressure p3 in [0, ps], previous sample;
 *     pressure p1 in [0, ps], previous sample;
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 *     sample time 0 < dt < 2 t_obs (the RK4 update's stability);
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_reduced_observer(
    const real xhat_prev[3], const real y_prev[1], const real pr_prev[2], const real y[1], const real pr[2], const real dt[1], const real p[10],
    real xhat[3]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_reduced_observer_hoist() checks p once, as nhm_reduced_observer() does, and computes every subexpression
 * of parameters only into the caller's nhm_reduced_observer_hoisted; nhm_reduced_observer_eval() then does the
 * per-call work. Their outputs equal nhm_reduced_observer()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_reduced_observer() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_reduced_observer() returns for the other inputs. */
#define NHM_REDUCED_OBSERVER_HOISTED_SIZE 8 /* constants the per-call part reads */
typedef struct {
    real p[10]; /* the checked parameter vector, layout NHM_REDUCED_OBSERVER_P_* */
    real c[8]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_reduced_observer_hoisted;

int nhm_reduced_observer_hoist(nhm_reduced_observer_hoisted *h, const real p[10]);

int nhm_reduced_observer_eval(
    const nhm_reduced_observer_hoisted *h,
    const real xhat_prev[3], const real y_prev[1], const real pr_prev[2], const real y[1], const real pr[2], const real dt[1],
    real xhat[3]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_REDUCED_OBSERVER_H */
