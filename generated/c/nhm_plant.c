/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     plant nhm
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_plant: Right-hand side of the nhm plant.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 208 operations (sympy count_ops) before cse, 127 after, 88 of them
 * per call of nhm_plant_eval (the rest, of parameters only, in nhm_plant_hoist).
 * Parameter-only factors grouped before cse: no (97 operations per call
 * grouped, 88 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_plant.h"


int nhm_plant(
    const real z[10], const real u[2], const real p[28],
    real zdot[10])
{
    /* z: state */
    const real x = z[0]; /* [m] */
    const real v = z[1]; /* [m/s] */
    const real y1 = z[2]; /* [m] */
    const real v1 = z[3]; /* [m/s] */
    const real y2 = z[4]; /* [m] */
    const real v2 = z[5]; /* [m/s] */
    const real p3 = z[6]; /* [Pa] */
    const real p4 = z[7]; /* [Pa] */
    const real p1 = z[8]; /* [Pa] */
    const real p2 = z[9]; /* [Pa] */

    /* u: spool positions (x_i >= 0 feeds the piston side) */
    const real u1 = u[0]; /* [m] */
    const real u2 = u[1]; /* [m] */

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

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((x + v) + y1) + (v1 + y2)) + (((v2 + p3) + p4) + (p1 + p2))) + ((((u1 + u2) + m) + (k1
        + k2)) + (((d1 + d2) + m1) + (m2 + A1)))) + (((((A2 + phi1) + phi2) + (y01 + y02)) + (((rho
        + beta) + Cd) + (w + Cd1))) + ((((Ad1 + Cd2) + Ad2) + (ps + C1)) + (((C2 + D1) + D2) + (c1 +
        c2)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(m1, m2), A1)),
        nhm_min2(nhm_min2(nhm_min2(A2, phi1), phi2), nhm_min2(y01, y02))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(nhm_min2(w, Cd1), Ad1)),
        nhm_min2(nhm_min2(nhm_min2(Cd2, Ad2), ps), nhm_min2(y01 - NHM_FABS(y1), y02 -
        NHM_FABS(y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(nhm_min2(1 - phi2, C1),
        C2)), nhm_min2(nhm_min2(nhm_min2(D1, D2), c1), nhm_min2(nhm_min2(c2, nhm_min2(nhm_min2(p3,
        p4), nhm_min2(p1, p2))), ps - nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2))))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(u, 2) ||
            !nhm_all_finite(p, 28)) {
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
            !(0 <= c2)) { /* c2 >= 0 */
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

    /* of parameters only (nhm_plant_hoist computes these once) */
    const real t6 = NHM_R(1.4142135623730951);
    const real t7 = NHM_SQRT(1/rho);
    const real t8 = t6*t7;
    const real t10 = -ps;
    const real t11 = Cd*t8*w;
    const real t12 = beta/A1;
    const real t17 = beta/A2;
    const real t18 = -d2;
    const real t19 = -k2;
    const real t20 = Ad1*Cd1*t8;
    const real t21 = -Ad2*Cd2*t8;
    const real t22 = 1/m;
    const real t23 = 1/m1;
    const real t24 = -C1;
    const real t25 = -D1;
    const real t26 = -A1*phi1;
    const real t27 = 1/m2;
    const real t28 = -A2;
    const real t29 = -C2;
    const real t30 = -D2;
    const real t31 = A2*phi2;
    const real t32 = t12/phi1;
    const real t33 = -t11;
    const real t34 = -t10;
    const real t35 = t17/phi2;
    const real t36 = -phi2;
    const real t37 = -c1;
    const real t38 = Cd*t6*t7*w;
    const real t39 = -c2;

    /* common subexpressions */
    const real t0 = -y1;
    const real t1 = d1*(-v + v1) + k1*(-t0 - x);
    const real t2 = -y2;
    const real t3 = t18*(v - v2) + t19*(t2 + x);
    const real t4 = A1*v1;
    const real t5 = p1 - p3;
    const real t9 = t20*nhm_ssqrt(t5);
    const real t13 = A2*v2;
    const real t14 = p2 - p4;
    const real t15 = t21*nhm_ssqrt(t14);
    const real t16 = t11*u2;

    /* zdot: state derivative */
    const real dx = v;
    const real dv = t22*(t1 + t3);
    const real dy1 = v1;
    const real dv1 = t23*(A1*p1 + p3*t26 - t1 + t24*nhm_sign(v1) + t25*v1);
    const real dy2 = v2;
    const real dv2 = t27*(p2*t28 + p4*t31 + t29*nhm_sign(v2) - t3 + t30*v2);
    const real dp3 = t32*(c1*t5 + phi1*t4 + t33*u1*NHM_SQRT(u1 > 0 ? p3 : -p3 + t34) + t9)/(t0 + y01);
    const real dp4 = t35*(c2*t14 + t13*t36 - t15 - t16*NHM_SQRT(u2 > 0 ? p4 : -p4 + t34))/(y02 + y2);
    const real dp1 = t12*(t37*t5 + t38*u1*NHM_SQRT(u1 > 0 ? -p1 + t34 : p1) - t4 - t9)/(y01 + y1);
    const real dp2 = t17*(t13 + t14*t39 + t15 + t16*NHM_SQRT(u2 > 0 ? -p2 + t34 : p2))/(t2 + y02);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((dv + dv1) + (dv2 + dp3)) + ((dp4 + dp1) + dp2));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dx) ||
        !isfinite(dv) ||
        !isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dy2) ||
        !isfinite(dv2) ||
        !isfinite(dp3) ||
        !isfinite(dp4) ||
        !isfinite(dp1) ||
        !isfinite(dp2))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    zdot[0] = dx;
    zdot[1] = dv;
    zdot[2] = dy1;
    zdot[3] = dv1;
    zdot[4] = dy2;
    zdot[5] = dv2;
    zdot[6] = dp3;
    zdot[7] = dp4;
    zdot[8] = dp1;
    zdot[9] = dp2;
    return NHM_OK;
}

