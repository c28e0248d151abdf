/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:1aa4e6a4285eb388
 *   emitter    nhm_sym/emit/c sha256:83c70e96967fec9d
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_reduced_virtual: Virtual controls of our design and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 1677 operations (sympy count_ops) before cse, 221 after, 155 of them
 * per call of nhm_reduced_virtual_eval (the rest, of parameters only, in nhm_reduced_virtual_hoist). */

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
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), nhm_min2(A1, phi1)),
        nhm_min2(nhm_min2(y01, rho), beta)), nhm_min2(nhm_min2(nhm_min2(Cd, w), Cd1),
        nhm_min2(nhm_min2(Ad1, ps), xv_max))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(L1, L2), L3),
        nhm_min2(nhm_min2(W2, W3), eps_f)), nhm_min2(nhm_min2(nhm_min2(Fmax1, Flay1), p[29]),
        nhm_min2(nhm_min2(p[30], y1 - (-y01)), y01 - y1)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), nhm_min2(D1, C01)),
        nhm_min2(nhm_min2(c01, gF1), sF1)), nhm_min2(nhm_min2(nhm_min2(p[27], p[28]), p3),
        nhm_min2(nhm_min2(ps - p3, p1), ps - p1))))))) {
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
    const real t0 = -L1;
    const real t1 = t0;
    const real t4 = 1/A1;
    const real t5 = m1*t4;
    const real t6 = t5;
    const real t7 = 1/m1;
    const real t8 = A1*phi1;
    const real t9 = t7*t8;
    const real t10 = D1*t7;
    const real t11 = d1*t7;
    const real t12 = k1*t7;
    const real t13 = (W2*W2);
    const real t14 = -L2;
    const real t16 = C01*t7;
    const real t17 = 1/eps_f;
    const real t18 = L1*t17;
    const real t23 = -xv_max;
    const real t24 = -ps;
    const real t26 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t27 = Cd*t26*w;
    const real t30 = phi1*t27;
    const real t33 = beta*c01;
    const real t37 = 1/Flay1;
    const real t39 = -t12;
    const real t40 = L1*L2 + t13;
    const real t41 = t16*t18;
    const real t48 = -t18;
    const real t49 = -t7;
    const real t50 = -t13;
    const real t51 = A1*y01;
    const real t52 = t8*y01;
    const real t53 = -t8;
    const real t54 = -t24;
    const real t55 = -t33;
    const real t56 = Ad1*Cd1*t26;
    const real t57 = -sF1;
    const real t58 = beta*t8;
    const real t59 = -t4;
    const real t60 = A1*t7;
    const real t61 = -t9;
    const real t62 = -t16;
    const real t63 = -t10;
    const real t64 = -t11;
    const real t65 = t5*(t0 + t10 + t11 + t14);
    const real t66 = t16*t17;
    const real t67 = L1 + L2;
    const real t68 = -t41;
    const real t69 = -t39 - t40;
    const real t70 = -(W3*W3)*t5;
    const real t71 = -t5;
    const real t72 = -L3;
    const real t73 = A1*beta;
    const real t74 = -t30;

    /* common subexpressions */
    const real t2 = -r_d0 + y1;
    const real t3 = L1*r_d1 + r_d2 + t1*v1;
    const real t15 = L1*t2 - r_d1 + v1;
    const nhm_tanh_sech2_pair t19 = nhm_tanh_sech2(r_d0*t18 + r_d1*t17 + t48*y1);
    const real t20 = t19.t;
    const real t21 = Fhat1*t49 + p3*t9 + t10*v1 + t11*v1 + t12*y1 + t14*t15 + t16*t20 + t2*t50 + t3;
    const real t22 = NHM_SQRT(p3);
    const real t25 = 1/(A1*y1 + t51);
    const real t28 = t25*t27;
    const real t29 = 1/(t52 + t53*y1);
    const real t31 = t29*t30;
    const real t32 = t22*t31 + t28*NHM_SQRT(-p1 + t54);
    const real t34 = p1*t33;
    const real t35 = p3*t55;
    const real t36 = t56*nhm_ssqrt(p1 - p3);
    const real t38 = Fhat1*t57 + gF1*t15;
    const real t42 = t19.s;
    const real t43 = phi1*(t29*t34 + t29*t35 + t29*t36 + t29*t58*v1) + r_d1*t6*(t40 + t41*t42) + r_d2*t6*(t42*t66 + t67) + r_d3*t6 + t59*(nhm_fmax(0, t38)*nhm_fmin(1, nhm_fmax(0, t37*(-Fhat1 + Fmax1))) + nhm_fmin(0, t38)*nhm_fmin(1, nhm_fmax(0, t37*(Fhat1 + Fmax1)))) + t6*v1*(t42*t68 + t69) + t65*(p1*t60 + p3*t61 + t20*t62 + t39*y1 + t63*v1 + t64*v1);
    const real t44 = (-Dhat1 + t15*t70 + t25*t34 + t25*t35 + t25*t36 + t25*t73*v1 + t43 + t72*(p1 + t21*t71))/t32;
    const real t45 = NHM_SQRT(-p3 + t54);
    const real t46 = nhm_fmin(xv_max, t32*nhm_fmin(0, t44)/(NHM_SQRT(p1)*t28 + t31*t45) + nhm_fmax(0, t44));
    const real t47 = t29*t74;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = r_d1 + t1*t2;
    const real v1d_dot = t3;
    const real p1d = t21*t6;
    const real p1d_dot = t22*t47*nhm_fmax(0, nhm_fmax(t23, t46)) + t43 + t45*t47*nhm_fmin(0, nhm_fmax(t23, t46));

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
    const real t0 = -L1;
    const real t1 = t0;
    const real t4 = 1/A1;
    const real t5 = m1*t4;
    const real t6 = t5;
    const real t7 = 1/m1;
    const real t8 = A1*phi1;
    const real t9 = t7*t8;
    const real t10 = D1*t7;
    const real t11 = d1*t7;
    const real t12 = k1*t7;
    const real t13 = (W2*W2);
    const real t14 = -L2;
    const real t16 = C01*t7;
    const real t17 = 1/eps_f;
    const real t18 = L1*t17;
    const real t23 = -xv_max;
    const real t24 = -ps;
    const real t26 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t27 = Cd*t26*w;
    const real t30 = phi1*t27;
    const real t33 = beta*c01;
    const real t37 = 1/Flay1;
    const real t39 = -t12;
    const real t40 = L1*L2 + t13;
    const real t41 = t16*t18;
    const real t48 = -t18;
    const real t49 = -t7;
    const real t50 = -t13;
    const real t51 = A1*y01;
    const real t52 = t8*y01;
    const real t53 = -t8;
    const real t54 = -t24;
    const real t55 = -t33;
    const real t56 = Ad1*Cd1*t26;
    const real t57 = -sF1;
    const real t58 = beta*t8;
    const real t59 = -t4;
    const real t60 = A1*t7;
    const real t61 = -t9;
    const real t62 = -t16;
    const real t63 = -t10;
    const real t64 = -t11;
    const real t65 = t5*(t0 + t10 + t11 + t14);
    const real t66 = t16*t17;
    const real t67 = L1 + L2;
    const real t68 = -t41;
    const real t69 = -t39 - t40;
    const real t70 = -(W3*W3)*t5;
    const real t71 = -t5;
    const real t72 = -L3;
    const real t73 = A1*beta;
    const real t74 = -t30;
    for (i = 0; i < 31; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t6;
    h->c[2] = t9;
    h->c[3] = t10;
    h->c[4] = t11;
    h->c[5] = t12;
    h->c[6] = t14;
    h->c[7] = t16;
    h->c[8] = t17;
    h->c[9] = t18;
    h->c[10] = t23;
    h->c[11] = t27;
    h->c[12] = t30;
    h->c[13] = t33;
    h->c[14] = t37;
    h->c[15] = t39;
    h->c[16] = t40;
    h->c[17] = t41;
    h->c[18] = t48;
    h->c[19] = t49;
    h->c[20] = t50;
    h->c[21] = t51;
    h->c[22] = t52;
    h->c[23] = t53;
    h->c[24] = t54;
    h->c[25] = t55;
    h->c[26] = t56;
    h->c[27] = t57;
    h->c[28] = t58;
    h->c[29] = t59;
    h->c[30] = t60;
    h->c[31] = t61;
    h->c[32] = t62;
    h->c[33] = t63;
    h->c[34] = t64;
    h->c[35] = t65;
    h->c[36] = t66;
    h->c[37] = t67;
    h->c[38] = t68;
    h->c[39] = t69;
    h->c[40] = t70;
    h->c[41] = t71;
    h->c[42] = t72;
    h->c[43] = t73;
    h->c[44] = t74;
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
    const real A1 = h->p[3]; /* [m^2] */
    const real phi1 = h->p[4]; /* [1] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    const real xv_max = h->p[14]; /* [m] */
    const real L1 = h->p[17]; /* [1/s] */
    const real gF1 = h->p[23]; /* [N/m] */
    const real Fmax1 = h->p[25]; /* [N] */
    const real t1 = h->c[0];
    const real t6 = h->c[1];
    const real t9 = h->c[2];
    const real t10 = h->c[3];
    const real t11 = h->c[4];
    const real t12 = h->c[5];
    const real t14 = h->c[6];
    const real t16 = h->c[7];
    const real t17 = h->c[8];
    const real t18 = h->c[9];
    const real t23 = h->c[10];
    const real t27 = h->c[11];
    const real t30 = h->c[12];
    const real t33 = h->c[13];
    const real t37 = h->c[14];
    const real t39 = h->c[15];
    const real t40 = h->c[16];
    const real t41 = h->c[17];
    const real t48 = h->c[18];
    const real t49 = h->c[19];
    const real t50 = h->c[20];
    const real t51 = h->c[21];
    const real t52 = h->c[22];
    const real t53 = h->c[23];
    const real t54 = h->c[24];
    const real t55 = h->c[25];
    const real t56 = h->c[26];
    const real t57 = h->c[27];
    const real t58 = h->c[28];
    const real t59 = h->c[29];
    const real t60 = h->c[30];
    const real t61 = h->c[31];
    const real t62 = h->c[32];
    const real t63 = h->c[33];
    const real t64 = h->c[34];
    const real t65 = h->c[35];
    const real t66 = h->c[36];
    const real t67 = h->c[37];
    const real t68 = h->c[38];
    const real t69 = h->c[39];
    const real t70 = h->c[40];
    const real t71 = h->c[41];
    const real t72 = h->c[42];
    const real t73 = h->c[43];
    const real t74 = h->c[44];
    /* the checks of nhm_reduced_virtual but those of p (done by nhm_reduced_virtual_hoist), in its order */
    const real nhm_in = ((((y1 + v1) + p3) + (p1 + r_d0)) + (((r_d1 + r_d2) + r_d3) + (Fhat1 + Dhat1)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y1 - (-y01), y01 - y1))
        & (int)(0 <= nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p1, ps - p1)))))) {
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

    /* common subexpressions */
    const real t2 = -r_d0 + y1;
    const real t3 = L1*r_d1 + r_d2 + t1*v1;
    const real t15 = L1*t2 - r_d1 + v1;
    const nhm_tanh_sech2_pair t19 = nhm_tanh_sech2(r_d0*t18 + r_d1*t17 + t48*y1);
    const real t20 = t19.t;
    const real t21 = Fhat1*t49 + p3*t9 + t10*v1 + t11*v1 + t12*y1 + t14*t15 + t16*t20 + t2*t50 + t3;
    const real t22 = NHM_SQRT(p3);
    const real t25 = 1/(A1*y1 + t51);
    const real t28 = t25*t27;
    const real t29 = 1/(t52 + t53*y1);
    const real t31 = t29*t30;
    const real t32 = t22*t31 + t28*NHM_SQRT(-p1 + t54);
    const real t34 = p1*t33;
    const real t35 = p3*t55;
    const real t36 = t56*nhm_ssqrt(p1 - p3);
    const real t38 = Fhat1*t57 + gF1*t15;
    const real t42 = t19.s;
    const real t43 = phi1*(t29*t34 + t29*t35 + t29*t36 + t29*t58*v1) + r_d1*t6*(t40 + t41*t42) + r_d2*t6*(t42*t66 + t67) + r_d3*t6 + t59*(nhm_fmax(0, t38)*nhm_fmin(1, nhm_fmax(0, t37*(-Fhat1 + Fmax1))) + nhm_fmin(0, t38)*nhm_fmin(1, nhm_fmax(0, t37*(Fhat1 + Fmax1)))) + t6*v1*(t42*t68 + t69) + t65*(p1*t60 + p3*t61 + t20*t62 + t39*y1 + t63*v1 + t64*v1);
    const real t44 = (-Dhat1 + t15*t70 + t25*t34 + t25*t35 + t25*t36 + t25*t73*v1 + t43 + t72*(p1 + t21*t71))/t32;
    const real t45 = NHM_SQRT(-p3 + t54);
    const real t46 = nhm_fmin(xv_max, t32*nhm_fmin(0, t44)/(NHM_SQRT(p1)*t28 + t31*t45) + nhm_fmax(0, t44));
    const real t47 = t29*t74;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = r_d1 + t1*t2;
    const real v1d_dot = t3;
    const real p1d = t21*t6;
    const real p1d_dot = t22*t47*nhm_fmax(0, nhm_fmax(t23, t46)) + t43 + t45*t47*nhm_fmin(0, nhm_fmax(t23, t46));

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
