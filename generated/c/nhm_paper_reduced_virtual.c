/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:7cb9a7ea7c3c1021
 *   emitter    nhm_sym/emit/c sha256:6b751a3a1401cd79
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_reduced_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 574 operations (sympy count_ops) before cse, 186 after, 130 of them
 * per call of nhm_paper_reduced_virtual_eval (the rest, of parameters only, in nhm_paper_reduced_virtual_hoist).
 * Parameter-only factors grouped before cse: yes (130 operations per call
 * grouped, 133 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_paper_reduced_virtual.h"


int nhm_paper_reduced_virtual(
    const real x[4], const real r[4], const real dhat[2], const real p[24],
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

    /* dhat: adaptive estimates, units of the error rate they bound */
    const real Dhat1 = dhat[0]; /* [] */
    const real Dhat2 = dhat[1]; /* [] */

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
    const real C01 = p[14]; /* [N] */
    const real c01 = p[15]; /* [m^3/(s Pa)] */
    const real L1 = p[16]; /* [1/s] */
    const real L2 = p[17]; /* [1/s] */
    const real L3 = p[18]; /* [1/s] */
    const real q1 = p[19]; /* [see Dhat] */
    const real eps_v = p[21]; /* [m/s] */
    const real eps_vel = p[22]; /* [m/s] */
    const real eps_p = p[23]; /* [Pa] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((y1 + v1) + p3) + (p1 + r_d0)) + ((r_d1 + r_d2) + (r_d3 + Dhat1))) + (((Dhat2 + k1) +
        (d1 + m1)) + ((A1 + phi1) + (y01 + rho)))) + (((((beta + Cd) + w) + (Cd1 + Ad1)) + ((ps +
        D1) + (C01 + c01))) + (((L1 + L2) + (L3 + q1)) + ((p[20] + eps_v) + (eps_vel + eps_p)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(Cd1, Ad1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, L1), L2), nhm_min2(nhm_min2(L3, q1), p[20])),
        nhm_min2(nhm_min2(nhm_min2(eps_v, eps_vel), eps_p), nhm_min2(y1 - (-y01), y01 - y1)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(C01, c01)),
        nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p1, ps - p1))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 4) ||
            !nhm_all_finite(r, 4) ||
            !nhm_all_finite(dhat, 2) ||
            !nhm_all_finite(p, 24)) {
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
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < q1) || /* q1 > 0 */
            !(0 < p[20]) || /* q2 > 0 */
            !(0 < eps_v) || /* eps_v > 0 */
            !(0 < eps_vel) || /* eps_vel > 0 */
            !(0 < eps_p)) { /* eps_p > 0 */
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

    /* of parameters only (nhm_paper_reduced_virtual_hoist computes these once) */
    const real t0 = -L1;
    const real t1 = t0;
    const real t5 = m1/A1;
    const real t6 = t5;
    const real t7 = 1/m1;
    const real t8 = A1*phi1;
    const real t9 = t7*t8;
    const real t10 = D1*t7;
    const real t11 = d1*t7;
    const real t12 = k1*t7;
    const real t13 = -L2;
    const real t15 = C01*t7;
    const real t16 = 1/eps_v;
    const real t19 = 1/eps_vel;
    const real t24 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t25 = Cd*t24*w;
    const real t28 = beta*c01;
    const real t34 = A1*t7;
    const real t35 = L1*L2 + 1;
    const real t36 = L1*t19;
    const real t38 = -t12;
    const real t40 = A1*y01;
    const real t41 = t8*y01;
    const real t42 = -t8;
    const real t43 = -t28;
    const real t44 = Ad1*Cd1*t24;
    const real t45 = beta*t8;
    const real t46 = -t5;
    const real t47 = L1 + L2;
    const real t48 = -t5/q1;
    const real t49 = -t36;
    const real t50 = -t35 - t38;
    const real t51 = -t19;
    const real t52 = t15*t16;
    const real t53 = t0 + t10 + t11 + t13;
    const real t54 = -t9;
    const real t55 = -t15;
    const real t56 = -t10;
    const real t57 = -t11;
    const real t58 = phi1*t25;
    const real t59 = -t34;
    const real t60 = -L3;
    const real t61 = 1/eps_p;
    const real t62 = A1*beta;
    const real t63 = -t25;

    /* common subexpressions */
    const real t2 = r_d0 - y1;
    const real t3 = -t2;
    const real t4 = L1*r_d1 + r_d2 + t1*v1;
    const real t14 = L1*t3 - r_d1 + v1;
    const nhm_tanh_sech2_pair t17 = nhm_tanh_sech2(t16*v1);
    const real t18 = t17.t;
    const nhm_tanh_sech2_pair t20 = nhm_tanh_sech2(t14*t19);
    const real t21 = t20.t;
    const real t22 = -Dhat1*t21 + p3*t9 + t10*v1 + t11*v1 + t12*y1 + t13*t14 + t15*t18 + t2 + t4;
    const real t23 = 1/(A1*y1 + t40);
    const real t26 = 1/(t41 + t42*y1);
    const real t27 = NHM_SQRT(p3)*t26;
    const real t29 = p1*t28;
    const real t30 = p3*t43;
    const real t31 = t44*nhm_ssqrt(p1 - p3);
    const real t32 = t26*t29 + t26*t30 + t26*t31 + t26*t45*v1;
    const real t33 = p1 + t22*t46;
    const real t37 = Dhat1*t20.s;
    const real t39 = r_d1*t6*(t35 + t36*t37) + r_d2*t6*(t19*t37 + t47) + r_d3*t6 + t14*(t21*t21)*t48 + t6*v1*(t37*t49 + t50) + t6*(t37*t51 + t52*t17.s + t53)*(p1*t34 + p3*t54 + t18*t55 + t38*y1 + t56*v1 + t57*v1);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = r_d1 + t1*t3;
    const real v1d_dot = t4;
    const real p1d = t22*t6;
    const real p1d_dot = phi1*(t27*t63*(-Dhat2*NHM_TANH(t33*t61) + phi1*t32 + t14*t59 + t23*t29 + t23*t30 + t23*t31 + t23*t62*v1 + t33*t60 + t39)/(t23*t25*NHM_SQRT(-p1 + ps) + t27*t58) + t32) + t39;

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

int nhm_paper_reduced_virtual_hoist(nhm_paper_reduced_virtual_hoisted *h, const real p[24])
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
    const real C01 = p[14]; /* [N] */
    const real c01 = p[15]; /* [m^3/(s Pa)] */
    const real L1 = p[16]; /* [1/s] */
    const real L2 = p[17]; /* [1/s] */
    const real L3 = p[18]; /* [1/s] */
    const real q1 = p[19]; /* [see Dhat] */
    const real eps_v = p[21]; /* [m/s] */
    const real eps_vel = p[22]; /* [m/s] */
    const real eps_p = p[23]; /* [Pa] */
    int i;
    /* the checks of nhm_paper_reduced_virtual on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + d1) + m1) + ((A1 + phi1) + y01)) + (((rho + beta) + Cd) + ((w + Cd1) + Ad1))) +
        ((((ps + D1) + C01) + ((c01 + L1) + L2)) + (((L3 + q1) + p[20]) + ((eps_v + eps_vel) +
        eps_p))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(phi1, y01)),
        nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, ps), L1), nhm_min2(L2, L3)),
        nhm_min2(nhm_min2(nhm_min2(q1, p[20]), eps_v), nhm_min2(eps_vel, eps_p)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(C01, c01)))))) {
        if (!nhm_all_finite(p, 24)) {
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
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < q1) || /* q1 > 0 */
            !(0 < p[20]) || /* q2 > 0 */
            !(0 < eps_v) || /* eps_v > 0 */
            !(0 < eps_vel) || /* eps_vel > 0 */
            !(0 < eps_p)) { /* eps_p > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = -L1;
    const real t1 = t0;
    const real t5 = m1/A1;
    const real t6 = t5;
    const real t7 = 1/m1;
    const real t8 = A1*phi1;
    const real t9 = t7*t8;
    const real t10 = D1*t7;
    const real t11 = d1*t7;
    const real t12 = k1*t7;
    const real t13 = -L2;
    const real t15 = C01*t7;
    const real t16 = 1/eps_v;
    const real t19 = 1/eps_vel;
    const real t24 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t25 = Cd*t24*w;
    const real t28 = beta*c01;
    const real t34 = A1*t7;
    const real t35 = L1*L2 + 1;
    const real t36 = L1*t19;
    const real t38 = -t12;
    const real t40 = A1*y01;
    const real t41 = t8*y01;
    const real t42 = -t8;
    const real t43 = -t28;
    const real t44 = Ad1*Cd1*t24;
    const real t45 = beta*t8;
    const real t46 = -t5;
    const real t47 = L1 + L2;
    const real t48 = -t5/q1;
    const real t49 = -t36;
    const real t50 = -t35 - t38;
    const real t51 = -t19;
    const real t52 = t15*t16;
    const real t53 = t0 + t10 + t11 + t13;
    const real t54 = -t9;
    const real t55 = -t15;
    const real t56 = -t10;
    const real t57 = -t11;
    const real t58 = phi1*t25;
    const real t59 = -t34;
    const real t60 = -L3;
    const real t61 = 1/eps_p;
    const real t62 = A1*beta;
    const real t63 = -t25;
    for (i = 0; i < 24; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t6;
    h->c[2] = t9;
    h->c[3] = t10;
    h->c[4] = t11;
    h->c[5] = t12;
    h->c[6] = t13;
    h->c[7] = t15;
    h->c[8] = t16;
    h->c[9] = t19;
    h->c[10] = t25;
    h->c[11] = t28;
    h->c[12] = t34;
    h->c[13] = t35;
    h->c[14] = t36;
    h->c[15] = t38;
    h->c[16] = t40;
    h->c[17] = t41;
    h->c[18] = t42;
    h->c[19] = t43;
    h->c[20] = t44;
    h->c[21] = t45;
    h->c[22] = t46;
    h->c[23] = t47;
    h->c[24] = t48;
    h->c[25] = t49;
    h->c[26] = t50;
    h->c[27] = t51;
    h->c[28] = t52;
    h->c[29] = t53;
    h->c[30] = t54;
    h->c[31] = t55;
    h->c[32] = t56;
    h->c[33] = t57;
    h->c[34] = t58;
    h->c[35] = t59;
    h->c[36] = t60;
    h->c[37] = t61;
    h->c[38] = t62;
    h->c[39] = t63;
    return NHM_OK;
}

int nhm_paper_reduced_virtual_eval(
    const nhm_paper_reduced_virtual_hoisted *h,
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
    const real Dhat1 = dhat[0]; /* [] */
    const real Dhat2 = dhat[1]; /* [] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    /* the checks of nhm_paper_reduced_virtual but those of p (done by nhm_paper_reduced_virtual_hoist), in its order */
    const real nhm_in = ((((y1 + v1) + p3) + (p1 + r_d0)) + (((r_d1 + r_d2) + r_d3) + (Dhat1 + Dhat2)));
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

    /* common subexpressions (each hoisted value read where first used) */
    const real t2 = r_d0 - y1;
    const real t3 = -t2;
    const real L1 = h->p[16]; /* [1/s] */
    const real t1 = h->c[0];
    const real t4 = L1*r_d1 + r_d2 + t1*v1;
    const real t14 = L1*t3 - r_d1 + v1;
    const real t16 = h->c[8];
    const nhm_tanh_sech2_pair t17 = nhm_tanh_sech2(t16*v1);
    const real t18 = t17.t;
    const real t19 = h->c[9];
    const nhm_tanh_sech2_pair t20 = nhm_tanh_sech2(t14*t19);
    const real t21 = t20.t;
    const real t10 = h->c[3];
    const real t11 = h->c[4];
    const real t12 = h->c[5];
    const real t13 = h->c[6];
    const real t15 = h->c[7];
    const real t9 = h->c[2];
    const real t22 = -Dhat1*t21 + p3*t9 + t10*v1 + t11*v1 + t12*y1 + t13*t14 + t15*t18 + t2 + t4;
    const real A1 = h->p[3]; /* [m^2] */
    const real t40 = h->c[16];
    const real t23 = 1/(A1*y1 + t40);
    const real t41 = h->c[17];
    const real t42 = h->c[18];
    const real t26 = 1/(t41 + t42*y1);
    const real t27 = NHM_SQRT(p3)*t26;
    const real t28 = h->c[11];
    const real t29 = p1*t28;
    const real t43 = h->c[19];
    const real t30 = p3*t43;
    const real t44 = h->c[20];
    const real t31 = t44*nhm_ssqrt(p1 - p3);
    const real t45 = h->c[21];
    const real t32 = t26*t29 + t26*t30 + t26*t31 + t26*t45*v1;
    const real t46 = h->c[22];
    const real t33 = p1 + t22*t46;
    const real t37 = Dhat1*t20.s;
    const real t34 = h->c[12];
    const real t35 = h->c[13];
    const real t36 = h->c[14];
    const real t38 = h->c[15];
    const real t47 = h->c[23];
    const real t48 = h->c[24];
    const real t49 = h->c[25];
    const real t50 = h->c[26];
    const real t51 = h->c[27];
    const real t52 = h->c[28];
    const real t53 = h->c[29];
    const real t54 = h->c[30];
    const real t55 = h->c[31];
    const real t56 = h->c[32];
    const real t57 = h->c[33];
    const real t6 = h->c[1];
    const real t39 = r_d1*t6*(t35 + t36*t37) + r_d2*t6*(t19*t37 + t47) + r_d3*t6 + t14*(t21*t21)*t48 + t6*v1*(t37*t49 + t50) + t6*(t37*t51 + t52*t17.s + t53)*(p1*t34 + p3*t54 + t18*t55 + t38*y1 + t56*v1 + t57*v1);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = r_d1 + t1*t3;
    const real v1d_dot = t4;
    const real p1d = t22*t6;
    const real phi1 = h->p[4]; /* [1] */
    const real t25 = h->c[10];
    const real t58 = h->c[34];
    const real t59 = h->c[35];
    const real t60 = h->c[36];
    const real t61 = h->c[37];
    const real t62 = h->c[38];
    const real t63 = h->c[39];
    const real p1d_dot = phi1*(t27*t63*(-Dhat2*NHM_TANH(t33*t61) + phi1*t32 + t14*t59 + t23*t29 + t23*t30 + t23*t31 + t23*t62*v1 + t33*t60 + t39)/(t23*t25*NHM_SQRT(-p1 + ps) + t27*t58) + t32) + t39;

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
