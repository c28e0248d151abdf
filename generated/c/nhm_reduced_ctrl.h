/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design ours_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_REDUCED_CTRL_H
#define NHM_REDUCED_CTRL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_REDUCED_CTRL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[4]: measured state */
#define NHM_REDUCED_CTRL_X_SIZE 4
#define NHM_REDUCED_CTRL_X_y1           0 /* [m] */
#define NHM_REDUCED_CTRL_X_v1           1 /* [m/s] */
#define NHM_REDUCED_CTRL_X_p3           2 /* [Pa] */
#define NHM_REDUCED_CTRL_X_p1           3 /* [Pa] */

/* r[4]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_REDUCED_CTRL_R_SIZE 4
#define NHM_REDUCED_CTRL_R_r_d0         0 /* [m] */
#define NHM_REDUCED_CTRL_R_r_d1         1 /* [m/s^1] */
#define NHM_REDUCED_CTRL_R_r_d2         2 /* [m/s^2] */
#define NHM_REDUCED_CTRL_R_r_d3         3 /* [m/s^3] */

/* dhat[2]: adaptive estimates: friction forces (N) and error-rate biases, signed, projected */
#define NHM_REDUCED_CTRL_DHAT_SIZE 2
#define NHM_REDUCED_CTRL_DHAT_Fhat1     0 /* [N] */
#define NHM_REDUCED_CTRL_DHAT_Dhat1     1 /* [Pa/s] */

/* p[31]: parameters, SI; defaults in the header's initializer */
#define NHM_REDUCED_CTRL_P_SIZE 31
#define NHM_REDUCED_CTRL_P_k1           0 /* [N/m] */
#define NHM_REDUCED_CTRL_P_d1           1 /* [N s/m] */
#define NHM_REDUCED_CTRL_P_m1           2 /* [kg] */
#define NHM_REDUCED_CTRL_P_A1           3 /* [m^2] */
#define NHM_REDUCED_CTRL_P_phi1         4 /* [1] */
#define NHM_REDUCED_CTRL_P_y01          5 /* [m] */
#define NHM_REDUCED_CTRL_P_rho          6 /* [kg/m^3] */
#define NHM_REDUCED_CTRL_P_beta         7 /* [Pa] */
#define NHM_REDUCED_CTRL_P_Cd           8 /* [1] */
#define NHM_REDUCED_CTRL_P_w            9 /* [m] */
#define NHM_REDUCED_CTRL_P_Cd1         10 /* [1] */
#define NHM_REDUCED_CTRL_P_Ad1         11 /* [m^2] */
#define NHM_REDUCED_CTRL_P_ps          12 /* [Pa] */
#define NHM_REDUCED_CTRL_P_D1          13 /* [N s/m] */
#define NHM_REDUCED_CTRL_P_xv_max      14 /* [m] */
#define NHM_REDUCED_CTRL_P_C01         15 /* [N] */
#define NHM_REDUCED_CTRL_P_c01         16 /* [m^3/(s Pa)] */
#define NHM_REDUCED_CTRL_P_L1          17 /* [1/s] */
#define NHM_REDUCED_CTRL_P_L2          18 /* [1/s] */
#define NHM_REDUCED_CTRL_P_L3          19 /* [1/s] */
#define NHM_REDUCED_CTRL_P_W2          20 /* [rad/s] */
#define NHM_REDUCED_CTRL_P_W3          21 /* [rad/s] */
#define NHM_REDUCED_CTRL_P_eps_f       22 /* [m/s] */
#define NHM_REDUCED_CTRL_P_gF1         23 /* [N/m] */
#define NHM_REDUCED_CTRL_P_sF1         24 /* [1/s] */
#define NHM_REDUCED_CTRL_P_Fmax1       25 /* [N] */
#define NHM_REDUCED_CTRL_P_Flay1       26 /* [N] */
#define NHM_REDUCED_CTRL_P_gD1         27 /* [1/s^2] */
#define NHM_REDUCED_CTRL_P_sD1         28 /* [1/s] */
#define NHM_REDUCED_CTRL_P_Dmax1       29 /* [Pa/s] */
#define NHM_REDUCED_CTRL_P_Dlay1       30 /* [Pa/s] */

/* u[1]: spool positions */
#define NHM_REDUCED_CTRL_U_SIZE 1
#define NHM_REDUCED_CTRL_U_u1           0 /* [m] */

