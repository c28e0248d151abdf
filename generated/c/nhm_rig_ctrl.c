/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours_rig
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_rig_ctrl: Control law of our full rig design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 2793 operations (sympy count_ops) before cse, 335 after, 218 of them
 * per call of nhm_rig_ctrl_eval (the rest, of parameters only, in nhm_rig_ctrl_hoist).
 * Parameter-only factors grouped before cse: yes (218 operations per call
 * grouped, 220 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_rig_ctrl.h"


int nhm_rig_ctrl(
    const real z[10], const real r[5], const real dhat[4], const real p[39],
    real u[2], real dhat_dot[4], real e[2])
{
    /* z: measured state */
    const real x = z[0]; /* [m] */
    const real y1 = z[2]; /* [m] */
    const real y2 = z[4]; /* [m] */
    const real p3 = z[6]; /* [Pa] */
    const real p4 = z[7]; /* [Pa] */
    const real p1 = z[8]; /* [Pa] */
    const real p2 = z[9]; /* [Pa] */

    /* r: reference and its time derivatives r, r', ..., r^(n) */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real r_d4 = r[4]; /* [m/s^4] */

    /* dhat: adaptive flow biases as piston velocities, signed, projected */
    const real QhatM = dhat[0]; /* [m/s] */
    const real ChatM = dhat[1]; /* [m/s] */
    const real QhatS = dhat[2]; /* [m/s] */
    const real ChatS = dhat[3]; /* [m/s] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real m = p[0]; /* [kg] */
    const real k1 = p[1]; /* [N/m] */
    const real k2 = p[2]; /* [N/m] */
    const real d1 = p[3]; /* [N s/m] */
    const real d2 = p[4]; /* [N s/m] */
    const real A1 = p[5]; /* [m^2] */
    const real A2 = p[6]; /* [m^2] */
    const real phi1 = p[7]; /* [1] */
    const real phi2 = p[8]; /* [1] */
    const real y01 = p[9]; /* [m] */
    const real y02 = p[10]; /* [m] */
    const real rho = p[11]; /* [kg/m^3] */
    const real Cd = p[12]; /* [1] */
    const real w = p[13]; /* [m] */
    const real Cd1 = p[14]; /* [1] */
    const real Ad1 = p[15]; /* [m^2] */
    const real Cd2 = p[16]; /* [1] */
    const real Ad2 = p[17]; /* [m^2] */
    const real ps = p[18]; /* [Pa] */
    const real xv_max = p[19]; /* [m] */
    const real c01 = p[20]; /* [m^3/(s Pa)] */
    const real c02 = p[21]; /* [m^3/(s Pa)] */
    const real LM = p[22]; /* [1/s] */
    const real gQM = p[23]; /* [1/s^2] */
    const real gCM = p[24]; /* [1/s^2] */
    const real sQM = p[25]; /* [1/s] */
    const real QmaxM = p[26]; /* [m/s] */
    const real QlayM = p[27]; /* [m/s] */
    const real LS = p[28]; /* [1/s] */
    const real gQS = p[29]; /* [1/s^2] */
    const real gCS = p[30]; /* [1/s^2] */
    const real sQS = p[31]; /* [1/s] */
    const real QmaxS = p[32]; /* [m/s] */
    const real QlayS = p[33]; /* [m/s] */
    const real dp_reg = p[34]; /* [Pa] */
    const real Fpre = p[35]; /* [N] */
    const real Tm = p[36]; /* [s] */
    const real Tv = p[37]; /* [s] */
    const real Tv2 = p[38]; /* [s^2] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((x + z[1]) + (y1 + z[3])) + ((y2 + z[5]) + (p3 + p4))) + (((p1 + p2) + (r_d0 + r_d1)) +
        ((r_d2 + r_d3) + r_d4))) + ((((QhatM + ChatM) + (QhatS + ChatS)) + ((m + k1) + k2)) + (((d1
        + d2) + (A1 + A2)) + ((phi1 + phi2) + y01)))) + (((((y02 + rho) + (Cd + w)) + ((Cd1 + Ad1) +
        (Cd2 + Ad2))) + (((ps + xv_max) + (c01 + c02)) + ((LM + gQM) + gCM))) + ((((sQM + QmaxM) +
        (QlayM + LS)) + ((gQS + gCS) + sQS)) + (((QmaxS + QlayS) + (dp_reg + Fpre)) + ((Tm + Tv) +
        Tv2)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), nhm_min2(k2, d1)),
        nhm_min2(nhm_min2(d2, A1), nhm_min2(A2, phi1))), nhm_min2(nhm_min2(nhm_min2(phi2, y01),
        nhm_min2(y02, rho)), nhm_min2(nhm_min2(Cd, w), Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, Cd2), nhm_min2(Ad2, ps)), nhm_min2(nhm_min2(xv_max,
        LM), QmaxM)), nhm_min2(nhm_min2(nhm_min2(QlayM, LS), nhm_min2(QmaxS, QlayS)),
        nhm_min2(nhm_min2(dp_reg, y01 - NHM_FABS(y1)), y02 - NHM_FABS(y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(c01, c02)),
        nhm_min2(nhm_min2(gQM, gCM), nhm_min2(sQM, gQS))), nhm_min2(nhm_min2(nhm_min2(gCS, sQS),
        nhm_min2(Tm, Tv)), nhm_min2(nhm_min2(Tv2, nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2))), ps
        - nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2))))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 4) ||
            !nhm_all_finite(p, 39)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
         * plausible-looking numbers or a division by zero; refused before anything is computed */
        if (!(0 < m) || /* m > 0 */
            !(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 < d1) || /* d1 > 0: the rig law moves the mass through the dampers: x' = (... + d1 y1' + d2 y2')/(d1 + d2) */
            !(0 < d2) || /* d2 > 0: the rig law moves the mass through the dampers: x' = (... + d1 y1' + d2 y2')/(d1 + d2) */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < phi2 && phi2 <= 1) || /* phi2 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < y02) || /* y02 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < Cd2) || /* Cd2 > 0 */
            !(0 < Ad2) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 <= c02) || /* c02 >= 0 */
            !(0 < LM) || /* LM > 0 */
            !(0 <= gQM) || /* gQM >= 0 */
            !(0 <= gCM) || /* gCM >= 0 */
            !(0 <= sQM) || /* sQM >= 0 */
            !(0 < QmaxM) || /* QmaxM > 0 */
            !(0 < QlayM) || /* QlayM > 0 */
            !(0 < LS) || /* LS > 0 */
            !(0 <= gQS) || /* gQS >= 0 */
            !(0 <= gCS) || /* gCS >= 0 */
            !(0 <= sQS) || /* sQS >= 0 */
            !(0 < QmaxS) || /* QmaxS > 0 */
            !(0 < QlayS) || /* QlayS > 0 */
            !(0 < dp_reg) || /* dp_reg > 0 */
            !(0 <= Tm) || /* Tm >= 0 */
            !(0 <= Tv) || /* Tv >= 0 */
            !(0 <= Tv2)) { /* Tv2 >= 0 */
            return NHM_ERR_PARAM;
        }
        /* physical domain: outside it the model is not defined */
        if (!(-y01 < y1 && y1 < y01)) { /* piston 1 inside its stroke (|y1| < y01) */
            return NHM_ERR_DOMAIN;
        }
        if (!(-y02 < y2 && y2 < y02)) { /* piston 2 inside its stroke (|y2| < y02) */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3 && p3 <= ps)) { /* pressure p3 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p4 && p4 <= ps)) { /* pressure p4 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1 && p1 <= ps)) { /* pressure p1 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p2 && p2 <= ps)) { /* pressure p2 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_rig_ctrl_hoist computes these once) */
    const real t0 = -xv_max;
    const real t2 = -2*ps;
    const real t3 = (dp_reg*dp_reg);
    const real t4 = (ps*ps) + t3;
    const real t6 = NHM_R(1.4142135623730951);
    const real t7 = NHM_SQRT(1/rho);
    const real t8 = A1*d1;
    const real t9 = A1*d2;
    const real t10 = t8 + t9;
    const real t11 = t10/d1;
    const real t14 = A2*d1;
    const real t15 = A2*d2;
    const real t16 = d2/(t14 + t15);
    const real t17 = t6*t7;
    const real t18 = Cd*t17*w;
    const real t19 = t16*t18;
    const real t20 = 1/A2;
    const real t21 = 1/A1;
    const real t22 = t11*t21;
    const real t23 = c01*t21;
    const real t24 = c02*t20;
    const real t26 = Ad1*Cd1*t17;
    const real t27 = t21*t26;
    const real t31 = Ad2*Cd2*t17;
    const real t32 = t20*t31;
    const real t36 = 3/ps;
    const real t37 = 2*Fpre;
    const real t41 = 1/(d1 + d2);
    const real t42 = k1*t41;
    const real t43 = k2*t41;
    const real t44 = c01*d1/t10;
    const real t45 = c02*t16;
    const real t47 = d1*t26;
    const real t49 = d2*t31;
    const real t55 = 1/QlayM;
    const real t56 = -sQM;
    const real t58 = -QmaxM;
    const real t60 = 1/QlayS;
    const real t61 = -sQS;
    const real t63 = -QmaxS;
    const real t65 = -Fpre*(1/k2 + 1/k1);
    const real t66 = (ps*(1 - phi2) - t20*t37)/(phi2 + 1);
    const real t67 = -(ps*(1 - phi1) - t21*t37)/(phi1 + 1);
    const real t68 = -t36;
    const real t69 = -NHM_R(0.5)*(Tm*Tm);
    const real t70 = (NHM_R(0.16666666666666666))*(Tm*Tm*Tm);
    const real t71 = -NHM_R(0.041666666666666664)*(Tm*Tm*Tm*Tm);
    const real t72 = d2*t36;
    const real t73 = d1*t36;
    const real t74 = -t45;
    const real t75 = -t44;
    const real t76 = t41*(Tv*d1 + Tv*d2 + m);
    const real t77 = t41*(Tv*m + Tv2*d1 + Tv2*d2);
    const real t78 = Tv2*m*t41;
    const real t79 = -LM;
    const real t80 = -t42;
    const real t81 = -t43;
    const real t82 = -t41;
    const real t83 = -t49;
    const real t84 = -t47;
    const real t85 = t18*t20;
    const real t86 = t19*t22;
    const real t87 = -t23;
    const real t88 = -t24;
    const real t89 = -LS;
    const real t90 = -t22;
    const real t91 = -t27;
    const real t92 = -t32;
    const real t93 = (NHM_R(0.5))*t11*t6/(Cd*t7*w);
    const real t94 = gCM*t41;
    const real t95 = -t58;
    const real t96 = -t63;

    /* common subexpressions */
    const real t1 = (p1*p1);
    const real t5 = NHM_SQRT(NHM_SQRT(p1*t2 + t1 + t4));
    const real t12 = (p2*p2);
    const real t13 = NHM_SQRT(NHM_SQRT(p2*t2 + t12 + t4));
    const real t25 = t65 + y1 - y2;
    const real t28 = t1 + t3;
    const real t29 = NHM_SQRT(NHM_SQRT(-2*p1*p3 + (p3*p3) + t28));
    const real t30 = 1/t29;
    const real t33 = t12 + t3;
    const real t34 = NHM_SQRT(NHM_SQRT(-2*p2*p4 + (p4*p4) + t33));
    const real t35 = 1/t34;
    const real t38 = p2 - p4 + t66;
    const real t39 = -p1 + p3 + t67;
    const real t40 = t36*t39 + t38*t68;
    const real t46 = Tm*r_d1 - r_d0 + r_d2*t69 + r_d3*t70 + r_d4*t71 + x;
    const real t48 = 1/(t29*t8 + t29*t9);
    const real t50 = 1/(t14*t34 + t15*t34);
    const real t51 = t38*t72 + t39*t73;
    const real t52 = ChatM*t51*t82 - QhatM + p1*t44 + p1*t47*t48 + p2*t50*t83 + p2*t74 + p3*t48*t84 + p3*t75 + p4*t45 + p4*t49*t50 + r_d1 + r_d2*t76 + r_d3*t77 + r_d4*t78 + t42*x + t43*x + t46*t79 + t80*y1 + t81*y2;
    const real t53 = (-ChatS*t40 - QhatS + p1*t23 + p1*t27*t30 + p2*t24 + p2*t32*t35 + p3*t30*t91 + p3*t87 + p4*t35*t92 + p4*t88 + t25*t89 + t52*t90)/(t13*t85 + t13*t86);
    const real t54 = t93*(t13*t19*t53 + t52)/t5;
    const real t57 = QhatM*t56 + gQM*t46;
    const real t59 = ChatM*t56 + t46*t51*t94;
    const real t62 = QhatS*t61 + gQS*t25;
    const real t64 = ChatS*t61 + gCS*t25*t40;

    /* u: spool positions */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t54) + t5*nhm_fmin(0, t54)/NHM_SQRT(NHM_SQRT(t28))));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, t13*nhm_fmin(0, t53)/NHM_SQRT(NHM_SQRT(t33)) + nhm_fmax(0, t53)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dQhatM = nhm_fmax(0, t57)*nhm_fmin(1, nhm_fmax(0, t55*(-QhatM + t95))) + nhm_fmin(0, t57)*nhm_fmin(1, nhm_fmax(0, t55*(QhatM + QmaxM)));
    const real dChatM = nhm_fmax(0, t59)*nhm_fmin(1, nhm_fmax(0, t55*(-ChatM + t95))) + nhm_fmin(0, t59)*nhm_fmin(1, nhm_fmax(0, t55*(ChatM + QmaxM)));
    const real dQhatS = nhm_fmax(0, t62)*nhm_fmin(1, nhm_fmax(0, t60*(-QhatS + t96))) + nhm_fmin(0, t62)*nhm_fmin(1, nhm_fmax(0, t60*(QhatS + QmaxS)));
    const real dChatS = nhm_fmax(0, t64)*nhm_fmin(1, nhm_fmax(0, t60*(-ChatS + t96))) + nhm_fmin(0, t64)*nhm_fmin(1, nhm_fmax(0, t60*(ChatS + QmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t46;
    const real e5 = t25;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + u2) + (dQhatM + dChatM)) + ((dQhatS + dChatS) + (e1 + e5)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dQhatM) ||
        !isfinite(dChatM) ||
        !isfinite(dQhatS) ||
        !isfinite(dChatS) ||
        !isfinite(e1) ||
        !isfinite(e5))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dQhatM;
    dhat_dot[1] = dChatM;
    dhat_dot[2] = dQhatS;
    dhat_dot[3] = dChatS;
    e[0] = e1;
    e[1] = e5;
    return NHM_OK;
}

