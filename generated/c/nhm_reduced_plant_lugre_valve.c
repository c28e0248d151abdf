/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     plant reduced_lugre_valve
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_reduced_plant_lugre_valve: Right-hand side of the reduced_lugre_valve plant.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 190 operations (sympy count_ops) before cse, 117 after, 79 of them
 * per call of nhm_reduced_plant_lugre_valve_eval (the rest, of parameters only, in nhm_reduced_plant_lugre_valve_hoist).
 * Parameter-only factors grouped before cse: yes (79 operations per call
 * grouped, 80 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_reduced_plant_lugre_valve.h"


int nhm_reduced_plant_lugre_valve(
    const real x[7], const real u[1], const real p[23],
    real xdot[7])
{
    /* x: state */
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */
    const real s1 = x[4]; /* [m] */
    const real xv1 = x[5]; /* [m] */
    const real dxv1 = x[6]; /* [m/s] */

    /* u: spool positions (x_i >= 0 feeds the piston side) */
    const real uc1 = u[0]; /* [m] */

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
    const real C1 = p[13]; /* [N] */
    const real D1 = p[14]; /* [N s/m] */
    const real c1 = p[15]; /* [m^3/(s Pa)] */
    const real sigma0 = p[16]; /* [N/m] */
    const real sigma1 = p[17]; /* [N s/m] */
    const real Fs_ratio = p[18]; /* [1] */
    const real vs = p[19]; /* [m/s] */
    const real xv_max = p[20]; /* [m] */
    const real f_v = p[21]; /* [Hz] */
    const real zeta_v = p[22]; /* [1] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((y1 + v1) + (p3 + p1)) + ((s1 + xv1) + (dxv1 + uc1))) + (((k1 + d1) + (m1 + A1)) +
        ((phi1 + y01) + (rho + beta)))) + ((((Cd + w) + (Cd1 + Ad1)) + ((ps + C1) + (D1 + c1))) +
        (((sigma0 + sigma1) + (Fs_ratio + vs)) + ((xv_max + f_v) + zeta_v))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(phi1, y01)),
        nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, ps), C1), nhm_min2(sigma0, sigma1)),
        nhm_min2(nhm_min2(nhm_min2(vs, xv_max), f_v), nhm_min2(zeta_v, y01 - NHM_FABS(y1))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), nhm_min2(D1, c1)), nhm_min2(nhm_min2(Fs_ratio -
        (1), xv_max - NHM_FABS(xv1)), nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3, p1)))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 7) ||
            !nhm_all_finite(u, 1) ||
            !nhm_all_finite(p, 23)) {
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
            !(0 < C1) || /* C1 > 0: LuGre's bristle rate divides by g(v), which vanishes with C_i */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= c1) || /* c1 >= 0 */
            !(0 < sigma0) || /* sigma0 > 0 */
            !(0 < sigma1) || /* sigma1 > 0 */
            !(1 <= Fs_ratio) || /* Fs_ratio >= 1 */
            !(0 < vs) || /* vs > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 < f_v) || /* f_v > 0 */
            !(0 < zeta_v)) { /* zeta_v > 0 */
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
        if (!(-xv_max <= xv1 && xv1 <= xv_max)) { /* spool 1 on its stroke (|xv1| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_reduced_plant_lugre_valve_hoist computes these once) */
    const real t1 = A1*phi1;
    const real t3 = beta/A1;
    const real t4 = -c1;
    const real t7 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t8 = Ad1*Cd1*t7;
    const real t9 = -ps;
    const real t10 = Cd*t7*w;
    const real t15 = -sigma0;
    const real t16 = C1*(Fs_ratio - 1);
    const real t17 = -1/(vs*vs);
    const real t18 = -xv_max;
    const real t19 = -NHM_R(12.566370614359172)*f_v*zeta_v;
    const real t20 = NHM_R(39.47841760435743)*(f_v*f_v);
    const real t21 = 1/m1;
    const real t22 = -t1;
    const real t23 = -sigma1;
    const real t24 = -D1;
    const real t25 = -d1;
    const real t26 = -k1;
    const real t27 = -t4;
    const real t28 = -t10;
    const real t29 = -t9;
    const real t30 = t3/phi1;
    const real t31 = -t8;
    const real t32 = -A1;

    /* common subexpressions */
    const real t0 = s1*t15;
    const real t2 = t0*NHM_FABS(v1)/(C1 + t16*NHM_EXP(t17*(v1*v1))) + v1;
    const real t5 = p1 - p3;
    const real t6 = nhm_ssqrt(t5);
    const real t11 = nhm_sign(dxv1);
    const real t12 = nhm_fmin(1, t11 + 1)*nhm_fmin(1, nhm_sign(t18 + xv1) + 1);
    const real t13 = nhm_fmin(1, 1 - t11)*nhm_fmin(1, nhm_sign(t18 - xv1) + 1);
    const real t14 = dxv1*t19 + t20*(uc1 - xv1);

    /* xdot: state derivative */
    const real dy1 = v1;
    const real dv1 = t21*(A1*p1 + p3*t22 + t0 + t2*t23 + t24*v1 + t25*v1 + t26*y1);
    const real dp3 = t30*(t1*v1 + t27*t5 + t28*xv1*NHM_SQRT(xv1 > 0 ? p3 : -p3 + t29) + t6*t8)/(y01 - y1);
    const real dp1 = t3*(t10*xv1*NHM_SQRT(xv1 > 0 ? -p1 + t29 : p1) + t31*t6 + t32*v1 + t4*t5)/(y01 + y1);
    const real ds1 = t2;
    const real dxv1_ = dxv1*(-t12 - t13 + 1);
    const real ddxv1 = -t12*nhm_fmax(0, t14) - t13*nhm_fmin(0, t14) + t14;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((dv1 + dp3) + dp1) + ((ds1 + dxv1_) + ddxv1));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dp3) ||
        !isfinite(dp1) ||
        !isfinite(ds1) ||
        !isfinite(dxv1_) ||
        !isfinite(ddxv1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dy1;
    xdot[1] = dv1;
    xdot[2] = dp3;
    xdot[3] = dp1;
    xdot[4] = ds1;
    xdot[5] = dxv1_;
    xdot[6] = ddxv1;
    return NHM_OK;
}

