/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     observer reduced
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_reduced_observer: Velocity observer of the reduced plant: the estimate at this sample.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 2457 operations (sympy count_ops) before cse, 152 after, 133 of them
 * per call of nhm_reduced_observer_eval (the rest, of parameters only, in nhm_reduced_observer_hoist).
 * Parameter-only factors grouped before cse: no (133 operations per call
 * grouped, 133 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_reduced_observer.h"


int nhm_reduced_observer(
    const real xhat_prev[3], const real y_prev[1], const real pr_prev[2], const real y[1], const real pr[2], const real dt[1], const real p[10],
    real xhat[3])
{
    /* xhat_prev: observer state at the previous sample: positions, velocities, disturbance forces per body */
    const real y1_hat_prev = xhat_prev[0]; /* [m] */
    const real v1_hat_prev = xhat_prev[1]; /* [m/s] */
    const real F_y1_hat_prev = xhat_prev[2]; /* [N] */

    /* y_prev: measured positions at the previous sample */
    const real y1_prev = y_prev[0]; /* [m] */

    /* pr_prev: measured chamber pressures at the previous sample */
    const real p3_prev = pr_prev[0]; /* [Pa] */
    const real p1_prev = pr_prev[1]; /* [Pa] */

    /* y: measured positions at the current sample */
    const real y1 = y[0]; /* [m] */

    /* pr: measured chamber pressures at the current sample */
    const real p3 = pr[0]; /* [Pa] */
    const real p1 = pr[1]; /* [Pa] */

    /* dt: time from the previous sample to this one */
    const real dt_ = dt[0]; /* [s] */

    /* p: parameters, SI; defaults in the header's initializer */
    const real k1 = p[0]; /* [N/m] */
    const real d1 = p[1]; /* [N s/m] */
    const real m1 = p[2]; /* [kg] */
    const real A1 = p[3]; /* [m^2] */
    const real phi1 = p[4]; /* [1] */
    const real y01 = p[5]; /* [m] */
    const real ps = p[6]; /* [Pa] */
    const real D1 = p[7]; /* [N s/m] */
    const real t_obs = p[8]; /* [s] */
    const real zeta_obs = p[9]; /* [1] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((y1_hat_prev + v1_hat_prev) + F_y1_hat_prev) + (y1_prev + p3_prev)) + (((p1_prev + y1) +
        p3) + (p1 + dt_))) + ((((k1 + d1) + m1) + (A1 + phi1)) + (((y01 + ps) + D1) + (t_obs +
        zeta_obs))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(k1, m1), A1), nhm_min2(phi1, y01)),
        nhm_min2(nhm_min2(nhm_min2(ps, t_obs), zeta_obs), nhm_min2(y01 - NHM_FABS(y1_prev), y01 -
        NHM_FABS(y1)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, 1 - phi1), D1), nhm_min2(nhm_min2(1 - zeta_obs,
        nhm_min2(nhm_min2(p3_prev, p1_prev), nhm_min2(p3, p1))), ps - nhm_max2(nhm_max2(p3_prev,
        p1_prev), nhm_max2(p3, p1)))))
        & (int)(0 < dt_) & (int)(dt_ < NHM_R(2.0)*t_obs)))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(xhat_prev, 3) ||
            !nhm_all_finite(y_prev, 1) ||
            !nhm_all_finite(pr_prev, 2) ||
            !nhm_all_finite(y, 1) ||
            !nhm_all_finite(pr, 2) ||
            !nhm_all_finite(dt, 1) ||
            !nhm_all_finite(p, 10)) {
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
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 < t_obs) || /* t_obs > 0: the observer's gains divide by its time constant */
            !(0 < zeta_obs && zeta_obs <= 1)) { /* zeta_obs in (0, 1]: the observer's error poles all have modulus 1/t_obs only for damping in (0, 1], which its dt bound relies on */
            return NHM_ERR_PARAM;
        }
        /* physical domain: outside it the model is not defined */
        if (!(-y01 < y1_prev && y1_prev < y01)) { /* piston 1 inside its stroke (|y1| < y01), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3_prev && p3_prev <= ps)) { /* pressure p3 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1_prev && p1_prev <= ps)) { /* pressure p1 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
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
        if (!(0 < dt_ && dt_ < NHM_R(2.0)*t_obs)) { /* sample time 0 < dt < 2 t_obs (the RK4 update's stability) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_reduced_observer_hoist computes these once) */
    const real t1 = 2*zeta_obs + 1;
    const real t2 = 1/m1;
    const real t3 = t2*(-D1 - d1);
    const real t4 = t1/t_obs + t3;
    const real t11 = k1*t2;
    const real t12 = A1*phi1;
    const real t13 = t1/(t_obs*t_obs) - t11 + t3*t4;
    const real t20 = m1/(t_obs*t_obs*t_obs);
    const real t39 = -t12;
    const real t40 = -t11;

    /* common subexpressions */
    const real t0 = -y1_hat_prev + y1_prev;
    const real t5 = t0*t4;
    const real t6 = (NHM_R(0.5))*dt_;
    const real t7 = t6*(t5 + v1_hat_prev) + y1_hat_prev;
    const real t8 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t9 = -t7 - t8;
    const real t10 = t4*t9;
    const real t14 = F_y1_hat_prev*t2 + t0*t13 + t2*(A1*p1_prev + p3_prev*t39) + t3*v1_hat_prev + t40*y1_hat_prev;
    const real t15 = dt_*t14;
    const real t16 = (NHM_R(0.5))*t15 + v1_hat_prev;
    const real t17 = t6*(t10 + t16) + y1_hat_prev;
    const real t18 = -t17 - t8;
    const real t19 = t18*t4;
    const real t21 = t0*t20;
    const real t22 = t2*(F_y1_hat_prev + t21*t6);
    const real t23 = t2*(A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t39*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev));
    const real t24 = t11*t7;
    const real t25 = t13*t9;
    const real t26 = t16*t3;
    const real t27 = dt_*(t22 + t23 - t24 + t25 + t26);
    const real t28 = (NHM_R(0.5))*t27 + v1_hat_prev;
    const real t29 = dt_*(t19 + t28) + y1_hat_prev;
    const real t30 = -t29 + y1;
    const real t31 = t20*t9;
    const real t32 = t2*(F_y1_hat_prev + t31*t6);
    const real t33 = t11*t17;
    const real t34 = t13*t18;
    const real t35 = t28*t3;
    const real t36 = dt_*(t23 + t32 - t33 + t34 + t35);
    const real t37 = (NHM_R(0.16666666666666666))*dt_;
    const real t38 = t18*t20;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real y1_hat = t37*(2*t10 + t15 + 2*t19 + t27 + t30*t4 + t36 + t5 + 6*v1_hat_prev) + y1_hat_prev;
    const real v1_hat = t37*(t13*t30 + t14 + t2*(F_y1_hat_prev + dt_*t38) + t2*(A1*p1 + p3*t39) + 2*t22 + 4*t23 - 2*t24 + 2*t25 + 2*t26 + t29*t40 + t3*(t36 + v1_hat_prev) + 2*t32 - 2*t33 + 2*t34 + 2*t35) + v1_hat_prev;
    const real F_y1_hat = F_y1_hat_prev + t37*(t20*t30 + t21 + 2*t31 + 2*t38);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((y1_hat + v1_hat) + F_y1_hat);
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(y1_hat) ||
        !isfinite(v1_hat) ||
        !isfinite(F_y1_hat))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xhat[0] = y1_hat;
    xhat[1] = v1_hat;
    xhat[2] = F_y1_hat;
    return NHM_OK;
}

