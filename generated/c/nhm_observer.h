/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     observer nhm
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_OBSERVER_H
#define NHM_OBSERVER_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_OBSERVER_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* xhat_prev[9]: observer state at the previous sample: positions, velocities, disturbance forces per body */
#define NHM_OBSERVER_XHAT_PREV_SIZE 9
#define NHM_OBSERVER_XHAT_PREV_x_hat_prev  0 /* [m] */
#define NHM_OBSERVER_XHAT_PREV_y1_hat_prev  1 /* [m] */
#define NHM_OBSERVER_XHAT_PREV_y2_hat_prev  2 /* [m] */
#define NHM_OBSERVER_XHAT_PREV_v_hat_prev  3 /* [m/s] */
#define NHM_OBSERVER_XHAT_PREV_v1_hat_prev  4 /* [m/s] */
#define NHM_OBSERVER_XHAT_PREV_v2_hat_prev  5 /* [m/s] */
#define NHM_OBSERVER_XHAT_PREV_F_x_hat_prev  6 /* [N] */
#define NHM_OBSERVER_XHAT_PREV_F_y1_hat_prev  7 /* [N] */
#define NHM_OBSERVER_XHAT_PREV_F_y2_hat_prev  8 /* [N] */

/* y_prev[3]: measured positions at the previous sample */
#define NHM_OBSERVER_Y_PREV_SIZE 3
#define NHM_OBSERVER_Y_PREV_x_prev      0 /* [m] */
#define NHM_OBSERVER_Y_PREV_y1_prev     1 /* [m] */
#define NHM_OBSERVER_Y_PREV_y2_prev     2 /* [m] */

/* pr_prev[4]: measured chamber pressures at the previous sample */
#define NHM_OBSERVER_PR_PREV_SIZE 4
#define NHM_OBSERVER_PR_PREV_p3_prev    0 /* [Pa] */
#define NHM_OBSERVER_PR_PREV_p4_prev    1 /* [Pa] */
#define NHM_OBSERVER_PR_PREV_p1_prev    2 /* [Pa] */
#define NHM_OBSERVER_PR_PREV_p2_prev    3 /* [Pa] */

/* y[3]: measured positions at the current sample */
#define NHM_OBSERVER_Y_SIZE 3
#define NHM_OBSERVER_Y_x                0 /* [m] */
#define NHM_OBSERVER_Y_y1               1 /* [m] */
#define NHM_OBSERVER_Y_y2               2 /* [m] */

/* pr[4]: measured chamber pressures at the current sample */
#define NHM_OBSERVER_PR_SIZE 4
#define NHM_OBSERVER_PR_p3              0 /* [Pa] */
#define NHM_OBSERVER_PR_p4              1 /* [Pa] */
#define NHM_OBSERVER_PR_p1              2 /* [Pa] */
#define NHM_OBSERVER_PR_p2              3 /* [Pa] */

/* dt[1]: time from the previous sample to this one */
#define NHM_OBSERVER_DT_SIZE 1
#define NHM_OBSERVER_DT_dt              0 /* [s] */

/* p[18]: parameters, SI; defaults in the header's initializer */
#define NHM_OBSERVER_P_SIZE 18
#define NHM_OBSERVER_P_m                0 /* [kg] */
#define NHM_OBSERVER_P_k1               1 /* [N/m] */
#define NHM_OBSERVER_P_k2               2 /* [N/m] */
#define NHM_OBSERVER_P_d1               3 /* [N s/m] */
#define NHM_OBSERVER_P_d2               4 /* [N s/m] */
#define NHM_OBSERVER_P_m1               5 /* [kg] */
#define NHM_OBSERVER_P_m2               6 /* [kg] */
#define NHM_OBSERVER_P_A1               7 /* [m^2] */
#define NHM_OBSERVER_P_A2               8 /* [m^2] */
#define NHM_OBSERVER_P_phi1             9 /* [1] */
#define NHM_OBSERVER_P_phi2            10 /* [1] */
#define NHM_OBSERVER_P_y01             11 /* [m] */
#define NHM_OBSERVER_P_y02             12 /* [m] */
#define NHM_OBSERVER_P_ps              13 /* [Pa] */
#define NHM_OBSERVER_P_D1              14 /* [N s/m] */
#define NHM_OBSERVER_P_D2              15 /* [N s/m] */
#define NHM_OBSERVER_P_t_obs           16 /* [s] */
#define NHM_OBSERVER_P_zeta_obs        17 /* [1] */