/* dhat_dot[2]: adaptation laws dDhat/dt */
#define NHM_REDUCED_CTRL_DHAT_DOT_SIZE 2
#define NHM_REDUCED_CTRL_DHAT_DOT_dFhat1  0 /* [N/s] */
#define NHM_REDUCED_CTRL_DHAT_DOT_dDhat1  1 /* [Pa/s/s] */

/* e[3]: tracking and virtual-control errors */
#define NHM_REDUCED_CTRL_E_SIZE 3
#define NHM_REDUCED_CTRL_E_e1           0 /* [m] */
#define NHM_REDUCED_CTRL_E_e2           1 /* [m/s] */
#define NHM_REDUCED_CTRL_E_e3           2 /* [Pa] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_REDUCED_CTRL_P_SIZE] = NHM_REDUCED_CTRL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_REDUCED_CTRL_P_DEFAULT \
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
        100.0, /* 13 D1 [N s/m] */ \
        0.001, /* 14 xv_max [m] */ \
        50.0, /* 15 C01 [N] */ \
        1e-11, /* 16 c01 [m^3/(s Pa)] */ \
        40.0, /* 17 L1 [1/s] */ \
        100.0, /* 18 L2 [1/s] */ \
        1000.0, /* 19 L3 [1/s] */ \
        40.0, /* 20 W2 [rad/s] */ \
        1000.0, /* 21 W3 [rad/s] */ \
        0.002, /* 22 eps_f [m/s] */ \
        550000.0, /* 23 gF1 [N/m] */ \
        0.01, /* 24 sF1 [1/s] */ \
        300.0, /* 25 Fmax1 [N] */ \
        30.0, /* 26 Flay1 [N] */ \
        1000000.0, /* 27 gD1 [1/s^2] */ \
        0.1, /* 28 sD1 [1/s] */ \
        1000000000.0, /* 29 Dmax1 [Pa/s] */ \
        100000000.0, /* 30 Dlay1 [Pa/s] */ \
    }

/* nhm_reduced_ctrl: Control law of our reduced design: spool inputs (saturated), adaptation, errors.
 *
 * Source: design ours_reduced.
 * x: in, measured state
 * r: in, reference and its time derivatives r, r', ..., r^(n)
 * dhat: in, adaptive estimates: friction forces (N) and error-rate biases, signed, projected
 * p: in, parameters, SI; defaults in the header's initializer
 * u: out, spool positions
 * dhat_dot: out, adaptation laws dDhat/dt
 * e: out, tracking and virtual-control errors
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     k1 > 0, d1 >= 0, m1 > 0, A1 > 0, phi1 in (0, 1], y01 > 0, rho > 0, beta > 0,
 *     Cd > 0, w > 0, Cd1 > 0, Ad1 > 0, ps > 0, D1 >= 0, xv_max > 0, C01 >= 0,
 *     c01 >= 0, L1 > 0, L2 > 0, L3 > 0, W2 > 0, W3 > 0, eps_f > 0, gF1 >= 0, sF1 >= 0,
 *     Fmax1 > 0, Flay1 > 0, gD1 >= 0, sD1 >= 0, Dmax1 > 0, Dlay1 > 0;
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_reduced_ctrl(
    const real x[4], const real r[4], const real dhat[2], const real p[31],
    real u[1], real dhat_dot[2], real e[3]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_reduced_ctrl_hoist() checks p once, as nhm_reduced_ctrl() does, and computes every subexpression
 * of parameters only into the caller's nhm_reduced_ctrl_hoisted; nhm_reduced_ctrl_eval() then does the
 * per-call work. Their outputs equal nhm_reduced_ctrl()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_reduced_ctrl() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_reduced_ctrl() returns for the other inputs. */
#define NHM_REDUCED_CTRL_HOISTED_SIZE  35 /* constants the per-call part reads */
typedef struct {
    real p[31]; /* the checked parameter vector, layout NHM_REDUCED_CTRL_P_* */
    real c[35]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_reduced_ctrl_hoisted;

int nhm_reduced_ctrl_hoist(nhm_reduced_ctrl_hoisted *h, const real p[31]);

int nhm_reduced_ctrl_eval(
    const nhm_reduced_ctrl_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real u[1], real dhat_dot[2], real e[3]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_REDUCED_CTRL_H */
