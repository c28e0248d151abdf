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
/* nhm_reduced_virtual: Virtual controls of our design and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 1677 operations (sympy count_ops) before cse, 192 after, 143 of them
 * per call of nhm_reduced_virtual_eval (the rest, of parameters only, in nhm_reduced_virtual_hoist).
 * Parameter-only factors grouped before cse: no (155 operations per call
 * grouped, 143 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_reduced_virtual.h"


int nhm_reduced_virtual(
    const real x[4], const real r[4], const real dhat[2], const real p[31],
    real xd[4])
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

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((y1 + v1) + p3) + ((p1 + r_d0) + r_d1)) + (((r_d2 + r_d3) + Fhat1) + (Dhat1 + k1))) +
        ((((d1 + m1) + A1) + (phi1 + y01)) + (((rho + beta) + Cd) + (w + Cd1)))) + (((((Ad1 + ps) +
        D1) + (xv_max + C01)) + (((c01 + L1) + L2) + (L3 + W2))) + ((((W3 + eps_f) + gF1) + (sF1 +
        Fmax1)) + (((Flay1 + p[27]) + p[28]) + (p[29] + p[30])))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), ps))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(xv_max, L1), L2), nhm_min2(nhm_min2(L3, W2), W3)),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax1), Flay1), nhm_min2(nhm_min2(p[29], p[30]), y01 -
        NHM_FABS(y1))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(nhm_min2(C01, c01), gF1)),
        nhm_min2(nhm_min2(nhm_min2(sF1, p[27]), p[28]), nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3,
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
            !(0 <= p[27]) || /* gD1 >= 0 */
            !(0 <= p[28]) || /* sD1 >= 0 */
            !(0 < p[29]) || /* Dmax1 > 0 */
            !(0 < p[30])) { /* Dlay1 > 0 */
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

    /* of parameters only (nhm_reduced_virtual_hoist computes these once) */
    const real t3 = 1/m1;
    const real t5 = (W2*W2);
    const real t6 = 1/eps_f;
    const real t7 = L1*t6;
    const real t9 = C01*t3;
    const real t10 = D1*t3;
    const real t11 = d1*t3;
    const real t13 = 1/A1;
    const real t14 = m1*t13;
    const real t16 = -xv_max;
    const real t17 = -ps;
    const real t18 = A1*y01;
    const real t22 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t23 = Cd*t22*w;
    const real t32 = beta*c01;
    const real t36 = 1/Flay1;
    const real t44 = -L1;
    const real t45 = -t7;
    const real t46 = k1*t3;
    const real t47 = A1*phi1*t3;
    const real t48 = -t3;
    const real t49 = -L2;
    const real t50 = -t5;
    const real t51 = phi1*t18;
    const real t52 = -phi1;
    const real t53 = -t17;
    const real t54 = Ad1*Cd1*t22;
    const real t55 = -sF1;
    const real t56 = L1*L2 + t5;
    const real t57 = -t13;
    const real t58 = L1 + L2;
    const real t59 = t14*(-L1 - L2 + t10 + t11);
    const real t60 = A1*t3;
    const real t61 = -L3;
    const real t62 = -(W3*W3)*t14;

    /* common subexpressions */
    const real t0 = -r_d0 + y1;
    const real t1 = L1*t0 - r_d1;
    const real t2 = L1*r_d1 + r_d2 + t44*v1;
    const real t4 = t1 + v1;
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(r_d0*t7 + r_d1*t6 + t45*y1);
    const real t12 = p3*t47 + t10*v1 + t11*v1 + t46*y1 + t9*t8.t;
    const real t15 = t14*(Fhat1*t48 + t0*t50 + t12 + t2 + t4*t49);
    const real t19 = A1*y1;
    const real t20 = 1/(t18 + t19);
    const real t21 = beta*t20;
    const real t24 = t21*t23;
    const real t25 = 1/(t19*t52 + t51);
    const real t26 = beta*t25;
    const real t27 = phi1*t26;
    const real t28 = t23*t27;
    const real t29 = NHM_SQRT(p3)*t28;
    const real t30 = t24*NHM_SQRT(-p1 + t53) + t29;
    const real t31 = A1*v1;
    const real t33 = t20*t32;
    const real t34 = t54*nhm_ssqrt(p1 - p3);
    const real t35 = t25*t32;
    const real t37 = Fhat1*t55 + gF1*t4;
    const real t38 = t9*t8.s;
    const real t39 = t38*t7 + t56;
    const real t40 = phi1*(p1*t35 - p3*t35 + t26*t34 + t27*t31) + r_d1*t14*t39 + r_d2*t14*(t38*t6 + t58) + r_d3*t14 + t14*v1*(-t39 + t46) + t57*(nhm_fmax(0, t37)*nhm_fmin(1, nhm_fmax(0, t36*(-Fhat1 + Fmax1))) + nhm_fmin(0, t37)*nhm_fmin(1, nhm_fmax(0, t36*(Fhat1 + Fmax1)))) + t59*(p1*t60 - t12);
    const real t41 = (-Dhat1 + p1*t33 - p3*t33 + t21*t31 + t21*t34 + t4*t62 + t40 + t61*(p1 - t15))/t30;
    const real t42 = t28*NHM_SQRT(-p3 + t53);
    const real t43 = nhm_fmin(xv_max, t30*nhm_fmin(0, t41)/(NHM_SQRT(p1)*t24 + t42) + nhm_fmax(0, t41));

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = -t1;
    const real v1d_dot = t2;
    const real p1d = t15;
    const real p1d_dot = -t29*nhm_fmax(0, nhm_fmax(t16, t43)) + t40 - t42*nhm_fmin(0, nhm_fmax(t16, t43));

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((v1d + v1d_dot) + (p1d + p1d_dot));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(v1d) ||
        !isfinite(v1d_dot) ||
        !isfinite(p1d) ||
        !isfinite(p1d_dot))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xd[0] = v1d;
    xd[1] = v1d_dot;
    xd[2] = p1d;
    xd[3] = p1d_dot;
    return NHM_OK;
}