/* xhat[9]: observer state at this sample (its velocities are the estimates) */
#define NHM_OBSERVER_XHAT_SIZE 9
#define NHM_OBSERVER_XHAT_x_hat         0 /* [m] */
#define NHM_OBSERVER_XHAT_y1_hat        1 /* [m] */
#define NHM_OBSERVER_XHAT_y2_hat        2 /* [m] */
#define NHM_OBSERVER_XHAT_v_hat         3 /* [m/s] */
#define NHM_OBSERVER_XHAT_v1_hat        4 /* [m/s] */
#define NHM_OBSERVER_XHAT_v2_hat        5 /* [m/s] */
#define NHM_OBSERVER_XHAT_F_x_hat       6 /* [N] */
#define NHM_OBSERVER_XHAT_F_y1_hat      7 /* [N] */
#define NHM_OBSERVER_XHAT_F_y2_hat      8 /* [N] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_OBSERVER_P_SIZE] = NHM_OBSERVER_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_OBSERVER_P_DEFAULT \
    { \
        10.0, /* 0 m [kg] */ \
        1000.0, /* 1 k1 [N/m] */ \
        1000.0, /* 2 k2 [N/m] */ \
        1000.0, /* 3 d1 [N s/m] */ \
        1000.0, /* 4 d2 [N s/m] */ \
        6.0, /* 5 m1 [kg] */ \
        6.0, /* 6 m2 [kg] */ \
        0.00145, /* 7 A1 [m^2] */ \
        0.00145, /* 8 A2 [m^2] */ \
        0.5, /* 9 phi1 [1] */ \
        0.5, /* 10 phi2 [1] */ \
        0.1, /* 11 y01 [m] */ \
        0.1, /* 12 y02 [m] */ \
        8000000.0, /* 13 ps [Pa] */ \
        100.0, /* 14 D1 [N s/m] */ \
        100.0, /* 15 D2 [N s/m] */ \
        0.0031830988618379067, /* 16 t_obs [s] */ \
        0.7, /* 17 zeta_obs [1] */ \
    }

/* nhm_observer: Velocity observer of the nhm plant: the estimate at this sample.
 *
 * Source: observer nhm.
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
 *     m > 0, k1 > 0, k2 > 0, d1 >= 0, d2 >= 0, m1 > 0, m2 > 0, A1 > 0, A2 > 0,
 *     phi1 in (0, 1], phi2 in (0, 1], y01 > 0, y02 > 0, ps > 0, D1 >= 0, D2 >= 0,
 *     t_obs > 0, zeta_obs in (0, 1]
 *     (t_obs > 0: the observer's gains divide by its time constant)
 *     (zeta_obs in (0, 1]: the observer's error poles all have modulus 1/t_obs only
 *     for damping in (0, 1], which its dt bound relies on);
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01), previous sample;
 *     piston 2 inside its stroke (|y2| < y02), previous sample;
 *     pressure p3 in [0, ps], previous sample;
 *     pressure p4 in [0, ps], previous sample;
 *     pressure p1 in [0, ps], previous sample;
 *     pressure p2 in [0, ps], previous sample;
 *     piston 1 inside its stroke (|y1| < y01);
 *     piston 2 inside its stroke (|y2| < y02);
 *     pressure p3 in [0, ps];
 *     pressure p4 in [0, ps];
 *     pressure p1 in [0, ps];
 *     pressure p2 in [0, ps];
 *     sample time 0 < dt < 2 t_obs (the RK4 update's stability);
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_observer(
    const real xhat_prev[9], const real y_prev[3], const real pr_prev[4], const real y[3], const real pr[4], const real dt[1], const real p[18],
    real xhat[9]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_observer_hoist() checks p once, as nhm_observer() does, and computes every subexpression
 * of parameters only into the caller's nhm_observer_hoisted; nhm_observer_eval() then does the
 * per-call work. Their outputs equal nhm_observer()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_observer() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_observer() returns for the other inputs. */
#define NHM_OBSERVER_HOISTED_SIZE      35 /* constants the per-call part reads */
typedef struct {
    real p[18]; /* the checked parameter vector, layout NHM_OBSERVER_P_* */
    real c[35]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_observer_hoisted;

int nhm_observer_hoist(nhm_observer_hoisted *h, const real p[18]);

int nhm_observer_eval(
    const nhm_observer_hoisted *h,
    const real xhat_prev[9], const real y_prev[3], const real pr_prev[4], const real y[3], const real pr[4], const real dt[1],
    real xhat[9]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_OBSERVER_H */
