/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design ours_rig_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_RIG_REDUCED_CTRL_H
#define NHM_RIG_REDUCED_CTRL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_RIG_REDUCED_CTRL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* x[4]: measured state */
#define NHM_RIG_REDUCED_CTRL_X_SIZE 4
#define NHM_RIG_REDUCED_CTRL_X_y1       0 /* [m] */
#define NHM_RIG_REDUCED_CTRL_X_v1       1 /* [m/s] */
#define NHM_RIG_REDUCED_CTRL_X_p3       2 /* [Pa] */
#define NHM_RIG_REDUCED_CTRL_X_p1       3 /* [Pa] */

/* r[4]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_RIG_REDUCED_CTRL_R_SIZE 4
#define NHM_RIG_REDUCED_CTRL_R_r_d0     0 /* [m] */
#define NHM_RIG_REDUCED_CTRL_R_r_d1     1 /* [m/s^1] */
#define NHM_RIG_REDUCED_CTRL_R_r_d2     2 /* [m/s^2] */
#define NHM_RIG_REDUCED_CTRL_R_r_d3     3 /* [m/s^3] */

/* dhat[2]: adaptive flow biases as piston velocities, signed, projected */
#define NHM_RIG_REDUCED_CTRL_DHAT_SIZE 2
#define NHM_RIG_REDUCED_CTRL_DHAT_Qhat1  0 /* [m/s] */
#define NHM_RIG_REDUCED_CTRL_DHAT_Chat1  1 /* [m/s] */

/* p[24]: parameters, SI; defaults in the header's initializer */
#define NHM_RIG_REDUCED_CTRL_P_SIZE 24
#define NHM_RIG_REDUCED_CTRL_P_A1       0 /* [m^2] */
#define NHM_RIG_REDUCED_CTRL_P_phi1     1 /* [1] */
#define NHM_RIG_REDUCED_CTRL_P_y01      2 /* [m] */
#define NHM_RIG_REDUCED_CTRL_P_rho      3 /* [kg/m^3] */
#define NHM_RIG_REDUCED_CTRL_P_Cd       4 /* [1] */
#define NHM_RIG_REDUCED_CTRL_P_w        5 /* [m] */
#define NHM_RIG_REDUCED_CTRL_P_Cd1      6 /* [1] */
#define NHM_RIG_REDUCED_CTRL_P_Ad1      7 /* [m^2] */
#define NHM_RIG_REDUCED_CTRL_P_ps       8 /* [Pa] */
#define NHM_RIG_REDUCED_CTRL_P_xv_max   9 /* [m] */
#define NHM_RIG_REDUCED_CTRL_P_c01     10 /* [m^3/(s Pa)] */
#define NHM_RIG_REDUCED_CTRL_P_L1      11 /* [1/s] */
#define NHM_RIG_REDUCED_CTRL_P_gQ1     12 /* [1/s^2] */
#define NHM_RIG_REDUCED_CTRL_P_gC1     13 /* [1/s^2] */
#define NHM_RIG_REDUCED_CTRL_P_sQ1     14 /* [1/s] */
#define NHM_RIG_REDUCED_CTRL_P_Qmax1   15 /* [m/s] */
#define NHM_RIG_REDUCED_CTRL_P_Qlay1   16 /* [m/s] */
#define NHM_RIG_REDUCED_CTRL_P_dp_reg  17 /* [Pa] */
#define NHM_RIG_REDUCED_CTRL_P_Tm      18 /* [s] */
#define NHM_RIG_REDUCED_CTRL_P_Tv      19 /* [s] */
#define NHM_RIG_REDUCED_CTRL_P_Tv2     20 /* [s^2] */
#define NHM_RIG_REDUCED_CTRL_P_p_guard 21 /* [Pa] */
#define NHM_RIG_REDUCED_CTRL_P_v_guard 22 /* [m/s] */
#define NHM_RIG_REDUCED_CTRL_P_u_guard 23 /* [m] */

/* u[1]: spool positions */
#define NHM_RIG_REDUCED_CTRL_U_SIZE 1
#define NHM_RIG_REDUCED_CTRL_U_u1       0 /* [m] */

/* dhat_dot[2]: adaptation laws dDhat/dt */
#define NHM_RIG_REDUCED_CTRL_DHAT_DOT_SIZE 2
#define NHM_RIG_REDUCED_CTRL_DHAT_DOT_dQhat1  0 /* [m/s^2] */
#define NHM_RIG_REDUCED_CTRL_DHAT_DOT_dChat1  1 /* [m/s^2] */