int nhm_reduced_virtual_hoist(nhm_reduced_virtual_hoisted *h, const real p[31])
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
    int i;
    /* the checks of nhm_reduced_virtual on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + d1) + (m1 + A1)) + ((phi1 + y01) + (rho + beta))) + (((Cd + w) + (Cd1 + Ad1)) +
        ((ps + D1) + (xv_max + C01)))) + ((((c01 + L1) + (L2 + L3)) + ((W2 + W3) + (eps_f + gF1))) +
        (((sF1 + Fmax1) + (Flay1 + p[27])) + ((p[28] + p[29]) + p[30]))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), ps))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(xv_max, L1), L2), nhm_min2(nhm_min2(L3, W2), W3)),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax1), Flay1), nhm_min2(p[29], p[30])))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(C01, c01)),
        nhm_min2(nhm_min2(gF1, sF1), nhm_min2(p[27], p[28]))))))) {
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
            !(0 <= p[27]) || /* gD1 >= 0 */
            !(0 <= p[28]) || /* sD1 >= 0 */
            !(0 < p[29]) || /* Dmax1 > 0 */
            !(0 < p[30])) { /* Dlay1 > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t3 = 1/m1;
    const real t5 = (W2*W2);
    const real t6 = 1/eps_f;
    const real t7 = L1*t6;
    const real t9 = C01*t3;
    const real t10 = D1*t3;
    const real t11 = d1*t3;
    const real t13 = 1/A1;
    const real t14 = m1*t13;
    const real t16 = -xv_max;
    const real t17 = -ps;
    const real t18 = A1*y01;
    const real t22 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t23 = Cd*t22*w;
    const real t32 = beta*c01;
    const real t36 = 1/Flay1;
    const real t44 = -L1;
    const real t45 = -t7;
    const real t46 = k1*t3;
    const real t47 = A1*phi1*t3;
    const real t48 = -t3;
    const real t49 = -L2;
    const real t50 = -t5;
    const real t51 = phi1*t18;
    const real t52 = -phi1;
    const real t53 = -t17;
    const real t54 = Ad1*Cd1*t22;
    const real t55 = -sF1;
    const real t56 = L1*L2 + t5;
    const real t57 = -t13;
    const real t58 = L1 + L2;
    const real t59 = t14*(-L1 - L2 + t10 + t11);
    const real t60 = A1*t3;
    const real t61 = -L3;
    const real t62 = -(W3*W3)*t14;
    for (i = 0; i < 31; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t6;
    h->c[1] = t7;
    h->c[2] = t9;
    h->c[3] = t10;
    h->c[4] = t11;
    h->c[5] = t14;
    h->c[6] = t16;
    h->c[7] = t18;
    h->c[8] = t23;
    h->c[9] = t32;
    h->c[10] = t36;
    h->c[11] = t44;
    h->c[12] = t45;
    h->c[13] = t46;
    h->c[14] = t47;
    h->c[15] = t48;
    h->c[16] = t49;
    h->c[17] = t50;
    h->c[18] = t51;
    h->c[19] = t52;
    h->c[20] = t53;
    h->c[21] = t54;
    h->c[22] = t55;
    h->c[23] = t56;
    h->c[24] = t57;
    h->c[25] = t58;
    h->c[26] = t59;
    h->c[27] = t60;
    h->c[28] = t61;
    h->c[29] = t62;
    return NHM_OK;
}

int nhm_reduced_virtual_eval(
    const nhm_reduced_virtual_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real xd[4])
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
    /* the checks of nhm_reduced_virtual but those of p (done by nhm_reduced_virtual_hoist), in its order */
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
    const real t0 = -r_d0 + y1;
    const real L1 = h->p[17]; /* [1/s] */
    const real t1 = L1*t0 - r_d1;
    const real t44 = h->c[11];
    const real t2 = L1*r_d1 + r_d2 + t44*v1;
    const real t4 = t1 + v1;
    const real t45 = h->c[12];
    const real t6 = h->c[0];
    const real t7 = h->c[1];
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(r_d0*t7 + r_d1*t6 + t45*y1);
    const real t10 = h->c[3];
    const real t11 = h->c[4];
    const real t46 = h->c[13];
    const real t47 = h->c[14];
    const real t9 = h->c[2];
    const real t12 = p3*t47 + t10*v1 + t11*v1 + t46*y1 + t9*t8.t;
    const real t14 = h->c[5];
    const real t48 = h->c[15];
    const real t49 = h->c[16];
    const real t50 = h->c[17];
    const real t15 = t14*(Fhat1*t48 + t0*t50 + t12 + t2 + t4*t49);
    const real A1 = h->p[3]; /* [m^2] */
    const real t19 = A1*y1;
    const real t18 = h->c[7];
    const real t20 = 1/(t18 + t19);
    const real beta = h->p[7]; /* [Pa] */
    const real t21 = beta*t20;
    const real t23 = h->c[8];
    const real t24 = t21*t23;
    const real t51 = h->c[18];
    const real t52 = h->c[19];
    const real t25 = 1/(t19*t52 + t51);
    const real t26 = beta*t25;
    const real phi1 = h->p[4]; /* [1] */
    const real t27 = phi1*t26;
    const real t28 = t23*t27;
    const real t29 = NHM_SQRT(p3)*t28;
    const real t53 = h->c[20];
    const real t30 = t24*NHM_SQRT(-p1 + t53) + t29;
    const real t31 = A1*v1;
    const real t32 = h->c[9];
    const real t33 = t20*t32;
    const real t54 = h->c[21];
    const real t34 = t54*nhm_ssqrt(p1 - p3);
    const real t35 = t25*t32;
    const real gF1 = h->p[23]; /* [N/m] */
    const real t55 = h->c[22];
    const real t37 = Fhat1*t55 + gF1*t4;
    const real t38 = t9*t8.s;
    const real t56 = h->c[23];
    const real t39 = t38*t7 + t56;
    const real Fmax1 = h->p[25]; /* [N] */
    const real t36 = h->c[10];
    const real t57 = h->c[24];
    const real t58 = h->c[25];
    const real t59 = h->c[26];
    const real t60 = h->c[27];
    const real t40 = phi1*(p1*t35 - p3*t35 + t26*t34 + t27*t31) + r_d1*t14*t39 + r_d2*t14*(t38*t6 + t58) + r_d3*t14 + t14*v1*(-t39 + t46) + t57*(nhm_fmax(0, t37)*nhm_fmin(1, nhm_fmax(0, t36*(-Fhat1 + Fmax1))) + nhm_fmin(0, t37)*nhm_fmin(1, nhm_fmax(0, t36*(Fhat1 + Fmax1)))) + t59*(p1*t60 - t12);
    const real t61 = h->c[28];
    const real t62 = h->c[29];
    const real t41 = (-Dhat1 + p1*t33 - p3*t33 + t21*t31 + t21*t34 + t4*t62 + t40 + t61*(p1 - t15))/t30;
    const real t42 = t28*NHM_SQRT(-p3 + t53);
    const real xv_max = h->p[14]; /* [m] */
    const real t43 = nhm_fmin(xv_max, t30*nhm_fmin(0, t41)/(NHM_SQRT(p1)*t24 + t42) + nhm_fmax(0, t41));

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = -t1;
    const real v1d_dot = t2;
    const real p1d = t15;
    const real t16 = h->c[6];
    const real p1d_dot = -t29*nhm_fmax(0, nhm_fmax(t16, t43)) + t40 - t42*nhm_fmin(0, nhm_fmax(t16, t43));

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((v1d + v1d_dot) + (p1d + p1d_dot));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(v1d) ||
        !isfinite(v1d_dot) ||
        !isfinite(p1d) ||
        !isfinite(p1d_dot))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xd[0] = v1d;
    xd[1] = v1d_dot;
    xd[2] = p1d;
    xd[3] = p1d_dot;
    return NHM_OK;
}
