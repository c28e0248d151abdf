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
/* nhm_paper_reduced_ctrl: Control law of the paper_reduced design: spool inputs, adaptation and errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 483 operations (sympy count_ops) before cse, 158 after, 119 of them
 * per call of nhm_paper_reduced_ctrl_eval (the rest, of parameters only, in nhm_paper_reduced_ctrl_hoist).
 * Parameter-only factors grouped before cse: no (126 operations per call
 * grouped, 119 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_paper_reduced_ctrl.h"


int nhm_paper_reduced_ctrl(
    const real x[4], const real r[4], const real dhat[2], const real p[24],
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
    const real q2 = p[20]; /* [see Dhat] */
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
        D1) + (C01 + c01))) + (((L1 + L2) + (L3 + q1)) + ((q2 + eps_v) + (eps_vel + eps_p)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01),
        rho)), nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(Cd1, Ad1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, L1), L2), nhm_min2(L3, q1)),
        nhm_min2(nhm_min2(nhm_min2(q2, eps_v), eps_vel), nhm_min2(eps_p, y01 - NHM_FABS(y1))))))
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
            !(0 < q2) || /* q2 > 0 */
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

    /* of parameters only (nhm_paper_reduced_ctrl_hoist computes these once) */
    const real t0 = A1*y01;
    const real t4 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t6 = Cd*w;
    const real t10 = m1/A1;
    const real t12 = beta*c01;
    const real t17 = 1/m1;
    const real t18 = A1*t17;
    const real t20 = 1/eps_vel;
    const real t27 = 1/eps_v;
    const real t29 = C01*t17;
    const real t30 = D1*t17;
    const real t31 = d1*t17;
    const real t35 = phi1*t0;
    const real t36 = -phi1;
    const real t37 = Ad1*Cd1;
    const real t38 = L1*L2 + 1;
    const real t39 = 1/q1;
    const real t40 = k1*t17;
    const real t41 = phi1*t18;
    const real t42 = -t10;
    const real t43 = -L1;
    const real t44 = -L2;
    const real t45 = 1/eps_p;
    const real t46 = t4*t6;
    const real t47 = -L3;
    const real t48 = -t18;
    const real t49 = L1 + L2;
    const real t50 = A1*t17;
    const real t51 = -L1 - L2 + t30 + t31;
    const real t52 = t27*t29;
    const real t53 = 1/q2;

    /* common subexpressions */
    const real t1 = A1*y1;
    const real t2 = 1/(t0 + t1);
    const real t3 = beta*t2;
    const real t5 = t3*t4;
    const real t7 = 1/(t1*t36 + t35);
    const real t8 = beta*t7;
    const real t9 = phi1*t8;
    const real t11 = A1*v1;
    const real t13 = t12*t2;
    const real t14 = r_d0 - y1;
    const real t15 = -t14;
    const real t16 = L1*t15 - r_d1 + v1;
    const real t19 = t37*nhm_ssqrt(p1 - p3);
    const nhm_tanh_sech2_pair t21 = nhm_tanh_sech2(t16*t20);
    const real t22 = Dhat1*t20*t21.s;
    const real t23 = L1*t22 + t38;
    const real t24 = t21.t;
    const real t25 = t16*t39;
    const real t26 = t12*t7;
    const nhm_tanh_sech2_pair t28 = nhm_tanh_sech2(t27*v1);
    const real t32 = p3*t41 + t29*t28.t + t30*v1 + t31*v1 + t40*y1;
    const real t33 = p1 + t42*(-Dhat1*t24 + L1*r_d1 + r_d2 + t14 + t16*t44 + t32 + t43*v1);
    const real t34 = NHM_TANH(t33*t45);

    /* u: spool positions */
    const real u1 = (-Dhat2*t34 + p1*t13 - p3*t13 + phi1*(p1*t26 - p3*t26 + t11*t9 + t19*t4*t8) + r_d1*t10*t23 + r_d2*t10*(t22 + t49) + r_d3*t10 + t10*v1*(-t23 + t40) + t10*(p1*t50 - t32)*(-t22 + t51 + t52*t28.s) + t11*t3 + t16*t48 + t19*t5 + (t24*t24)*t25*t42 + t33*t47)/(NHM_SQRT(p3)*t46*t9 + t5*t6*NHM_SQRT(-p1 + ps));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t24*t25;
    const real dDhat2 = t33*t34*t53;

    /* e: tracking and virtual-control errors */
    const real e1 = t15;
    const real e2 = t16;
    const real e3 = t33;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + dDhat1) + dDhat2) + ((e1 + e2) + e3));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dDhat1) ||
        !isfinite(dDhat2) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dDhat1;
    dhat_dot[1] = dDhat2;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    return NHM_OK;
}

