/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design ours
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_CTRL_H
#define NHM_CTRL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_CTRL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* z[10]: measured state */
#define NHM_CTRL_Z_SIZE 10
#define NHM_CTRL_Z_x                    0 /* [m] */
#define NHM_CTRL_Z_v                    1 /* [m/s] */
#define NHM_CTRL_Z_y1                   2 /* [m] */
#define NHM_CTRL_Z_v1                   3 /* [m/s] */
#define NHM_CTRL_Z_y2                   4 /* [m] */
#define NHM_CTRL_Z_v2                   5 /* [m/s] */
#define NHM_CTRL_Z_p3                   6 /* [Pa] */
#define NHM_CTRL_Z_p4                   7 /* [Pa] */
#define NHM_CTRL_Z_p1                   8 /* [Pa] */
#define NHM_CTRL_Z_p2                   9 /* [Pa] */

/* r[5]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_CTRL_R_SIZE 5
#define NHM_CTRL_R_r_d0                 0 /* [m] */
#define NHM_CTRL_R_r_d1                 1 /* [m/s^1] */
#define NHM_CTRL_R_r_d2                 2 /* [m/s^2] */
#define NHM_CTRL_R_r_d3                 3 /* [m/s^3] */
#define NHM_CTRL_R_r_d4                 4 /* [m/s^4] */

/* dhat[4]: adaptive estimates: friction forces (N) and error-rate biases, signed, projected */
#define NHM_CTRL_DHAT_SIZE 4
#define NHM_CTRL_DHAT_FhatM             0 /* [N] */
#define NHM_CTRL_DHAT_DhatM             1 /* [m/s^4] */
#define NHM_CTRL_DHAT_FhatS             2 /* [N] */
#define NHM_CTRL_DHAT_DhatS             3 /* [m/s^3] */

/* p[53]: parameters, SI; defaults in the header's initializer */
#define NHM_CTRL_P_SIZE 53
#define NHM_CTRL_P_m                    0 /* [kg] */
#define NHM_CTRL_P_k1                   1 /* [N/m] */
#define NHM_CTRL_P_k2                   2 /* [N/m] */
#define NHM_CTRL_P_d1                   3 /* [N s/m] */
#define NHM_CTRL_P_d2                   4 /* [N s/m] */
#define NHM_CTRL_P_m1                   5 /* [kg] */
#define NHM_CTRL_P_m2                   6 /* [kg] */
#define NHM_CTRL_P_A1                   7 /* [m^2] */
#define NHM_CTRL_P_A2                   8 /* [m^2] */
#define NHM_CTRL_P_phi1                 9 /* [1] */
#define NHM_CTRL_P_phi2                10 /* [1] */
#define NHM_CTRL_P_y01                 11 /* [m] */
#define NHM_CTRL_P_y02                 12 /* [m] */
#define NHM_CTRL_P_rho                 13 /* [kg/m^3] */
#define NHM_CTRL_P_beta                14 /* [Pa] */
#define NHM_CTRL_P_Cd                  15 /* [1] */
#define NHM_CTRL_P_w                   16 /* [m] */
#define NHM_CTRL_P_Cd1                 17 /* [1] */
#define NHM_CTRL_P_Ad1                 18 /* [m^2] */
#define NHM_CTRL_P_Cd2                 19 /* [1] */
#define NHM_CTRL_P_Ad2                 20 /* [m^2] */
#define NHM_CTRL_P_ps                  21 /* [Pa] */
#define NHM_CTRL_P_D1                  22 /* [N s/m] */
#define NHM_CTRL_P_D2                  23 /* [N s/m] */
#define NHM_CTRL_P_xv_max              24 /* [m] */
#define NHM_CTRL_P_C01                 25 /* [N] */
#define NHM_CTRL_P_C02                 26 /* [N] */
#define NHM_CTRL_P_c01                 27 /* [m^3/(s Pa)] */
#define NHM_CTRL_P_c02                 28 /* [m^3/(s Pa)] */
#define NHM_CTRL_P_L1                  29 /* [1/s] */
#define NHM_CTRL_P_L2                  30 /* [1/s] */
#define NHM_CTRL_P_L3                  31 /* [1/s] */
#define NHM_CTRL_P_L4                  32 /* [1/s] */
#define NHM_CTRL_P_W2                  33 /* [rad/s] */
#define NHM_CTRL_P_W3                  34 /* [rad/s] */
#define NHM_CTRL_P_W4                  35 /* [rad/s] */
#define NHM_CTRL_P_L5                  36 /* [1/s] */
#define NHM_CTRL_P_L6                  37 /* [1/s] */
#define NHM_CTRL_P_L7                  38 /* [1/s] */
#define NHM_CTRL_P_W6                  39 /* [rad/s] */
#define NHM_CTRL_P_W7                  40 /* [rad/s] */
#define NHM_CTRL_P_Fpre                41 /* [N] */
#define NHM_CTRL_P_eps_f               42 /* [m/s] */
#define NHM_CTRL_P_gFM                 43 /* [N s/m] */
#define NHM_CTRL_P_gFS                 44 /* [N/m] */
#define NHM_CTRL_P_sF                  45 /* [1/s] */
#define NHM_CTRL_P_Fmax                46 /* [N] */
#define NHM_CTRL_P_Flay                47 /* [N] */
#define NHM_CTRL_P_gDM                 48 /* [1/s^2] */
#define NHM_CTRL_P_gDS                 49 /* [1/s^2] */
#define NHM_CTRL_P_sD                  50 /* [1/s] */
#define NHM_CTRL_P_DmaxM               51 /* [m/s^4] */
#define NHM_CTRL_P_DmaxS               52 /* [m/s^3] */