int nhm_reduced_plant_lugre_valve_hoist(nhm_reduced_plant_lugre_valve_hoisted *h, const real p[23])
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
    const real C1 = p[13]; /* [N] */
    const real D1 = p[14]; /* [N s/m] */
    const real c1 = p[15]; /* [m^3/(s Pa)] */
    const real sigma0 = p[16]; /* [N/m] */
    const real sigma1 = p[17]; /* [N s/m] */
    const real Fs_ratio = p[18]; /* [1] */
    const real vs = p[19]; /* [m/s] */
    const real xv_max = p[20]; /* [m] */
    const real f_v = p[21]; /* [Hz] */
    const real zeta_v = p[22]; /* [1] */
    int i;
    /* the checks of nhm_reduced_plant_lugre_valve on p, in its order: fast path, then one by one */
    const real nhm_in = (((((k1 + d1) + m1) + ((A1 + phi1) + y01)) + (((rho + beta) + Cd) + ((w + Cd1) + Ad1))) +
        ((((ps + C1) + D1) + ((c1 + sigma0) + sigma1)) + (((Fs_ratio + vs) + xv_max) + (f_v +
        zeta_v))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(phi1, y01)),
        nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad1, ps), C1), nhm_min2(sigma0, sigma1)),
        nhm_min2(nhm_min2(vs, xv_max), nhm_min2(f_v, zeta_v)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(c1, Fs_ratio - (1))))))) {
        if (!nhm_all_finite(p, 23)) {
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
            !(0 < C1) || /* C1 > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= c1) || /* c1 >= 0 */
            !(0 < sigma0) || /* sigma0 > 0 */
            !(0 < sigma1) || /* sigma1 > 0 */
            !(1 <= Fs_ratio) || /* Fs_ratio >= 1 */
            !(0 < vs) || /* vs > 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 < f_v) || /* f_v > 0 */
            !(0 < zeta_v)) { /* zeta_v > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t1 = A1*phi1;
    const real t3 = beta/A1;
    const real t4 = -c1;
    const real t7 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t8 = Ad1*Cd1*t7;
    const real t9 = -ps;
    const real t10 = Cd*t7*w;
    const real t15 = -sigma0;
    const real t16 = C1*(Fs_ratio - 1);
    const real t17 = -1/(vs*vs);
    const real t18 = -xv_max;
    const real t19 = -NHM_R(12.566370614359172)*f_v*zeta_v;
    const real t20 = NHM_R(39.47841760435743)*(f_v*f_v);
    const real t21 = 1/m1;
    const real t22 = -t1;
    const real t23 = -sigma1;
    const real t24 = -D1;
    const real t25 = -d1;
    const real t26 = -k1;
    const real t27 = -t4;
    const real t28 = -t10;
    const real t29 = -t9;
    const real t30 = t3/phi1;
    const real t31 = -t8;
    const real t32 = -A1;
    for (i = 0; i < 23; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t3;
    h->c[2] = t4;
    h->c[3] = t8;
    h->c[4] = t10;
    h->c[5] = t15;
    h->c[6] = t16;
    h->c[7] = t17;
    h->c[8] = t18;
    h->c[9] = t19;
    h->c[10] = t20;
    h->c[11] = t21;
    h->c[12] = t22;
    h->c[13] = t23;
    h->c[14] = t24;
    h->c[15] = t25;
    h->c[16] = t26;
    h->c[17] = t27;
    h->c[18] = t28;
    h->c[19] = t29;
    h->c[20] = t30;
    h->c[21] = t31;
    h->c[22] = t32;
    return NHM_OK;
}

int nhm_reduced_plant_lugre_valve_eval(
    const nhm_reduced_plant_lugre_valve_hoisted *h,
    const real x[7], const real u[1],
    real xdot[7])
{
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */
    const real s1 = x[4]; /* [m] */
    const real xv1 = x[5]; /* [m] */
    const real dxv1 = x[6]; /* [m/s] */
    const real uc1 = u[0]; /* [m] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    const real xv_max = h->p[20]; /* [m] */
    /* the checks of nhm_reduced_plant_lugre_valve but those of p (done by nhm_reduced_plant_lugre_valve_hoist), in its order */
    const real nhm_in = (((y1 + v1) + (p3 + p1)) + ((s1 + xv1) + (dxv1 + uc1)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < y01 - NHM_FABS(y1))
        & (int)(0 <= nhm_min2(nhm_min2(xv_max - NHM_FABS(xv1), nhm_min2(p3, p1)), ps - nhm_max2(p3, p1)))))) {
        if (!nhm_all_finite(x, 7) ||
            !nhm_all_finite(u, 1)) {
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
        if (!(-xv_max <= xv1 && xv1 <= xv_max)) { /* spool 1 on its stroke (|xv1| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t15 = h->c[5];
    const real t0 = s1*t15;
    const real C1 = h->p[13]; /* [N] */
    const real t16 = h->c[6];
    const real t17 = h->c[7];
    const real t2 = t0*NHM_FABS(v1)/(C1 + t16*NHM_EXP(t17*(v1*v1))) + v1;
    const real t5 = p1 - p3;
    const real t6 = nhm_ssqrt(t5);
    const real t11 = nhm_sign(dxv1);
    const real t18 = h->c[8];
    const real t12 = nhm_fmin(1, t11 + 1)*nhm_fmin(1, nhm_sign(t18 + xv1) + 1);
    const real t13 = nhm_fmin(1, 1 - t11)*nhm_fmin(1, nhm_sign(t18 - xv1) + 1);
    const real t19 = h->c[9];
    const real t20 = h->c[10];
    const real t14 = dxv1*t19 + t20*(uc1 - xv1);

    /* xdot: state derivative */
    const real dy1 = v1;
    const real A1 = h->p[3]; /* [m^2] */
    const real t21 = h->c[11];
    const real t22 = h->c[12];
    const real t23 = h->c[13];
    const real t24 = h->c[14];
    const real t25 = h->c[15];
    const real t26 = h->c[16];
    const real dv1 = t21*(A1*p1 + p3*t22 + t0 + t2*t23 + t24*v1 + t25*v1 + t26*y1);
    const real t1 = h->c[0];
    const real t27 = h->c[17];
    const real t28 = h->c[18];
    const real t29 = h->c[19];
    const real t30 = h->c[20];
    const real t8 = h->c[3];
    const real dp3 = t30*(t1*v1 + t27*t5 + t28*xv1*NHM_SQRT(xv1 > 0 ? p3 : -p3 + t29) + t6*t8)/(y01 - y1);
    const real t10 = h->c[4];
    const real t3 = h->c[1];
    const real t31 = h->c[21];
    const real t32 = h->c[22];
    const real t4 = h->c[2];
    const real dp1 = t3*(t10*xv1*NHM_SQRT(xv1 > 0 ? -p1 + t29 : p1) + t31*t6 + t32*v1 + t4*t5)/(y01 + y1);
    const real ds1 = t2;
    const real dxv1_ = dxv1*(-t12 - t13 + 1);
    const real ddxv1 = -t12*nhm_fmax(0, t14) - t13*nhm_fmin(0, t14) + t14;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((dv1 + dp3) + dp1) + ((ds1 + dxv1_) + ddxv1));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dp3) ||
        !isfinite(dp1) ||
        !isfinite(ds1) ||
        !isfinite(dxv1_) ||
        !isfinite(ddxv1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dy1;
    xdot[1] = dv1;
    xdot[2] = dp3;
    xdot[3] = dp1;
    xdot[4] = ds1;
    xdot[5] = dxv1_;
    xdot[6] = ddxv1;
    return NHM_OK;
}