int nhm_paper_reduced_ctrl_hoist(nhm_paper_reduced_ctrl_hoisted *h, const real p[24])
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
    const real q2 = p[20]; /* [see Dhat] */
    const real eps_v = p[21]; /* [m/s] */
    const real eps_vel = p[22]; /* [m/s] */
    const real eps_p = p[23]; /* [Pa] */
    int i;
    /* the checks of nhm_paper_reduced_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + d1) + m1) + ((A1 + phi1) + y01)) + (((rho + beta) + Cd) + ((w + Cd1) + Ad1))) +
        ((((ps + D1) + C01) + ((c01 + L1) + L2)) + (((L3 + q1) + q2) + ((eps_v + eps_vel) +
        eps_p))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(phi1, y01)),
        nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, ps), L1), nhm_min2(L2, L3)),
        nhm_min2(nhm_min2(nhm_min2(q1, q2), eps_v), nhm_min2(eps_vel, eps_p)))))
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
            !(0 < q2) || /* q2 > 0 */
            !(0 < eps_v) || /* eps_v > 0 */
            !(0 < eps_vel) || /* eps_vel > 0 */
            !(0 < eps_p)) { /* eps_p > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = A1*y01;
    const real t4 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t6 = Cd*w;
    const real t10 = m1/A1;
    const real t12 = beta*c01;
    const real t17 = 1/m1;
    const real t18 = A1*t17;
    const real t20 = 1/eps_vel;
    const real t27 = 1/eps_v;
    const real t29 = C01*t17;
    const real t30 = D1*t17;
    const real t31 = d1*t17;
    const real t35 = phi1*t0;
    const real t36 = -phi1;
    const real t37 = Ad1*Cd1;
    const real t38 = L1*L2 + 1;
    const real t39 = 1/q1;
    const real t40 = k1*t17;
    const real t41 = phi1*t18;
    const real t42 = -t10;
    const real t43 = -L1;
    const real t44 = -L2;
    const real t45 = 1/eps_p;
    const real t46 = t4*t6;
    const real t47 = -L3;
    const real t48 = -t18;
    const real t49 = L1 + L2;
    const real t50 = A1*t17;
    const real t51 = -L1 - L2 + t30 + t31;
    const real t52 = t27*t29;
    const real t53 = 1/q2;
    for (i = 0; i < 24; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t4;
    h->c[2] = t6;
    h->c[3] = t10;
    h->c[4] = t12;
    h->c[5] = t20;
    h->c[6] = t27;
    h->c[7] = t29;
    h->c[8] = t30;
    h->c[9] = t31;
    h->c[10] = t35;
    h->c[11] = t36;
    h->c[12] = t37;
    h->c[13] = t38;
    h->c[14] = t39;
    h->c[15] = t40;
    h->c[16] = t41;
    h->c[17] = t42;
    h->c[18] = t43;
    h->c[19] = t44;
    h->c[20] = t45;
    h->c[21] = t46;
    h->c[22] = t47;
    h->c[23] = t48;
    h->c[24] = t49;
    h->c[25] = t50;
    h->c[26] = t51;
    h->c[27] = t52;
    h->c[28] = t53;
    return NHM_OK;
}

int nhm_paper_reduced_ctrl_eval(
    const nhm_paper_reduced_ctrl_hoisted *h,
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
    const real Dhat1 = dhat[0]; /* [] */
    const real Dhat2 = dhat[1]; /* [] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    /* the checks of nhm_paper_reduced_ctrl but those of p (done by nhm_paper_reduced_ctrl_hoist), in its order */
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
    const real A1 = h->p[3]; /* [m^2] */
    const real t1 = A1*y1;
    const real t0 = h->c[0];
    const real t2 = 1/(t0 + t1);
    const real beta = h->p[7]; /* [Pa] */
    const real t3 = beta*t2;
    const real t4 = h->c[1];
    const real t5 = t3*t4;
    const real t35 = h->c[10];
    const real t36 = h->c[11];
    const real t7 = 1/(t1*t36 + t35);
    const real t8 = beta*t7;
    const real phi1 = h->p[4]; /* [1] */
    const real t9 = phi1*t8;
    const real t11 = A1*v1;
    const real t12 = h->c[4];
    const real t13 = t12*t2;
    const real t14 = r_d0 - y1;
    const real t15 = -t14;
    const real L1 = h->p[16]; /* [1/s] */
    const real t16 = L1*t15 - r_d1 + v1;
    const real t37 = h->c[12];
    const real t19 = t37*nhm_ssqrt(p1 - p3);
    const real t20 = h->c[5];
    const nhm_tanh_sech2_pair t21 = nhm_tanh_sech2(t16*t20);
    const real t22 = Dhat1*t20*t21.s;
    const real t38 = h->c[13];
    const real t23 = L1*t22 + t38;
    const real t24 = t21.t;
    const real t39 = h->c[14];
    const real t25 = t16*t39;
    const real t26 = t12*t7;
    const real t27 = h->c[6];
    const nhm_tanh_sech2_pair t28 = nhm_tanh_sech2(t27*v1);
    const real t29 = h->c[7];
    const real t30 = h->c[8];
    const real t31 = h->c[9];
    const real t40 = h->c[15];
    const real t41 = h->c[16];
    const real t32 = p3*t41 + t29*t28.t + t30*v1 + t31*v1 + t40*y1;
    const real t42 = h->c[17];
    const real t43 = h->c[18];
    const real t44 = h->c[19];
    const real t33 = p1 + t42*(-Dhat1*t24 + L1*r_d1 + r_d2 + t14 + t16*t44 + t32 + t43*v1);
    const real t45 = h->c[20];
    const real t34 = NHM_TANH(t33*t45);

    /* u: spool positions */
    const real t10 = h->c[3];
    const real t46 = h->c[21];
    const real t47 = h->c[22];
    const real t48 = h->c[23];
    const real t49 = h->c[24];
    const real t50 = h->c[25];
    const real t51 = h->c[26];
    const real t52 = h->c[27];
    const real t6 = h->c[2];
    const real u1 = (-Dhat2*t34 + p1*t13 - p3*t13 + phi1*(p1*t26 - p3*t26 + t11*t9 + t19*t4*t8) + r_d1*t10*t23 + r_d2*t10*(t22 + t49) + r_d3*t10 + t10*v1*(-t23 + t40) + t10*(p1*t50 - t32)*(-t22 + t51 + t52*t28.s) + t11*t3 + t16*t48 + t19*t5 + (t24*t24)*t25*t42 + t33*t47)/(NHM_SQRT(p3)*t46*t9 + t5*t6*NHM_SQRT(-p1 + ps));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t24*t25;
    const real t53 = h->c[28];
    const real dDhat2 = t33*t34*t53;

    /* e: tracking and virtual-control errors */
    const real e1 = t15;
    const real e2 = t16;
    const real e3 = t33;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((u1 + dDhat1) + dDhat2) + ((e1 + e2) + e3));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dDhat1) ||
        !isfinite(dDhat2) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dDhat1;
    dhat_dot[1] = dDhat2;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    return NHM_OK;
}
