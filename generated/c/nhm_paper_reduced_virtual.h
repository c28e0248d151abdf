/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design paper_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_PAPER_REDUCED_VIRTUAL_H
#define NHM_PAPER_REDUCED_VIRTUAL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_PAPER_REDUCED_VIRTUAL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[4]: measured state */
#define NHM_PAPER_REDUCED_VIRTUAL_X_SIZE 4
#define NHM_PAPER_REDUCED_VIRTUAL_X_y1  0 /* [m] */
#define NHM_PAPER_REDUCED_VIRTUAL_X_v1  1 /* [m/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_X_p3  2 /* [Pa] */
#define NHM_PAPER_REDUCED_VIRTUAL_X_p1  3 /* [Pa] */

/* r[4]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_PAPER_REDUCED_VIRTUAL_R_SIZE 4
#define NHM_PAPER_REDUCED_VIRTUAL_R_r_d0  0 /* [m] */
#define NHM_PAPER_REDUCED_VIRTUAL_R_r_d1  1 /* [m/s^1] */
#define NHM_PAPER_REDUCED_VIRTUAL_R_r_d2  2 /* [m/s^2] */
#define NHM_PAPER_REDUCED_VIRTUAL_R_r_d3  3 /* [m/s^3] */

/* dhat[2]: adaptive estimates, units of the error rate they bound */
#define NHM_PAPER_REDUCED_VIRTUAL_DHAT_SIZE 2
#define NHM_PAPER_REDUCED_VIRTUAL_DHAT_Dhat1  0 /* [] */
#define NHM_PAPER_REDUCED_VIRTUAL_DHAT_Dhat2  1 /* [] */

/* p[24]: parameters, SI; defaults in the header's initializer */
#define NHM_PAPER_REDUCED_VIRTUAL_P_SIZE 24
#define NHM_PAPER_REDUCED_VIRTUAL_P_k1  0 /* [N/m] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_d1  1 /* [N s/m] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_m1  2 /* [kg] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_A1  3 /* [m^2] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_phi1  4 /* [1] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_y01  5 /* [m] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_rho  6 /* [kg/m^3] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_beta  7 /* [Pa] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_Cd  8 /* [1] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_w   9 /* [m] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_Cd1 10 /* [1] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_Ad1 11 /* [m^2] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_ps 12 /* [Pa] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_D1 13 /* [N s/m] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_C01 14 /* [N] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_c01 15 /* [m^3/(s Pa)] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_L1 16 /* [1/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_L2 17 /* [1/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_L3 18 /* [1/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_q1 19 /* [see Dhat] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_q2 20 /* [see Dhat] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_eps_v 21 /* [m/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_eps_vel 22 /* [m/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_P_eps_p 23 /* [Pa] */

/* xd[4]: virtual controls x_k^d and their total time derivatives along the closed loop */
#define NHM_PAPER_REDUCED_VIRTUAL_XD_SIZE 4
#define NHM_PAPER_REDUCED_VIRTUAL_XD_v1d  0 /* [m/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_XD_v1d_dot  1 /* [m/s/s] */
#define NHM_PAPER_REDUCED_VIRTUAL_XD_p1d  2 /* [Pa] */
#define NHM_PAPER_REDUCED_VIRTUAL_XD_p1d_dot  3 /* [Pa/s] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_PAPER_REDUCED_VIRTUAL_P_SIZE] = NHM_PAPER_REDUCED_VIRTUAL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_PAPER_REDUCED_VIRTUAL_P_DEFAULT \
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
        50.0, /* 14 C01 [N] */ \
        1e-11, /* 15 c01 [m^3/(s Pa)] */ \
        10.0, /* 16 L1 [1/s] */ \
        20.0, /* 17 L2 [1/s] */ \
        20.0, /* 18 L3 [1/s] */ \
        0.5, /* 19 q1 [see Dhat] */ \
        0.5, /* 20 q2 [see Dhat] */ \
        0.001, /* 21 eps_v [m/s] */ \
        0.001, /* 22 eps_vel [m/s] */ \
        1000.0, /* 23 eps_p [Pa] */ \
    }

/* nhm_paper_reduced_virtual: Virtual controls and their analytic derivatives.
 *
 * Source: design paper_reduced.
 * x: in, measured state
 * r: in, reference and its time derivatives r, r', ..., r^(n)
 * dhat: in, adaptive estimates, units of the error rate they bound
 * p: in, parameters, SI; defaults in the header's initializer
 * xd: out, virtual controls x_k^d and their total time derivatives along the closed loop
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     k1 > 0, d1 >= 0, m1 > 0, A1 > 0, phi1 in (0, 1], y01 > 0, rho > 0, beta > 0,
 *     Cd > 0, w > 0, Cd1 > 0, Ad1 > 0, ps > 0, D1 >= 0, C01 >= 0, c01 >= 0, L1 > 0,
 *     L2 > 0, L3 > 0, q1 > 0, q2 > 0, eps_v > 0, eps_vel > 0, eps_p > 0;
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_paper_reduced_virtual(
    const real x[4], const real r[4], const real dhat[2], const real p[24],
    real xd[4]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_paper_reduced_virtual_hoist() checks p once, as nhm_paper_reduced_virtual() does, and computes every subexpression
 * of parameters only into the caller's nhm_paper_reduced_virtual_hoisted; nhm_paper_reduced_virtual_eval() then does the
 * per-call work. Their outputs equal nhm_paper_reduced_virtual()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_paper_reduced_virtual() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_paper_reduced_virtual() returns for the other inputs. */
#define NHM_PAPER_REDUCED_VIRTUAL_HOISTED_SIZE 26 /* constants the per-call part reads */
typedef struct {
    real p[24]; /* the checked parameter vector, layout NHM_PAPER_REDUCED_VIRTUAL_P_* */
    real c[26]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_paper_reduced_virtual_hoisted;

int nhm_paper_reduced_virtual_hoist(nhm_paper_reduced_virtual_hoisted *h, const real p[24]);

int nhm_paper_reduced_virtual_eval(
    const nhm_paper_reduced_virtual_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real xd[4]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_PAPER_REDUCED_VIRTUAL_H */
