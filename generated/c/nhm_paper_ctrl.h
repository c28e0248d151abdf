/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design paper
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_PAPER_CTRL_H
#define NHM_PAPER_CTRL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_PAPER_CTRL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* z[10]: measured state */
#define NHM_PAPER_CTRL_Z_SIZE 10
#define NHM_PAPER_CTRL_Z_x              0 /* [m] */
#define NHM_PAPER_CTRL_Z_v              1 /* [m/s] */
#define NHM_PAPER_CTRL_Z_y1             2 /* [m] */
#define NHM_PAPER_CTRL_Z_v1             3 /* [m/s] */
#define NHM_PAPER_CTRL_Z_y2             4 /* [m] */
#define NHM_PAPER_CTRL_Z_v2             5 /* [m/s] */
#define NHM_PAPER_CTRL_Z_p3             6 /* [Pa] */
#define NHM_PAPER_CTRL_Z_p4             7 /* [Pa] */
#define NHM_PAPER_CTRL_Z_p1             8 /* [Pa] */
#define NHM_PAPER_CTRL_Z_p2             9 /* [Pa] */

/* r[6]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_PAPER_CTRL_R_SIZE 6
#define NHM_PAPER_CTRL_R_r_d0           0 /* [m] */
#define NHM_PAPER_CTRL_R_r_d1           1 /* [m/s^1] */
#define NHM_PAPER_CTRL_R_r_d2           2 /* [m/s^2] */
#define NHM_PAPER_CTRL_R_r_d3           3 /* [m/s^3] */
#define NHM_PAPER_CTRL_R_r_d4           4 /* [m/s^4] */
#define NHM_PAPER_CTRL_R_r_d5           5 /* [m/s^5] */

/* dhat[6]: adaptive estimates, units of the error rate they bound */
#define NHM_PAPER_CTRL_DHAT_SIZE 6
#define NHM_PAPER_CTRL_DHAT_Dhat1       0 /* [] */
#define NHM_PAPER_CTRL_DHAT_Dhat2       1 /* [] */
#define NHM_PAPER_CTRL_DHAT_Dhat3       2 /* [] */
#define NHM_PAPER_CTRL_DHAT_Dhat4       3 /* [] */
#define NHM_PAPER_CTRL_DHAT_Dhat5       4 /* [] */
#define NHM_PAPER_CTRL_DHAT_Dhat6       5 /* [] */

/* p[46]: parameters, SI; defaults in the header's initializer */
#define NHM_PAPER_CTRL_P_SIZE 46
#define NHM_PAPER_CTRL_P_m              0 /* [kg] */
#define NHM_PAPER_CTRL_P_k1             1 /* [N/m] */
#define NHM_PAPER_CTRL_P_k2             2 /* [N/m] */
#define NHM_PAPER_CTRL_P_d1             3 /* [N s/m] */
#define NHM_PAPER_CTRL_P_d2             4 /* [N s/m] */
#define NHM_PAPER_CTRL_P_m1             5 /* [kg] */
#define NHM_PAPER_CTRL_P_m2             6 /* [kg] */
#define NHM_PAPER_CTRL_P_A1             7 /* [m^2] */
#define NHM_PAPER_CTRL_P_A2             8 /* [m^2] */
#define NHM_PAPER_CTRL_P_phi1           9 /* [1] */
#define NHM_PAPER_CTRL_P_phi2          10 /* [1] */
#define NHM_PAPER_CTRL_P_y01           11 /* [m] */
#define NHM_PAPER_CTRL_P_y02           12 /* [m] */
#define NHM_PAPER_CTRL_P_rho           13 /* [kg/m^3] */
#define NHM_PAPER_CTRL_P_beta          14 /* [Pa] */
#define NHM_PAPER_CTRL_P_Cd            15 /* [1] */
#define NHM_PAPER_CTRL_P_w             16 /* [m] */
#define NHM_PAPER_CTRL_P_Cd1           17 /* [1] */
#define NHM_PAPER_CTRL_P_Ad1           18 /* [m^2] */
#define NHM_PAPER_CTRL_P_Cd2           19 /* [1] */
#define NHM_PAPER_CTRL_P_Ad2           20 /* [m^2] */
#define NHM_PAPER_CTRL_P_ps            21 /* [Pa] */
#define NHM_PAPER_CTRL_P_D1            22 /* [N s/m] */
#define NHM_PAPER_CTRL_P_D2            23 /* [N s/m] */
#define NHM_PAPER_CTRL_P_C01           24 /* [N] */
#define NHM_PAPER_CTRL_P_C02           25 /* [N] */
#define NHM_PAPER_CTRL_P_c01           26 /* [m^3/(s Pa)] */
#define NHM_PAPER_CTRL_P_c02           27 /* [m^3/(s Pa)] */
#define NHM_PAPER_CTRL_P_L1            28 /* [1/s] */
#define NHM_PAPER_CTRL_P_L2            29 /* [1/s] */
#define NHM_PAPER_CTRL_P_L3            30 /* [1/s] */
#define NHM_PAPER_CTRL_P_L4            31 /* [1/s] */
#define NHM_PAPER_CTRL_P_L5            32 /* [1/s] */
#define NHM_PAPER_CTRL_P_L6            33 /* [1/s] */
#define NHM_PAPER_CTRL_P_L7            34 /* [1/s] */
#define NHM_PAPER_CTRL_P_L8            35 /* [1/s] */
#define NHM_PAPER_CTRL_P_L9            36 /* [1/s] */
#define NHM_PAPER_CTRL_P_q1            37 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_q2            38 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_q3            39 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_q4            40 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_q5            41 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_q6            42 /* [see Dhat] */
#define NHM_PAPER_CTRL_P_eps_v         43 /* [m/s] */
#define NHM_PAPER_CTRL_P_eps_vel       44 /* [m/s] */
#define NHM_PAPER_CTRL_P_eps_p         45 /* [Pa] */

