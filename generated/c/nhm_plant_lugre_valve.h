/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     plant nhm_lugre_valve
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_PLANT_LUGRE_VALVE_H
#define NHM_PLANT_LUGRE_VALVE_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_PLANT_LUGRE_VALVE_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[16]: state */
#define NHM_PLANT_LUGRE_VALVE_X_SIZE 16
#define NHM_PLANT_LUGRE_VALVE_X_x       0 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_v       1 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_X_y1      2 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_v1      3 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_X_y2      4 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_v2      5 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_X_p3      6 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_X_p4      7 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_X_p1      8 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_X_p2      9 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_X_s1     10 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_s2     11 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_xv1    12 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_dxv1   13 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_X_xv2    14 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_X_dxv2   15 /* [m/s] */

/* u[2]: spool positions (x_i >= 0 feeds the piston side) */
#define NHM_PLANT_LUGRE_VALVE_U_SIZE 2
#define NHM_PLANT_LUGRE_VALVE_U_uc1     0 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_U_uc2     1 /* [m] */

/* p[35]: parameters, SI; defaults in the header's initializer */
#define NHM_PLANT_LUGRE_VALVE_P_SIZE 35
#define NHM_PLANT_LUGRE_VALVE_P_m       0 /* [kg] */
#define NHM_PLANT_LUGRE_VALVE_P_k1      1 /* [N/m] */
#define NHM_PLANT_LUGRE_VALVE_P_k2      2 /* [N/m] */
#define NHM_PLANT_LUGRE_VALVE_P_d1      3 /* [N s/m] */
#define NHM_PLANT_LUGRE_VALVE_P_d2      4 /* [N s/m] */
#define NHM_PLANT_LUGRE_VALVE_P_m1      5 /* [kg] */
#define NHM_PLANT_LUGRE_VALVE_P_m2      6 /* [kg] */
#define NHM_PLANT_LUGRE_VALVE_P_A1      7 /* [m^2] */
#define NHM_PLANT_LUGRE_VALVE_P_A2      8 /* [m^2] */
#define NHM_PLANT_LUGRE_VALVE_P_phi1    9 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_phi2   10 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_y01    11 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_P_y02    12 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_P_rho    13 /* [kg/m^3] */
#define NHM_PLANT_LUGRE_VALVE_P_beta   14 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_P_Cd     15 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_w      16 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_P_Cd1    17 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_Ad1    18 /* [m^2] */
#define NHM_PLANT_LUGRE_VALVE_P_Cd2    19 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_Ad2    20 /* [m^2] */
#define NHM_PLANT_LUGRE_VALVE_P_ps     21 /* [Pa] */
#define NHM_PLANT_LUGRE_VALVE_P_C1     22 /* [N] */
#define NHM_PLANT_LUGRE_VALVE_P_C2     23 /* [N] */
#define NHM_PLANT_LUGRE_VALVE_P_D1     24 /* [N s/m] */
#define NHM_PLANT_LUGRE_VALVE_P_D2     25 /* [N s/m] */
#define NHM_PLANT_LUGRE_VALVE_P_c1     26 /* [m^3/(s Pa)] */
#define NHM_PLANT_LUGRE_VALVE_P_c2     27 /* [m^3/(s Pa)] */
#define NHM_PLANT_LUGRE_VALVE_P_sigma0 28 /* [N/m] */
#define NHM_PLANT_LUGRE_VALVE_P_sigma1 29 /* [N s/m] */
#define NHM_PLANT_LUGRE_VALVE_P_Fs_ratio 30 /* [1] */
#define NHM_PLANT_LUGRE_VALVE_P_vs     31 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_P_xv_max 32 /* [m] */
#define NHM_PLANT_LUGRE_VALVE_P_f_v    33 /* [Hz] */
#define NHM_PLANT_LUGRE_VALVE_P_zeta_v 34 /* [1] */

