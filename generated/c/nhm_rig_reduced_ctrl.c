/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours_rig_reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_rig_reduced_ctrl: Control law of our reduced rig design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 798 operations (sympy count_ops) before cse, 153 after, 104 of them
 * per call of nhm_rig_reduced_ctrl_eval (the rest, of parameters only, in nhm_rig_reduced_ctrl_hoist).
 * Parameter-only factors grouped before cse: yes (104 operations per call
 * grouped, 108 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_rig_reduced_ctrl.h"


int nhm_rig_reduced_ctrl(
    const real x[4], const real r[4], const real dhat[2], const real p[24],
    real u[1], real dhat_dot[2], real e[1])
{
    /* x: measured state */
    const real y1 = x[0]; /* [m] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */

    /* r: reference and its time derivatives r, r', ..., r^(n) */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */

    /* dhat: adaptive flow biases as piston velocities, signed, projected */
    const real Qhat1 = dhat[0]; /* [m/s] */
    const real Chat1 = dhat[1]; /* [m/s] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real A1 = p[0]; /* [m^2] */
    const real phi1 = p[1]; /* [1] */
    const real y01 = p[2]; /* [m] */
    const real rho = p[3]; /* [kg/m^3] */
    const real Cd = p[4]; /* [1] */
    const real w = p[5]; /* [m] */
    const real Cd1 = p[6]; /* [1] */
    const real Ad1 = p[7]; /* [m^2] */
    const real ps = p[8]; /* [Pa] */
    const real xv_max = p[9]; /* [m] */
    const real c01 = p[10]; /* [m^3/(s Pa)] */
    const real L1 = p[11]; /* [1/s] */
    const real gQ1 = p[12]; /* [1/s^2] */
    const real gC1 = p[13]; /* [1/s^2] */
    const real sQ1 = p[14]; /* [1/s] */
    const real Qmax1 = p[15]; /* [m/s] */
    const real Qlay1 = p[16]; /* [m/s] */
    const real dp_reg = p[17]; /* [Pa] */
    const real Tm = p[18]; /* [s] */
    const real Tv = p[19]; /* [s] */
    const real Tv2 = p[20]; /* [s^2] */
    const real p_guard = p[21]; /* [Pa] */
    const real v_guard = p[22]; /* [m/s] */
    const real u_guard = p[23]; /* [m] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((y1 + x[1]) + p3) + (p1 + r_d0)) + ((r_d1 + r_d2) + (r_d3 + Qhat1))) + (((Chat1 + A1) +
        (phi1 + y01)) + ((rho + Cd) + (w + Cd1)))) + (((((Ad1 + ps) + xv_max) + (c01 + L1)) + ((gQ1
        + gC1) + (sQ1 + Qmax1))) + (((Qlay1 + dp_reg) + (Tm + Tv)) + ((Tv2 + p_guard) + (v_guard +
        u_guard)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(A1, phi1), y01), nhm_min2(rho, Cd)),
        nhm_min2(nhm_min2(w, Cd1), nhm_min2(Ad1, ps))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(xv_max,
        L1), Qmax1), nhm_min2(Qlay1, dp_reg)), nhm_min2(nhm_min2(p_guard, v_guard),
        nhm_min2(u_guard, y01 - NHM_FABS(y1))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, c01), gQ1), nhm_min2(gC1, sQ1)),
        nhm_min2(nhm_min2(nhm_min2(Tm, Tv), Tv2), nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3,
        p1)))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 4) ||
            !nhm_all_finite(r, 4) ||
            !nhm_all_finite(dhat, 2) ||
            !nhm_all_finite(p, 24)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
         * plausible-looking numbers or a division by zero; refused before anything is computed */
        if (!(0 < A1) || /* A1 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 <= gQ1) || /* gQ1 >= 0 */
            !(0 <= gC1) || /* gC1 >= 0 */
            !(0 <= sQ1) || /* sQ1 >= 0 */
            !(0 < Qmax1) || /* Qmax1 > 0 */
            !(0 < Qlay1) || /* Qlay1 > 0 */
            !(0 < dp_reg) || /* dp_reg > 0 */
            !(0 <= Tm) || /* Tm >= 0 */
            !(0 <= Tv) || /* Tv >= 0 */
            !(0 <= Tv2) || /* Tv2 >= 0 */
            !(0 < p_guard) || /* p_guard > 0 */
            !(0 < v_guard) || /* v_guard > 0 */
            !(0 < u_guard)) { /* u_guard > 0 */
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

    /* of parameters only (nhm_rig_reduced_ctrl_hoist computes these once) */
    const real t0 = NHM_R(1.4142135623730951);
    const real t1 = NHM_SQRT(1/rho);
    const real t3 = (dp_reg*dp_reg);
    const real t5 = 1/A1;
    const real t6 = c01*t5;
    const real t8 = 3/ps;
    const real t10 = Ad1*Cd1*t0*t1*t5;
    const real t16 = 1/Qlay1;
    const real t17 = -sQ1;
    const real t19 = -Qmax1;
    const real t21 = -2*ps;
    const real t22 = (ps*ps) + t3;
    const real t23 = -NHM_R(0.5)*(Tm*Tm);
    const real t24 = (NHM_R(0.16666666666666666))*(Tm*Tm*Tm);
    const real t25 = -ps*(1 - phi1)/(phi1 + 1);
    const real t26 = -t6;
    const real t27 = -L1;
    const real t28 = -t8;
    const real t29 = -t10;
    const real t30 = (NHM_R(0.5))*A1*t0/(Cd*t1*w);
    const real t31 = gC1*t8;
    const real t32 = -xv_max;
    const real t33 = -u_guard;
    const real t34 = 1/v_guard;
    const real t35 = -v_guard;
    const real t36 = 1/p_guard;
    const real t37 = -p_guard;
    const real t38 = 20*u_guard;
    const real t39 = 4/u_guard;
    const real t40 = -t19;

    /* common subexpressions */
    const real t2 = (p1*p1);
    const real t4 = NHM_SQRT(NHM_SQRT(p1*t21 + t2 + t22));
    const real t7 = Tm*r_d1 - r_d0 + r_d2*t23 + r_d3*t24 + y1;
    const real t9 = -p1 + p3 + t25;
    const real t11 = t2 + t3;
    const real t12 = 1/NHM_SQRT(NHM_SQRT(-2*p1*p3 + (p3*p3) + t11));
    const real t13 = Tv*r_d2 + Tv2*r_d3 + r_d1;
    const real t14 = t30*(Chat1*t28*t9 - Qhat1 + p1*t10*t12 + p1*t6 + p3*t12*t29 + p3*t26 + t13 + t27*t7)/t4;
    const real t15 = nhm_fmax(0, t14) + t4*nhm_fmin(0, t14)/NHM_SQRT(NHM_SQRT(t11));
    const real t18 = Qhat1*t17 + gQ1*t7;
    const real t20 = Chat1*t17 + t31*t7*t9;

    /* u: spool positions */
    const real u1 = nhm_fmax(t32, nhm_fmin(xv_max, t15 - nhm_fmax(0, t15 - nhm_fmax(t33, t38*nhm_fmax(t34*(t35 + NHM_FABS(t13)), t36*(t37 + nhm_fmin(p1, p3)))))*nhm_fmin(1, nhm_fmax(0, t15*t39))));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dQhat1 = nhm_fmax(0, t18)*nhm_fmin(1, nhm_fmax(0, t16*(-Qhat1 + t40))) + nhm_fmin(0, t18)*nhm_fmin(1, nhm_fmax(0, t16*(Qhat1 + Qmax1)));
    const real dChat1 = nhm_fmax(0, t20)*nhm_fmin(1, nhm_fmax(0, t16*(-Chat1 + t40))) + nhm_fmin(0, t20)*nhm_fmin(1, nhm_fmax(0, t16*(Chat1 + Qmax1)));

    /* e: tracking and virtual-control errors */
    const real e1 = t7;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((u1 + dQhat1) + (dChat1 + e1));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dQhat1) ||
        !isfinite(dChat1) ||
        !isfinite(e1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dQhat1;
    dhat_dot[1] = dChat1;
    e[0] = e1;
    return NHM_OK;
}

int nhm_rig_reduced_ctrl_hoist(nhm_rig_reduced_ctrl_hoisted *h, const real p[24])
{
    const real A1 = p[0]; /* [m^2] */
    const real phi1 = p[1]; /* [1] */
    const real y01 = p[2]; /* [m] */
    const real rho = p[3]; /* [kg/m^3] */
    const real Cd = p[4]; /* [1] */
    const real w = p[5]; /* [m] */
    const real Cd1 = p[6]; /* [1] */
    const real Ad1 = p[7]; /* [m^2] */
    const real ps = p[8]; /* [Pa] */
    const real xv_max = p[9]; /* [m] */
    const real c01 = p[10]; /* [m^3/(s Pa)] */
    const real L1 = p[11]; /* [1/s] */
    const real gQ1 = p[12]; /* [1/s^2] */
    const real gC1 = p[13]; /* [1/s^2] */
    const real sQ1 = p[14]; /* [1/s] */
    const real Qmax1 = p[15]; /* [m/s] */
    const real Qlay1 = p[16]; /* [m/s] */
    const real dp_reg = p[17]; /* [Pa] */
    const real Tm = p[18]; /* [s] */
    const real Tv = p[19]; /* [s] */
    const real Tv2 = p[20]; /* [s^2] */
    const real p_guard = p[21]; /* [Pa] */
    const real v_guard = p[22]; /* [m/s] */
    const real u_guard = p[23]; /* [m] */
    int i;
    /* the checks of nhm_rig_reduced_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = (((((A1 + phi1) + y01) + ((rho + Cd) + w)) + (((Cd1 + Ad1) + ps) + ((xv_max + c01) + L1))) +
        ((((gQ1 + gC1) + sQ1) + ((Qmax1 + Qlay1) + dp_reg)) + (((Tm + Tv) + Tv2) + ((p_guard +
        v_guard) + u_guard))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(A1, phi1), y01), nhm_min2(rho, Cd)),
        nhm_min2(nhm_min2(w, Cd1), nhm_min2(Ad1, ps))), nhm_min2(nhm_min2(nhm_min2(xv_max, L1),
        nhm_min2(Qmax1, Qlay1)), nhm_min2(nhm_min2(dp_reg, p_guard), nhm_min2(v_guard, u_guard)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(1 - phi1, c01), nhm_min2(gQ1, gC1)), nhm_min2(nhm_min2(sQ1, Tm),
        nhm_min2(Tv, Tv2))))))) {
        if (!nhm_all_finite(p, 24)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < A1) || /* A1 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 <= gQ1) || /* gQ1 >= 0 */
            !(0 <= gC1) || /* gC1 >= 0 */
            !(0 <= sQ1) || /* sQ1 >= 0 */
            !(0 < Qmax1) || /* Qmax1 > 0 */
            !(0 < Qlay1) || /* Qlay1 > 0 */
            !(0 < dp_reg) || /* dp_reg > 0 */
            !(0 <= Tm) || /* Tm >= 0 */
            !(0 <= Tv) || /* Tv >= 0 */
            !(0 <= Tv2) || /* Tv2 >= 0 */
            !(0 < p_guard) || /* p_guard > 0 */
            !(0 < v_guard) || /* v_guard > 0 */
            !(0 < u_guard)) { /* u_guard > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = NHM_R(1.4142135623730951);
    const real t1 = NHM_SQRT(1/rho);
    const real t3 = (dp_reg*dp_reg);
    const real t5 = 1/A1;
    const real t6 = c01*t5;
    const real t8 = 3/ps;
    const real t10 = Ad1*Cd1*t0*t1*t5;
    const real t16 = 1/Qlay1;
    const real t17 = -sQ1;
    const real t19 = -Qmax1;
    const real t21 = -2*ps;
    const real t22 = (ps*ps) + t3;
    const real t23 = -NHM_R(0.5)*(Tm*Tm);
    const real t24 = (NHM_R(0.16666666666666666))*(Tm*Tm*Tm);
    const real t25 = -ps*(1 - phi1)/(phi1 + 1);
    const real t26 = -t6;
    const real t27 = -L1;
    const real t28 = -t8;
    const real t29 = -t10;
    const real t30 = (NHM_R(0.5))*A1*t0/(Cd*t1*w);
    const real t31 = gC1*t8;
    const real t32 = -xv_max;
    const real t33 = -u_guard;
    const real t34 = 1/v_guard;
    const real t35 = -v_guard;
    const real t36 = 1/p_guard;
    const real t37 = -p_guard;
    const real t38 = 20*u_guard;
    const real t39 = 4/u_guard;
    const real t40 = -t19;
    for (i = 0; i < 24; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t3;
    h->c[1] = t6;
    h->c[2] = t10;
    h->c[3] = t16;
    h->c[4] = t17;
    h->c[5] = t21;
    h->c[6] = t22;
    h->c[7] = t23;
    h->c[8] = t24;
    h->c[9] = t25;
    h->c[10] = t26;
    h->c[11] = t27;
    h->c[12] = t28;
    h->c[13] = t29;
    h->c[14] = t30;
    h->c[15] = t31;
    h->c[16] = t32;
    h->c[17] = t33;
    h->c[18] = t34;
    h->c[19] = t35;
    h->c[20] = t36;
    h->c[21] = t37;
    h->c[22] = t38;
    h->c[23] = t39;
    h->c[24] = t40;
    return NHM_OK;
}

int nhm_rig_reduced_ctrl_eval(
    const nhm_rig_reduced_ctrl_hoisted *h,
    const real x[4], const real r[4], const real dhat[2],
    real u[1], real dhat_dot[2], real e[1])
{
    const real y1 = x[0]; /* [m] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real Qhat1 = dhat[0]; /* [m/s] */
    const real Chat1 = dhat[1]; /* [m/s] */
    const real y01 = h->p[2]; /* [m] */
    const real ps = h->p[8]; /* [Pa] */
    /* the checks of nhm_rig_reduced_ctrl but those of p (done by nhm_rig_reduced_ctrl_hoist), in its order */
    const real nhm_in = ((((y1 + x[1]) + p3) + (p1 + r_d0)) + (((r_d1 + r_d2) + r_d3) + (Qhat1 + Chat1)));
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
    const real t2 = (p1*p1);
    const real t21 = h->c[5];
    const real t22 = h->c[6];
    const real t4 = NHM_SQRT(NHM_SQRT(p1*t21 + t2 + t22));
    const real Tm = h->p[18]; /* [s] */
    const real t23 = h->c[7];
    const real t24 = h->c[8];
    const real t7 = Tm*r_d1 - r_d0 + r_d2*t23 + r_d3*t24 + y1;
    const real t25 = h->c[9];
    const real t9 = -p1 + p3 + t25;
    const real t3 = h->c[0];
    const real t11 = t2 + t3;
    const real t12 = 1/NHM_SQRT(NHM_SQRT(-2*p1*p3 + (p3*p3) + t11));
    const real Tv = h->p[19]; /* [s] */
    const real Tv2 = h->p[20]; /* [s^2] */
    const real t13 = Tv*r_d2 + Tv2*r_d3 + r_d1;
    const real t10 = h->c[2];
    const real t26 = h->c[10];
    const real t27 = h->c[11];
    const real t28 = h->c[12];
    const real t29 = h->c[13];
    const real t30 = h->c[14];
    const real t6 = h->c[1];
    const real t14 = t30*(Chat1*t28*t9 - Qhat1 + p1*t10*t12 + p1*t6 + p3*t12*t29 + p3*t26 + t13 + t27*t7)/t4;
    const real t15 = nhm_fmax(0, t14) + t4*nhm_fmin(0, t14)/NHM_SQRT(NHM_SQRT(t11));
    const real gQ1 = h->p[12]; /* [1/s^2] */
    const real t17 = h->c[4];
    const real t18 = Qhat1*t17 + gQ1*t7;
    const real t31 = h->c[15];
    const real t20 = Chat1*t17 + t31*t7*t9;

    /* u: spool positions */
    const real t32 = h->c[16];
    const real t33 = h->c[17];
    const real t34 = h->c[18];
    const real t35 = h->c[19];
    const real t36 = h->c[20];
    const real t37 = h->c[21];
    const real t38 = h->c[22];
    const real t39 = h->c[23];
    const real xv_max = h->p[9]; /* [m] */
    const real u1 = nhm_fmax(t32, nhm_fmin(xv_max, t15 - nhm_fmax(0, t15 - nhm_fmax(t33, t38*nhm_fmax(t34*(t35 + NHM_FABS(t13)), t36*(t37 + nhm_fmin(p1, p3)))))*nhm_fmin(1, nhm_fmax(0, t15*t39))));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real Qmax1 = h->p[15]; /* [m/s] */
    const real t16 = h->c[3];
    const real t40 = h->c[24];
    const real dQhat1 = nhm_fmax(0, t18)*nhm_fmin(1, nhm_fmax(0, t16*(-Qhat1 + t40))) + nhm_fmin(0, t18)*nhm_fmin(1, nhm_fmax(0, t16*(Qhat1 + Qmax1)));
    const real dChat1 = nhm_fmax(0, t20)*nhm_fmin(1, nhm_fmax(0, t16*(-Chat1 + t40))) + nhm_fmin(0, t20)*nhm_fmin(1, nhm_fmax(0, t16*(Chat1 + Qmax1)));

    /* e: tracking and virtual-control errors */
    const real e1 = t7;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((u1 + dQhat1) + (dChat1 + e1));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(dQhat1) ||
        !isfinite(dChat1) ||
        !isfinite(e1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    dhat_dot[0] = dQhat1;
    dhat_dot[1] = dChat1;
    e[0] = e1;
    return NHM_OK;
}