int nhm_reduced_observer_hoist(nhm_reduced_observer_hoisted *h, const real p[10])
{
    const real k1 = p[0]; /* [N/m] */
    const real d1 = p[1]; /* [N s/m] */
    const real m1 = p[2]; /* [kg] */
    const real A1 = p[3]; /* [m^2] */
    const real phi1 = p[4]; /* [1] */
    const real y01 = p[5]; /* [m] */
    const real ps = p[6]; /* [Pa] */
    const real D1 = p[7]; /* [N s/m] */
    const real t_obs = p[8]; /* [s] */
    const real zeta_obs = p[9]; /* [1] */
    int i;
    /* the checks of nhm_reduced_observer on p, in its order: fast path, then one by one */
    const real nhm_in = ((((k1 + d1) + m1) + (A1 + phi1)) + (((y01 + ps) + D1) + (t_obs + zeta_obs)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(k1, m1), nhm_min2(A1, phi1)), nhm_min2(nhm_min2(y01, ps),
        nhm_min2(t_obs, zeta_obs))))
        & (int)(0 <= nhm_min2(nhm_min2(d1, 1 - phi1), nhm_min2(D1, 1 - zeta_obs)))))) {
        if (!nhm_all_finite(p, 10)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < k1) || /* k1 > 0 */
            !(0 <= d1) || /* d1 >= 0 */
            !(0 < m1) || /* m1 > 0 */
            !(0 < A1) || /* A1 > 0 */
            !(0 < phi1 && phi1 <= 1) || /* phi1 in (0, 1] */
            !(0 < y01) || /* y01 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 < t_obs) || /* t_obs > 0 */
            !(0 < zeta_obs && zeta_obs <= 1)) { /* zeta_obs in (0, 1] */
            return NHM_ERR_PARAM;
        }
    }
    const real t1 = 2*zeta_obs + 1;
    const real t2 = 1/m1;
    const real t3 = t2*(-D1 - d1);
    const real t4 = t1/t_obs + t3;
    const real t11 = k1*t2;
    const real t12 = A1*phi1;
    const real t13 = t1/(t_obs*t_obs) - t11 + t3*t4;
    const real t20 = m1/(t_obs*t_obs*t_obs);
    const real t39 = -t12;
    const real t40 = -t11;
    for (i = 0; i < 10; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t2;
    h->c[1] = t3;
    h->c[2] = t4;
    h->c[3] = t11;
    h->c[4] = t13;
    h->c[5] = t20;
    h->c[6] = t39;
    h->c[7] = t40;
    return NHM_OK;
}