/* u[2]: spool positions */
#define NHM_PAPER_CTRL_U_SIZE 2
#define NHM_PAPER_CTRL_U_u1             0 /* [m] */
#define NHM_PAPER_CTRL_U_u2             1 /* [m] */

/* dhat_dot[6]: adaptation laws dDhat/dt */
#define NHM_PAPER_CTRL_DHAT_DOT_SIZE 6
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat1  0 /* [1/s] */
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat2  1 /* [1/s] */
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat3  2 /* [1/s] */
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat4  3 /* [1/s] */
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat5  4 /* [1/s] */
#define NHM_PAPER_CTRL_DHAT_DOT_dDhat6  5 /* [1/s] */

/* e[8]: tracking and virtual-control errors */
#define NHM_PAPER_CTRL_E_SIZE 8
#define NHM_PAPER_CTRL_E_e1             0 /* [m] */
#define NHM_PAPER_CTRL_E_e2             1 /* [m/s] */
#define NHM_PAPER_CTRL_E_e3             2 /* [m] */
#define NHM_PAPER_CTRL_E_e4             3 /* [m/s] */
#define NHM_PAPER_CTRL_E_e9             4 /* [Pa] */
#define NHM_PAPER_CTRL_E_e5             5 /* [m] */
#define NHM_PAPER_CTRL_E_e6             6 /* [m/s] */
#define NHM_PAPER_CTRL_E_e10            7 /* [Pa] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_PAPER_CTRL_P_SIZE] = NHM_PAPER_CTRL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_PAPER_CTRL_P_DEFAULT \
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
        50.0, /* 24 C01 [N] */ \
        50.0, /* 25 C02 [N] */ \
        1e-11, /* 26 c01 [m^3/(s Pa)] */ \
        1e-11, /* 27 c02 [m^3/(s Pa)] */ \
        10.0, /* 28 L1 [1/s] */ \
        20.0, /* 29 L2 [1/s] */ \
        20.0, /* 30 L3 [1/s] */ \
        20.0, /* 31 L4 [1/s] */ \
        20.0, /* 32 L5 [1/s] */ \
        20.0, /* 33 L6 [1/s] */ \
        20.0, /* 34 L7 [1/s] */ \
        20.0, /* 35 L8 [1/s] */ \
        20.0, /* 36 L9 [1/s] */ \
        0.5, /* 37 q1 [see Dhat] */ \
        0.5, /* 38 q2 [see Dhat] */ \
        0.5, /* 39 q3 [see Dhat] */ \
        0.5, /* 40 q4 [see Dhat] */ \
        0.5, /* 41 q5 [see Dhat] */ \
        0.5, /* 42 q6 [see Dhat] */ \
        0.001, /* 43 eps_v [m/s] */ \
        0.001, /* 44 eps_vel [m/s] */ \
        1000.0, /* 45 eps_p [Pa] */ \
    }

/* nhm_paper_ctrl: Control law of the paper design: spool inputs, adaptation and errors.
 *
 * Source: design paper.
 * z: in, measured state
 * r: in, reference and its time derivatives r, r', ..., r^(n)
 * dhat: in, adaptive estimates, units of the error rate they bound
 * p: in, parameters, SI; defaults in the header's initializer
 * u: out, spool positions
 * dhat_dot: out, adaptation laws dDhat/dt
 * e: out, tracking and virtual-control errors
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     m > 0, k1 > 0, k2 > 0, d1 >= 0, d2 >= 0, m1 > 0, m2 > 0, A1 > 0, A2 > 0,
 *     phi1 in (0, 1], phi2 in (0, 1], y01 > 0, y02 > 0, rho > 0, beta > 0, Cd > 0,
 *     w > 0, Cd1 > 0, Ad1 > 0, Cd2 > 0, Ad2 > 0, ps > 0, D1 >= 0, D2 >= 0, C01 >= 0,
 *     C02 >= 0, c01 >= 0, c02 >= 0, L1 > 0, L2 > 0, L3 > 0, L4 > 0, L5 > 0, L6 > 0,
 *     L7 > 0, L8 > 0, L9 > 0, q1 > 0, q2 > 0, q3 > 0, q4 > 0, q5 > 0, q6 > 0,
 *     eps_v > 0, eps_vel > 0, eps_p > 0;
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
int nhm_paper_ctrl(
    const real z[10], const real r[6], const real dhat[6], const real p[46],
    real u[2], real dhat_dot[6], real e[8]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_paper_ctrl_hoist() checks p once, as nhm_paper_ctrl() does, and computes every subexpression
 * of parameters only into the caller's nhm_paper_ctrl_hoisted; nhm_paper_ctrl_eval() then does the
 * per-call work. Their outputs equal nhm_paper_ctrl()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_paper_ctrl() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_paper_ctrl() returns for the other inputs. */
#define NHM_PAPER_CTRL_HOISTED_SIZE    121 /* constants the per-call part reads */
typedef struct {
    real p[46]; /* the checked parameter vector, layout NHM_PAPER_CTRL_P_* */
    real c[121]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_paper_ctrl_hoisted;

int nhm_paper_ctrl_hoist(nhm_paper_ctrl_hoisted *h, const real p[46]);

int nhm_paper_ctrl_eval(
    const nhm_paper_ctrl_hoisted *h,
    const real z[10], const real r[6], const real dhat[6],
    real u[2], real dhat_dot[6], real e[8]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_PAPER_CTRL_H */
