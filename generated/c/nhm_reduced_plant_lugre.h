/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     plant reduced_lugre
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_REDUCED_PLANT_LUGRE_H
#define NHM_REDUCED_PLANT_LUGRE_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_REDUCED_PLANT_LUGRE_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[5]: state */
#define NHM_REDUCED_PLANT_LUGRE_X_SIZE 5
#define NHM_REDUCED_PLANT_LUGRE_X_y1    0 /* [m] */
#define NHM_REDUCED_PLANT_LUGRE_X_v1    1 /* [m/s] */
#define NHM_REDUCED_PLANT_LUGRE_X_p3    2 /* [Pa] */
#define NHM_REDUCED_PLANT_LUGRE_X_p1    3 /* [Pa] */
#define NHM_REDUCED_PLANT_LUGRE_X_s1    4 /* [m] */

/* u[1]: spool positions (x_i >= 0 feeds the piston side) */
#define NHM_REDUCED_PLANT_LUGRE_U_SIZE 1
#define NHM_REDUCED_PLANT_LUGRE_U_u1    0 /* [m] */

/* p[20]: parameters, SI; defaults in the header's initializer */
#define NHM_REDUCED_PLANT_LUGRE_P_SIZE 20
#define NHM_REDUCED_PLANT_LUGRE_P_k1    0 /* [N/m] */
#define NHM_REDUCED_PLANT_LUGRE_P_d1    1 /* [N s/m] */
#define NHM_REDUCED_PLANT_LUGRE_P_m1    2 /* [kg] */
#define NHM_REDUCED_PLANT_LUGRE_P_A1    3 /* [m^2] */
#define NHM_REDUCED_PLANT_LUGRE_P_phi1  4 /* [1] */
#define NHM_REDUCED_PLANT_LUGRE_P_y01   5 /* [m] */
#define NHM_REDUCED_PLANT_LUGRE_P_rho   6 /* [kg/m^3] */
#define NHM_REDUCED_PLANT_LUGRE_P_beta  7 /* [Pa] */
#define NHM_REDUCED_PLANT_LUGRE_P_Cd    8 /* [1] */
#define NHM_REDUCED_PLANT_LUGRE_P_w     9 /* [m] */
#define NHM_REDUCED_PLANT_LUGRE_P_Cd1  10 /* [1] */
#define NHM_REDUCED_PLANT_LUGRE_P_Ad1  11 /* [m^2] */
#define NHM_REDUCED_PLANT_LUGRE_P_ps   12 /* [Pa] */
#define NHM_REDUCED_PLANT_LUGRE_P_C1   13 /* [N] */
#define NHM_REDUCED_PLANT_LUGRE_P_D1   14 /* [N s/m] */
#define NHM_REDUCED_PLANT_LUGRE_P_c1   15 /* [m^3/(s Pa)] */
#define NHM_REDUCED_PLANT_LUGRE_P_sigma0 16 /* [N/m] */
#define NHM_REDUCED_PLANT_LUGRE_P_sigma1 17 /* [N s/m] */
#define NHM_REDUCED_PLANT_LUGRE_P_Fs_ratio 18 /* [1] */
#define NHM_REDUCED_PLANT_LUGRE_P_vs   19 /* [m/s] */

/* xdot[5]: state derivative */
#define NHM_REDUCED_PLANT_LUGRE_XDOT_SIZE 5
#define NHM_REDUCED_PLANT_LUGRE_XDOT_dy1  0 /* [m/s] */
#define NHM_REDUCED_PLANT_LUGRE_XDOT_dv1  1 /* [m/s/s] */
#define NHM_REDUCED_PLANT_LUGRE_XDOT_dp3  2 /* [Pa/s] */
#define NHM_REDUCED_PLANT_LUGRE_XDOT_dp1  3 /* [Pa/s] */
#define NHM_REDUCED_PLANT_LUGRE_XDOT_ds1  4 /* [m/s] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_REDUCED_PLANT_LUGRE_P_SIZE] = NHM_REDUCED_PLANT_LUGRE_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_REDUCED_PLANT_LUGRE_P_DEFAULT \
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
        100000.0, /* 16 sigma0 [N/m] */ \
        774.5966692414834, /* 17 sigma1 [N s/m] */ \
        1.2, /* 18 Fs_ratio [1] */ \
        0.01, /* 19 vs [m/s] */ \
    }

/* nhm_reduced_plant_lugre: Right-hand side of the reduced_lugre plant.
 *
 * Source: plant reduced_lugre.
 * x: in, state
 * u: in, spool positions (x_i >= 0 feeds the piston side)
 * p: in, parameters, SI; defaults in the header's initializer
 * xdot: out, state derivative
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     k1 > 0, d1 >= 0, m1 > 0, A1 > 0, phi1 in (0, 1], y01 > 0, rho > 0, beta > 0,
 *     Cd > 0, w > 0, Cd1 > 0, Ad1 > 0, ps > 0, C1 > 0, D1 >= 0, c1 >= 0, sigma0 > 0,
 *     sigma1 > 0, Fs_ratio >= 1, vs > 0
 *     (C1 > 0: LuGre's bristle rate divides by g(v), which vanishes with C_i);
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_reduced_plant_lugre(
    const real x[5], const real u[1], const real p[20],
    real xdot[5]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_reduced_plant_lugre_hoist() checks p once, as nhm_reduced_plant_lugre() does, and computes every subexpression
 * of parameters only into the caller's nhm_reduced_plant_lugre_hoisted; nhm_reduced_plant_lugre_eval() then does the
 * per-call work. Their outputs equal nhm_reduced_plant_lugre()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_reduced_plant_lugre() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_reduced_plant_lugre() returns for the other inputs. */
#define NHM_REDUCED_PLANT_LUGRE_HOISTED_SIZE 15 /* constants the per-call part reads */
typedef struct {
    real p[20]; /* the checked parameter vector, layout NHM_REDUCED_PLANT_LUGRE_P_* */
    real c[15]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_reduced_plant_lugre_hoisted;

int nhm_reduced_plant_lugre_hoist(nhm_reduced_plant_lugre_hoisted *h, const real p[20]);

int nhm_reduced_plant_lugre_eval(
    const nhm_reduced_plant_lugre_hoisted *h,
    const real x[5], const real u[1],
    real xdot[5]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_REDUCED_PLANT_LUGRE_H */
