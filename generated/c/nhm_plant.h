/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     plant nhm
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_PLANT_H
#define NHM_PLANT_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_PLANT_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* z[10]: state */
#define NHM_PLANT_Z_SIZE 10
#define NHM_PLANT_Z_x                   0 /* [m] */
#define NHM_PLANT_Z_v                   1 /* [m/s] */
#define NHM_PLANT_Z_y1                  2 /* [m] */
#define NHM_PLANT_Z_v1                  3 /* [m/s] */
#define NHM_PLANT_Z_y2                  4 /* [m] */
#define NHM_PLANT_Z_v2                  5 /* [m/s] */
#define NHM_PLANT_Z_p3                  6 /* [Pa] */
#define NHM_PLANT_Z_p4                  7 /* [Pa] */
#define NHM_PLANT_Z_p1                  8 /* [Pa] */
#define NHM_PLANT_Z_p2                  9 /* [Pa] */

/* u[2]: spool positions (x_i >= 0 feeds the piston side) */
#define NHM_PLANT_U_SIZE 2
#define NHM_PLANT_U_u1                  0 /* [m] */
#define NHM_PLANT_U_u2                  1 /* [m] */

/* p[28]: parameters, SI; defaults in the header's initializer */
#define NHM_PLANT_P_SIZE 28
#define NHM_PLANT_P_m                   0 /* [kg] */
#define NHM_PLANT_P_k1                  1 /* [N/m] */
#define NHM_PLANT_P_k2                  2 /* [N/m] */
#define NHM_PLANT_P_d1                  3 /* [N s/m] */
#define NHM_PLANT_P_d2                  4 /* [N s/m] */
#define NHM_PLANT_P_m1                  5 /* [kg] */
#define NHM_PLANT_P_m2                  6 /* [kg] */
#define NHM_PLANT_P_A1                  7 /* [m^2] */
#define NHM_PLANT_P_A2                  8 /* [m^2] */
#define NHM_PLANT_P_phi1                9 /* [1] */
#define NHM_PLANT_P_phi2               10 /* [1] */
#define NHM_PLANT_P_y01                11 /* [m] */
#define NHM_PLANT_P_y02                12 /* [m] */
#define NHM_PLANT_P_rho                13 /* [kg/m^3] */
#define NHM_PLANT_P_beta               14 /* [Pa] */
#define NHM_PLANT_P_Cd                 15 /* [1] */
#define NHM_PLANT_P_w                  16 /* [m] */
#define NHM_PLANT_P_Cd1                17 /* [1] */
#define NHM_PLANT_P_Ad1                18 /* [m^2] */
#define NHM_PLANT_P_Cd2                19 /* [1] */
#define NHM_PLANT_P_Ad2                20 /* [m^2] */
#define NHM_PLANT_P_ps                 21 /* [Pa] */
#define NHM_PLANT_P_C1                 22 /* [N] */
#define NHM_PLANT_P_C2                 23 /* [N] */
#define NHM_PLANT_P_D1                 24 /* [N s/m] */
#define NHM_PLANT_P_D2                 25 /* [N s/m] */
#define NHM_PLANT_P_c1                 26 /* [m^3/(s Pa)] */
#define NHM_PLANT_P_c2                 27 /* [m^3/(s Pa)] */

/* zdot[10]: state derivative */
#define NHM_PLANT_ZDOT_SIZE 10
#define NHM_PLANT_ZDOT_dx               0 /* [m/s] */
#define NHM_PLANT_ZDOT_dv               1 /* [m/s/s] */
#define NHM_PLANT_ZDOT_dy1              2 /* [m/s] */
#define NHM_PLANT_ZDOT_dv1              3 /* [m/s/s] */
#define NHM_PLANT_ZDOT_dy2              4 /* [m/s] */
#define NHM_PLANT_ZDOT_dv2              5 /* [m/s/s] */
#define NHM_PLANT_ZDOT_dp3              6 /* [Pa/s] */
#define NHM_PLANT_ZDOT_dp4              7 /* [Pa/s] */
#define NHM_PLANT_ZDOT_dp1              8 /* [Pa/s] */
#define NHM_PLANT_ZDOT_dp2              9 /* [Pa/s] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_PLANT_P_SIZE] = NHM_PLANT_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_PLANT_P_DEFAULT \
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
        900.0, /* 13 rho [kg/m^3] */ \
        1266500000.0, /* 14 beta [Pa] */ \
        0.65, /* 15 Cd [1] */ \
        0.007, /* 16 w [m] */ \
        0.65, /* 17 Cd1 [1] */ \
        5e-07, /* 18 Ad1 [m^2] */ \
        0.65, /* 19 Cd2 [1] */ \
        5e-07, /* 20 Ad2 [m^2] */ \
        8000000.0, /* 21 ps [Pa] */ \
        50.0, /* 22 C1 [N] */ \
        50.0, /* 23 C2 [N] */ \
        100.0, /* 24 D1 [N s/m] */ \
        100.0, /* 25 D2 [N s/m] */ \
        1e-11, /* 26 c1 [m^3/(s Pa)] */ \
        1e-11, /* 27 c2 [m^3/(s Pa)] */ \
    }

/* nhm_plant: Right-hand side of the nhm plant.
 *
 * Source: plant nhm.
 * z: in, state
 * u: in, spool positions (x_i >= 0 feeds the piston side)
 * p: in, parameters, SI; defaults in the header's initializer
 * zdot: out, state derivative
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     m > 0, k1 > 0, k2 > 0, d1 >= 0, d2 >= 0, m1 > 0, m2 > 0, A1 > 0, A2 > 0,
 *     phi1 in (0, 1], phi2 in (0, 1], y01 > 0, y02 > 0, rho > 0, beta > 0, Cd > 0,
 *     w > 0, Cd1 > 0, Ad1 > 0, Cd2 > 0, Ad2 > 0, ps > 0, C1 >= 0, C2 >= 0, D1 >= 0,
 *     D2 >= 0, c1 >= 0, c2 >= 0;
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     piston 2 inside its stroke (|y2| < y02);
 *     pressure p3 in [0, ps];
 *     pressure p4 in [0, ps];
 *     pressure p1 in [0, ps];
 *     pressure p2 in [0, ps];
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_plant(
    const real z[10], const real u[2], const real p[28],
    real zdot[10]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_plant_hoist() checks p once, as nhm_plant() does, and computes every subexpression
 * of parameters only into the caller's nhm_plant_hoisted; nhm_plant_eval() then does the
 * per-call work. Their outputs equal nhm_plant()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_plant() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_plant() returns for the other inputs. */
#define NHM_PLANT_HOISTED_SIZE         25 /* constants the per-call part reads */
typedef struct {
    real p[28]; /* the checked parameter vector, layout NHM_PLANT_P_* */
    real c[25]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_plant_hoisted;

int nhm_plant_hoist(nhm_plant_hoisted *h, const real p[28]);

int nhm_plant_eval(
    const nhm_plant_hoisted *h,
    const real z[10], const real u[2],
    real zdot[10]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_PLANT_H */
