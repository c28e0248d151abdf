/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     plant reduced_valve
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_REDUCED_PLANT_VALVE_H
#define NHM_REDUCED_PLANT_VALVE_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_REDUCED_PLANT_VALVE_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[6]: state */
#define NHM_REDUCED_PLANT_VALVE_X_SIZE 6
#define NHM_REDUCED_PLANT_VALVE_X_y1    0 /* [m] */
#define NHM_REDUCED_PLANT_VALVE_X_v1    1 /* [m/s] */
#define NHM_REDUCED_PLANT_VALVE_X_p3    2 /* [Pa] */
#define NHM_REDUCED_PLANT_VALVE_X_p1    3 /* [Pa] */
#define NHM_REDUCED_PLANT_VALVE_X_xv1   4 /* [m] */
#define NHM_REDUCED_PLANT_VALVE_X_dxv1  5 /* [m/s] */

/* u[1]: spool positions (x_i >= 0 feeds the piston side) */
#define NHM_REDUCED_PLANT_VALVE_U_SIZE 1
#define NHM_REDUCED_PLANT_VALVE_U_uc1   0 /* [m] */

/* p[19]: parameters, SI; defaults in the header's initializer */
#define NHM_REDUCED_PLANT_VALVE_P_SIZE 19
#define NHM_REDUCED_PLANT_VALVE_P_k1    0 /* [N/m] */
#define NHM_REDUCED_PLANT_VALVE_P_d1    1 /* [N s/m] */
#define NHM_REDUCED_PLANT_VALVE_P_m1    2 /* [kg] */
#define NHM_REDUCED_PLANT_VALVE_P_A1    3 /* [m^2] */
#define NHM_REDUCED_PLANT_VALVE_P_phi1  4 /* [1] */
#define NHM_REDUCED_PLANT_VALVE_P_y01   5 /* [m] */
#define NHM_REDUCED_PLANT_VALVE_P_rho   6 /* [kg/m^3] */
#define NHM_REDUCED_PLANT_VALVE_P_beta  7 /* [Pa] */
#define NHM_REDUCED_PLANT_VALVE_P_Cd    8 /* [1] */
#define NHM_REDUCED_PLANT_VALVE_P_w     9 /* [m] */
#define NHM_REDUCED_PLANT_VALVE_P_Cd1  10 /* [1] */
#define NHM_REDUCED_PLANT_VALVE_P_Ad1  11 /* [m^2] */
#define NHM_REDUCED_PLANT_VALVE_P_ps   12 /* [Pa] */
#define NHM_REDUCED_PLANT_VALVE_P_C1   13 /* [N] */
#define NHM_REDUCED_PLANT_VALVE_P_D1   14 /* [N s/m] */
#define NHM_REDUCED_PLANT_VALVE_P_c1   15 /* [m^3/(s Pa)] */
#define NHM_REDUCED_PLANT_VALVE_P_xv_max 16 /* [m] */
#define NHM_REDUCED_PLANT_VALVE_P_f_v  17 /* [Hz] */
#define NHM_REDUCED_PLANT_VALVE_P_zeta_v 18 /* [1] */

/* xdot[6]: state derivative */
#define NHM_REDUCED_PLANT_VALVE_XDOT_SIZE 6
#define NHM_REDUCED_PLANT_VALVE_XDOT_dy1  0 /* [m/s] */
#define NHM_REDUCED_PLANT_VALVE_XDOT_dv1  1 /* [m/s/s] */
#define NHM_REDUCED_PLANT_VALVE_XDOT_dp3  2 /* [Pa/s] */
#define NHM_REDUCED_PLANT_VALVE_XDOT_dp1  3 /* [Pa/s] */
#define NHM_REDUCED_PLANT_VALVE_XDOT_dxv1  4 /* [m/s] */
#define NHM_REDUCED_PLANT_VALVE_XDOT_ddxv1  5 /* [m/s/s] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_REDUCED_PLANT_VALVE_P_SIZE] = NHM_REDUCED_PLANT_VALVE_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_REDUCED_PLANT_VALVE_P_DEFAULT \
    { \
        1000.0, /* 0 k1 [N/m] */ \
        1000.0, /* 1 d1 [N s/m] */ \
        6.0, /* 2 m1 [kg] */ \
        0.00145, /* 3 A1 [m^2] */ \
        0.5, /* 4 phi1 [1] */ \
        0.1, /* 5 y01 [m] */ \
        900.0, /* 6 rho [kg/m^3] */ \
        1266500000.0, /* 7 beta [Pa] */ \
        0.65, /* 8 Cd [1] */ \
        0.007, /* 9 w [m] */ \
        0.65, /* 10 Cd1 [1] */ \
        5e-07, /* 11 Ad1 [m^2] */ \
        8000000.0, /* 12 ps [Pa] */ \
        50.0, /* 13 C1 [N] */ \
        100.0, /* 14 D1 [N s/m] */ \
        1e-11, /* 15 c1 [m^3/(s Pa)] */ \
        0.001, /* 16 xv_max [m] */ \
        80.0, /* 17 f_v [Hz] */ \
        0.7, /* 18 zeta_v [1] */ \
    }

/* nhm_reduced_plant_valve: Right-hand side of the reduced_valve plant.
 *
 * Source: plant reduced_valve.
 * x: in, state
 * u: in, spool positions (x_i >= 0 feeds the piston side)
 * p: in, parameters, SI; defaults in the header's initializer
 * xdot: out, state derivative
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     k1 > 0, d1 >= 0, m1 > 0, A1 > 0, phi1 in (0, 1], y01 > 0, rho > 0, beta > 0,
 *     Cd > 0, w > 0, Cd1 > 0, Ad1 > 0, ps > 0, C1 >= 0, D1 >= 0, c1 >= 0, xv_max > 0,
 *     f_v > 0, zeta_v > 0;
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 *     spool 1 on its stroke (|xv1| <= xv_max);
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_reduced_plant_valve(
    const real x[6], const real u[1], const real p[19],
    real xdot[6]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_reduced_plant_valve_hoist() checks p once, as nhm_reduced_plant_valve() does, and computes every subexpression
 * of parameters only into the caller's nhm_reduced_plant_valve_hoisted; nhm_reduced_plant_valve_eval() then does the
 * per-call work. Their outputs equal nhm_reduced_plant_valve()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_reduced_plant_valve() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_reduced_plant_valve() returns for the other inputs. */
#define NHM_REDUCED_PLANT_VALVE_HOISTED_SIZE 20 /* constants the per-call part reads */
typedef struct {
    real p[19]; /* the checked parameter vector, layout NHM_REDUCED_PLANT_VALVE_P_* */
    real c[20]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_reduced_plant_valve_hoisted;

int nhm_reduced_plant_valve_hoist(nhm_reduced_plant_valve_hoisted *h, const real p[19]);

int nhm_reduced_plant_valve_eval(
    const nhm_reduced_plant_valve_hoisted *h,
    const real x[6], const real u[1],
    real xdot[6]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_REDUCED_PLANT_VALVE_H */