/* e[1]: tracking and virtual-control errors */
#define NHM_RIG_REDUCED_CTRL_E_SIZE 1
#define NHM_RIG_REDUCED_CTRL_E_e1       0 /* [m] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_RIG_REDUCED_CTRL_P_SIZE] = NHM_RIG_REDUCED_CTRL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_RIG_REDUCED_CTRL_P_DEFAULT \
    { \
        0.00145, /* 0 A1 [m^2] */ \
        0.5, /* 1 phi1 [1] */ \
        0.1, /* 2 y01 [m] */ \
        900.0, /* 3 rho [kg/m^3] */ \
        0.65, /* 4 Cd [1] */ \
        0.007, /* 5 w [m] */ \
        0.65, /* 6 Cd1 [1] */ \
        5e-07, /* 7 Ad1 [m^2] */ \
        8000000.0, /* 8 ps [Pa] */ \
        0.001, /* 9 xv_max [m] */ \
        1e-11, /* 10 c01 [m^3/(s Pa)] */ \
        46.672142042058596, /* 11 L1 [1/s] */ \
        544.5722106985233, /* 12 gQ1 [1/s^2] */ \
        0.0, /* 13 gC1 [1/s^2] */ \
        0.01, /* 14 sQ1 [1/s] */ \
        0.05, /* 15 Qmax1 [m/s] */ \
        0.005, /* 16 Qlay1 [m/s] */ \
        100000.0, /* 17 dp_reg [Pa] */ \
        0.001, /* 18 Tm [s] */ \
        0.0032852115041081685, /* 19 Tv [s] */ \
        5.475464488082904e-06, /* 20 Tv2 [s^2] */ \
        500000.0, /* 21 p_guard [Pa] */ \
        0.007, /* 22 v_guard [m/s] */ \
        4.5e-05, /* 23 u_guard [m] */ \
    }

/* nhm_rig_reduced_ctrl: Control law of our reduced rig design: spool inputs (saturated), adaptation, errors.
 *
 * Source: design ours_rig_reduced.
 * x: in, measured state
 * r: in, reference and its time derivatives r, r', ..., r^(n)
 * dhat: in, adaptive flow biases as piston velocities, signed, projected
 * p: in, parameters, SI; defaults in the header's initializer
 * u: out, spool positions
 * dhat_dot: out, adaptation laws dDhat/dt
 * e: out, tracking and virtual-control errors
 *
 * Returns NHM_OK (0) and writes every output, or, writing none:
 * NHM_ERR_NONFINITE_INPUT if any input element is NaN or +-Inf;
 * NHM_ERR_PARAM if a parameter is non-physical, checked before anything else is:
 *     A1 > 0, phi1 in (0, 1], y01 > 0, rho > 0, Cd > 0, w > 0, Cd1 > 0, Ad1 > 0,
 *     ps > 0, xv_max > 0, c01 >= 0, L1 > 0, gQ1 >= 0, gC1 >= 0, sQ1 >= 0, Qmax1 > 0,
 *     Qlay1 > 0, dp_reg > 0, Tm >= 0, Tv >= 0, Tv2 >= 0, p_guard > 0, v_guard > 0,
 *     u_guard > 0;
 * NHM_ERR_DOMAIN if a state is outside the physical domain:
 *     piston 1 inside its stroke (|y1| < y01);
 *     pressure p3 in [0, ps];
 *     pressure p1 in [0, ps];
 * NHM_ERR_NONFINITE_OUTPUT if an output is not finite (an overflow).
 * The first check that fails, in this order, sets the status.
 * Reentrant: no heap, no global or static state. */
int nhm_rig_reduced_ctrl(
    const real x[4], const real r[4], const real dhat[2], const real p[24],
    real u[1], real dhat_dot[2], real e[1]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_rig_reduced_ctrl_hoist() checks p once, as nhm_rig_reduced_ctrl() does, and computes every subexpression
 * of parameters only into the caller's nhm_rig_reduced_ctrl_hoisted; nhm_rig_reduced_ctrl_eval() then does the
 * per-call work. Their outputs equal nhm_rig_reduced_ctrl()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_rig_reduced_ctrl() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_rig_reduced_ctrl() returns for the other inputs. */
#define NHM_RIG_REDUCED_CTRL_HOISTED_SIZE 25 /* constants the per-call part reads */
typedef struct {
    real p[24]; /* the checked parameter vector, layout NHM_RIG_REDUCED_CTRL_P_* */
    real c[25]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_rig_reduced_ctrl_hoisted;

int nhm_rig_reduced_ctrl_hoist(nhm_rig_reduced_ctrl_hoisted *h, const real p[24]);

int nhm_rig_reduced_ctrl_eval(
    const nhm_rig_reduced_ctrl_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real u[1], real dhat_dot[2], real e[1]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_RIG_REDUCED_CTRL_H */
