/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     plant nhm_valve
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_plant_valve: Right-hand side of the nhm_valve plant.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 342 operations (sympy count_ops) before cse, 194 after, 148 of them
 * per call of nhm_plant_valve_eval (the rest, of parameters only, in nhm_plant_valve_hoist).
 * Parameter-only factors grouped before cse: no (153 operations per call
 * grouped, 148 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_plant_valve.h"


int nhm_plant_valve(
    const real x[14], const real u[2], const real p[31],
    real xdot[14])
{
    /* x: state */
    const real x_ = x[0]; /* [m] */
    const real v = x[1]; /* [m/s] */
    const real y1 = x[2]; /* [m] */
    const real v1 = x[3]; /* [m/s] */
    const real y2 = x[4]; /* [m] */
    const real v2 = x[5]; /* [m/s] */
    const real p3 = x[6]; /* [Pa] */
    const real p4 = x[7]; /* [Pa] */
    const real p1 = x[8]; /* [Pa] */
    const real p2 = x[9]; /* [Pa] */
    const real xv1 = x[10]; /* [m] */
    const real dxv1 = x[11]; /* [m/s] */
    const real xv2 = x[12]; /* [m] */
    const real dxv2 = x[13]; /* [m/s] */

    /* u: spool positions (x_i >= 0 feeds the piston side) */
    const real uc1 = u[0]; /* [m] */
    const real uc2 = u[1]; /* [m] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real m = p[0]; /* [kg] */
    const real k1 = p[1]; /* [N/m] */
    const real k2 = p[2]; /* [N/m] */
    const real d1 = p[3]; /* [N s/m] */
    const real d2 = p[4]; /* [N s/m] */
    const real m1 = p[5]; /* [kg] */
    const real m2 = p[6]; /* [kg] */
    const real A1 = p[7]; /* [m^2] */
    const real A2 = p[8]; /* [m^2] */
    const real phi1 = p[9]; /* [1] */
    const real phi2 = p[10]; /* [1] */
    const real y01 = p[11]; /* [m] */
    const real y02 = p[12]; /* [m] */
    const real rho = p[13]; /* [kg/m^3] */
    const real beta = p[14]; /* [Pa] */
    const real Cd = p[15]; /* [1] */
    const real w = p[16]; /* [m] */
    const real Cd1 = p[17]; /* [1] */
    const real Ad1 = p[18]; /* [m^2] */
    const real Cd2 = p[19]; /* [1] */
    const real Ad2 = p[20]; /* [m^2] */
    const real ps = p[21]; /* [Pa] */
    const real C1 = p[22]; /* [N] */
    const real C2 = p[23]; /* [N] */
    const real D1 = p[24]; /* [N s/m] */
    const real D2 = p[25]; /* [N s/m] */
    const real c1 = p[26]; /* [m^3/(s Pa)] */
    const real c2 = p[27]; /* [m^3/(s Pa)] */
    const real xv_max = p[28]; /* [m] */
    const real f_v = p[29]; /* [Hz] */
    const real zeta_v = p[30]; /* [1] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((x_ + v) + y1) + ((v1 + y2) + v2)) + (((p3 + p4) + p1) + ((p2 + xv1) + dxv1))) +
        ((((xv2 + dxv2) + uc1) + ((uc2 + m) + k1)) + (((k2 + d1) + d2) + ((m1 + m2) + A1)))) +
        (((((A2 + phi1) + phi2) + ((y01 + y02) + rho)) + (((beta + Cd) + w) + ((Cd1 + Ad1) + Cd2)))
        + ((((Ad2 + ps) + C1) + ((C2 + D1) + D2)) + (((c1 + c2) + xv_max) + (f_v + zeta_v)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), nhm_min2(k2, m1)),
        nhm_min2(nhm_min2(m2, A1), A2)), nhm_min2(nhm_min2(nhm_min2(phi1, phi2), y01),
        nhm_min2(nhm_min2(y02, rho), beta))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(Cd, w), Cd1),
        nhm_min2(nhm_min2(Ad1, Cd2), Ad2)), nhm_min2(nhm_min2(nhm_min2(ps, xv_max), f_v),
        nhm_min2(nhm_min2(zeta_v, y01 - NHM_FABS(y1)), y02 - NHM_FABS(y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), nhm_min2(1 - phi1, 1 - phi2)),
        nhm_min2(nhm_min2(C1, C2), D1)), nhm_min2(nhm_min2(nhm_min2(D2, c1), nhm_min2(c2, xv_max -
        NHM_FABS(xv1))), nhm_min2(nhm_min2(xv_max - NHM_FABS(xv2), nhm_min2(nhm_min2(p3, p4),
        nhm_min2(p1, p2))), ps - nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2))))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 14) ||
            !nhm_all_finite(u, 2) ||
            !nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
         * plausible-looking numbers or a division by zero; refused before anything is computed */
        if (!(0 < m) || /* m > 0 */
            !(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 <= d2) || /* d2 >= 0 */
            !(0 < m1) || /* m1 > 0 */
            !(0 < m2) || /* m2 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < phi2 && phi2 <= 1) || /* phi2 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < y02) || /* y02 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < beta) || /* beta > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < Cd2) || /* Cd2 > 0 */
            !(0 < Ad2) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= C1) || /* C1 >= 0 */
            !(0 <= C2) || /* C2 >= 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 <= c1) || /* c1 >= 0 */
            !(0 <= c2) || /* c2 >= 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 < f_v) || /* f_v > 0 */
            !(0 < zeta_v)) { /* zeta_v > 0 */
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
        if (!(-xv_max <= xv1 && xv1 <= xv_max)) { /* spool 1 on its stroke (|xv1| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
        if (!(-xv_max <= xv2 && xv2 <= xv_max)) { /* spool 2 on its stroke (|xv2| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_plant_valve_hoist computes these once) */
    const real t6 = NHM_R(1.4142135623730951);
    const real t7 = NHM_SQRT(1/rho);
    const real t8 = t6*t7;
    const real t10 = -ps;
    const real t11 = Cd*t8*w;
    const real t12 = beta/A1;
    const real t17 = beta/A2;
    const real t19 = -xv_max;
    const real t22 = NHM_R(12.566370614359172)*f_v*zeta_v;
    const real t23 = (f_v*f_v);
    const real t31 = -d2;
    const real t32 = -k2;
    const real t33 = Ad1*Cd1*t8;
    const real t34 = -Ad2*Cd2*t8;
    const real t35 = -xv_max;
    const real t36 = -NHM_R(39.47841760435743)*t23;
    const real t37 = 1/m;
    const real t38 = 1/m1;
    const real t39 = -C1;
    const real t40 = -D1;
    const real t41 = -A1*phi1;
    const real t42 = 1/m2;
    const real t43 = -A2;
    const real t44 = -C2;
    const real t45 = -D2;
    const real t46 = A2*phi2;
    const real t47 = t12/phi1;
    const real t48 = -t11;
    const real t49 = -t10;
    const real t50 = t17/phi2;
    const real t51 = -phi2;
    const real t52 = -c1;
    const real t53 = Cd*t6*t7*w;
    const real t54 = -c2;

    /* common subexpressions */
    const real t0 = -y1;
    const real t1 = d1*(-v + v1) + k1*(-t0 - x_);
    const real t2 = -y2;
    const real t3 = t31*(v - v2) + t32*(t2 + x_);
    const real t4 = A1*v1;
    const real t5 = p1 - p3;
    const real t9 = t33*nhm_ssqrt(t5);
    const real t13 = A2*v2;
    const real t14 = p2 - p4;
    const real t15 = t34*nhm_ssqrt(t14);
    const real t16 = t11*xv2;
    const real t18 = nhm_sign(dxv1);
    const real t20 = nhm_fmin(1, t18 + 1)*nhm_fmin(1, nhm_sign(t19 + xv1) + 1);
    const real t21 = nhm_fmin(1, 1 - t18)*nhm_fmin(1, nhm_sign(t35 - xv1) + 1);
    const real t24 = dxv1*t22 + t36*(uc1 - xv1);
    const real t25 = -t24;
    const real t26 = nhm_sign(dxv2);
    const real t27 = nhm_fmin(1, t26 + 1)*nhm_fmin(1, nhm_sign(t19 + xv2) + 1);
    const real t28 = nhm_fmin(1, 1 - t26)*nhm_fmin(1, nhm_sign(t35 - xv2) + 1);
    const real t29 = dxv2*t22 + t36*(uc2 - xv2);
    const real t30 = -t29;

    /* xdot: state derivative */
    const real dx = v;
    const real dv = t37*(t1 + t3);
    const real dy1 = v1;
    const real dv1 = t38*(A1*p1 + p3*t41 - t1 + t39*nhm_sign(v1) + t40*v1);
    const real dy2 = v2;
    const real dv2 = t42*(p2*t43 + p4*t46 - t3 + t44*nhm_sign(v2) + t45*v2);
    const real dp3 = t47*(c1*t5 + phi1*t4 + t48*xv1*NHM_SQRT(xv1 > 0 ? p3 : -p3 + t49) + t9)/(t0 + y01);
    const real dp4 = t50*(c2*t14 + t13*t51 - t15 - t16*NHM_SQRT(xv2 > 0 ? p4 : -p4 + t49))/(y02 + y2);
    const real dp1 = t12*(-t4 + t5*t52 + t53*xv1*NHM_SQRT(xv1 > 0 ? -p1 + t49 : p1) - t9)/(y01 + y1);
    const real dp2 = t17*(t13 + t14*t54 + t15 + t16*NHM_SQRT(xv2 > 0 ? -p2 + t49 : p2))/(t2 + y02);
    const real dxv1_ = dxv1*(-t20 - t21 + 1);
    const real ddxv1 = -t20*nhm_fmax(0, t25) - t21*nhm_fmin(0, t25) - t24;
    const real dxv2_ = dxv2*(-t27 - t28 + 1);
    const real ddxv2 = -t27*nhm_fmax(0, t30) - t28*nhm_fmin(0, t30) - t29;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((dv + dv1) + dv2) + ((dp3 + dp4) + dp1)) + (((dp2 + dxv1_) + ddxv1) + (dxv2_ + ddxv2)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dx) ||
        !isfinite(dv) ||
        !isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dy2) ||
        !isfinite(dv2) ||
        !isfinite(dp3) ||
        !isfinite(dp4) ||
        !isfinite(dp1) ||
        !isfinite(dp2) ||
        !isfinite(dxv1_) ||
        !isfinite(ddxv1) ||
        !isfinite(dxv2_) ||
        !isfinite(ddxv2))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dx;
    xdot[1] = dv;
    xdot[2] = dy1;
    xdot[3] = dv1;
    xdot[4] = dy2;
    xdot[5] = dv2;
    xdot[6] = dp3;
    xdot[7] = dp4;
    xdot[8] = dp1;
    xdot[9] = dp2;
    xdot[10] = dxv1_;
    xdot[11] = ddxv1;
    xdot[12] = dxv2_;
    xdot[13] = ddxv2;
    return NHM_OK;
}