int nhm_reduced_observer_eval(
    const nhm_reduced_observer_hoisted *h,
    const real xhat_prev[3], const real y_prev[1], const real pr_prev[2], const real y[1], const real pr[2], const real dt[1],
    real xhat[3])
{
    const real y1_hat_prev = xhat_prev[0]; /* [m] */
    const real v1_hat_prev = xhat_prev[1]; /* [m/s] */
    const real F_y1_hat_prev = xhat_prev[2]; /* [N] */
    const real y1_prev = y_prev[0]; /* [m] */
    const real p3_prev = pr_prev[0]; /* [Pa] */
    const real p1_prev = pr_prev[1]; /* [Pa] */
    const real y1 = y[0]; /* [m] */
    const real p3 = pr[0]; /* [Pa] */
    const real p1 = pr[1]; /* [Pa] */
    const real dt_ = dt[0]; /* [s] */
    const real y01 = h->p[5]; /* [m] */
    const real ps = h->p[6]; /* [Pa] */
    const real t_obs = h->p[8]; /* [s] */
    /* the checks of nhm_reduced_observer but those of p (done by nhm_reduced_observer_hoist), in its order */
    const real nhm_in = ((((y1_hat_prev + v1_hat_prev) + F_y1_hat_prev) + (y1_prev + p3_prev)) + (((p1_prev + y1) +
        p3) + (p1 + dt_)));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1_prev), y01 - NHM_FABS(y1)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3_prev, p1_prev), nhm_min2(p3, p1)), ps -
        nhm_max2(nhm_max2(p3_prev, p1_prev), nhm_max2(p3, p1))))
        & (int)(0 < dt_) & (int)(dt_ < NHM_R(2.0)*t_obs)))) {
        if (!nhm_all_finite(xhat_prev, 3) ||
            !nhm_all_finite(y_prev, 1) ||
            !nhm_all_finite(pr_prev, 2) ||
            !nhm_all_finite(y, 1) ||
            !nhm_all_finite(pr, 2) ||
            !nhm_all_finite(dt, 1)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(-y01 < y1_prev && y1_prev < y01)) { /* piston 1 inside its stroke (|y1| < y01), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3_prev && p3_prev <= ps)) { /* pressure p3 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1_prev && p1_prev <= ps)) { /* pressure p1 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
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
        if (!(0 < dt_ && dt_ < NHM_R(2.0)*t_obs)) { /* sample time 0 < dt < 2 t_obs (the RK4 update's stability) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t0 = -y1_hat_prev + y1_prev;
    const real t4 = h->c[2];
    const real t5 = t0*t4;
    const real t6 = (NHM_R(0.5))*dt_;
    const real t7 = t6*(t5 + v1_hat_prev) + y1_hat_prev;
    const real t8 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t9 = -t7 - t8;
    const real t10 = t4*t9;
    const real A1 = h->p[3]; /* [m^2] */
    const real t13 = h->c[4];
    const real t2 = h->c[0];
    const real t3 = h->c[1];
    const real t39 = h->c[6];
    const real t40 = h->c[7];
    const real t14 = F_y1_hat_prev*t2 + t0*t13 + t2*(A1*p1_prev + p3_prev*t39) + t3*v1_hat_prev + t40*y1_hat_prev;
    const real t15 = dt_*t14;
    const real t16 = (NHM_R(0.5))*t15 + v1_hat_prev;
    const real t17 = t6*(t10 + t16) + y1_hat_prev;
    const real t18 = -t17 - t8;
    const real t19 = t18*t4;
    const real t20 = h->c[5];
    const real t21 = t0*t20;
    const real t22 = t2*(F_y1_hat_prev + t21*t6);
    const real t23 = t2*(A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t39*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev));
    const real t11 = h->c[3];
    const real t24 = t11*t7;
    const real t25 = t13*t9;
    const real t26 = t16*t3;
    const real t27 = dt_*(t22 + t23 - t24 + t25 + t26);
    const real t28 = (NHM_R(0.5))*t27 + v1_hat_prev;
    const real t29 = dt_*(t19 + t28) + y1_hat_prev;
    const real t30 = -t29 + y1;
    const real t31 = t20*t9;
    const real t32 = t2*(F_y1_hat_prev + t31*t6);
    const real t33 = t11*t17;
    const real t34 = t13*t18;
    const real t35 = t28*t3;
    const real t36 = dt_*(t23 + t32 - t33 + t34 + t35);
    const real t37 = (NHM_R(0.16666666666666666))*dt_;
    const real t38 = t18*t20;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real y1_hat = t37*(2*t10 + t15 + 2*t19 + t27 + t30*t4 + t36 + t5 + 6*v1_hat_prev) + y1_hat_prev;
    const real v1_hat = t37*(t13*t30 + t14 + t2*(F_y1_hat_prev + dt_*t38) + t2*(A1*p1 + p3*t39) + 2*t22 + 4*t23 - 2*t24 + 2*t25 + 2*t26 + t29*t40 + t3*(t36 + v1_hat_prev) + 2*t32 - 2*t33 + 2*t34 + 2*t35) + v1_hat_prev;
    const real F_y1_hat = F_y1_hat_prev + t37*(t20*t30 + t21 + 2*t31 + 2*t38);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((y1_hat + v1_hat) + F_y1_hat);
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(y1_hat) ||
        !isfinite(v1_hat) ||
        !isfinite(F_y1_hat))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xhat[0] = y1_hat;
    xhat[1] = v1_hat;
    xhat[2] = F_y1_hat;
    return NHM_OK;
}
