/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_reduced_ctrl: Control law of our reduced design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 882 operations (sympy count_ops) before cse, 204 after, 153 of them
 * per call of nhm_reduced_ctrl_eval (the rest, of parameters only, in nhm_reduced_ctrl_hoist).
 * Parameter-only factors grouped before cse: no (158 operations per call
 * grouped, 153 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_reduced_ctrl.h"


int nhm_reduced_ctrl(
    const real x[4], const real r[4], const real dhat[2], const real p[31],
    real u[1], real dhat_dot[2], real e[3])
{
    /* x: measured state */
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */

    /* r: reference and its time derivatives r, r', ..., r^(n) */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */

    /* dhat: adaptive estimates: friction forces (N) and error-rate biases, signed, projected */
    const real Fhat1 = dhat[0]; /* [N] */
    const real Dhat1 = dhat[1]; /* [Pa/s] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real k1 = p[0]; /* [N/m] */
    const real d1 = p[1]; /* [N s/m] */
    const real m1 = p[2]; /* [kg] */
    const real A1 = p[3]; /* [m^2] */
    const real phi1 = p[4]; /* [1] */
    const real y01 = p[5]; /* [m] */
    const real rho = p[6]; /* [kg/m^3] */
    const real beta = p[7]; /* [Pa] */
    const real Cd = p[8]; /* [1] */
    const real w = p[9]; /* [m] */
    const real Cd1 = p[10]; /* [1] */
    const real Ad1 = p[11]; /* [m^2] */
    const real ps = p[12]; /* [Pa] */
    const real D1 = p[13]; /* [N s/m] */
    const real xv_max = p[14]; /* [m] */
    const real C01 = p[15]; /* [N] */
    const real c01 = p[16]; /* [m^3/(s Pa)] */
    const real L1 = p[17]; /* [1/s] */
    const real L2 = p[18]; /* [1/s] */
    const real L3 = p[19]; /* [1/s] */
    const real W2 = p[20]; /* [rad/s] */
    const real W3 = p[21]; /* [rad/s] */
    const real eps_f = p[22]; /* [m/s] */
    const real gF1 = p[23]; /* [N/m] */
    const real sF1 = p[24]; /* [1/s] */
    const real Fmax1 = p[25]; /* [N] */
    const real Flay1 = p[26]; /* [N] */
    const real gD1 = p[27]; /* [1/s^2] */
    const real sD1 = p[28]; /* [1/s] */
    const real Dmax1 = p[29]; /* [Pa/s] */
    const real Dlay1 = p[30]; /* [Pa/s] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((y1 + v1) + p3) + ((p1 + r_d0) + r_d1)) + (((r_d2 + r_d3) + Fhat1) + (Dhat1 + k1))) +
        ((((d1 + m1) + A1) + (phi1 + y01)) + (((rho + beta) + Cd) + (w + Cd1)))) + (((((Ad1 + ps) +
        D1) + (xv_max + C01)) + (((c01 + L1) + L2) + (L3 + W2))) + ((((W3 + eps_f) + gF1) + (sF1 +
        Fmax1)) + (((Flay1 + gD1) + sD1) + (Dmax1 + Dlay1)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), ps))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(xv_max, L1), L2), nhm_min2(nhm_min2(L3, W2), W3)),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax1), Flay1), nhm_min2(nhm_min2(Dmax1, Dlay1), y01 -
        NHM_FABS(y1))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(nhm_min2(C01, c01), gF1)),
        nhm_min2(nhm_min2(nhm_min2(sF1, gD1), sD1), nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3,
        p1)))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 4) ||
            !nhm_all_finite(r, 4) ||
            !nhm_all_finite(dhat, 2) ||
            !nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
         * plausible-looking numbers or a division by zero; refused before anything is computed */
        if (!(0 < k1) || /* k1 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 < m1) || /* m1 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < beta) || /* beta > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < W2) || /* W2 > 0 */
            !(0 < W3) || /* W3 > 0 */
            !(0 < eps_f) || /* eps_f > 0 */
            !(0 <= gF1) || /* gF1 >= 0 */
            !(0 <= sF1) || /* sF1 >= 0 */
            !(0 < Fmax1) || /* Fmax1 > 0 */
            !(0 < Flay1) || /* Flay1 > 0 */
            !(0 <= gD1) || /* gD1 >= 0 */
            !(0 <= sD1) || /* sD1 >= 0 */
            !(0 < Dmax1) || /* Dmax1 > 0 */
            !(0 < Dlay1)) { /* Dlay1 > 0 */
            return NHM_ERR_PARAM;
        }
        /* physical domain: outside it the model is not defined */
        if (!(-y01 < y1 && y1 < y01)) { /* piston 1 inside its stroke (|y1| < y01) */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3 && p3 <= ps)) { /* pressure p3 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1 && p1 <= ps)) { /* pressure p1 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_reduced_ctrl_hoist computes these once) */
    const real t0 = -ps;
    const real t1 = A1*y01;
    const real t5 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t7 = Cd*w;
    const real t14 = 1/A1;
    const real t15 = m1*t14;
    const real t17 = beta*c01;
    const real t22 = 1/eps_f;
    const real t23 = L1*t22;
    const real t25 = 1/m1;
    const real t26 = C01*t25;
    const real t28 = (W2*W2);
    const real t30 = 1/Flay1;
    const real t34 = D1*t25;
    const real t35 = d1*t25;
    const real t39 = 1/Dlay1;
    const real t41 = phi1*t1;
    const real t42 = -phi1;
    const real t43 = t5*t7;
    const real t44 = -t0;
    const real t45 = Ad1*Cd1;
    const real t46 = -t23;
    const real t47 = L1*L2 + t28;
    const real t48 = -sF1;
    const real t49 = k1*t25;
    const real t50 = A1*phi1*t25;
    const real t51 = -t15;
    const real t52 = -t25;
    const real t53 = -L1;
    const real t54 = -L2;
    const real t55 = -t28;
    const real t56 = -L3;
    const real t57 = -t14;
    const real t58 = L1 + L2;
    const real t59 = t15*(-L1 - L2 + t34 + t35);
    const real t60 = A1*t25;
    const real t61 = -(W3*W3)*t15;
    const real t62 = -sD1;
    const real t63 = -xv_max;

    /* common subexpressions */
    const real t2 = A1*y1;
    const real t3 = 1/(t1 + t2);
    const real t4 = beta*t3;
    const real t6 = t4*t5;
    const real t8 = t6*t7;
    const real t9 = 1/(t2*t42 + t41);
    const real t10 = beta*t9;
    const real t11 = phi1*t10;
    const real t12 = t11*t43;
    const real t13 = NHM_SQRT(p3)*t12 + t8*NHM_SQRT(-p1 + t44);
    const real t16 = A1*v1;
    const real t18 = t17*t3;
    const real t19 = -r_d0 + y1;
    const real t20 = L1*t19 - r_d1 + v1;
    const real t21 = t45*nhm_ssqrt(p1 - p3);
    const nhm_tanh_sech2_pair t24 = nhm_tanh_sech2(r_d0*t23 + r_d1*t22 + t46*y1);
    const real t27 = t26*t24.s;
    const real t29 = t23*t27 + t47;
    const real t31 = Fhat1*t48 + gF1*t20;
    const real t32 = nhm_fmax(0, t31)*nhm_fmin(1, nhm_fmax(0, t30*(-Fhat1 + Fmax1))) + nhm_fmin(0, t31)*nhm_fmin(1, nhm_fmax(0, t30*(Fhat1 + Fmax1)));
    const real t33 = t17*t9;
    const real t36 = p3*t50 + t26*t24.t + t34*v1 + t35*v1 + t49*y1;
    const real t37 = p1 + t51*(Fhat1*t52 + L1*r_d1 + r_d2 + t19*t55 + t20*t54 + t36 + t53*v1);
    const real t38 = (-Dhat1 + p1*t18 - p3*t18 + phi1*(p1*t33 - p3*t33 + t10*t21*t5 + t11*t16) + r_d1*t15*t29 + r_d2*t15*(t22*t27 + t58) + r_d3*t15 + t15*v1*(-t29 + t49) + t16*t4 + t20*t61 + t21*t6 + t32*t57 + t37*t56 + t59*(p1*t60 - t36))/t13;
    const real t40 = Dhat1*t62 + gD1*t37;

    /* u: spool positions */
    const real u1 = nhm_fmax(t63, nhm_fmin(xv_max, t13*nhm_fmin(0, t38)/(NHM_SQRT(p1)*t8 + t12*NHM_SQRT(-p3 + t44)) + nhm_fmax(0, t38)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dFhat1 = t32;
    const real dDhat1 = nhm_fmax(0, t40)*nhm_fmin(1, nhm_fmax(0, t39*(-Dhat1 + Dmax1))) + nhm_fmin(0, t40)*nhm_fmin(1, nhm_fmax(0, t39*(Dhat1 + Dmax1)));

    /* e: tracking and virtual-control errors */
    const real e1 = t19;
    const real e2 = t20;
    const real e3 = t37;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + dFhat1) + dDhat1) + ((e1 + e2) + e3));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dFhat1) ||
        !isfinite(dDhat1) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dFhat1;
    dhat_dot[1] = dDhat1;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    return NHM_OK;
}