int nhm_plant_valve_hoist(nhm_plant_valve_hoisted *h, const real p[31])
{
    const real m = p[0]; /* [kg] */
    const real k1 = p[1]; /* [N/m] */
    const real k2 = p[2]; /* [N/m] */
    const real d1 = p[3]; /* [N s/m] */
    const real d2 = p[4]; /* [N s/m] */
    const real m1 = p[5]; /* [kg] */
    const real m2 = p[6]; /* [kg] */
    const real A1 = p[7]; /* [m^2] */
    const real A2 = p[8]; /* [m^2] */
    const real phi1 = p[9]; /* [1] */
    const real phi2 = p[10]; /* [1] */
    const real y01 = p[11]; /* [m] */
    const real y02 = p[12]; /* [m] */
    const real rho = p[13]; /* [kg/m^3] */
    const real beta = p[14]; /* [Pa] */
    const real Cd = p[15]; /* [1] */
    const real w = p[16]; /* [m] */
    const real Cd1 = p[17]; /* [1] */
    const real Ad1 = p[18]; /* [m^2] */
    const real Cd2 = p[19]; /* [1] */
    const real Ad2 = p[20]; /* [m^2] */
    const real ps = p[21]; /* [Pa] */
    const real C1 = p[22]; /* [N] */
    const real C2 = p[23]; /* [N] */
    const real D1 = p[24]; /* [N s/m] */
    const real D2 = p[25]; /* [N s/m] */
    const real c1 = p[26]; /* [m^3/(s Pa)] */
    const real c2 = p[27]; /* [m^3/(s Pa)] */
    const real xv_max = p[28]; /* [m] */
    const real f_v = p[29]; /* [Hz] */
    const real zeta_v = p[30]; /* [1] */
    int i;
    /* the checks of nhm_plant_valve on p, in its order: fast path, then one by one */
    const real nhm_in = (((((m + k1) + (k2 + d1)) + ((d2 + m1) + (m2 + A1))) + (((A2 + phi1) + (phi2 + y01)) + ((y02
        + rho) + (beta + Cd)))) + ((((w + Cd1) + (Ad1 + Cd2)) + ((Ad2 + ps) + (C1 + C2))) + (((D1 +
        D2) + (c1 + c2)) + ((xv_max + f_v) + zeta_v))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(m1, m2), A1)),
        nhm_min2(nhm_min2(nhm_min2(A2, phi1), phi2), nhm_min2(nhm_min2(y01, y02), rho))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), Cd2)),
        nhm_min2(nhm_min2(nhm_min2(Ad2, ps), xv_max), nhm_min2(f_v, zeta_v)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(1 - phi2, C1)),
        nhm_min2(nhm_min2(nhm_min2(C2, D1), D2), nhm_min2(c1, c2))))))) {
        if (!nhm_all_finite(p, 31)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < m) || /* m > 0 */
            !(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 <= d2) || /* d2 >= 0 */
            !(0 < m1) || /* m1 > 0 */
            !(0 < m2) || /* m2 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < A2) || /* A2 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < phi2 && phi2 <= 1) || /* phi2 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < y02) || /* y02 > 0 */
            !(0 < rho) || /* rho > 0 */
            !(0 < beta) || /* beta > 0 */
            !(0 < Cd) || /* Cd > 0 */
            !(0 < w) || /* w > 0 */
            !(0 < Cd1) || /* Cd1 > 0 */
            !(0 < Ad1) || /* Ad1 > 0 */
            !(0 < Cd2) || /* Cd2 > 0 */
            !(0 < Ad2) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= C1) || /* C1 >= 0 */
            !(0 <= C2) || /* C2 >= 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 <= c1) || /* c1 >= 0 */
            !(0 <= c2) || /* c2 >= 0 */
            !(0 < xv_max) || /* xv_max > 0 */
            !(0 < f_v) || /* f_v > 0 */
            !(0 < zeta_v)) { /* zeta_v > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t6 = NHM_R(1.4142135623730951);
    const real t7 = NHM_SQRT(1/rho);
    const real t8 = t6*t7;
    const real t10 = -ps;
    const real t11 = Cd*t8*w;
    const real t12 = beta/A1;
    const real t17 = beta/A2;
    const real t19 = -xv_max;
    const real t22 = NHM_R(12.566370614359172)*f_v*zeta_v;
    const real t23 = (f_v*f_v);
    const real t31 = -d2;
    const real t32 = -k2;
    const real t33 = Ad1*Cd1*t8;
    const real t34 = -Ad2*Cd2*t8;
    const real t35 = -xv_max;
    const real t36 = -NHM_R(39.47841760435743)*t23;
    const real t37 = 1/m;
    const real t38 = 1/m1;
    const real t39 = -C1;
    const real t40 = -D1;
    const real t41 = -A1*phi1;
    const real t42 = 1/m2;
    const real t43 = -A2;
    const real t44 = -C2;
    const real t45 = -D2;
    const real t46 = A2*phi2;
    const real t47 = t12/phi1;
    const real t48 = -t11;
    const real t49 = -t10;
    const real t50 = t17/phi2;
    const real t51 = -phi2;
    const real t52 = -c1;
    const real t53 = Cd*t6*t7*w;
    const real t54 = -c2;
    for (i = 0; i < 31; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t11;
    h->c[1] = t12;
    h->c[2] = t17;
    h->c[3] = t19;
    h->c[4] = t22;
    h->c[5] = t31;
    h->c[6] = t32;
    h->c[7] = t33;
    h->c[8] = t34;
    h->c[9] = t35;
    h->c[10] = t36;
    h->c[11] = t37;
    h->c[12] = t38;
    h->c[13] = t39;
    h->c[14] = t40;
    h->c[15] = t41;
    h->c[16] = t42;
    h->c[17] = t43;
    h->c[18] = t44;
    h->c[19] = t45;
    h->c[20] = t46;
    h->c[21] = t47;
    h->c[22] = t48;
    h->c[23] = t49;
    h->c[24] = t50;
    h->c[25] = t51;
    h->c[26] = t52;
    h->c[27] = t53;
    h->c[28] = t54;
    return NHM_OK;
}

int nhm_plant_valve_eval(
    const nhm_plant_valve_hoisted *h,
    const real x[14], const real u[2],
    real xdot[14])
{
    const real x_ = x[0]; /* [m] */
    const real v = x[1]; /* [m/s] */
    const real y1 = x[2]; /* [m] */
    const real v1 = x[3]; /* [m/s] */
    const real y2 = x[4]; /* [m] */
    const real v2 = x[5]; /* [m/s] */
    const real p3 = x[6]; /* [Pa] */
    const real p4 = x[7]; /* [Pa] */
    const real p1 = x[8]; /* [Pa] */
    const real p2 = x[9]; /* [Pa] */
    const real xv1 = x[10]; /* [m] */
    const real dxv1 = x[11]; /* [m/s] */
    const real xv2 = x[12]; /* [m] */
    const real dxv2 = x[13]; /* [m/s] */
    const real uc1 = u[0]; /* [m] */
    const real uc2 = u[1]; /* [m] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    const real xv_max = h->p[28]; /* [m] */
    /* the checks of nhm_plant_valve but those of p (done by nhm_plant_valve_hoist), in its order */
    const real nhm_in = ((((x_ + v) + (y1 + v1)) + ((y2 + v2) + (p3 + p4))) + (((p1 + p2) + (xv1 + dxv1)) + ((xv2 +
        dxv2) + (uc1 + uc2))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2)))
        & (int)(0 <= nhm_min2(nhm_min2(xv_max - NHM_FABS(xv1), xv_max - NHM_FABS(xv2)),
        nhm_min2(nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4),
        nhm_max2(p1, p2)))))))) {
        if (!nhm_all_finite(x, 14) ||
            !nhm_all_finite(u, 2)) {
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
        if (!(-xv_max <= xv1 && xv1 <= xv_max)) { /* spool 1 on its stroke (|xv1| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
        if (!(-xv_max <= xv2 && xv2 <= xv_max)) { /* spool 2 on its stroke (|xv2| <= xv_max) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t0 = -y1;
    const real d1 = h->p[3]; /* [N s/m] */
    const real k1 = h->p[1]; /* [N/m] */
    const real t1 = d1*(-v + v1) + k1*(-t0 - x_);
    const real t2 = -y2;
    const real t31 = h->c[5];
    const real t32 = h->c[6];
    const real t3 = t31*(v - v2) + t32*(t2 + x_);
    const real A1 = h->p[7]; /* [m^2] */
    const real t4 = A1*v1;
    const real t5 = p1 - p3;
    const real t33 = h->c[7];
    const real t9 = t33*nhm_ssqrt(t5);
    const real A2 = h->p[8]; /* [m^2] */
    const real t13 = A2*v2;
    const real t14 = p2 - p4;
    const real t34 = h->c[8];
    const real t15 = t34*nhm_ssqrt(t14);
    const real t11 = h->c[0];
    const real t16 = t11*xv2;
    const real t18 = nhm_sign(dxv1);
    const real t19 = h->c[3];
    const real t20 = nhm_fmin(1, t18 + 1)*nhm_fmin(1, nhm_sign(t19 + xv1) + 1);
    const real t35 = h->c[9];
    const real t21 = nhm_fmin(1, 1 - t18)*nhm_fmin(1, nhm_sign(t35 - xv1) + 1);
    const real t22 = h->c[4];
    const real t36 = h->c[10];
    const real t24 = dxv1*t22 + t36*(uc1 - xv1);
    const real t25 = -t24;
    const real t26 = nhm_sign(dxv2);
    const real t27 = nhm_fmin(1, t26 + 1)*nhm_fmin(1, nhm_sign(t19 + xv2) + 1);
    const real t28 = nhm_fmin(1, 1 - t26)*nhm_fmin(1, nhm_sign(t35 - xv2) + 1);
    const real t29 = dxv2*t22 + t36*(uc2 - xv2);
    const real t30 = -t29;

    /* xdot: state derivative */
    const real dx = v;
    const real t37 = h->c[11];
    const real dv = t37*(t1 + t3);
    const real dy1 = v1;
    const real t38 = h->c[12];
    const real t39 = h->c[13];
    const real t40 = h->c[14];
    const real t41 = h->c[15];
    const real dv1 = t38*(A1*p1 + p3*t41 - t1 + t39*nhm_sign(v1) + t40*v1);
    const real dy2 = v2;
    const real t42 = h->c[16];
    const real t43 = h->c[17];
    const real t44 = h->c[18];
    const real t45 = h->c[19];
    const real t46 = h->c[20];
    const real dv2 = t42*(p2*t43 + p4*t46 - t3 + t44*nhm_sign(v2) + t45*v2);
    const real c1 = h->p[26]; /* [m^3/(s Pa)] */
    const real phi1 = h->p[9]; /* [1] */
    const real t47 = h->c[21];
    const real t48 = h->c[22];
    const real t49 = h->c[23];
    const real dp3 = t47*(c1*t5 + phi1*t4 + t48*xv1*NHM_SQRT(xv1 > 0 ? p3 : -p3 + t49) + t9)/(t0 + y01);
    const real c2 = h->p[27]; /* [m^3/(s Pa)] */
    const real t50 = h->c[24];
    const real t51 = h->c[25];
    const real dp4 = t50*(c2*t14 + t13*t51 - t15 - t16*NHM_SQRT(xv2 > 0 ? p4 : -p4 + t49))/(y02 + y2);
    const real t12 = h->c[1];
    const real t52 = h->c[26];
    const real t53 = h->c[27];
    const real dp1 = t12*(-t4 + t5*t52 + t53*xv1*NHM_SQRT(xv1 > 0 ? -p1 + t49 : p1) - t9)/(y01 + y1);
    const real t17 = h->c[2];
    const real t54 = h->c[28];
    const real dp2 = t17*(t13 + t14*t54 + t15 + t16*NHM_SQRT(xv2 > 0 ? -p2 + t49 : p2))/(t2 + y02);
    const real dxv1_ = dxv1*(-t20 - t21 + 1);
    const real ddxv1 = -t20*nhm_fmax(0, t25) - t21*nhm_fmin(0, t25) - t24;
    const real dxv2_ = dxv2*(-t27 - t28 + 1);
    const real ddxv2 = -t27*nhm_fmax(0, t30) - t28*nhm_fmin(0, t30) - t29;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((dv + dv1) + dv2) + ((dp3 + dp4) + dp1)) + (((dp2 + dxv1_) + ddxv1) + (dxv2_ + ddxv2)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dx) ||
        !isfinite(dv) ||
        !isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dy2) ||
        !isfinite(dv2) ||
        !isfinite(dp3) ||
        !isfinite(dp4) ||
        !isfinite(dp1) ||
        !isfinite(dp2) ||
        !isfinite(dxv1_) ||
        !isfinite(ddxv1) ||
        !isfinite(dxv2_) ||
        !isfinite(ddxv2))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dx;
    xdot[1] = dv;
    xdot[2] = dy1;
    xdot[3] = dv1;
    xdot[4] = dy2;
    xdot[5] = dv2;
    xdot[6] = dp3;
    xdot[7] = dp4;
    xdot[8] = dp1;
    xdot[9] = dp2;
    xdot[10] = dxv1_;
    xdot[11] = ddxv1;
    xdot[12] = dxv2_;
    xdot[13] = ddxv2;
    return NHM_OK;
}
