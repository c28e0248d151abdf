/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     plant reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_reduced_plant: Right-hand side of the reduced plant.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 96 operations (sympy count_ops) before cse, 66 after, 40 of them
 * per call of nhm_reduced_plant_eval (the rest, of parameters only, in nhm_reduced_plant_hoist).
 * Parameter-only factors grouped before cse: no (41 operations per call
 * grouped, 40 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_reduced_plant.h"


int nhm_reduced_plant(
    const real x[4], const real u[1], const real p[16],
    real xdot[4])
{
    /* x: state */
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */

    /* u: spool positions (x_i >= 0 feeds the piston side) */
    const real u1 = u[0]; /* [m] */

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

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((y1 + v1) + p3) + ((p1 + u1) + k1)) + (((d1 + m1) + A1) + (phi1 + y01))) + ((((rho +
        beta) + Cd) + (w + Cd1)) + (((Ad1 + ps) + C1) + (D1 + c1))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), nhm_min2(A1, phi1)), nhm_min2(nhm_min2(y01,
        rho), beta)), nhm_min2(nhm_min2(nhm_min2(Cd, w), Cd1), nhm_min2(nhm_min2(Ad1, ps), y01 -
        NHM_FABS(y1)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), nhm_min2(C1, D1)), nhm_min2(nhm_min2(c1,
        nhm_min2(p3, p1)), ps - nhm_max2(p3, p1))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(x, 4) ||
            !nhm_all_finite(u, 1) ||
            !nhm_all_finite(p, 16)) {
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
            !(0 <= C1) || /* C1 >= 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= c1)) { /* c1 >= 0 */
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

    /* of parameters only (nhm_reduced_plant_hoist computes these once) */
    const real t2 = NHM_R(1.4142135623730951);
    const real t3 = NHM_SQRT(1/rho);
    const real t4 = t2*t3;
    const real t6 = -ps;
    const real t7 = beta/A1;
    const real t8 = Ad1*Cd1*t4;
    const real t9 = 1/m1;
    const real t10 = -C1;
    const real t11 = -D1;
    const real t12 = -d1;
    const real t13 = -k1;
    const real t14 = -A1*phi1;
    const real t15 = t7/phi1;
    const real t16 = -Cd*t4*w;
    const real t17 = -t6;
    const real t18 = -c1;
    const real t19 = Cd*t2*t3*w;

    /* common subexpressions */
    const real t0 = A1*v1;
    const real t1 = p1 - p3;
    const real t5 = t8*nhm_ssqrt(t1);

    /* xdot: state derivative */
    const real dy1 = v1;
    const real dv1 = t9*(A1*p1 + p3*t14 + t10*nhm_sign(v1) + t11*v1 + t12*v1 + t13*y1);
    const real dp3 = t15*(c1*t1 + phi1*t0 + t16*u1*NHM_SQRT(u1 > 0 ? p3 : -p3 + t17) + t5)/(y01 - y1);
    const real dp1 = t7*(-t0 + t1*t18 + t19*u1*NHM_SQRT(u1 > 0 ? -p1 + t17 : p1) - t5)/(y01 + y1);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((dv1 + dp3) + dp1);
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dp3) ||
        !isfinite(dp1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dy1;
    xdot[1] = dv1;
    xdot[2] = dp3;
    xdot[3] = dp1;
    return NHM_OK;
}