int nhm_plant_hoist(nhm_plant_hoisted *h, const real p[28])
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
    int i;
    /* the checks of nhm_plant on p, in its order: fast path, then one by one */
    const real nhm_in = (((((m + k1) + (k2 + d1)) + ((d2 + m1) + m2)) + (((A1 + A2) + (phi1 + phi2)) + ((y01 + y02)
        + rho))) + ((((beta + Cd) + (w + Cd1)) + ((Ad1 + Cd2) + Ad2)) + (((ps + C1) + (C2 + D1)) +
        ((D2 + c1) + c2))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(nhm_min2(A1, A2), phi1), nhm_min2(phi2, y01))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y02, rho), beta), nhm_min2(Cd, w)),
        nhm_min2(nhm_min2(nhm_min2(Cd1, Ad1), Cd2), nhm_min2(Ad2, ps)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(1 - phi2, C1)),
        nhm_min2(nhm_min2(nhm_min2(C2, D1), D2), nhm_min2(c1, c2))))))) {
        if (!nhm_all_finite(p, 28)) {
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
            !(0 <= c2)) { /* c2 >= 0 */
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
    const real t18 = -d2;
    const real t19 = -k2;
    const real t20 = Ad1*Cd1*t8;
    const real t21 = -Ad2*Cd2*t8;
    const real t22 = 1/m;
    const real t23 = 1/m1;
    const real t24 = -C1;
    const real t25 = -D1;
    const real t26 = -A1*phi1;
    const real t27 = 1/m2;
    const real t28 = -A2;
    const real t29 = -C2;
    const real t30 = -D2;
    const real t31 = A2*phi2;
    const real t32 = t12/phi1;
    const real t33 = -t11;
    const real t34 = -t10;
    const real t35 = t17/phi2;
    const real t36 = -phi2;
    const real t37 = -c1;
    const real t38 = Cd*t6*t7*w;
    const real t39 = -c2;
    for (i = 0; i < 28; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t11;
    h->c[1] = t12;
    h->c[2] = t17;
    h->c[3] = t18;
    h->c[4] = t19;
    h->c[5] = t20;
    h->c[6] = t21;
    h->c[7] = t22;
    h->c[8] = t23;
    h->c[9] = t24;
    h->c[10] = t25;
    h->c[11] = t26;
    h->c[12] = t27;
    h->c[13] = t28;
    h->c[14] = t29;
    h->c[15] = t30;
    h->c[16] = t31;
    h->c[17] = t32;
    h->c[18] = t33;
    h->c[19] = t34;
    h->c[20] = t35;
    h->c[21] = t36;
    h->c[22] = t37;
    h->c[23] = t38;
    h->c[24] = t39;
    return NHM_OK;
}

int nhm_plant_eval(
    const nhm_plant_hoisted *h,
    const real z[10], const real u[2],
    real zdot[10])
{
    const real x = z[0]; /* [m] */
    const real v = z[1]; /* [m/s] */
    const real y1 = z[2]; /* [m] */
    const real v1 = z[3]; /* [m/s] */
    const real y2 = z[4]; /* [m] */
    const real v2 = z[5]; /* [m/s] */
    const real p3 = z[6]; /* [Pa] */
    const real p4 = z[7]; /* [Pa] */
    const real p1 = z[8]; /* [Pa] */
    const real p2 = z[9]; /* [Pa] */
    const real u1 = u[0]; /* [m] */
    const real u2 = u[1]; /* [m] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    /* the checks of nhm_plant but those of p (done by nhm_plant_hoist), in its order */
    const real nhm_in = ((((x + v) + y1) + ((v1 + y2) + v2)) + (((p3 + p4) + p1) + ((p2 + u1) + u2)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4),
        nhm_max2(p1, p2))))))) {
        if (!nhm_all_finite(z, 10) ||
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
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t0 = -y1;
    const real d1 = h->p[3]; /* [N s/m] */
    const real k1 = h->p[1]; /* [N/m] */
    const real t1 = d1*(-v + v1) + k1*(-t0 - x);
    const real t2 = -y2;
    const real t18 = h->c[3];
    const real t19 = h->c[4];
    const real t3 = t18*(v - v2) + t19*(t2 + x);
    const real A1 = h->p[7]; /* [m^2] */
    const real t4 = A1*v1;
    const real t5 = p1 - p3;
    const real t20 = h->c[5];
    const real t9 = t20*nhm_ssqrt(t5);
    const real A2 = h->p[8]; /* [m^2] */
    const real t13 = A2*v2;
    const real t14 = p2 - p4;
    const real t21 = h->c[6];
    const real t15 = t21*nhm_ssqrt(t14);
    const real t11 = h->c[0];
    const real t16 = t11*u2;

    /* zdot: state derivative */
    const real dx = v;
    const real t22 = h->c[7];
    const real dv = t22*(t1 + t3);
    const real dy1 = v1;
    const real t23 = h->c[8];
    const real t24 = h->c[9];
    const real t25 = h->c[10];
    const real t26 = h->c[11];
    const real dv1 = t23*(A1*p1 + p3*t26 - t1 + t24*nhm_sign(v1) + t25*v1);
    const real dy2 = v2;
    const real t27 = h->c[12];
    const real t28 = h->c[13];
    const real t29 = h->c[14];
    const real t30 = h->c[15];
    const real t31 = h->c[16];
    const real dv2 = t27*(p2*t28 + p4*t31 + t29*nhm_sign(v2) - t3 + t30*v2);
    const real c1 = h->p[26]; /* [m^3/(s Pa)] */
    const real phi1 = h->p[9]; /* [1] */
    const real t32 = h->c[17];
    const real t33 = h->c[18];
    const real t34 = h->c[19];
    const real dp3 = t32*(c1*t5 + phi1*t4 + t33*u1*NHM_SQRT(u1 > 0 ? p3 : -p3 + t34) + t9)/(t0 + y01);
    const real c2 = h->p[27]; /* [m^3/(s Pa)] */
    const real t35 = h->c[20];
    const real t36 = h->c[21];
    const real dp4 = t35*(c2*t14 + t13*t36 - t15 - t16*NHM_SQRT(u2 > 0 ? p4 : -p4 + t34))/(y02 + y2);
    const real t12 = h->c[1];
    const real t37 = h->c[22];
    const real t38 = h->c[23];
    const real dp1 = t12*(t37*t5 + t38*u1*NHM_SQRT(u1 > 0 ? -p1 + t34 : p1) - t4 - t9)/(y01 + y1);
    const real t17 = h->c[2];
    const real t39 = h->c[24];
    const real dp2 = t17*(t13 + t14*t39 + t15 + t16*NHM_SQRT(u2 > 0 ? -p2 + t34 : p2))/(t2 + y02);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = (((dv + dv1) + (dv2 + dp3)) + ((dp4 + dp1) + dp2));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dx) ||
        !isfinite(dv) ||
        !isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dy2) ||
        !isfinite(dv2) ||
        !isfinite(dp3) ||
        !isfinite(dp4) ||
        !isfinite(dp1) ||
        !isfinite(dp2))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    zdot[0] = dx;
    zdot[1] = dv;
    zdot[2] = dy1;
    zdot[3] = dv1;
    zdot[4] = dy2;
    zdot[5] = dv2;
    zdot[6] = dp3;
    zdot[7] = dp4;
    zdot[8] = dp1;
    zdot[9] = dp2;
    return NHM_OK;
}
