/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     observer nhm
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_observer: Velocity observer of the nhm plant: the estimate at this sample.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 51399 operations (sympy count_ops) before cse, 672 after, 587 of them
 * per call of nhm_observer_eval (the rest, of parameters only, in nhm_observer_hoist).
 * Parameter-only factors grouped before cse: no (587 operations per call
 * grouped, 587 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_observer.h"


int nhm_observer(
    const real xhat_prev[9], const real y_prev[3], const real pr_prev[4], const real y[3], const real pr[4], const real dt[1], const real p[18],
    real xhat[9])
{
    /* xhat_prev: observer state at the previous sample: positions, velocities, disturbance forces per body */
    const real x_hat_prev = xhat_prev[0]; /* [m] */
    const real y1_hat_prev = xhat_prev[1]; /* [m] */
    const real y2_hat_prev = xhat_prev[2]; /* [m] */
    const real v_hat_prev = xhat_prev[3]; /* [m/s] */
    const real v1_hat_prev = xhat_prev[4]; /* [m/s] */
    const real v2_hat_prev = xhat_prev[5]; /* [m/s] */
    const real F_x_hat_prev = xhat_prev[6]; /* [N] */
    const real F_y1_hat_prev = xhat_prev[7]; /* [N] */
    const real F_y2_hat_prev = xhat_prev[8]; /* [N] */

    /* y_prev: measured positions at the previous sample */
    const real x_prev = y_prev[0]; /* [m] */
    const real y1_prev = y_prev[1]; /* [m] */
    const real y2_prev = y_prev[2]; /* [m] */

    /* pr_prev: measured chamber pressures at the previous sample */
    const real p3_prev = pr_prev[0]; /* [Pa] */
    const real p4_prev = pr_prev[1]; /* [Pa] */
    const real p1_prev = pr_prev[2]; /* [Pa] */
    const real p2_prev = pr_prev[3]; /* [Pa] */

    /* y: measured positions at the current sample */
    const real x = y[0]; /* [m] */
    const real y1 = y[1]; /* [m] */
    const real y2 = y[2]; /* [m] */

    /* pr: measured chamber pressures at the current sample */
    const real p3 = pr[0]; /* [Pa] */
    const real p4 = pr[1]; /* [Pa] */
    const real p1 = pr[2]; /* [Pa] */
    const real p2 = pr[3]; /* [Pa] */

    /* dt: time from the previous sample to this one */
    const real dt_ = dt[0]; /* [s] */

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
    const real ps = p[13]; /* [Pa] */
    const real D1 = p[14]; /* [N s/m] */
    const real D2 = p[15]; /* [N s/m] */
    const real t_obs = p[16]; /* [s] */
    const real zeta_obs = p[17]; /* [1] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = ((((((x_hat_prev + y1_hat_prev) + y2_hat_prev) + ((v_hat_prev + v1_hat_prev) + v2_hat_prev))
        + (((F_x_hat_prev + F_y1_hat_prev) + F_y2_hat_prev) + (x_prev + y1_prev))) + ((((y2_prev +
        p3_prev) + p4_prev) + (p1_prev + p2_prev)) + (((x + y1) + y2) + (p3 + p4)))) + (((((p1 + p2)
        + dt_) + ((m + k1) + k2)) + (((d1 + d2) + m1) + (m2 + A1))) + ((((A2 + phi1) + phi2) + (y01
        + y02)) + (((ps + D1) + D2) + (t_obs + zeta_obs)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(A1, A2), nhm_min2(phi1, phi2))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(y01,
        y02), ps), nhm_min2(t_obs, zeta_obs)), nhm_min2(nhm_min2(y01 - NHM_FABS(y1_prev), y02 -
        NHM_FABS(y2_prev)), nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(1 - phi2, D1)),
        nhm_min2(nhm_min2(D2, 1 - zeta_obs), nhm_min2(nhm_min2(nhm_min2(nhm_min2(p3_prev, p4_prev),
        nhm_min2(p1_prev, p2_prev)), nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2))), ps -
        nhm_max2(nhm_max2(nhm_max2(p3_prev, p4_prev), nhm_max2(p1_prev, p2_prev)),
        nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2)))))))
        & (int)(0 < dt_) & (int)(dt_ < NHM_R(2.0)*t_obs)))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(xhat_prev, 9) ||
            !nhm_all_finite(y_prev, 3) ||
            !nhm_all_finite(pr_prev, 4) ||
            !nhm_all_finite(y, 3) ||
            !nhm_all_finite(pr, 4) ||
            !nhm_all_finite(dt, 1) ||
            !nhm_all_finite(p, 18)) {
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
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 < t_obs) || /* t_obs > 0: the observer's gains divide by its time constant */
            !(0 < zeta_obs && zeta_obs <= 1)) { /* zeta_obs in (0, 1]: the observer's error poles all have modulus 1/t_obs only for damping in (0, 1], which its dt bound relies on */
            return NHM_ERR_PARAM;
        }
        /* physical domain: outside it the model is not defined */
        if (!(-y01 < y1_prev && y1_prev < y01)) { /* piston 1 inside its stroke (|y1| < y01), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(-y02 < y2_prev && y2_prev < y02)) { /* piston 2 inside its stroke (|y2| < y02), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3_prev && p3_prev <= ps)) { /* pressure p3 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p4_prev && p4_prev <= ps)) { /* pressure p4 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1_prev && p1_prev <= ps)) { /* pressure p1 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p2_prev && p2_prev <= ps)) { /* pressure p2 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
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
        if (!(0 < dt_ && dt_ < NHM_R(2.0)*t_obs)) { /* sample time 0 < dt < 2 t_obs (the RK4 update's stability) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* of parameters only (nhm_observer_hoist computes these once) */
    const real t0 = 1/m;
    const real t3 = 2*zeta_obs + 1;
    const real t4 = t3/t_obs;
    const real t5 = -d1 - d2;
    const real t6 = t0*t5;
    const real t7 = t4 + t6;
    const real t9 = d1*t0;
    const real t11 = d2*t0;
    const real t16 = 1/(t_obs*t_obs*t_obs);
    const real t17 = m*t16;
    const real t20 = 1/m1;
    const real t21 = -D1 - d1;
    const real t22 = t20*t21;
    const real t23 = t22 + t4;
    const real t24 = d1*t20;
    const real t31 = k1*t20;
    const real t32 = A1*phi1;
    const real t33 = t0*t20;
    const real t34 = d1*d2;
    const real t35 = t33*t34;
    const real t36 = d1*t21/(m1*m1) + t24*t7 + t31;
    const real t37 = t3/(t_obs*t_obs);
    const real t38 = (d1*d1)*t33 + t37;
    const real t39 = t22*t23 - t31 + t38;
    const real t44 = k1*t0;
    const real t46 = 1/m2;
    const real t47 = -D2 - d2;
    const real t48 = t46*t47;
    const real t49 = t4 + t48;
    const real t50 = d2*t46;
    const real t57 = k2*t46;
    const real t58 = t0*t46;
    const real t59 = t34*t58;
    const real t60 = d2*t47/(m2*m2) + t50*t7 + t57;
    const real t61 = (d2*d2)*t58;
    const real t62 = t37 + t48*t49 - t57 + t61;
    const real t67 = k2*t0;
    const real t69 = t5/(m*m);
    const real t70 = d1*t69 + t23*t9 + t44;
    const real t73 = d2*t69 + t11*t49 + t67;
    const real t79 = t0*(-k1 - k2);
    const real t80 = t38 + t6*t7 + t61 + t79;
    const real t88 = m1*t16;
    const real t102 = m2*t16;
    const real t171 = -t32;
    const real t172 = -t31;
    const real t173 = -A2;
    const real t174 = A2*phi2;
    const real t175 = -t57;

    /* common subexpressions */
    const real t1 = (NHM_R(0.5))*dt_;
    const real t2 = -x_hat_prev + x_prev;
    const real t8 = -y1_hat_prev + y1_prev;
    const real t10 = -y2_hat_prev + y2_prev;
    const real t12 = t10*t11 + t2*t7 + t8*t9;
    const real t13 = t1*(t12 + v_hat_prev) + x_hat_prev;
    const real t14 = -NHM_R(0.5)*x - NHM_R(0.5)*x_prev;
    const real t15 = -t13 - t14;
    const real t18 = t15*t17;
    const real t19 = t0*(F_x_hat_prev + t1*t18);
    const real t25 = t2*t24 + t23*t8;
    const real t26 = t1*(t25 + v1_hat_prev) + y1_hat_prev;
    const real t27 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t28 = -t26 - t27;
    const real t29 = t23*t28;
    const real t30 = t15*t24;
    const real t40 = F_y1_hat_prev*t20 + t10*t35 + t172*y1_hat_prev + t2*t36 + t20*(A1*p1_prev + p3_prev*t171) + t22*v1_hat_prev + t24*v_hat_prev + t31*x_hat_prev + t39*t8;
    const real t41 = dt_*t40;
    const real t42 = (NHM_R(0.5))*t41 + v1_hat_prev;
    const real t43 = t1*(t29 + t30 + t42) + y1_hat_prev;
    const real t45 = t43*t44;
    const real t51 = t10*t49 + t2*t50;
    const real t52 = t1*(t51 + v2_hat_prev) + y2_hat_prev;
    const real t53 = -NHM_R(0.5)*y2 - NHM_R(0.5)*y2_prev;
    const real t54 = -t52 - t53;
    const real t55 = t49*t54;
    const real t56 = t15*t50;
    const real t63 = F_y2_hat_prev*t46 + t10*t62 + t175*y2_hat_prev + t2*t60 + t46*(p2_prev*t173 + p4_prev*t174) + t48*v2_hat_prev + t50*v_hat_prev + t57*x_hat_prev + t59*t8;
    const real t64 = dt_*t63;
    const real t65 = (NHM_R(0.5))*t64 + v2_hat_prev;
    const real t66 = t1*(t55 + t56 + t65) + y2_hat_prev;
    const real t68 = t66*t67;
    const real t71 = -t27 - t43;
    const real t72 = t70*t71;
    const real t74 = -t53 - t66;
    const real t75 = t73*t74;
    const real t76 = t15*t7;
    const real t77 = t28*t9;
    const real t78 = t11*t54;
    const real t81 = F_x_hat_prev*t0 + t10*t73 + t11*v2_hat_prev + t2*t80 + t44*y1_hat_prev + t6*v_hat_prev + t67*y2_hat_prev + t70*t8 + t79*x_hat_prev + t9*v1_hat_prev;
    const real t82 = dt_*t81;
    const real t83 = (NHM_R(0.5))*t82 + v_hat_prev;
    const real t84 = t1*(t76 + t77 + t78 + t83) + x_hat_prev;
    const real t85 = t79*t84;
    const real t86 = -t14 - t84;
    const real t87 = t80*t86;
    const real t89 = t8*t88;
    const real t90 = t20*(F_y1_hat_prev + t1*t89);
    const real t91 = t20*(A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t171*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev));
    const real t92 = t26*t31;
    const real t93 = t13*t31;
    const real t94 = t35*t54;
    const real t95 = t15*t36;
    const real t96 = t28*t39;
    const real t97 = t22*t42;
    const real t98 = t24*t83;
    const real t99 = dt_*(t90 + t91 - t92 + t93 + t94 + t95 + t96 + t97 + t98);
    const real t100 = (NHM_R(0.5))*t99 + v1_hat_prev;
    const real t101 = t100*t9;
    const real t103 = t10*t102;
    const real t104 = t46*(F_y2_hat_prev + t1*t103);
    const real t105 = t46*(t173*((NHM_R(0.5))*p2 + (NHM_R(0.5))*p2_prev) + t174*((NHM_R(0.5))*p4 + (NHM_R(0.5))*p4_prev));
    const real t106 = t52*t57;
    const real t107 = t13*t57;
    const real t108 = t28*t59;
    const real t109 = t15*t60;
    const real t110 = t54*t62;
    const real t111 = t48*t65;
    const real t112 = t50*t83;
    const real t113 = dt_*(t104 + t105 - t106 + t107 + t108 + t109 + t110 + t111 + t112);
    const real t114 = (NHM_R(0.5))*t113 + v2_hat_prev;
    const real t115 = t11*t114;
    const real t116 = t17*t2;
    const real t117 = t0*(F_x_hat_prev + t1*t116);
    const real t118 = t26*t44;
    const real t119 = t52*t67;
    const real t120 = t13*t79;
    const real t121 = t28*t70;
    const real t122 = t54*t73;
    const real t123 = t15*t80;
    const real t124 = t42*t9;
    const real t125 = t11*t65;
    const real t126 = t6*t83;
    const real t127 = dt_*(t117 + t118 + t119 + t120 + t121 + t122 + t123 + t124 + t125 + t126);
    const real t128 = (NHM_R(0.5))*t127 + v_hat_prev;
    const real t129 = t128*t6;
    const real t130 = dt_*(t101 + t115 + t129 + t19 + t45 + t68 + t72 + t75 + t85 + t87);
    const real t131 = t7*t86;
    const real t132 = t71*t9;
    const real t133 = t11*t74;
    const real t134 = dt_*(t128 + t131 + t132 + t133) + x_hat_prev;
    const real t135 = -t134 + x;
    const real t136 = t23*t71;
    const real t137 = t24*t86;
    const real t138 = dt_*(t100 + t136 + t137) + y1_hat_prev;
    const real t139 = -t138 + y1;
    const real t140 = t49*t74;
    const real t141 = t50*t86;
    const real t142 = dt_*(t114 + t140 + t141) + y2_hat_prev;
    const real t143 = -t142 + y2;
    const real t144 = (NHM_R(0.16666666666666666))*dt_;
    const real t145 = t28*t88;
    const real t146 = t20*(F_y1_hat_prev + t1*t145);
    const real t147 = t31*t43;
    const real t148 = t35*t74;
    const real t149 = t39*t71;
    const real t150 = t31*t84;
    const real t151 = t36*t86;
    const real t152 = t100*t22;
    const real t153 = t128*t24;
    const real t154 = dt_*(t146 - t147 + t148 + t149 + t150 + t151 + t152 + t153 + t91);
    const real t155 = t102*t54;
    const real t156 = t46*(F_y2_hat_prev + t1*t155);
    const real t157 = t57*t66;
    const real t158 = t59*t71;
    const real t159 = t62*t74;
    const real t160 = t57*t84;
    const real t161 = t60*t86;
    const real t162 = t114*t48;
    const real t163 = t128*t50;
    const real t164 = dt_*(t105 + t156 - t157 + t158 + t159 + t160 + t161 + t162 + t163);
    const real t165 = t17*t86;
    const real t166 = t154 + v1_hat_prev;
    const real t167 = t164 + v2_hat_prev;
    const real t168 = t130 + v_hat_prev;
    const real t169 = t71*t88;
    const real t170 = t102*t74;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real x_hat = t144*(t11*t143 + t12 + t127 + t130 + 2*t131 + 2*t132 + 2*t133 + t135*t7 + t139*t9 + 2*t76 + 2*t77 + 2*t78 + t82 + 6*v_hat_prev) + x_hat_prev;
    const real y1_hat = t144*(t135*t24 + 2*t136 + 2*t137 + t139*t23 + t154 + t25 + 2*t29 + 2*t30 + t41 + t99 + 6*v1_hat_prev) + y1_hat_prev;
    const real y2_hat = t144*(t113 + t135*t50 + 2*t140 + 2*t141 + t143*t49 + t164 + t51 + 2*t55 + 2*t56 + t64 + 6*v2_hat_prev) + y2_hat_prev;
    const real v_hat = t144*(t0*(F_x_hat_prev + dt_*t165) + 2*t101 + t11*t167 + 2*t115 + 2*t117 + 2*t118 + 2*t119 + 2*t120 + 2*t121 + 2*t122 + 2*t123 + 2*t124 + 2*t125 + 2*t126 + 2*t129 + t134*t79 + t135*t80 + t138*t44 + t139*t70 + t142*t67 + t143*t73 + t166*t9 + t168*t6 + 2*t19 + 2*t45 + 2*t68 + 2*t72 + 2*t75 + t81 + 2*t85 + 2*t87) + v_hat_prev;
    const real v1_hat = t144*(t134*t31 + t135*t36 + t138*t172 + t139*t39 + t143*t35 + 2*t146 - 2*t147 + 2*t148 + 2*t149 + 2*t150 + 2*t151 + 2*t152 + 2*t153 + t166*t22 + t168*t24 + t20*(F_y1_hat_prev + dt_*t169) + t20*(A1*p1 + p3*t171) + t40 + 2*t90 + 4*t91 - 2*t92 + 2*t93 + 2*t94 + 2*t95 + 2*t96 + 2*t97 + 2*t98) + v1_hat_prev;
    const real v2_hat = t144*(2*t104 + 4*t105 - 2*t106 + 2*t107 + 2*t108 + 2*t109 + 2*t110 + 2*t111 + 2*t112 + t134*t57 + t135*t60 + t139*t59 + t142*t175 + t143*t62 + 2*t156 - 2*t157 + 2*t158 + 2*t159 + 2*t160 + 2*t161 + 2*t162 + 2*t163 + t167*t48 + t168*t50 + t46*(F_y2_hat_prev + dt_*t170) + t46*(p2*t173 + p4*t174) + t63) + v2_hat_prev;
    const real F_x_hat = F_x_hat_prev + t144*(t116 + t135*t17 + 2*t165 + 2*t18);
    const real F_y1_hat = F_y1_hat_prev + t144*(t139*t88 + 2*t145 + 2*t169 + t89);
    const real F_y2_hat = F_y2_hat_prev + t144*(t102*t143 + t103 + 2*t155 + 2*t170);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((x_hat + y1_hat) + y2_hat) + (v_hat + v1_hat)) + ((v2_hat + F_x_hat) + (F_y1_hat +
        F_y2_hat)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(x_hat) ||
        !isfinite(y1_hat) ||
        !isfinite(y2_hat) ||
        !isfinite(v_hat) ||
        !isfinite(v1_hat) ||
        !isfinite(v2_hat) ||
        !isfinite(F_x_hat) ||
        !isfinite(F_y1_hat) ||
        !isfinite(F_y2_hat))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xhat[0] = x_hat;
    xhat[1] = y1_hat;
    xhat[2] = y2_hat;
    xhat[3] = v_hat;
    xhat[4] = v1_hat;
    xhat[5] = v2_hat;
    xhat[6] = F_x_hat;
    xhat[7] = F_y1_hat;
    xhat[8] = F_y2_hat;
    return NHM_OK;
}

