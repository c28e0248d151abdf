/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours_rig
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:1aa4e6a4285eb388
 *   emitter    nhm_sym/emit/c sha256:95090b18d8389ada
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_rig_ctrl: Control law of our full rig design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 1949 operations (sympy count_ops) before cse, 221 after, 151 of them
 * per call of nhm_rig_ctrl_eval (the rest, of parameters only, in nhm_rig_ctrl_hoist). */

#include "nhm_rig_ctrl.h"


int nhm_rig_ctrl(
    const real z[10], const real r[5], const real dhat[2], const real p[31],
    real u[2], real dhat_dot[2], real e[2])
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

    /* dhat: adaptive flow biases as piston velocities, signed, projected */
    const real QhatM = dhat[0]; /* [m/s] */
    const real QhatS = dhat[1]; /* [m/s] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real k1 = p[0]; /* [N/m] */
    const real k2 = p[1]; /* [N/m] */
    const real d1 = p[2]; /* [N s/m] */
    const real d2 = p[3]; /* [N s/m] */
    const real A1 = p[4]; /* [m^2] */
    const real A2 = p[5]; /* [m^2] */
    const real y01 = p[6]; /* [m] */
    const real y02 = p[7]; /* [m] */
    const real rho = p[8]; /* [kg/m^3] */
    const real Cd = p[9]; /* [1] */
    const real w = p[10]; /* [m] */
    const real Cd1 = p[11]; /* [1] */
    const real Ad1 = p[12]; /* [m^2] */
    const real Cd2 = p[13]; /* [1] */
    const real Ad2 = p[14]; /* [m^2] */
    const real ps = p[15]; /* [Pa] */
    const real xv_max = p[16]; /* [m] */
    const real c01 = p[17]; /* [m^3/(s Pa)] */
    const real c02 = p[18]; /* [m^3/(s Pa)] */
    const real LM = p[19]; /* [1/s] */
    const real gQM = p[20]; /* [1/s^2] */
    const real sQM = p[21]; /* [1/s] */
    const real QmaxM = p[22]; /* [m/s] */
    const real QlayM = p[23]; /* [m/s] */
    const real LS = p[24]; /* [1/s] */
    const real gQS = p[25]; /* [1/s^2] */
    const real sQS = p[26]; /* [1/s] */
    const real QmaxS = p[27]; /* [m/s] */
    const real QlayS = p[28]; /* [m/s] */
    const real dp_reg = p[29]; /* [Pa] */
    const real Fpre = p[30]; /* [N] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((x + z[1]) + y1) + ((z[3] + y2) + z[5])) + (((p3 + p4) + p1) + ((p2 + r_d0) + r_d1))) +
        ((((r[2] + r[3]) + r[4]) + ((QhatM + QhatS) + k1)) + (((k2 + d1) + d2) + ((A1 + A2) +
        y01)))) + (((((y02 + rho) + Cd) + ((w + Cd1) + Ad1)) + (((Cd2 + Ad2) + ps) + ((xv_max + c01)
        + c02))) + ((((LM + gQM) + sQM) + ((QmaxM + QlayM) + LS)) + (((gQS + sQS) + QmaxS) + ((QlayS
        + dp_reg) + Fpre)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, k2), A1), nhm_min2(nhm_min2(A2, y01),
        y02)), nhm_min2(nhm_min2(nhm_min2(rho, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), Cd2))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad2, ps), xv_max), nhm_min2(nhm_min2(QmaxM, QlayM),
        QmaxS)), nhm_min2(nhm_min2(nhm_min2(QlayS, y1 - (-y01)), y01 - y1), nhm_min2(y2 - (-y02),
        y02 - y2)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), nhm_min2(c01, c02)), nhm_min2(nhm_min2(gQM,
        sQM), nhm_min2(gQS, sQS))), nhm_min2(nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p4, ps - p4)),
        nhm_min2(nhm_min2(p1, ps - p1), nhm_min2(p2, ps - p2)))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 2) ||
            !nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
         * plausible-looking numbers or a division by zero; refused before anything is computed */
        if (!(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 <= d2) || /* d2 >= 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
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
            !(0 <= gQM) || /* gQM >= 0 */
            !(0 <= sQM) || /* sQM >= 0 */
            !(0 < QmaxM) || /* QmaxM > 0 */
            !(0 < QlayM) || /* QlayM > 0 */
            !(0 <= gQS) || /* gQS >= 0 */
            !(0 <= sQS) || /* sQS >= 0 */
            !(0 < QmaxS) || /* QmaxS > 0 */
            !(0 < QlayS)) { /* QlayS > 0 */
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
    const real t1 = -ps;
    const real t3 = NHM_R(1.4142135623730951);
    const real t4 = NHM_SQRT(1/rho);
    const real t5 = A1*d1;
    const real t6 = A1*d2;
    const real t7 = t5 + t6;
    const real t8 = t7/d1;
    const real t10 = A2*d1;
    const real t11 = A2*d2;
    const real t12 = d2/(t10 + t11);
    const real t13 = t3*t4;
    const real t14 = Cd*t13*w;
    const real t15 = t12*t14;
    const real t16 = 1/A2;
    const real t17 = 1/A1;
    const real t18 = t17*t8;
    const real t19 = c01*t17;
    const real t20 = c02*t16;
    const real t22 = Ad1*Cd1*t13;
    const real t23 = t17*t22;
    const real t24 = (dp_reg*dp_reg);
    const real t27 = Ad2*Cd2*t13;
    const real t28 = t16*t27;
    const real t31 = 1/(d1 + d2);
    const real t32 = k1*t31;
    const real t33 = k2*t31;
    const real t35 = c01*d1/t7;
    const real t36 = c02*t12;
    const real t37 = d1*t22;
    const real t39 = d2*t27;
    const real t44 = 1/QlayM;
    const real t46 = 1/QlayS;
    const real t48 = -t1;
    const real t49 = -Fpre*(1/k2 + 1/k1);
    const real t50 = -t36;
    const real t51 = -t35;
    const real t52 = -LM;
    const real t53 = -t32;
    const real t54 = -t33;
    const real t55 = -t39;
    const real t56 = -t37;
    const real t57 = t14*t16;
    const real t58 = t15*t18;
    const real t59 = -t19;
    const real t60 = -t20;
    const real t61 = -LS;
    const real t62 = -t18;
    const real t63 = -t23;
    const real t64 = -t28;
    const real t65 = (NHM_R(0.5))*t3*t8/(Cd*t4*w);
    const real t66 = -sQM;
    const real t67 = -sQS;

    /* common subexpressions */
    const real t2 = NHM_SQRT(-p1 + t48);
    const real t9 = NHM_SQRT(-p2 + t48);
    const real t21 = t49 + y1 - y2;
    const real t25 = NHM_POW((p1*p1) - 2*p1*p3 + (p3*p3) + t24, NHM_R(0.25));
    const real t26 = 1/t25;
    const real t29 = NHM_POW((p2*p2) - 2*p2*p4 + (p4*p4) + t24, NHM_R(0.25));
    const real t30 = 1/t29;
    const real t34 = -r_d0 + x;
    const real t38 = 1/(t25*t5 + t25*t6);
    const real t40 = 1/(t10*t29 + t11*t29);
    const real t41 = -QhatM + p1*t35 + p1*t37*t38 + p2*t40*t55 + p2*t50 + p3*t38*t56 + p3*t51 + p4*t36 + p4*t39*t40 + r_d1 + t32*x + t33*x + t34*t52 + t53*y1 + t54*y2;
    const real t42 = (-QhatS + p1*t19 + p1*t23*t26 + p2*t20 + p2*t28*t30 + p3*t26*t63 + p3*t59 + p4*t30*t64 + p4*t60 + t21*t61 + t41*t62)/(t57*t9 + t58*t9);
    const real t43 = t65*(t15*t42*t9 + t41)/t2;
    const real t45 = QhatM*t66 + gQM*t34;
    const real t47 = QhatS*t67 + gQS*t21;

    /* u: spool positions */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t43) + t2*nhm_fmin(0, t43)/NHM_SQRT(p1)));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t42) + t9*nhm_fmin(0, t42)/NHM_SQRT(p2)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dQhatM = nhm_fmax(0, t45)*nhm_fmin(1, nhm_fmax(0, t44*(-QhatM + QmaxM))) + nhm_fmin(0, t45)*nhm_fmin(1, nhm_fmax(0, t44*(QhatM + QmaxM)));
    const real dQhatS = nhm_fmax(0, t47)*nhm_fmin(1, nhm_fmax(0, t46*(-QhatS + QmaxS))) + nhm_fmin(0, t47)*nhm_fmin(1, nhm_fmax(0, t46*(QhatS + QmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t34;
    const real e5 = t21;

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + u2) + dQhatM) + ((dQhatS + e1) + e5));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dQhatM) ||
        !isfinite(dQhatS) ||
        !isfinite(e1) ||
        !isfinite(e5))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dQhatM;
    dhat_dot[1] = dQhatS;
    e[0] = e1;
    e[1] = e5;
    return NHM_OK;
}