/* xdot[16]: state derivative */
#define NHM_PLANT_LUGRE_VALVE_XDOT_SIZE 16
#define NHM_PLANT_LUGRE_VALVE_XDOT_dx   0 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dv   1 /* [m/s/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dy1  2 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dv1  3 /* [m/s/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dy2  4 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dv2  5 /* [m/s/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dp3  6 /* [Pa/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dp4  7 /* [Pa/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dp1  8 /* [Pa/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dp2  9 /* [Pa/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_ds1 10 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_ds2 11 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dxv1 12 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_ddxv1 13 /* [m/s/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_dxv2 14 /* [m/s] */
#define NHM_PLANT_LUGRE_VALVE_XDOT_ddxv2 15 /* [m/s/s] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_PLANT_LUGRE_VALVE_P_SIZE] = NHM_PLANT_LUGRE_VALVE_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_PLANT_LUGRE_VALVE_P_DEFAULT \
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
        100000.0, /* 28 sigma0 [N/m] */ \
        774.5966692414834, /* 29 sigma1 [N s/m] */ \
        1.2, /* 30 Fs_ratio [1] */ \
        0.01, /* 31 vs [m/s] */ \
        0.001, /* 32 xv_max [m] */ \
        80.0, /* 33 f_v [Hz] */ \
        0.7, /* 34 zeta_v [1] */ \
    }

/* nhm_plant_lugre_valve: Right-hand side of the nhm_lugre_valve plant.
 *
 * Source: plant nhm_lugre_valve.
 * x: in, state
 * u: in, spool positions (x_i >= 0 feeds the piston side)
 * p: in, parameters, SI; defaults in the header's initializer
 * xdot: out, state derivative
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     m > 0, k1 > 0, k2 > 0, d1 >= 0, d2 >= 0, m1 > 0, m2 > 0, A1 > 0, A2 > 0,
 *     phi1 in (0, 1], phi2 in (0, 1], y01 > 0, y02 > 0, rho > 0, beta > 0, Cd > 0,
 *     w > 0, Cd1 > 0, Ad1 > 0, Cd2 > 0, Ad2 > 0, ps > 0, C1 > 0, C2 > 0, D1 >= 0,
 *     D2 >= 0, c1 >= 0, c2 >= 0, sigma0 > 0, sigma1 > 0, Fs_ratio >= 1, vs > 0,
 *     xv_max > 0, f_v > 0, zeta_v > 0
 *     (C1 > 0, C2 > 0: LuGre's bristle rate divides by g(v), which vanishes with C_i);
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     piston 2 inside its stroke (|y2| < y02);
 *     pressure p3 in [0, ps];
 *     pressure p4 in [0, ps];
 *     pressure p1 in [0, ps];
 *     pressure p2 in [0, ps];
 *     spool 1 on its stroke (|xv1| <= xv_max);
 *     spool 2 on its stroke (|xv2| <= xv_max);
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_plant_lugre_valve(
    const real x[16], const real u[2], const real p[35],
    real xdot[16]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_plant_lugre_valve_hoist() checks p once, as nhm_plant_lugre_valve() does, and computes every subexpression
 * of parameters only into the caller's nhm_plant_lugre_valve_hoisted; nhm_plant_lugre_valve_eval() then does the
 * per-call work. Their outputs equal nhm_plant_lugre_valve()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_plant_lugre_valve() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_plant_lugre_valve() returns for the other inputs. */
#define NHM_PLANT_LUGRE_VALVE_HOISTED_SIZE 31 /* constants the per-call part reads */
typedef struct {
    real p[35]; /* the checked parameter vector, layout NHM_PLANT_LUGRE_VALVE_P_* */
    real c[31]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_plant_lugre_valve_hoisted;

int nhm_plant_lugre_valve_hoist(nhm_plant_lugre_valve_hoisted *h, const real p[35]);

int nhm_plant_lugre_valve_eval(
    const nhm_plant_lugre_valve_hoisted *h,
    const real x[16], const real u[2],
    real xdot[16]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_PLANT_LUGRE_VALVE_H */