int nhm_reduced_ctrl_hoist(nhm_reduced_ctrl_hoisted *h, const real p[31])
{
    const real k1 = p[0]; /* [N/m] */
    const real d1 = p[1]; /* [N s/m] */
    const real m1 = p[2]; /* [kg] */
    const real A1 = p[3]; /* [m^2] */
    const real phi1 = p[4]; /* [1] */
    const real y01 = p[5]; /* [m] */
    const real rho = p[6]; /* [kg/m^3] */
    const real beta = p[7]; /* [Pa] */
    const real Cd = p[8]; /* [1] */
    const real w = p[9]; /* [m] */
    const real Cd1 = p[10]; /* [1] */
    const real Ad1 = p[11]; /* [m^2] */
    const real ps = p[12]; /* [Pa] */
    const real D1 = p[13]; /* [N s/m] */
    const real xv_max = p[14]; /* [m] */
    const real C01 = p[15]; /* [N] */
    const real c01 = p[16]; /* [m^3/(s Pa)] */
    const real L1 = p[17]; /* [1/s] */
    const real L2 = p[18]; /* [1/s] */
    const real L3 = p[19]; /* [1/s] */
    const real W2 = p[20]; /* [rad/s] */
    const real W3 = p[21]; /* [rad/s] */
    const real eps_f = p[22]; /* [m/s] */
    const real gF1 = p[23]; /* [N/m] */
    const real sF1 = p[24]; /* [1/s] */
    const real Fmax1 = p[25]; /* [N] */
    const real Flay1 = p[26]; /* [N] */
    const real gD1 = p[27]; /* [1/s^2] */
    const real sD1 = p[28]; /* [1/s] */
    const real Dmax1 = p[29]; /* [Pa/s] */
    const real Dlay1 = p[30]; /* [Pa/s] */
    int i;
    /* the checks of nhm_reduced_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + d1) + (m1 + A1)) + ((phi1 + y01) + (rho + beta))) + (((Cd + w) + (Cd1 + Ad1)) +
        ((ps + D1) + (xv_max + C01)))) + ((((c01 + L1) + (L2 + L3)) + ((W2 + W3) + (eps_f + gF1))) +
        (((sF1 + Fmax1) + (Flay1 + gD1)) + ((sD1 + Dmax1) + Dlay1))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), ps))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(xv_max, L1), L2), nhm_min2(nhm_min2(L3, W2), W3)),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax1), Flay1), nhm_min2(Dmax1, Dlay1)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(C01, c01)),
        nhm_min2(nhm_min2(gF1, sF1), nhm_min2(gD1, sD1))))))) {
        if (!nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < k1) || /* k1 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 < m1) || /* m1 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < beta) || /* beta > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < W2) || /* W2 > 0 */
            !(0 < W3) || /* W3 > 0 */
            !(0 < eps_f) || /* eps_f > 0 */
            !(0 <= gF1) || /* gF1 >= 0 */
            !(0 <= sF1) || /* sF1 >= 0 */
            !(0 < Fmax1) || /* Fmax1 > 0 */
            !(0 < Flay1) || /* Flay1 > 0 */
            !(0 <= gD1) || /* gD1 >= 0 */
            !(0 <= sD1) || /* sD1 >= 0 */
            !(0 < Dmax1) || /* Dmax1 > 0 */
            !(0 < Dlay1)) { /* Dlay1 > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = -ps;
    const real t1 = A1*y01;
    const real t5 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t7 = Cd*w;
    const real t14 = 1/A1;
    const real t15 = m1*t14;
    const real t17 = beta*c01;
    const real t22 = 1/eps_f;
    const real t23 = L1*t22;
    const real t25 = 1/m1;
    const real t26 = C01*t25;
    const real t28 = (W2*W2);
    const real t30 = 1/Flay1;
    const real t34 = D1*t25;
    const real t35 = d1*t25;
    const real t39 = 1/Dlay1;
    const real t41 = phi1*t1;
    const real t42 = -phi1;
    const real t43 = t5*t7;
    const real t44 = -t0;
    const real t45 = Ad1*Cd1;
    const real t46 = -t23;
    const real t47 = L1*L2 + t28;
    const real t48 = -sF1;
    const real t49 = k1*t25;
    const real t50 = A1*phi1*t25;
    const real t51 = -t15;
    const real t52 = -t25;
    const real t53 = -L1;
    const real t54 = -L2;
    const real t55 = -t28;
    const real t56 = -L3;
    const real t57 = -t14;
    const real t58 = L1 + L2;
    const real t59 = t15*(-L1 - L2 + t34 + t35);
    const real t60 = A1*t25;
    const real t61 = -(W3*W3)*t15;
    const real t62 = -sD1;
    const real t63 = -xv_max;
    for (i = 0; i < 31; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t5;
    h->c[2] = t7;
    h->c[3] = t15;
    h->c[4] = t17;
    h->c[5] = t22;
    h->c[6] = t23;
    h->c[7] = t26;
    h->c[8] = t30;
    h->c[9] = t34;
    h->c[10] = t35;
    h->c[11] = t39;
    h->c[12] = t41;
    h->c[13] = t42;
    h->c[14] = t43;
    h->c[15] = t44;
    h->c[16] = t45;
    h->c[17] = t46;
    h->c[18] = t47;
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
    return NHM_OK;
}

int nhm_reduced_ctrl_eval(
    const nhm_reduced_ctrl_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real u[1], real dhat_dot[2], real e[3])
{
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real Fhat1 = dhat[0]; /* [N] */
    const real Dhat1 = dhat[1]; /* [Pa/s] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    /* the checks of nhm_reduced_ctrl but those of p (done by nhm_reduced_ctrl_hoist), in its order */
    const real nhm_in = ((((y1 + v1) + p3) + (p1 + r_d0)) + (((r_d1 + r_d2) + r_d3) + (Fhat1 + Dhat1)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < y01 - NHM_FABS(y1))
        & (int)(0 <= nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3, p1)))))) {
        if (!nhm_all_finite(x, 4) ||
            !nhm_all_finite(r, 4) ||
            !nhm_all_finite(dhat, 2)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(-y01 < y1 && y1 < y01)) { /* piston 1 inside its stroke (|y1| < y01) */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3 && p3 <= ps)) { /* pressure p3 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1 && p1 <= ps)) { /* pressure p1 in [0, ps] */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real A1 = h->p[3]; /* [m^2] */
    const real t2 = A1*y1;
    const real t1 = h->c[0];
    const real t3 = 1/(t1 + t2);
    const real beta = h->p[7]; /* [Pa] */
    const real t4 = beta*t3;
    const real t5 = h->c[1];
    const real t6 = t4*t5;
    const real t7 = h->c[2];
    const real t8 = t6*t7;
    const real t41 = h->c[12];
    const real t42 = h->c[13];
    const real t9 = 1/(t2*t42 + t41);
    const real t10 = beta*t9;
    const real phi1 = h->p[4]; /* [1] */
    const real t11 = phi1*t10;
    const real t43 = h->c[14];
    const real t12 = t11*t43;
    const real t44 = h->c[15];
    const real t13 = NHM_SQRT(p3)*t12 + t8*NHM_SQRT(-p1 + t44);
    const real t16 = A1*v1;
    const real t17 = h->c[4];
    const real t18 = t17*t3;
    const real t19 = -r_d0 + y1;
    const real L1 = h->p[17]; /* [1/s] */
    const real t20 = L1*t19 - r_d1 + v1;
    const real t45 = h->c[16];
    const real t21 = t45*nhm_ssqrt(p1 - p3);
    const real t22 = h->c[5];
    const real t23 = h->c[6];
    const real t46 = h->c[17];
    const nhm_tanh_sech2_pair t24 = nhm_tanh_sech2(r_d0*t23 + r_d1*t22 + t46*y1);
    const real t26 = h->c[7];
    const real t27 = t26*t24.s;
    const real t47 = h->c[18];
    const real t29 = t23*t27 + t47;
    const real gF1 = h->p[23]; /* [N/m] */
    const real t48 = h->c[19];
    const real t31 = Fhat1*t48 + gF1*t20;
    const real Fmax1 = h->p[25]; /* [N] */
    const real t30 = h->c[8];
    const real t32 = nhm_fmax(0, t31)*nhm_fmin(1, nhm_fmax(0, t30*(-Fhat1 + Fmax1))) + nhm_fmin(0, t31)*nhm_fmin(1, nhm_fmax(0, t30*(Fhat1 + Fmax1)));
    const real t33 = t17*t9;
    const real t34 = h->c[9];
    const real t35 = h->c[10];
    const real t49 = h->c[20];
    const real t50 = h->c[21];
    const real t36 = p3*t50 + t26*t24.t + t34*v1 + t35*v1 + t49*y1;
    const real t51 = h->c[22];
    const real t52 = h->c[23];
    const real t53 = h->c[24];
    const real t54 = h->c[25];
    const real t55 = h->c[26];
    const real t37 = p1 + t51*(Fhat1*t52 + L1*r_d1 + r_d2 + t19*t55 + t20*t54 + t36 + t53*v1);
    const real t15 = h->c[3];
    const real t56 = h->c[27];
    const real t57 = h->c[28];
    const real t58 = h->c[29];
    const real t59 = h->c[30];
    const real t60 = h->c[31];
    const real t61 = h->c[32];
    const real t38 = (-Dhat1 + p1*t18 - p3*t18 + phi1*(p1*t33 - p3*t33 + t10*t21*t5 + t11*t16) + r_d1*t15*t29 + r_d2*t15*(t22*t27 + t58) + r_d3*t15 + t15*v1*(-t29 + t49) + t16*t4 + t20*t61 + t21*t6 + t32*t57 + t37*t56 + t59*(p1*t60 - t36))/t13;
    const real gD1 = h->p[27]; /* [1/s^2] */
    const real t62 = h->c[33];
    const real t40 = Dhat1*t62 + gD1*t37;

    /* u: spool positions */
    const real t63 = h->c[34];
    const real xv_max = h->p[14]; /* [m] */
    const real u1 = nhm_fmax(t63, nhm_fmin(xv_max, t13*nhm_fmin(0, t38)/(NHM_SQRT(p1)*t8 + t12*NHM_SQRT(-p3 + t44)) + nhm_fmax(0, t38)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dFhat1 = t32;
    const real Dmax1 = h->p[29]; /* [Pa/s] */
    const real t39 = h->c[11];
    const real dDhat1 = nhm_fmax(0, t40)*nhm_fmin(1, nhm_fmax(0, t39*(-Dhat1 + Dmax1))) + nhm_fmin(0, t40)*nhm_fmin(1, nhm_fmax(0, t39*(Dhat1 + Dmax1)));

    /* e: tracking and virtual-control errors */
    const real e1 = t19;
    const real e2 = t20;
    const real e3 = t37;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + dFhat1) + dDhat1) + ((e1 + e2) + e3));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dFhat1) ||
        !isfinite(dDhat1) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dFhat1;
    dhat_dot[1] = dDhat1;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    return NHM_OK;
}
