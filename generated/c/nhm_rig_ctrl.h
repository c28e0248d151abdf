/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.h.jinja
 *   source     design ours_rig
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_RIG_CTRL_H
#define NHM_RIG_CTRL_H

#include "nhm_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Argument layouts: NHM_RIG_CTRL_<ARG>_<element> is the element's index in <arg>,
 * the comment its unit (SI). */

/* z[10]: measured state */
#define NHM_RIG_CTRL_Z_SIZE 10
#define NHM_RIG_CTRL_Z_x                0 /* [m] */
#define NHM_RIG_CTRL_Z_v                1 /* [m/s] */
#define NHM_RIG_CTRL_Z_y1               2 /* [m] */
#define NHM_RIG_CTRL_Z_v1               3 /* [m/s] */
#define NHM_RIG_CTRL_Z_y2               4 /* [m] */
#define NHM_RIG_CTRL_Z_v2               5 /* [m/s] */
#define NHM_RIG_CTRL_Z_p3               6 /* [Pa] */
#define NHM_RIG_CTRL_Z_p4               7 /* [Pa] */
#define NHM_RIG_CTRL_Z_p1               8 /* [Pa] */
#define NHM_RIG_CTRL_Z_p2               9 /* [Pa] */

/* r[5]: reference and its time derivatives r, r', ..., r^(n) */
#define NHM_RIG_CTRL_R_SIZE 5
#define NHM_RIG_CTRL_R_r_d0             0 /* [m] */
#define NHM_RIG_CTRL_R_r_d1             1 /* [m/s^1] */
#define NHM_RIG_CTRL_R_r_d2             2 /* [m/s^2] */
#define NHM_RIG_CTRL_R_r_d3             3 /* [m/s^3] */
#define NHM_RIG_CTRL_R_r_d4             4 /* [m/s^4] */

/* dhat[4]: adaptive flow biases as piston velocities, signed, projected */
#define NHM_RIG_CTRL_DHAT_SIZE 4
#define NHM_RIG_CTRL_DHAT_QhatM         0 /* [m/s] */
#define NHM_RIG_CTRL_DHAT_ChatM         1 /* [m/s] */
#define NHM_RIG_CTRL_DHAT_QhatS         2 /* [m/s] */
#define NHM_RIG_CTRL_DHAT_ChatS         3 /* [m/s] */

/* p[39]: parameters, SI; defaults in the header's initializer */
#define NHM_RIG_CTRL_P_SIZE 39
#define NHM_RIG_CTRL_P_m                0 /* [kg] */
#define NHM_RIG_CTRL_P_k1               1 /* [N/m] */
#define NHM_RIG_CTRL_P_k2               2 /* [N/m] */
#define NHM_RIG_CTRL_P_d1               3 /* [N s/m] */
#define NHM_RIG_CTRL_P_d2               4 /* [N s/m] */
#define NHM_RIG_CTRL_P_A1               5 /* [m^2] */
#define NHM_RIG_CTRL_P_A2               6 /* [m^2] */
#define NHM_RIG_CTRL_P_phi1             7 /* [1] */
#define NHM_RIG_CTRL_P_phi2             8 /* [1] */
#define NHM_RIG_CTRL_P_y01              9 /* [m] */
#define NHM_RIG_CTRL_P_y02             10 /* [m] */
#define NHM_RIG_CTRL_P_rho             11 /* [kg/m^3] */
#define NHM_RIG_CTRL_P_Cd              12 /* [1] */
#define NHM_RIG_CTRL_P_w               13 /* [m] */
#define NHM_RIG_CTRL_P_Cd1             14 /* [1] */
#define NHM_RIG_CTRL_P_Ad1             15 /* [m^2] */
#define NHM_RIG_CTRL_P_Cd2             16 /* [1] */
#define NHM_RIG_CTRL_P_Ad2             17 /* [m^2] */
#define NHM_RIG_CTRL_P_ps              18 /* [Pa] */
#define NHM_RIG_CTRL_P_xv_max          19 /* [m] */
#define NHM_RIG_CTRL_P_c01             20 /* [m^3/(s Pa)] */
#define NHM_RIG_CTRL_P_c02             21 /* [m^3/(s Pa)] */
#define NHM_RIG_CTRL_P_LM              22 /* [1/s] */
#define NHM_RIG_CTRL_P_gQM             23 /* [1/s^2] */
#define NHM_RIG_CTRL_P_gCM             24 /* [1/s^2] */
#define NHM_RIG_CTRL_P_sQM             25 /* [1/s] */
#define NHM_RIG_CTRL_P_QmaxM           26 /* [m/s] */
#define NHM_RIG_CTRL_P_QlayM           27 /* [m/s] */
#define NHM_RIG_CTRL_P_LS              28 /* [1/s] */
#define NHM_RIG_CTRL_P_gQS             29 /* [1/s^2] */
#define NHM_RIG_CTRL_P_gCS             30 /* [1/s^2] */
#define NHM_RIG_CTRL_P_sQS             31 /* [1/s] */
#define NHM_RIG_CTRL_P_QmaxS           32 /* [m/s] */
#define NHM_RIG_CTRL_P_QlayS           33 /* [m/s] */
#define NHM_RIG_CTRL_P_dp_reg          34 /* [Pa] */
#define NHM_RIG_CTRL_P_Fpre            35 /* [N] */
#define NHM_RIG_CTRL_P_Tm              36 /* [s] */
#define NHM_RIG_CTRL_P_Tv              37 /* [s] */
#define NHM_RIG_CTRL_P_Tv2             38 /* [s^2] */

