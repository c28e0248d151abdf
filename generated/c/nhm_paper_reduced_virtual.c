/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_reduced_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 574 operations (sympy count_ops) before cse, 158 after, 121 of them
 * per call of nhm_paper_reduced_virtual_eval (the rest, of parameters only, in nhm_paper_reduced_virtual_hoist).
 * Parameter-only factors grouped before cse: no (130 operations per call
 * grouped, 121 not; the form with fewer is emitted, a tie ungrouped). */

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
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, L1), L2), nhm_min2(L3, q1)),
        nhm_min2(nhm_min2(nhm_min2(p[20], eps_v), eps_vel), nhm_min2(eps_p, y01 - NHM_FABS(y1))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), nhm_min2(D1, C01)), nhm_min2(nhm_min2(c01,
        nhm_min2(p3, p1)), ps - nhm_max2(p3, p1))))))) {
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
    const real t3 = 1/eps_vel;
    const real t7 = 1/eps_v;
    const real t9 = 1/m1;
    const real t10 = C01*t9;
    const real t11 = D1*t9;
    const real t12 = d1*t9;
    const real t13 = A1*t9;
    const real t15 = m1/A1;
    const real t17 = A1*y01;
    const real t21 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t23 = Cd*w;
    const real t28 = beta*c01;
    const real t39 = -L1;
    const real t40 = k1*t9;
    const real t41 = phi1*t13;
    const real t42 = -L2;
    const real t43 = phi1*t17;
    const real t44 = -phi1;
    const real t45 = Ad1*Cd1;
    const real t46 = L1*L2 + 1;
    const real t47 = L1 + L2;
    const real t48 = A1*t9;
    const real t49 = -L1 - L2 + t11 + t12;
    const real t50 = t10*t7;
    const real t51 = -t15/q1;
    const real t52 = 1/eps_p;
    const real t53 = -L3;
    const real t54 = -t13;

    /* common subexpressions */
    const real t0 = r_d0 - y1;
    const real t1 = -r_d1 + t0*t39;
    const real t2 = L1*r_d1 + r_d2 + t39*v1;
    const real t4 = t1 + v1;
    const nhm_tanh_sech2_pair t5 = nhm_tanh_sech2(t3*t4);
    const real t6 = t5.t;
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(t7*v1);
    const real t14 = p3*t41 + t10*t8.t + t11*v1 + t12*v1 + t40*y1;
    const real t16 = t15*(-Dhat1*t6 + t0 + t14 + t2 + t4*t42);
    const real t18 = A1*y1;
    const real t19 = 1/(t17 + t18);
    const real t20 = beta*t19;
    const real t22 = t20*t21;
    const real t24 = 1/(t18*t44 + t43);
    const real t25 = beta*t24;
    const real t26 = phi1*t25;
    const real t27 = NHM_SQRT(p3)*t23;
    const real t29 = t24*t28;
    const real t30 = A1*v1;
    const real t31 = t21*t25;
    const real t32 = t45*nhm_ssqrt(p1 - p3);
    const real t33 = p1*t29 - p3*t29 + t26*t30 + t31*t32;
    const real t34 = p1 - t16;
    const real t35 = t19*t28;
    const real t36 = Dhat1*t3*t5.s;
    const real t37 = L1*t36 + t46;
    const real t38 = r_d1*t15*t37 + r_d2*t15*(t36 + t47) + r_d3*t15 + t15*v1*(-t37 + t40) + t15*(p1*t48 - t14)*(-t36 + t49 + t50*t8.s) + t4*t51*(t6*t6);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = -t1;
    const real v1d_dot = t2;
    const real p1d = t16;
    const real p1d_dot = phi1*(-t27*t31*(-Dhat2*NHM_TANH(t34*t52) + p1*t35 - p3*t35 + phi1*t33 + t20*t30 + t22*t32 + t34*t53 + t38 + t4*t54)/(t21*t26*t27 + t22*t23*NHM_SQRT(-p1 + ps)) + t33) + t38;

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
    const real t3 = 1/eps_vel;
    const real t7 = 1/eps_v;
    const real t9 = 1/m1;
    const real t10 = C01*t9;
    const real t11 = D1*t9;
    const real t12 = d1*t9;
    const real t13 = A1*t9;
    const real t15 = m1/A1;
    const real t17 = A1*y01;
    const real t21 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t23 = Cd*w;
    const real t28 = beta*c01;
    const real t39 = -L1;
    const real t40 = k1*t9;
    const real t41 = phi1*t13;
    const real t42 = -L2;
    const real t43 = phi1*t17;
    const real t44 = -phi1;
    const real t45 = Ad1*Cd1;
    const real t46 = L1*L2 + 1;
    const real t47 = L1 + L2;
    const real t48 = A1*t9;
    const real t49 = -L1 - L2 + t11 + t12;
    const real t50 = t10*t7;
    const real t51 = -t15/q1;
    const real t52 = 1/eps_p;
    const real t53 = -L3;
    const real t54 = -t13;
    for (i = 0; i < 24; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t3;
    h->c[1] = t7;
    h->c[2] = t10;
    h->c[3] = t11;
    h->c[4] = t12;
    h->c[5] = t15;
    h->c[6] = t17;
    h->c[7] = t21;
    h->c[8] = t23;
    h->c[9] = t28;
    h->c[10] = t39;
    h->c[11] = t40;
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
    const real t0 = r_d0 - y1;
    const real t39 = h->c[10];
    const real t1 = -r_d1 + t0*t39;
    const real L1 = h->p[16]; /* [1/s] */
    const real t2 = L1*r_d1 + r_d2 + t39*v1;
    const real t4 = t1 + v1;
    const real t3 = h->c[0];
    const nhm_tanh_sech2_pair t5 = nhm_tanh_sech2(t3*t4);
    const real t6 = t5.t;
    const real t7 = h->c[1];
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(t7*v1);
    const real t10 = h->c[2];
    const real t11 = h->c[3];
    const real t12 = h->c[4];
    const real t40 = h->c[11];
    const real t41 = h->c[12];
    const real t14 = p3*t41 + t10*t8.t + t11*v1 + t12*v1 + t40*y1;
    const real t15 = h->c[5];
    const real t42 = h->c[13];
    const real t16 = t15*(-Dhat1*t6 + t0 + t14 + t2 + t4*t42);
    const real A1 = h->p[3]; /* [m^2] */
    const real t18 = A1*y1;
    const real t17 = h->c[6];
    const real t19 = 1/(t17 + t18);
    const real beta = h->p[7]; /* [Pa] */
    const real t20 = beta*t19;
    const real t21 = h->c[7];
    const real t22 = t20*t21;
    const real t43 = h->c[14];
    const real t44 = h->c[15];
    const real t24 = 1/(t18*t44 + t43);
    const real t25 = beta*t24;
    const real phi1 = h->p[4]; /* [1] */
    const real t26 = phi1*t25;
    const real t23 = h->c[8];
    const real t27 = NHM_SQRT(p3)*t23;
    const real t28 = h->c[9];
    const real t29 = t24*t28;
    const real t30 = A1*v1;
    const real t31 = t21*t25;
    const real t45 = h->c[16];
    const real t32 = t45*nhm_ssqrt(p1 - p3);
    const real t33 = p1*t29 - p3*t29 + t26*t30 + t31*t32;
    const real t34 = p1 - t16;
    const real t35 = t19*t28;
    const real t36 = Dhat1*t3*t5.s;
    const real t46 = h->c[17];
    const real t37 = L1*t36 + t46;
    const real t47 = h->c[18];
    const real t48 = h->c[19];
    const real t49 = h->c[20];
    const real t50 = h->c[21];
    const real t51 = h->c[22];
    const real t38 = r_d1*t15*t37 + r_d2*t15*(t36 + t47) + r_d3*t15 + t15*v1*(-t37 + t40) + t15*(p1*t48 - t14)*(-t36 + t49 + t50*t8.s) + t4*t51*(t6*t6);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real v1d = -t1;
    const real v1d_dot = t2;
    const real p1d = t16;
    const real t52 = h->c[23];
    const real t53 = h->c[24];
    const real t54 = h->c[25];
    const real p1d_dot = phi1*(-t27*t31*(-Dhat2*NHM_TANH(t34*t52) + p1*t35 - p3*t35 + phi1*t33 + t20*t30 + t22*t32 + t34*t53 + t38 + t4*t54)/(t21*t26*t27 + t22*t23*NHM_SQRT(-p1 + ps)) + t33) + t38;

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