int nhm_rig_ctrl_hoist(nhm_rig_ctrl_hoisted *h, const real p[39])
{
    const real m = p[0]; /* [kg] */
    const real k1 = p[1]; /* [N/m] */
    const real k2 = p[2]; /* [N/m] */
    const real d1 = p[3]; /* [N s/m] */
    const real d2 = p[4]; /* [N s/m] */
    const real A1 = p[5]; /* [m^2] */
    const real A2 = p[6]; /* [m^2] */
    const real phi1 = p[7]; /* [1] */
    const real phi2 = p[8]; /* [1] */
    const real y01 = p[9]; /* [m] */
    const real y02 = p[10]; /* [m] */
    const real rho = p[11]; /* [kg/m^3] */
    const real Cd = p[12]; /* [1] */
    const real w = p[13]; /* [m] */
    const real Cd1 = p[14]; /* [1] */
    const real Ad1 = p[15]; /* [m^2] */
    const real Cd2 = p[16]; /* [1] */
    const real Ad2 = p[17]; /* [m^2] */
    const real ps = p[18]; /* [Pa] */
    const real xv_max = p[19]; /* [m] */
    const real c01 = p[20]; /* [m^3/(s Pa)] */
    const real c02 = p[21]; /* [m^3/(s Pa)] */
    const real LM = p[22]; /* [1/s] */
    const real gQM = p[23]; /* [1/s^2] */
    const real gCM = p[24]; /* [1/s^2] */
    const real sQM = p[25]; /* [1/s] */
    const real QmaxM = p[26]; /* [m/s] */
    const real QlayM = p[27]; /* [m/s] */
    const real LS = p[28]; /* [1/s] */
    const real gQS = p[29]; /* [1/s^2] */
    const real gCS = p[30]; /* [1/s^2] */
    const real sQS = p[31]; /* [1/s] */
    const real QmaxS = p[32]; /* [m/s] */
    const real QlayS = p[33]; /* [m/s] */
    const real dp_reg = p[34]; /* [Pa] */
    const real Fpre = p[35]; /* [N] */
    const real Tm = p[36]; /* [s] */
    const real Tv = p[37]; /* [s] */
    const real Tv2 = p[38]; /* [s^2] */
    int i;
    /* the checks of nhm_rig_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = ((((((m + k1) + k2) + (d1 + d2)) + (((A1 + A2) + phi1) + (phi2 + y01))) + ((((y02 + rho) +
        Cd) + (w + Cd1)) + (((Ad1 + Cd2) + Ad2) + (ps + xv_max)))) + (((((c01 + c02) + LM) + (gQM +
        gCM)) + (((sQM + QmaxM) + QlayM) + (LS + gQS))) + ((((gCS + sQS) + QmaxS) + (QlayS +
        dp_reg)) + ((Fpre + Tm) + (Tv + Tv2)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), nhm_min2(k2, d1)),
        nhm_min2(nhm_min2(d2, A1), A2)), nhm_min2(nhm_min2(nhm_min2(phi1, phi2), nhm_min2(y01,
        y02)), nhm_min2(nhm_min2(rho, Cd), w))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(Cd1, Ad1),
        nhm_min2(Cd2, Ad2)), nhm_min2(nhm_min2(ps, xv_max), LM)), nhm_min2(nhm_min2(nhm_min2(QmaxM,
        QlayM), LS), nhm_min2(nhm_min2(QmaxS, QlayS), dp_reg)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(c01, c02)),
        nhm_min2(nhm_min2(gQM, gCM), sQM)), nhm_min2(nhm_min2(nhm_min2(gQS, gCS), sQS),
        nhm_min2(nhm_min2(Tm, Tv), Tv2))))))) {
        if (!nhm_all_finite(p, 39)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < m) || /* m > 0 */
            !(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 < d1) || /* d1 > 0 */
            !(0 < d2) || /* d2 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < phi2 && phi2 <= 1) || /* phi2 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < y02) || /* y02 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < Cd2) || /* Cd2 > 0 */
            !(0 < Ad2) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 <= c02) || /* c02 >= 0 */
            !(0 < LM) || /* LM > 0 */
            !(0 <= gQM) || /* gQM >= 0 */
            !(0 <= gCM) || /* gCM >= 0 */
            !(0 <= sQM) || /* sQM >= 0 */
            !(0 < QmaxM) || /* QmaxM > 0 */
            !(0 < QlayM) || /* QlayM > 0 */
            !(0 < LS) || /* LS > 0 */
            !(0 <= gQS) || /* gQS >= 0 */
            !(0 <= gCS) || /* gCS >= 0 */
            !(0 <= sQS) || /* sQS >= 0 */
            !(0 < QmaxS) || /* QmaxS > 0 */
            !(0 < QlayS) || /* QlayS > 0 */
            !(0 < dp_reg) || /* dp_reg > 0 */
            !(0 <= Tm) || /* Tm >= 0 */
            !(0 <= Tv) || /* Tv >= 0 */
            !(0 <= Tv2)) { /* Tv2 >= 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = -xv_max;
    const real t2 = -2*ps;
    const real t3 = (dp_reg*dp_reg);
    const real t4 = (ps*ps) + t3;
    const real t6 = NHM_R(1.4142135623730951);
    const real t7 = NHM_SQRT(1/rho);
    const real t8 = A1*d1;
    const real t9 = A1*d2;
    const real t10 = t8 + t9;
    const real t11 = t10/d1;
    const real t14 = A2*d1;
    const real t15 = A2*d2;
    const real t16 = d2/(t14 + t15);
    const real t17 = t6*t7;
    const real t18 = Cd*t17*w;
    const real t19 = t16*t18;
    const real t20 = 1/A2;
    const real t21 = 1/A1;
    const real t22 = t11*t21;
    const real t23 = c01*t21;
    const real t24 = c02*t20;
    const real t26 = Ad1*Cd1*t17;
    const real t27 = t21*t26;
    const real t31 = Ad2*Cd2*t17;
    const real t32 = t20*t31;
    const real t36 = 3/ps;
    const real t37 = 2*Fpre;
    const real t41 = 1/(d1 + d2);
    const real t42 = k1*t41;
    const real t43 = k2*t41;
    const real t44 = c01*d1/t10;
    const real t45 = c02*t16;
    const real t47 = d1*t26;
    const real t49 = d2*t31;
    const real t55 = 1/QlayM;
    const real t56 = -sQM;
    const real t58 = -QmaxM;
    const real t60 = 1/QlayS;
    const real t61 = -sQS;
    const real t63 = -QmaxS;
    const real t65 = -Fpre*(1/k2 + 1/k1);
    const real t66 = (ps*(1 - phi2) - t20*t37)/(phi2 + 1);
    const real t67 = -(ps*(1 - phi1) - t21*t37)/(phi1 + 1);
    const real t68 = -t36;
    const real t69 = -NHM_R(0.5)*(Tm*Tm);
    const real t70 = (NHM_R(0.16666666666666666))*(Tm*Tm*Tm);
    const real t71 = -NHM_R(0.041666666666666664)*(Tm*Tm*Tm*Tm);
    const real t72 = d2*t36;
    const real t73 = d1*t36;
    const real t74 = -t45;
    const real t75 = -t44;
    const real t76 = t41*(Tv*d1 + Tv*d2 + m);
    const real t77 = t41*(Tv*m + Tv2*d1 + Tv2*d2);
    const real t78 = Tv2*m*t41;
    const real t79 = -LM;
    const real t80 = -t42;
    const real t81 = -t43;
    const real t82 = -t41;
    const real t83 = -t49;
    const real t84 = -t47;
    const real t85 = t18*t20;
    const real t86 = t19*t22;
    const real t87 = -t23;
    const real t88 = -t24;
    const real t89 = -LS;
    const real t90 = -t22;
    const real t91 = -t27;
    const real t92 = -t32;
    const real t93 = (NHM_R(0.5))*t11*t6/(Cd*t7*w);
    const real t94 = gCM*t41;
    const real t95 = -t58;
    const real t96 = -t63;
    for (i = 0; i < 39; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t2;
    h->c[2] = t3;
    h->c[3] = t4;
    h->c[4] = t8;
    h->c[5] = t9;
    h->c[6] = t14;
    h->c[7] = t15;
    h->c[8] = t19;
    h->c[9] = t23;
    h->c[10] = t24;
    h->c[11] = t27;
    h->c[12] = t32;
    h->c[13] = t36;
    h->c[14] = t42;
    h->c[15] = t43;
    h->c[16] = t44;
    h->c[17] = t45;
    h->c[18] = t47;
    h->c[19] = t49;
    h->c[20] = t55;
    h->c[21] = t56;
    h->c[22] = t60;
    h->c[23] = t61;
    h->c[24] = t65;
    h->c[25] = t66;
    h->c[26] = t67;
    h->c[27] = t68;
    h->c[28] = t69;
    h->c[29] = t70;
    h->c[30] = t71;
    h->c[31] = t72;
    h->c[32] = t73;
    h->c[33] = t74;
    h->c[34] = t75;
    h->c[35] = t76;
    h->c[36] = t77;
    h->c[37] = t78;
    h->c[38] = t79;
    h->c[39] = t80;
    h->c[40] = t81;
    h->c[41] = t82;
    h->c[42] = t83;
    h->c[43] = t84;
    h->c[44] = t85;
    h->c[45] = t86;
    h->c[46] = t87;
    h->c[47] = t88;
    h->c[48] = t89;
    h->c[49] = t90;
    h->c[50] = t91;
    h->c[51] = t92;
    h->c[52] = t93;
    h->c[53] = t94;
    h->c[54] = t95;
    h->c[55] = t96;
    return NHM_OK;
}

int nhm_rig_ctrl_eval(
    const nhm_rig_ctrl_hoisted *h,
    const real z[10], const real r[5], const real dhat[4],
    real u[2], real dhat_dot[4], real e[2])
{
    const real x = z[0]; /* [m] */
    const real y1 = z[2]; /* [m] */
    const real y2 = z[4]; /* [m] */
    const real p3 = z[6]; /* [Pa] */
    const real p4 = z[7]; /* [Pa] */
    const real p1 = z[8]; /* [Pa] */
    const real p2 = z[9]; /* [Pa] */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real r_d4 = r[4]; /* [m/s^4] */
    const real QhatM = dhat[0]; /* [m/s] */
    const real ChatM = dhat[1]; /* [m/s] */
    const real QhatS = dhat[2]; /* [m/s] */
    const real ChatS = dhat[3]; /* [m/s] */
    const real y01 = h->p[9]; /* [m] */
    const real y02 = h->p[10]; /* [m] */
    const real ps = h->p[18]; /* [Pa] */
    /* the checks of nhm_rig_ctrl but those of p (done by nhm_rig_ctrl_hoist), in its order */
    const real nhm_in = (((((x + z[1]) + y1) + (z[3] + y2)) + (((z[5] + p3) + p4) + (p1 + p2))) + ((((r_d0 + r_d1) +
        r_d2) + (r_d3 + r_d4)) + ((QhatM + ChatM) + (QhatS + ChatS))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4),
        nhm_max2(p1, p2))))))) {
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 4)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(-y01 < y1 && y1 < y01)) { /* piston 1 inside its stroke (|y1| < y01) */
            return NHM_ERR_DOMAIN;
        }
        if (!(-y02 < y2 && y2 < y02)) { /* piston 2 inside its stroke (|y2| < y02) */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3 && p3 <= ps)) { /* pressure p3 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p4 && p4 <= ps)) { /* pressure p4 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1 && p1 <= ps)) { /* pressure p1 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p2 && p2 <= ps)) { /* pressure p2 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t1 = (p1*p1);
    const real t2 = h->c[1];
    const real t4 = h->c[3];
    const real t5 = NHM_SQRT(NHM_SQRT(p1*t2 + t1 + t4));
    const real t12 = (p2*p2);
    const real t13 = NHM_SQRT(NHM_SQRT(p2*t2 + t12 + t4));
    const real t65 = h->c[24];
    const real t25 = t65 + y1 - y2;
    const real t3 = h->c[2];
    const real t28 = t1 + t3;
    const real t29 = NHM_SQRT(NHM_SQRT(-2*p1*p3 + (p3*p3) + t28));
    const real t30 = 1/t29;
    const real t33 = t12 + t3;
    const real t34 = NHM_SQRT(NHM_SQRT(-2*p2*p4 + (p4*p4) + t33));
    const real t35 = 1/t34;
    const real t66 = h->c[25];
    const real t38 = p2 - p4 + t66;
    const real t67 = h->c[26];
    const real t39 = -p1 + p3 + t67;
    const real t36 = h->c[13];
    const real t68 = h->c[27];
    const real t40 = t36*t39 + t38*t68;
    const real Tm = h->p[36]; /* [s] */
    const real t69 = h->c[28];
    const real t70 = h->c[29];
    const real t71 = h->c[30];
    const real t46 = Tm*r_d1 - r_d0 + r_d2*t69 + r_d3*t70 + r_d4*t71 + x;
    const real t8 = h->c[4];
    const real t9 = h->c[5];
    const real t48 = 1/(t29*t8 + t29*t9);
    const real t14 = h->c[6];
    const real t15 = h->c[7];
    const real t50 = 1/(t14*t34 + t15*t34);
    const real t72 = h->c[31];
    const real t73 = h->c[32];
    const real t51 = t38*t72 + t39*t73;
    const real t42 = h->c[14];
    const real t43 = h->c[15];
    const real t44 = h->c[16];
    const real t45 = h->c[17];
    const real t47 = h->c[18];
    const real t49 = h->c[19];
    const real t74 = h->c[33];
    const real t75 = h->c[34];
    const real t76 = h->c[35];
    const real t77 = h->c[36];
    const real t78 = h->c[37];
    const real t79 = h->c[38];
    const real t80 = h->c[39];
    const real t81 = h->c[40];
    const real t82 = h->c[41];
    const real t83 = h->c[42];
    const real t84 = h->c[43];
    const real t52 = ChatM*t51*t82 - QhatM + p1*t44 + p1*t47*t48 + p2*t50*t83 + p2*t74 + p3*t48*t84 + p3*t75 + p4*t45 + p4*t49*t50 + r_d1 + r_d2*t76 + r_d3*t77 + r_d4*t78 + t42*x + t43*x + t46*t79 + t80*y1 + t81*y2;
    const real t23 = h->c[9];
    const real t24 = h->c[10];
    const real t27 = h->c[11];
    const real t32 = h->c[12];
    const real t85 = h->c[44];
    const real t86 = h->c[45];
    const real t87 = h->c[46];
    const real t88 = h->c[47];
    const real t89 = h->c[48];
    const real t90 = h->c[49];
    const real t91 = h->c[50];
    const real t92 = h->c[51];
    const real t53 = (-ChatS*t40 - QhatS + p1*t23 + p1*t27*t30 + p2*t24 + p2*t32*t35 + p3*t30*t91 + p3*t87 + p4*t35*t92 + p4*t88 + t25*t89 + t52*t90)/(t13*t85 + t13*t86);
    const real t19 = h->c[8];
    const real t93 = h->c[52];
    const real t54 = t93*(t13*t19*t53 + t52)/t5;
    const real gQM = h->p[23]; /* [1/s^2] */
    const real t56 = h->c[21];
    const real t57 = QhatM*t56 + gQM*t46;
    const real t94 = h->c[53];
    const real t59 = ChatM*t56 + t46*t51*t94;
    const real gQS = h->p[29]; /* [1/s^2] */
    const real t61 = h->c[23];
    const real t62 = QhatS*t61 + gQS*t25;
    const real gCS = h->p[30]; /* [1/s^2] */
    const real t64 = ChatS*t61 + gCS*t25*t40;

    /* u: spool positions */
    const real t0 = h->c[0];
    const real xv_max = h->p[19]; /* [m] */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t54) + t5*nhm_fmin(0, t54)/NHM_SQRT(NHM_SQRT(t28))));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, t13*nhm_fmin(0, t53)/NHM_SQRT(NHM_SQRT(t33)) + nhm_fmax(0, t53)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real QmaxM = h->p[26]; /* [m/s] */
    const real t55 = h->c[20];
    const real t95 = h->c[54];
    const real dQhatM = nhm_fmax(0, t57)*nhm_fmin(1, nhm_fmax(0, t55*(-QhatM + t95))) + nhm_fmin(0, t57)*nhm_fmin(1, nhm_fmax(0, t55*(QhatM + QmaxM)));
    const real dChatM = nhm_fmax(0, t59)*nhm_fmin(1, nhm_fmax(0, t55*(-ChatM + t95))) + nhm_fmin(0, t59)*nhm_fmin(1, nhm_fmax(0, t55*(ChatM + QmaxM)));
    const real QmaxS = h->p[32]; /* [m/s] */
    const real t60 = h->c[22];
    const real t96 = h->c[55];
    const real dQhatS = nhm_fmax(0, t62)*nhm_fmin(1, nhm_fmax(0, t60*(-QhatS + t96))) + nhm_fmin(0, t62)*nhm_fmin(1, nhm_fmax(0, t60*(QhatS + QmaxS)));
    const real dChatS = nhm_fmax(0, t64)*nhm_fmin(1, nhm_fmax(0, t60*(-ChatS + t96))) + nhm_fmin(0, t64)*nhm_fmin(1, nhm_fmax(0, t60*(ChatS + QmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t46;
    const real e5 = t25;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + u2) + (dQhatM + dChatM)) + ((dQhatS + dChatS) + (e1 + e5)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dQhatM) ||
        !isfinite(dChatM) ||
        !isfinite(dQhatS) ||
        !isfinite(dChatS) ||
        !isfinite(e1) ||
        !isfinite(e5))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dQhatM;
    dhat_dot[1] = dChatM;
    dhat_dot[2] = dQhatS;
    dhat_dot[3] = dChatS;
    e[0] = e1;
    e[1] = e5;
    return NHM_OK;
}