/* u[2]: spool positions */
#define NHM_RIG_CTRL_U_SIZE 2
#define NHM_RIG_CTRL_U_u1               0 /* [m] */
#define NHM_RIG_CTRL_U_u2               1 /* [m] */

/* dhat_dot[4]: adaptation laws dDhat/dt */
#define NHM_RIG_CTRL_DHAT_DOT_SIZE 4
#define NHM_RIG_CTRL_DHAT_DOT_dQhatM    0 /* [m/s^2] */
#define NHM_RIG_CTRL_DHAT_DOT_dChatM    1 /* [m/s^2] */
#define NHM_RIG_CTRL_DHAT_DOT_dQhatS    2 /* [m/s^2] */
#define NHM_RIG_CTRL_DHAT_DOT_dChatS    3 /* [m/s^2] */

/* e[2]: tracking and virtual-control errors */
#define NHM_RIG_CTRL_E_SIZE 2
#define NHM_RIG_CTRL_E_e1               0 /* [m] */
#define NHM_RIG_CTRL_E_e5               1 /* [m] */

/* The default parameter vector (SI), for an initializer:
 *     real p[NHM_RIG_CTRL_P_SIZE] = NHM_RIG_CTRL_P_DEFAULT;
 * A macro rather than a static const array: the caller owns (and may tune) its copy,
 * and a header array would be duplicated, and warned about as unused, in every file
 * that includes this one. */