int nhm_reduced_plant_hoist(nhm_reduced_plant_hoisted *h, const real p[16])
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
    int i;
    /* the checks of nhm_reduced_plant on p, in its order: fast path, then one by one */
    const real nhm_in = ((((k1 + d1) + (m1 + A1)) + ((phi1 + y01) + (rho + beta))) + (((Cd + w) + (Cd1 + Ad1)) +
        ((ps + C1) + (D1 + c1))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(nhm_min2(phi1, y01), rho)),
        nhm_min2(nhm_min2(nhm_min2(beta, Cd), w), nhm_min2(nhm_min2(Cd1, Ad1), ps))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), C1), nhm_min2(D1, c1)))))) {
        if (!nhm_all_finite(p, 16)) {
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
            !(0 <= C1) || /* C1 >= 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= c1)) { /* c1 >= 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t2 = NHM_R(1.4142135623730951);
    const real t3 = NHM_SQRT(1/rho);
    const real t4 = t2*t3;
    const real t6 = -ps;
    const real t7 = beta/A1;
    const real t8 = Ad1*Cd1*t4;
    const real t9 = 1/m1;
    const real t10 = -C1;
    const real t11 = -D1;
    const real t12 = -d1;
    const real t13 = -k1;
    const real t14 = -A1*phi1;
    const real t15 = t7/phi1;
    const real t16 = -Cd*t4*w;
    const real t17 = -t6;
    const real t18 = -c1;
    const real t19 = Cd*t2*t3*w;
    for (i = 0; i < 16; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t7;
    h->c[1] = t8;
    h->c[2] = t9;
    h->c[3] = t10;
    h->c[4] = t11;
    h->c[5] = t12;
    h->c[6] = t13;
    h->c[7] = t14;
    h->c[8] = t15;
    h->c[9] = t16;
    h->c[10] = t17;
    h->c[11] = t18;
    h->c[12] = t19;
    return NHM_OK;
}

int nhm_reduced_plant_eval(
    const nhm_reduced_plant_hoisted *h,
    const real x[4], const real u[1],
    real xdot[4])
{
    const real y1 = x[0]; /* [m] */
    const real v1 = x[1]; /* [m/s] */
    const real p3 = x[2]; /* [Pa] */
    const real p1 = x[3]; /* [Pa] */
    const real u1 = u[0]; /* [m] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[12]; /* [Pa] */
    /* the checks of nhm_reduced_plant but those of p (done by nhm_reduced_plant_hoist), in its order */
    const real nhm_in = (((y1 + v1) + p3) + (p1 + u1));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < y01 - NHM_FABS(y1))
        & (int)(0 <= nhm_min2(nhm_min2(p3, p1), ps - nhm_max2(p3, p1)))))) {
        if (!nhm_all_finite(x, 4) ||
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
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real A1 = h->p[3]; /* [m^2] */
    const real t0 = A1*v1;
    const real t1 = p1 - p3;
    const real t8 = h->c[1];
    const real t5 = t8*nhm_ssqrt(t1);

    /* xdot: state derivative */
    const real dy1 = v1;
    const real t10 = h->c[3];
    const real t11 = h->c[4];
    const real t12 = h->c[5];
    const real t13 = h->c[6];
    const real t14 = h->c[7];
    const real t9 = h->c[2];
    const real dv1 = t9*(A1*p1 + p3*t14 + t10*nhm_sign(v1) + t11*v1 + t12*v1 + t13*y1);
    const real c1 = h->p[15]; /* [m^3/(s Pa)] */
    const real phi1 = h->p[4]; /* [1] */
    const real t15 = h->c[8];
    const real t16 = h->c[9];
    const real t17 = h->c[10];
    const real dp3 = t15*(c1*t1 + phi1*t0 + t16*u1*NHM_SQRT(u1 > 0 ? p3 : -p3 + t17) + t5)/(y01 - y1);
    const real t18 = h->c[11];
    const real t19 = h->c[12];
    const real t7 = h->c[0];
    const real dp1 = t7*(-t0 + t1*t18 + t19*u1*NHM_SQRT(u1 > 0 ? -p1 + t17 : p1) - t5)/(y01 + y1);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((dv1 + dp3) + dp1);
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(dy1) ||
        !isfinite(dv1) ||
        !isfinite(dp3) ||
        !isfinite(dp1))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xdot[0] = dy1;
    xdot[1] = dv1;
    xdot[2] = dp3;
    xdot[3] = dp1;
    return NHM_OK;
}