int nhm_observer_hoist(nhm_observer_hoisted *h, const real p[18])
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
    const real ps = p[13]; /* [Pa] */
    const real D1 = p[14]; /* [N s/m] */
    const real D2 = p[15]; /* [N s/m] */
    const real t_obs = p[16]; /* [s] */
    const real zeta_obs = p[17]; /* [1] */
    int i;
    /* the checks of nhm_observer on p, in its order: fast path, then one by one */
    const real nhm_in = (((((m + k1) + k2) + (d1 + d2)) + ((m1 + m2) + (A1 + A2))) + ((((phi1 + phi2) + y01) + (y02
        + ps)) + ((D1 + D2) + (t_obs + zeta_obs))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), nhm_min2(k2, m1)), nhm_min2(nhm_min2(m2, A1),
        A2)), nhm_min2(nhm_min2(nhm_min2(phi1, phi2), nhm_min2(y01, y02)), nhm_min2(nhm_min2(ps,
        t_obs), zeta_obs))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(d1, d2), nhm_min2(1 - phi1, 1 - phi2)), nhm_min2(nhm_min2(D1,
        D2), 1 - zeta_obs)))))) {
        if (!nhm_all_finite(p, 18)) {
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
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 < t_obs) || /* t_obs > 0 */
            !(0 < zeta_obs && zeta_obs <= 1)) { /* zeta_obs in (0, 1] */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = 1/m;
    const real t3 = 2*zeta_obs + 1;
    const real t4 = t3/t_obs;
    const real t5 = -d1 - d2;
    const real t6 = t0*t5;
    const real t7 = t4 + t6;
    const real t9 = d1*t0;
    const real t11 = d2*t0;
    const real t16 = 1/(t_obs*t_obs*t_obs);
    const real t17 = m*t16;
    const real t20 = 1/m1;
    const real t21 = -D1 - d1;
    const real t22 = t20*t21;
    const real t23 = t22 + t4;
    const real t24 = d1*t20;
    const real t31 = k1*t20;
    const real t32 = A1*phi1;
    const real t33 = t0*t20;
    const real t34 = d1*d2;
    const real t35 = t33*t34;
    const real t36 = d1*t21/(m1*m1) + t24*t7 + t31;
    const real t37 = t3/(t_obs*t_obs);
    const real t38 = (d1*d1)*t33 + t37;
    const real t39 = t22*t23 - t31 + t38;
    const real t44 = k1*t0;
    const real t46 = 1/m2;
    const real t47 = -D2 - d2;
    const real t48 = t46*t47;
    const real t49 = t4 + t48;
    const real t50 = d2*t46;
    const real t57 = k2*t46;
    const real t58 = t0*t46;
    const real t59 = t34*t58;
    const real t60 = d2*t47/(m2*m2) + t50*t7 + t57;
    const real t61 = (d2*d2)*t58;
    const real t62 = t37 + t48*t49 - t57 + t61;
    const real t67 = k2*t0;
    const real t69 = t5/(m*m);
    const real t70 = d1*t69 + t23*t9 + t44;
    const real t73 = d2*t69 + t11*t49 + t67;
    const real t79 = t0*(-k1 - k2);
    const real t80 = t38 + t6*t7 + t61 + t79;
    const real t88 = m1*t16;
    const real t102 = m2*t16;
    const real t171 = -t32;
    const real t172 = -t31;
    const real t173 = -A2;
    const real t174 = A2*phi2;
    const real t175 = -t57;
    for (i = 0; i < 18; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t6;
    h->c[2] = t7;
    h->c[3] = t9;
    h->c[4] = t11;
    h->c[5] = t17;
    h->c[6] = t20;
    h->c[7] = t22;
    h->c[8] = t23;
    h->c[9] = t24;
    h->c[10] = t31;
    h->c[11] = t35;
    h->c[12] = t36;
    h->c[13] = t39;
    h->c[14] = t44;
    h->c[15] = t46;
    h->c[16] = t48;
    h->c[17] = t49;
    h->c[18] = t50;
    h->c[19] = t57;
    h->c[20] = t59;
    h->c[21] = t60;
    h->c[22] = t62;
    h->c[23] = t67;
    h->c[24] = t70;
    h->c[25] = t73;
    h->c[26] = t79;
    h->c[27] = t80;
    h->c[28] = t88;
    h->c[29] = t102;
    h->c[30] = t171;
    h->c[31] = t172;
    h->c[32] = t173;
    h->c[33] = t174;
    h->c[34] = t175;
    return NHM_OK;
}

int nhm_observer_eval(
    const nhm_observer_hoisted *h,
    const real xhat_prev[9], const real y_prev[3], const real pr_prev[4], const real y[3], const real pr[4], const real dt[1],
    real xhat[9])
{
    const real x_hat_prev = xhat_prev[0]; /* [m] */
    const real y1_hat_prev = xhat_prev[1]; /* [m] */
    const real y2_hat_prev = xhat_prev[2]; /* [m] */
    const real v_hat_prev = xhat_prev[3]; /* [m/s] */
    const real v1_hat_prev = xhat_prev[4]; /* [m/s] */
    const real v2_hat_prev = xhat_prev[5]; /* [m/s] */
    const real F_x_hat_prev = xhat_prev[6]; /* [N] */
    const real F_y1_hat_prev = xhat_prev[7]; /* [N] */
    const real F_y2_hat_prev = xhat_prev[8]; /* [N] */
    const real x_prev = y_prev[0]; /* [m] */
    const real y1_prev = y_prev[1]; /* [m] */
    const real y2_prev = y_prev[2]; /* [m] */
    const real p3_prev = pr_prev[0]; /* [Pa] */
    const real p4_prev = pr_prev[1]; /* [Pa] */
    const real p1_prev = pr_prev[2]; /* [Pa] */
    const real p2_prev = pr_prev[3]; /* [Pa] */
    const real x = y[0]; /* [m] */
    const real y1 = y[1]; /* [m] */
    const real y2 = y[2]; /* [m] */
    const real p3 = pr[0]; /* [Pa] */
    const real p4 = pr[1]; /* [Pa] */
    const real p1 = pr[2]; /* [Pa] */
    const real p2 = pr[3]; /* [Pa] */
    const real dt_ = dt[0]; /* [s] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[13]; /* [Pa] */
    const real t_obs = h->p[16]; /* [s] */
    /* the checks of nhm_observer but those of p (done by nhm_observer_hoist), in its order */
    const real nhm_in = (((((x_hat_prev + y1_hat_prev) + y2_hat_prev) + ((v_hat_prev + v1_hat_prev) + v2_hat_prev))
        + (((F_x_hat_prev + F_y1_hat_prev) + F_y2_hat_prev) + ((x_prev + y1_prev) + y2_prev))) +
        ((((p3_prev + p4_prev) + p1_prev) + ((p2_prev + x) + y1)) + (((y2 + p3) + p4) + ((p1 + p2) +
        dt_))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(y01 - NHM_FABS(y1_prev), y02 - NHM_FABS(y2_prev)), nhm_min2(y01 -
        NHM_FABS(y1), y02 - NHM_FABS(y2))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(p3_prev, p4_prev), nhm_min2(p1_prev, p2_prev)),
        nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2))), ps - nhm_max2(nhm_max2(nhm_max2(p3_prev,
        p4_prev), nhm_max2(p1_prev, p2_prev)), nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2)))))
        & (int)(0 < dt_) & (int)(dt_ < NHM_R(2.0)*t_obs)))) {
        if (!nhm_all_finite(xhat_prev, 9) ||
            !nhm_all_finite(y_prev, 3) ||
            !nhm_all_finite(pr_prev, 4) ||
            !nhm_all_finite(y, 3) ||
            !nhm_all_finite(pr, 4) ||
            !nhm_all_finite(dt, 1)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(-y01 < y1_prev && y1_prev < y01)) { /* piston 1 inside its stroke (|y1| < y01), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(-y02 < y2_prev && y2_prev < y02)) { /* piston 2 inside its stroke (|y2| < y02), previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p3_prev && p3_prev <= ps)) { /* pressure p3 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p4_prev && p4_prev <= ps)) { /* pressure p4 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p1_prev && p1_prev <= ps)) { /* pressure p1 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
        }
        if (!(0 <= p2_prev && p2_prev <= ps)) { /* pressure p2 in [0, ps], previous sample */
            return NHM_ERR_DOMAIN;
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
        if (!(0 < dt_ && dt_ < NHM_R(2.0)*t_obs)) { /* sample time 0 < dt < 2 t_obs (the RK4 update's stability) */
            return NHM_ERR_DOMAIN;
        }
    }

    /* common subexpressions (each hoisted value read where first used) */
    const real t1 = (NHM_R(0.5))*dt_;
    const real t2 = -x_hat_prev + x_prev;
    const real t8 = -y1_hat_prev + y1_prev;
    const real t10 = -y2_hat_prev + y2_prev;
    const real t11 = h->c[4];
    const real t7 = h->c[2];
    const real t9 = h->c[3];
    const real t12 = t10*t11 + t2*t7 + t8*t9;
    const real t13 = t1*(t12 + v_hat_prev) + x_hat_prev;
    const real t14 = -NHM_R(0.5)*x - NHM_R(0.5)*x_prev;
    const real t15 = -t13 - t14;
    const real t17 = h->c[5];
    const real t18 = t15*t17;
    const real t0 = h->c[0];
    const real t19 = t0*(F_x_hat_prev + t1*t18);
    const real t23 = h->c[8];
    const real t24 = h->c[9];
    const real t25 = t2*t24 + t23*t8;
    const real t26 = t1*(t25 + v1_hat_prev) + y1_hat_prev;
    const real t27 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t28 = -t26 - t27;
    const real t29 = t23*t28;
    const real t30 = t15*t24;
    const real A1 = h->p[7]; /* [m^2] */
    const real t171 = h->c[30];
    const real t172 = h->c[31];
    const real t20 = h->c[6];
    const real t22 = h->c[7];
    const real t31 = h->c[10];
    const real t35 = h->c[11];
    const real t36 = h->c[12];
    const real t39 = h->c[13];
    const real t40 = F_y1_hat_prev*t20 + t10*t35 + t172*y1_hat_prev + t2*t36 + t20*(A1*p1_prev + p3_prev*t171) + t22*v1_hat_prev + t24*v_hat_prev + t31*x_hat_prev + t39*t8;
    const real t41 = dt_*t40;
    const real t42 = (NHM_R(0.5))*t41 + v1_hat_prev;
    const real t43 = t1*(t29 + t30 + t42) + y1_hat_prev;
    const real t44 = h->c[14];
    const real t45 = t43*t44;
    const real t49 = h->c[17];
    const real t50 = h->c[18];
    const real t51 = t10*t49 + t2*t50;
    const real t52 = t1*(t51 + v2_hat_prev) + y2_hat_prev;
    const real t53 = -NHM_R(0.5)*y2 - NHM_R(0.5)*y2_prev;
    const real t54 = -t52 - t53;
    const real t55 = t49*t54;
    const real t56 = t15*t50;
    const real t173 = h->c[32];
    const real t174 = h->c[33];
    const real t175 = h->c[34];
    const real t46 = h->c[15];
    const real t48 = h->c[16];
    const real t57 = h->c[19];
    const real t59 = h->c[20];
    const real t60 = h->c[21];
    const real t62 = h->c[22];
    const real t63 = F_y2_hat_prev*t46 + t10*t62 + t175*y2_hat_prev + t2*t60 + t46*(p2_prev*t173 + p4_prev*t174) + t48*v2_hat_prev + t50*v_hat_prev + t57*x_hat_prev + t59*t8;
    const real t64 = dt_*t63;
    const real t65 = (NHM_R(0.5))*t64 + v2_hat_prev;
    const real t66 = t1*(t55 + t56 + t65) + y2_hat_prev;
    const real t67 = h->c[23];
    const real t68 = t66*t67;
    const real t71 = -t27 - t43;
    const real t70 = h->c[24];
    const real t72 = t70*t71;
    const real t74 = -t53 - t66;
    const real t73 = h->c[25];
    const real t75 = t73*t74;
    const real t76 = t15*t7;
    const real t77 = t28*t9;
    const real t78 = t11*t54;
    const real t6 = h->c[1];
    const real t79 = h->c[26];
    const real t80 = h->c[27];
    const real t81 = F_x_hat_prev*t0 + t10*t73 + t11*v2_hat_prev + t2*t80 + t44*y1_hat_prev + t6*v_hat_prev + t67*y2_hat_prev + t70*t8 + t79*x_hat_prev + t9*v1_hat_prev;
    const real t82 = dt_*t81;
    const real t83 = (NHM_R(0.5))*t82 + v_hat_prev;
    const real t84 = t1*(t76 + t77 + t78 + t83) + x_hat_prev;
    const real t85 = t79*t84;
    const real t86 = -t14 - t84;
    const real t87 = t80*t86;
    const real t88 = h->c[28];
    const real t89 = t8*t88;
    const real t90 = t20*(F_y1_hat_prev + t1*t89);
    const real t91 = t20*(A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t171*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev));
    const real t92 = t26*t31;
    const real t93 = t13*t31;
    const real t94 = t35*t54;
    const real t95 = t15*t36;
    const real t96 = t28*t39;
    const real t97 = t22*t42;
    const real t98 = t24*t83;
    const real t99 = dt_*(t90 + t91 - t92 + t93 + t94 + t95 + t96 + t97 + t98);
    const real t100 = (NHM_R(0.5))*t99 + v1_hat_prev;
    const real t101 = t100*t9;
    const real t102 = h->c[29];
    const real t103 = t10*t102;
    const real t104 = t46*(F_y2_hat_prev + t1*t103);
    const real t105 = t46*(t173*((NHM_R(0.5))*p2 + (NHM_R(0.5))*p2_prev) + t174*((NHM_R(0.5))*p4 + (NHM_R(0.5))*p4_prev));
    const real t106 = t52*t57;
    const real t107 = t13*t57;
    const real t108 = t28*t59;
    const real t109 = t15*t60;
    const real t110 = t54*t62;
    const real t111 = t48*t65;
    const real t112 = t50*t83;
    const real t113 = dt_*(t104 + t105 - t106 + t107 + t108 + t109 + t110 + t111 + t112);
    const real t114 = (NHM_R(0.5))*t113 + v2_hat_prev;
    const real t115 = t11*t114;
    const real t116 = t17*t2;
    const real t117 = t0*(F_x_hat_prev + t1*t116);
    const real t118 = t26*t44;
    const real t119 = t52*t67;
    const real t120 = t13*t79;
    const real t121 = t28*t70;
    const real t122 = t54*t73;
    const real t123 = t15*t80;
    const real t124 = t42*t9;
    const real t125 = t11*t65;
    const real t126 = t6*t83;
    const real t127 = dt_*(t117 + t118 + t119 + t120 + t121 + t122 + t123 + t124 + t125 + t126);
    const real t128 = (NHM_R(0.5))*t127 + v_hat_prev;
    const real t129 = t128*t6;
    const real t130 = dt_*(t101 + t115 + t129 + t19 + t45 + t68 + t72 + t75 + t85 + t87);
    const real t131 = t7*t86;
    const real t132 = t71*t9;
    const real t133 = t11*t74;
    const real t134 = dt_*(t128 + t131 + t132 + t133) + x_hat_prev;
    const real t135 = -t134 + x;
    const real t136 = t23*t71;
    const real t137 = t24*t86;
    const real t138 = dt_*(t100 + t136 + t137) + y1_hat_prev;
    const real t139 = -t138 + y1;
    const real t140 = t49*t74;
    const real t141 = t50*t86;
    const real t142 = dt_*(t114 + t140 + t141) + y2_hat_prev;
    const real t143 = -t142 + y2;
    const real t144 = (NHM_R(0.16666666666666666))*dt_;
    const real t145 = t28*t88;
    const real t146 = t20*(F_y1_hat_prev + t1*t145);
    const real t147 = t31*t43;
    const real t148 = t35*t74;
    const real t149 = t39*t71;
    const real t150 = t31*t84;
    const real t151 = t36*t86;
    const real t152 = t100*t22;
    const real t153 = t128*t24;
    const real t154 = dt_*(t146 - t147 + t148 + t149 + t150 + t151 + t152 + t153 + t91);
    const real t155 = t102*t54;
    const real t156 = t46*(F_y2_hat_prev + t1*t155);
    const real t157 = t57*t66;
    const real t158 = t59*t71;
    const real t159 = t62*t74;
    const real t160 = t57*t84;
    const real t161 = t60*t86;
    const real t162 = t114*t48;
    const real t163 = t128*t50;
    const real t164 = dt_*(t105 + t156 - t157 + t158 + t159 + t160 + t161 + t162 + t163);
    const real t165 = t17*t86;
    const real t166 = t154 + v1_hat_prev;
    const real t167 = t164 + v2_hat_prev;
    const real t168 = t130 + v_hat_prev;
    const real t169 = t71*t88;
    const real t170 = t102*t74;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real x_hat = t144*(t11*t143 + t12 + t127 + t130 + 2*t131 + 2*t132 + 2*t133 + t135*t7 + t139*t9 + 2*t76 + 2*t77 + 2*t78 + t82 + 6*v_hat_prev) + x_hat_prev;
    const real y1_hat = t144*(t135*t24 + 2*t136 + 2*t137 + t139*t23 + t154 + t25 + 2*t29 + 2*t30 + t41 + t99 + 6*v1_hat_prev) + y1_hat_prev;
    const real y2_hat = t144*(t113 + t135*t50 + 2*t140 + 2*t141 + t143*t49 + t164 + t51 + 2*t55 + 2*t56 + t64 + 6*v2_hat_prev) + y2_hat_prev;
    const real v_hat = t144*(t0*(F_x_hat_prev + dt_*t165) + 2*t101 + t11*t167 + 2*t115 + 2*t117 + 2*t118 + 2*t119 + 2*t120 + 2*t121 + 2*t122 + 2*t123 + 2*t124 + 2*t125 + 2*t126 + 2*t129 + t134*t79 + t135*t80 + t138*t44 + t139*t70 + t142*t67 + t143*t73 + t166*t9 + t168*t6 + 2*t19 + 2*t45 + 2*t68 + 2*t72 + 2*t75 + t81 + 2*t85 + 2*t87) + v_hat_prev;
    const real v1_hat = t144*(t134*t31 + t135*t36 + t138*t172 + t139*t39 + t143*t35 + 2*t146 - 2*t147 + 2*t148 + 2*t149 + 2*t150 + 2*t151 + 2*t152 + 2*t153 + t166*t22 + t168*t24 + t20*(F_y1_hat_prev + dt_*t169) + t20*(A1*p1 + p3*t171) + t40 + 2*t90 + 4*t91 - 2*t92 + 2*t93 + 2*t94 + 2*t95 + 2*t96 + 2*t97 + 2*t98) + v1_hat_prev;
    const real v2_hat = t144*(2*t104 + 4*t105 - 2*t106 + 2*t107 + 2*t108 + 2*t109 + 2*t110 + 2*t111 + 2*t112 + t134*t57 + t135*t60 + t139*t59 + t142*t175 + t143*t62 + 2*t156 - 2*t157 + 2*t158 + 2*t159 + 2*t160 + 2*t161 + 2*t162 + 2*t163 + t167*t48 + t168*t50 + t46*(F_y2_hat_prev + dt_*t170) + t46*(p2*t173 + p4*t174) + t63) + v2_hat_prev;
    const real F_x_hat = F_x_hat_prev + t144*(t116 + t135*t17 + 2*t165 + 2*t18);
    const real F_y1_hat = F_y1_hat_prev + t144*(t139*t88 + 2*t145 + 2*t169 + t89);
    const real F_y2_hat = F_y2_hat_prev + t144*(t102*t143 + t103 + 2*t155 + 2*t170);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((x_hat + y1_hat) + y2_hat) + (v_hat + v1_hat)) + ((v2_hat + F_x_hat) + (F_y1_hat +
        F_y2_hat)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(x_hat) ||
        !isfinite(y1_hat) ||
        !isfinite(y2_hat) ||
        !isfinite(v_hat) ||
        !isfinite(v1_hat) ||
        !isfinite(v2_hat) ||
        !isfinite(F_x_hat) ||
        !isfinite(F_y1_hat) ||
        !isfinite(F_y2_hat))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xhat[0] = x_hat;
    xhat[1] = y1_hat;
    xhat[2] = y2_hat;
    xhat[3] = v_hat;
    xhat[4] = v1_hat;
    xhat[5] = v2_hat;
    xhat[6] = F_x_hat;
    xhat[7] = F_y1_hat;
    xhat[8] = F_y2_hat;
    return NHM_OK;
}