#define NHM_RIG_CTRL_P_DEFAULT \
    { \
        10.0, /* 0 m [kg] */ \
        1000.0, /* 1 k1 [N/m] */ \
        1000.0, /* 2 k2 [N/m] */ \
        1000.0, /* 3 d1 [N s/m] */ \
        1000.0, /* 4 d2 [N s/m] */ \
        0.00145, /* 5 A1 [m^2] */ \
        0.00145, /* 6 A2 [m^2] */ \
        0.5, /* 7 phi1 [1] */ \
        0.5, /* 8 phi2 [1] */ \
        0.1, /* 9 y01 [m] */ \
        0.1, /* 10 y02 [m] */ \
        900.0, /* 11 rho [kg/m^3] */ \
        0.65, /* 12 Cd [1] */ \
        0.007, /* 13 w [m] */ \
        0.65, /* 14 Cd1 [1] */ \
        5e-07, /* 15 Ad1 [m^2] */ \
        0.65, /* 16 Cd2 [1] */ \
        5e-07, /* 17 Ad2 [m^2] */ \
        8000000.0, /* 18 ps [Pa] */ \
        0.001, /* 19 xv_max [m] */ \
        1e-11, /* 20 c01 [m^3/(s Pa)] */ \
        1e-11, /* 21 c02 [m^3/(s Pa)] */ \
        46.672142042058596, /* 22 LM [1/s] */ \
        544.5722106985233, /* 23 gQM [1/s^2] */ \
        0.0, /* 24 gCM [1/s^2] */ \
        0.01, /* 25 sQM [1/s] */ \
        0.05, /* 26 QmaxM [m/s] */ \
        0.005, /* 27 QlayM [m/s] */ \
        46.672142042058596, /* 28 LS [1/s] */ \
        544.5722106985233, /* 29 gQS [1/s^2] */ \
        0.0, /* 30 gCS [1/s^2] */ \
        0.01, /* 31 sQS [1/s] */ \
        0.05, /* 32 QmaxS [m/s] */ \
        0.005, /* 33 QlayS [m/s] */ \
        100000.0, /* 34 dp_reg [Pa] */ \
        47.0, /* 35 Fpre [N] */ \
        0.001, /* 36 Tm [s] */ \
        0.0032852115041081685, /* 37 Tv [s] */ \
        5.475464488082904e-06, /* 38 Tv2 [s^2] */ \
    }

/* nhm_rig_ctrl: Control law of our full rig design: spool inputs (saturated), adaptation, errors.
 *
 * Source: design ours_rig.
 * z: in, measured state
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
 *     m > 0, k1 > 0, k2 > 0, d1 > 0, d2 > 0, A1 > 0, A2 > 0, phi1 in (0, 1],
 *     phi2 in (0, 1], y01 > 0, y02 > 0, rho > 0, Cd > 0, w > 0, Cd1 > 0, Ad1 > 0,
 *     Cd2 > 0, Ad2 > 0, ps > 0, xv_max > 0, c01 >= 0, c02 >= 0, LM > 0, gQM >= 0,
 *     gCM >= 0, sQM >= 0, QmaxM > 0, QlayM > 0, LS > 0, gQS >= 0, gCS >= 0, sQS >= 0,
 *     QmaxS > 0, QlayS > 0, dp_reg > 0, Tm >= 0, Tv >= 0, Tv2 >= 0
 *     (d1 > 0, d2 > 0: the rig law moves the mass through the dampers: x' = (... + d1
 *     y1' + d2 y2')/(d1 + d2));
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
int nhm_rig_ctrl(
    const real z[10], const real r[5], const real dhat[4], const real p[39],
    real u[2], real dhat_dot[4], real e[2]);

/* The same function in two parts, for a caller that keeps p fixed over many calls:
 * nhm_rig_ctrl_hoist() checks p once, as nhm_rig_ctrl() does, and computes every subexpression
 * of parameters only into the caller's nhm_rig_ctrl_hoisted; nhm_rig_ctrl_eval() then does the
 * per-call work. Their outputs equal nhm_rig_ctrl()'s bit for bit (the same expressions in the
 * same order), and so do their statuses: hoist returns NHM_ERR_NONFINITE_INPUT or
 * NHM_ERR_PARAM as nhm_rig_ctrl() would for that p, writing nothing into h; eval, with an h
 * that hoist accepted, returns what nhm_rig_ctrl() returns for the other inputs. */
#define NHM_RIG_CTRL_HOISTED_SIZE      56 /* constants the per-call part reads */
typedef struct {
    real p[39]; /* the checked parameter vector, layout NHM_RIG_CTRL_P_* */
    real c[56]; /* the parameter-only subexpressions (at least one member: C99) */
} nhm_rig_ctrl_hoisted;

int nhm_rig_ctrl_hoist(nhm_rig_ctrl_hoisted *h, const real p[39]);

int nhm_rig_ctrl_eval(
    const nhm_rig_ctrl_hoisted *h,
    const real z[10], const real r[5], const real dhat[4],
    real u[2], real dhat_dot[4], real e[2]);

#ifdef __cplusplus
}
#endif

#endif /* NHM_RIG_CTRL_H */