/* u[2]: spool positions */
#define NHM_CTRL_U_SIZE 2
#define NHM_CTRL_U_u1                   0 /* [m] */
#define NHM_CTRL_U_u2                   1 /* [m] */

/* dhat_dot[4]: adaptation laws dDhat/dt */
#define NHM_CTRL_DHAT_DOT_SIZE 4
#define NHM_CTRL_DHAT_DOT_dFhatM        0 /* [N/s] */
#define NHM_CTRL_DHAT_DOT_dDhatM        1 /* [m/s^4/s] */
#define NHM_CTRL_DHAT_DOT_dFhatS        2 /* [N/s] */
#define NHM_CTRL_DHAT_DOT_dDhatS        3 /* [m/s^3/s] */

/* e[7]: tracking and virtual-control errors */
#define NHM_CTRL_E_SIZE 7
#define NHM_CTRL_E_e1                   0 /* [m] */
#define NHM_CTRL_E_e2                   1 /* [m/s] */
#define NHM_CTRL_E_e3                   2 /* [m/s^2] */
#define NHM_CTRL_E_e4                   3 /* [m/s^3] */
#define NHM_CTRL_E_e5                   4 /* [m] */
#define NHM_CTRL_E_e6                   5 /* [m/s] */
#define NHM_CTRL_E_e7                   6 /* [m/s^2] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_CTRL_P_SIZE] = NHM_CTRL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_CTRL_P_DEFAULT \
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
        100.0, /* 22 D1 [N s/m] */ \
        100.0, /* 23 D2 [N s/m] */ \
        0.001, /* 24 xv_max [m] */ \
        50.0, /* 25 C01 [N] */ \
        50.0, /* 26 C02 [N] */ \
        1e-11, /* 27 c01 [m^3/(s Pa)] */ \
        1e-11, /* 28 c02 [m^3/(s Pa)] */ \
        40.0, /* 29 L1 [1/s] */ \
        80.0, /* 30 L2 [1/s] */ \
        400.0, /* 31 L3 [1/s] */ \
        1000.0, /* 32 L4 [1/s] */ \
        40.0, /* 33 W2 [rad/s] */ \
        80.0, /* 34 W3 [rad/s] */ \
        400.0, /* 35 W4 [rad/s] */ \
        40.0, /* 36 L5 [1/s] */ \
        100.0, /* 37 L6 [1/s] */ \
        1000.0, /* 38 L7 [1/s] */ \
        40.0, /* 39 W6 [rad/s] */ \
        1000.0, /* 40 W7 [rad/s] */ \
        47.0, /* 41 Fpre [N] */ \
        0.002, /* 42 eps_f [m/s] */ \
        472000.0, /* 43 gFM [N s/m] */ \
        15300.0, /* 44 gFS [N/m] */ \
        0.01, /* 45 sF [1/s] */ \
        300.0, /* 46 Fmax [N] */ \
        30.0, /* 47 Flay [N] */ \
        1000000.0, /* 48 gDM [1/s^2] */ \
        1000000.0, /* 49 gDS [1/s^2] */ \
        0.1, /* 50 sD [1/s] */ \
        50000000.0, /* 51 DmaxM [m/s^4] */ \
        500000.0, /* 52 DmaxS [m/s^3] */ \
    }

/* nhm_ctrl: Control law of our full design: spool inputs (saturated), adaptation, errors.
 *
 * Source: design ours.
 * z: in, measured state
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
 *     m > 0, k1 > 0, k2 > 0, d1 > 0, d2 > 0, m1 > 0, m2 > 0, A1 > 0, A2 > 0,
 *     phi1 in (0, 1], phi2 in (0, 1], y01 > 0, y02 > 0, rho > 0, beta > 0, Cd > 0,
 *     w > 0, Cd1 > 0, Ad1 > 0, Cd2 > 0, Ad2 > 0, ps > 0, D1 >= 0, D2 >= 0, xv_max > 0,
 *     C01 >= 0, C02 >= 0, c01 >= 0, c02 >= 0, L1 > 0, L2 > 0, L3 > 0, L4 > 0, W2 > 0,
 *     W3 > 0, W4 > 0, L5 > 0, L6 > 0, L7 > 0, W6 > 0, W7 > 0, eps_f > 0, gFM >= 0,
 *     gFS >= 0, sF >= 0, Fmax > 0, Flay > 0, gDM >= 0, gDS >= 0, sD >= 0, DmaxM > 0,
 *     DmaxS > 0
 *     (d1 > 0, d2 > 0: the law drives the mass through the dampers: F_D = (d1 f1/m1 -
 *     d2 f2/m2)/m);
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
int nhm_ctrl(
    const real z[10], const real r[5], const real dhat[4], const real p[53],
    real u[2], real dhat_dot[4], real e[7]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_ctrl_hoist() checks p once, as nhm_ctrl() does, and computes every subexpression
 * of parameters only into the caller's nhm_ctrl_hoisted; nhm_ctrl_eval() then does the
 * per-call work. Their outputs equal nhm_ctrl()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_ctrl() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_ctrl() returns for the other inputs. */
#define NHM_CTRL_HOISTED_SIZE          142 /* constants the per-call part reads */
typedef struct {
    real p[53]; /* the checked parameter vector, layout NHM_CTRL_P_* */
    real c[142]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_ctrl_hoisted;

int nhm_ctrl_hoist(nhm_ctrl_hoisted *h, const real p[53]);

int nhm_ctrl_eval(
    const nhm_ctrl_hoisted *h,
    const real z[10], const real r[5], const real dhat[4],
    real u[2], real dhat_dot[4], real e[7]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_CTRL_H */