int nhm_rig_ctrl_hoist(nhm_rig_ctrl_hoisted *h, const real p[31])
{
    const real k1 = p[0]; /* [N/m] */
    const real k2 = p[1]; /* [N/m] */
    const real d1 = p[2]; /* [N s/m] */
    const real d2 = p[3]; /* [N s/m] */
    const real A1 = p[4]; /* [m^2] */
    const real A2 = p[5]; /* [m^2] */
    const real y01 = p[6]; /* [m] */
    const real y02 = p[7]; /* [m] */
    const real rho = p[8]; /* [kg/m^3] */
    const real Cd = p[9]; /* [1] */
    const real w = p[10]; /* [m] */
    const real Cd1 = p[11]; /* [1] */
    const real Ad1 = p[12]; /* [m^2] */
    const real Cd2 = p[13]; /* [1] */
    const real Ad2 = p[14]; /* [m^2] */
    const real ps = p[15]; /* [Pa] */
    const real xv_max = p[16]; /* [m] */
    const real c01 = p[17]; /* [m^3/(s Pa)] */
    const real c02 = p[18]; /* [m^3/(s Pa)] */
    const real LM = p[19]; /* [1/s] */
    const real gQM = p[20]; /* [1/s^2] */
    const real sQM = p[21]; /* [1/s] */
    const real QmaxM = p[22]; /* [m/s] */
    const real QlayM = p[23]; /* [m/s] */
    const real LS = p[24]; /* [1/s] */
    const real gQS = p[25]; /* [1/s^2] */
    const real sQS = p[26]; /* [1/s] */
    const real QmaxS = p[27]; /* [m/s] */
    const real QlayS = p[28]; /* [m/s] */
    const real dp_reg = p[29]; /* [Pa] */
    const real Fpre = p[30]; /* [N] */
    int i;
    /* the checks of nhm_rig_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + k2) + (d1 + d2)) + ((A1 + A2) + (y01 + y02))) + (((rho + Cd) + (w + Cd1)) + ((Ad1
        + Cd2) + (Ad2 + ps)))) + ((((xv_max + c01) + (c02 + LM)) + ((gQM + sQM) + (QmaxM + QlayM)))
        + (((LS + gQS) + (sQS + QmaxS)) + ((QlayS + dp_reg) + Fpre))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, k2), A1), nhm_min2(A2, y01)),
        nhm_min2(nhm_min2(nhm_min2(y02, rho), Cd), nhm_min2(w, Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, Cd2), Ad2), nhm_min2(ps, xv_max)),
        nhm_min2(nhm_min2(QmaxM, QlayM), nhm_min2(QmaxS, QlayS)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, d2), nhm_min2(c01, c02)), nhm_min2(nhm_min2(gQM, sQM),
        nhm_min2(gQS, sQS))))))) {
        if (!nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 <= d2) || /* d2 >= 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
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
            !(0 <= gQM) || /* gQM >= 0 */
            !(0 <= sQM) || /* sQM >= 0 */
            !(0 < QmaxM) || /* QmaxM > 0 */
            !(0 < QlayM) || /* QlayM > 0 */
            !(0 <= gQS) || /* gQS >= 0 */
            !(0 <= sQS) || /* sQS >= 0 */
            !(0 < QmaxS) || /* QmaxS > 0 */
            !(0 < QlayS)) { /* QlayS > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = -xv_max;
    const real t1 = -ps;
    const real t3 = NHM_R(1.4142135623730951);
    const real t4 = NHM_SQRT(1/rho);
    const real t5 = A1*d1;
    const real t6 = A1*d2;
    const real t7 = t5 + t6;
    const real t8 = t7/d1;
    const real t10 = A2*d1;
    const real t11 = A2*d2;
    const real t12 = d2/(t10 + t11);
    const real t13 = t3*t4;
    const real t14 = Cd*t13*w;
    const real t15 = t12*t14;
    const real t16 = 1/A2;
    const real t17 = 1/A1;
    const real t18 = t17*t8;
    const real t19 = c01*t17;
    const real t20 = c02*t16;
    const real t22 = Ad1*Cd1*t13;
    const real t23 = t17*t22;
    const real t24 = (dp_reg*dp_reg);
    const real t27 = Ad2*Cd2*t13;
    const real t28 = t16*t27;
    const real t31 = 1/(d1 + d2);
    const real t32 = k1*t31;
    const real t33 = k2*t31;
    const real t35 = c01*d1/t7;
    const real t36 = c02*t12;
    const real t37 = d1*t22;
    const real t39 = d2*t27;
    const real t44 = 1/QlayM;
    const real t46 = 1/QlayS;
    const real t48 = -t1;
    const real t49 = -Fpre*(1/k2 + 1/k1);
    const real t50 = -t36;
    const real t51 = -t35;
    const real t52 = -LM;
    const real t53 = -t32;
    const real t54 = -t33;
    const real t55 = -t39;
    const real t56 = -t37;
    const real t57 = t14*t16;
    const real t58 = t15*t18;
    const real t59 = -t19;
    const real t60 = -t20;
    const real t61 = -LS;
    const real t62 = -t18;
    const real t63 = -t23;
    const real t64 = -t28;
    const real t65 = (NHM_R(0.5))*t3*t8/(Cd*t4*w);
    const real t66 = -sQM;
    const real t67 = -sQS;
    for (i = 0; i < 31; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t5;
    h->c[2] = t6;
    h->c[3] = t10;
    h->c[4] = t11;
    h->c[5] = t15;
    h->c[6] = t19;
    h->c[7] = t20;
    h->c[8] = t23;
    h->c[9] = t24;
    h->c[10] = t28;
    h->c[11] = t32;
    h->c[12] = t33;
    h->c[13] = t35;
    h->c[14] = t36;
    h->c[15] = t37;
    h->c[16] = t39;
    h->c[17] = t44;
    h->c[18] = t46;
    h->c[19] = t48;
    h->c[20] = t49;
    h->c[21] = t50;
    h->c[22] = t51;
    h->c[23] = t52;
    h->c[24] = t53;
    h->c[25] = t54;
    h->c[26] = t55;
    h->c[27] = t56;
    h->c[28] = t57;
    h->c[29] = t58;
    h->c[30] = t59;
    h->c[31] = t60;
    h->c[32] = t61;
    h->c[33] = t62;
    h->c[34] = t63;
    h->c[35] = t64;
    h->c[36] = t65;
    h->c[37] = t66;
    h->c[38] = t67;
    return NHM_OK;
}

int nhm_rig_ctrl_eval(
    const nhm_rig_ctrl_hoisted *h,
    const real z[10], const real r[5], const real dhat[2],
    real u[2], real dhat_dot[2], real e[2])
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
    const real QhatM = dhat[0]; /* [m/s] */
    const real QhatS = dhat[1]; /* [m/s] */
    const real y01 = h->p[6]; /* [m] */
    const real y02 = h->p[7]; /* [m] */
    const real ps = h->p[15]; /* [Pa] */
    const real xv_max = h->p[16]; /* [m] */
    const real gQM = h->p[20]; /* [1/s^2] */
    const real QmaxM = h->p[22]; /* [m/s] */
    const real gQS = h->p[25]; /* [1/s^2] */
    const real QmaxS = h->p[27]; /* [m/s] */
    const real t0 = h->c[0];
    const real t5 = h->c[1];
    const real t6 = h->c[2];
    const real t10 = h->c[3];
    const real t11 = h->c[4];
    const real t15 = h->c[5];
    const real t19 = h->c[6];
    const real t20 = h->c[7];
    const real t23 = h->c[8];
    const real t24 = h->c[9];
    const real t28 = h->c[10];
    const real t32 = h->c[11];
    const real t33 = h->c[12];
    const real t35 = h->c[13];
    const real t36 = h->c[14];
    const real t37 = h->c[15];
    const real t39 = h->c[16];
    const real t44 = h->c[17];
    const real t46 = h->c[18];
    const real t48 = h->c[19];
    const real t49 = h->c[20];
    const real t50 = h->c[21];
    const real t51 = h->c[22];
    const real t52 = h->c[23];
    const real t53 = h->c[24];
    const real t54 = h->c[25];
    const real t55 = h->c[26];
    const real t56 = h->c[27];
    const real t57 = h->c[28];
    const real t58 = h->c[29];
    const real t59 = h->c[30];
    const real t60 = h->c[31];
    const real t61 = h->c[32];
    const real t62 = h->c[33];
    const real t63 = h->c[34];
    const real t64 = h->c[35];
    const real t65 = h->c[36];
    const real t66 = h->c[37];
    const real t67 = h->c[38];
    /* the checks of nhm_rig_ctrl but those of p (done by nhm_rig_ctrl_hoist), in its order */
    const real nhm_in = (((((x + z[1]) + y1) + (z[3] + y2)) + ((z[5] + p3) + (p4 + p1))) + (((p2 + r_d0) + (r_d1 +
        r[2])) + ((r[3] + r[4]) + (QhatM + QhatS))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(y1 - (-y01), y01 - y1), nhm_min2(y2 - (-y02), y02 - y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p4, ps - p4)), nhm_min2(nhm_min2(p1, ps -
        p1), nhm_min2(p2, ps - p2))))))) {
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 2)) {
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

    /* common subexpressions */
    const real t2 = NHM_SQRT(-p1 + t48);
    const real t9 = NHM_SQRT(-p2 + t48);
    const real t21 = t49 + y1 - y2;
    const real t25 = NHM_POW((p1*p1) - 2*p1*p3 + (p3*p3) + t24, NHM_R(0.25));
    const real t26 = 1/t25;
    const real t29 = NHM_POW((p2*p2) - 2*p2*p4 + (p4*p4) + t24, NHM_R(0.25));
    const real t30 = 1/t29;
    const real t34 = -r_d0 + x;
    const real t38 = 1/(t25*t5 + t25*t6);
    const real t40 = 1/(t10*t29 + t11*t29);
    const real t41 = -QhatM + p1*t35 + p1*t37*t38 + p2*t40*t55 + p2*t50 + p3*t38*t56 + p3*t51 + p4*t36 + p4*t39*t40 + r_d1 + t32*x + t33*x + t34*t52 + t53*y1 + t54*y2;
    const real t42 = (-QhatS + p1*t19 + p1*t23*t26 + p2*t20 + p2*t28*t30 + p3*t26*t63 + p3*t59 + p4*t30*t64 + p4*t60 + t21*t61 + t41*t62)/(t57*t9 + t58*t9);
    const real t43 = t65*(t15*t42*t9 + t41)/t2;
    const real t45 = QhatM*t66 + gQM*t34;
    const real t47 = QhatS*t67 + gQS*t21;

    /* u: spool positions */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t43) + t2*nhm_fmin(0, t43)/NHM_SQRT(p1)));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, nhm_fmax(0, t42) + t9*nhm_fmin(0, t42)/NHM_SQRT(p2)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dQhatM = nhm_fmax(0, t45)*nhm_fmin(1, nhm_fmax(0, t44*(-QhatM + QmaxM))) + nhm_fmin(0, t45)*nhm_fmin(1, nhm_fmax(0, t44*(QhatM + QmaxM)));
    const real dQhatS = nhm_fmax(0, t47)*nhm_fmin(1, nhm_fmax(0, t46*(-QhatS + QmaxS))) + nhm_fmin(0, t47)*nhm_fmin(1, nhm_fmax(0, t46*(QhatS + QmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t34;
    const real e5 = t21;

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + u2) + dQhatM) + ((dQhatS + e1) + e5));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dQhatM) ||
        !isfinite(dQhatS) ||
        !isfinite(e1) ||
        !isfinite(e5))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dQhatM;
    dhat_dot[1] = dQhatS;
    e[0] = e1;
    e[1] = e5;
    return NHM_OK;
}
