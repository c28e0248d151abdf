/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     observer nhm
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:7cb9a7ea7c3c1021
 *   emitter    nhm_sym/emit/c sha256:6b751a3a1401cd79
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_observer: Velocity observer of the nhm plant: the estimate at this sample.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 51399 operations (sympy count_ops) before cse, 734 after, 587 of them
 * per call of nhm_observer_eval (the rest, of parameters only, in nhm_observer_hoist).
 * Parameter-only factors grouped before cse: yes (587 operations per call
 * grouped, 590 not; the form with fewer is emitted, a tie ungrouped). */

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
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(m1, m2), A1)),
        nhm_min2(nhm_min2(nhm_min2(A2, phi1), phi2), nhm_min2(y01, y02))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, t_obs), zeta_obs), nhm_min2(nhm_min2(y1_prev -
        (-y01), y01 - y1_prev), y2_prev - (-y02))), nhm_min2(nhm_min2(nhm_min2(y02 - y2_prev, y1 -
        (-y01)), y01 - y1), nhm_min2(y2 - (-y02), y02 - y2)))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(nhm_min2(1 - phi2,
        D1), D2)), nhm_min2(nhm_min2(nhm_min2(1 - zeta_obs, p3_prev), ps - p3_prev),
        nhm_min2(nhm_min2(p4_prev, ps - p4_prev), p1_prev))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps
        - p1_prev, p2_prev), ps - p2_prev), nhm_min2(nhm_min2(p3, ps - p3), p4)),
        nhm_min2(nhm_min2(nhm_min2(ps - p4, p1), ps - p1), nhm_min2(p2, ps - p2)))))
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
    const real t2 = 2*zeta_obs + 1;
    const real t3 = t2/t_obs;
    const real t4 = -d1 - d2;
    const real t5 = t0*t4;
    const real t6 = t3 + t5;
    const real t8 = d1*t0;
    const real t9 = t8;
    const real t11 = d2*t0;
    const real t12 = t11;
    const real t18 = 1/(t_obs*t_obs*t_obs);
    const real t19 = m*t18;
    const real t22 = k1*t0;
    const real t23 = t22;
    const real t24 = 1/m1;
    const real t25 = -D1 - d1;
    const real t26 = t24*t25;
    const real t27 = t26 + t3;
    const real t28 = d1*t24;
    const real t29 = t28;
    const real t34 = k1*t24;
    const real t35 = t34;
    const real t36 = -t34;
    const real t37 = t36;
    const real t38 = t26;
    const real t39 = -A1*phi1;
    const real t40 = d2*t8;
    const real t41 = t24*t40;
    const real t42 = d1*t25/(m1*m1);
    const real t43 = t28*t6;
    const real t44 = t34 + t42 + t43;
    const real t45 = t26*t27;
    const real t46 = t2/(t_obs*t_obs);
    const real t47 = (d1*d1)*t24;
    const real t48 = t0*t47 + t46;
    const real t49 = t36 + t45 + t48;
    const real t54 = k2*t0;
    const real t55 = t54;
    const real t56 = 1/m2;
    const real t57 = -D2 - d2;
    const real t58 = t56*t57;
    const real t59 = t3 + t58;
    const real t60 = d2*t56;
    const real t61 = t60;
    const real t66 = k2*t56;
    const real t67 = t66;
    const real t68 = -t66;
    const real t69 = t68;
    const real t70 = t58;
    const real t71 = t60*t8;
    const real t72 = -A2;
    const real t73 = A2*phi2;
    const real t74 = d2*t57/(m2*m2);
    const real t75 = t6*t60;
    const real t76 = t66 + t74 + t75;
    const real t77 = (d2*d2)*t56;
    const real t78 = t0*t77;
    const real t79 = t58*t59;
    const real t80 = t46 + t68 + t78 + t79;
    const real t85 = t4/(m*m);
    const real t86 = d1*t85;
    const real t87 = t27*t8;
    const real t88 = t22 + t86 + t87;
    const real t90 = d2*t85;
    const real t91 = t11*t59;
    const real t92 = t54 + t90 + t91;
    const real t94 = t0*(-k1 - k2);
    const real t95 = t94;
    const real t96 = t5;
    const real t97 = t5*t6;
    const real t98 = t48 + t78 + t94 + t97;
    const real t104 = m1*t18;
    const real t111 = m2*t18;
    const real t128 = 2*t3;
    const real t129 = 2*t5;
    const real t130 = t128 + t129;
    const real t131 = 2*t8;
    const real t132 = t131;
    const real t133 = 2*t11;
    const real t137 = 2*t28;
    const real t138 = 2*t26;
    const real t139 = t128 + t138;
    const real t142 = 2*t60;
    const real t143 = 2*t58;
    const real t144 = t128 + t143;
    const real t145 = t19;
    const real t146 = 2*t0;
    const real t147 = t146;
    const real t151 = t129;
    const real t152 = 2*t94;
    const real t153 = t152;
    const real t154 = 2*t22;
    const real t155 = t154;
    const real t156 = 2*t54;
    const real t157 = t156;
    const real t158 = t146*t77;
    const real t159 = 2*t46;
    const real t160 = t146*t47 + t159;
    const real t161 = t152 + t158 + t160 + 2*t97;
    const real t162 = t154 + 2*t86 + 2*t87;
    const real t163 = t156 + 2*t90 + 2*t91;
    const real t164 = t104;
    const real t165 = 2*t24;
    const real t166 = t165;
    const real t167 = t138;
    const real t168 = 2*t34;
    const real t169 = t168;
    const real t170 = -t168;
    const real t171 = t170;
    const real t172 = t168 + 2*t42 + 2*t43;
    const real t173 = t160 + t170 + 2*t45;
    const real t174 = t165*t40;
    const real t175 = t111;
    const real t176 = 2*t56;
    const real t177 = t143;
    const real t178 = 2*t66;
    const real t179 = t178;
    const real t180 = -t178;
    const real t181 = t180;
    const real t182 = t178 + 2*t74 + 2*t75;
    const real t183 = t131*t60;
    const real t184 = t158 + t159 + t180 + 2*t79;
    const real t185 = 2*t19;
    const real t186 = 2*t104;
    const real t187 = 2*t111;
    const real t188 = (NHM_R(0.5))*t19;
    const real t189 = (NHM_R(0.5))*t104;
    const real t190 = (NHM_R(0.5))*t111;
    const real t191 = 4*t24;
    const real t192 = 4*t56;

    /* common subexpressions */
    const real t1 = -x_hat_prev + x_prev;
    const real t7 = -y1_hat_prev + y1_prev;
    const real t10 = -y2_hat_prev + y2_prev;
    const real t13 = t1*t6 + t10*t12 + t7*t9;
    const real t14 = (NHM_R(0.5))*dt_;
    const real t15 = t14*(t13 + v_hat_prev) + x_hat_prev;
    const real t16 = -NHM_R(0.5)*x - NHM_R(0.5)*x_prev;
    const real t17 = -t15 - t16;
    const real t20 = dt_*t188;
    const real t21 = F_x_hat_prev + t17*t20;
    const real t30 = t1*t29 + t27*t7;
    const real t31 = t14*(t30 + v1_hat_prev) + y1_hat_prev;
    const real t32 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t33 = -t31 - t32;
    const real t50 = F_y1_hat_prev*t24 + t1*t44 + t10*t41 + t24*(A1*p1_prev + p3_prev*t39) + t29*v_hat_prev + t35*x_hat_prev + t37*y1_hat_prev + t38*v1_hat_prev + t49*t7;
    const real t51 = dt_*t50;
    const real t52 = (NHM_R(0.5))*t51 + v1_hat_prev;
    const real t53 = t14*(t17*t29 + t27*t33 + t52) + y1_hat_prev;
    const real t62 = t1*t61 + t10*t59;
    const real t63 = t14*(t62 + v2_hat_prev) + y2_hat_prev;
    const real t64 = -NHM_R(0.5)*y2 - NHM_R(0.5)*y2_prev;
    const real t65 = -t63 - t64;
    const real t81 = F_y2_hat_prev*t56 + t1*t76 + t10*t80 + t56*(p2_prev*t72 + p4_prev*t73) + t61*v_hat_prev + t67*x_hat_prev + t69*y2_hat_prev + t7*t71 + t70*v2_hat_prev;
    const real t82 = dt_*t81;
    const real t83 = (NHM_R(0.5))*t82 + v2_hat_prev;
    const real t84 = t14*(t17*t61 + t59*t65 + t83) + y2_hat_prev;
    const real t89 = -t32 - t53;
    const real t93 = -t64 - t84;
    const real t99 = F_x_hat_prev*t0 + t1*t98 + t10*t92 + t12*v2_hat_prev + t23*y1_hat_prev + t55*y2_hat_prev + t7*t88 + t9*v1_hat_prev + t95*x_hat_prev + t96*v_hat_prev;
    const real t100 = dt_*t99;
    const real t101 = (NHM_R(0.5))*t100 + v_hat_prev;
    const real t102 = t14*(t101 + t12*t65 + t17*t6 + t33*t9) + x_hat_prev;
    const real t103 = -t102 - t16;
    const real t105 = dt_*t189;
    const real t106 = F_y1_hat_prev + t105*t7;
    const real t107 = A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t39*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev);
    const real t108 = t107*t24;
    const real t109 = dt_*(t101*t29 + t106*t24 + t108 + t15*t35 + t17*t44 + t31*t37 + t33*t49 + t38*t52 + t41*t65);
    const real t110 = (NHM_R(0.5))*t109 + v1_hat_prev;
    const real t112 = dt_*t190;
    const real t113 = F_y2_hat_prev + t10*t112;
    const real t114 = t72*((NHM_R(0.5))*p2 + (NHM_R(0.5))*p2_prev) + t73*((NHM_R(0.5))*p4 + (NHM_R(0.5))*p4_prev);
    const real t115 = t114*t56;
    const real t116 = dt_*(t101*t61 + t113*t56 + t115 + t15*t67 + t17*t76 + t33*t71 + t63*t69 + t65*t80 + t70*t83);
    const real t117 = (NHM_R(0.5))*t116 + v2_hat_prev;
    const real t118 = F_x_hat_prev + t1*t20;
    const real t119 = dt_*(t0*t118 + t101*t96 + t12*t83 + t15*t95 + t17*t98 + t23*t31 + t33*t88 + t52*t9 + t55*t63 + t65*t92);
    const real t120 = (NHM_R(0.5))*t119 + v_hat_prev;
    const real t121 = dt_*(t0*t21 + t102*t95 + t103*t98 + t110*t9 + t117*t12 + t120*t96 + t23*t53 + t55*t84 + t88*t89 + t92*t93);
    const real t122 = dt_*(t103*t6 + t12*t93 + t120 + t89*t9) + x_hat_prev;
    const real t123 = -t122 + x;
    const real t124 = dt_*(t103*t29 + t110 + t27*t89) + y1_hat_prev;
    const real t125 = -t124 + y1;
    const real t126 = dt_*(t103*t61 + t117 + t59*t93) + y2_hat_prev;
    const real t127 = -t126 + y2;
    const real t134 = (NHM_R(0.16666666666666666))*dt_;
    const real t135 = F_y1_hat_prev + t105*t33;
    const real t136 = dt_*(t102*t35 + t103*t44 + t108 + t110*t38 + t120*t29 + t135*t24 + t37*t53 + t41*t93 + t49*t89);
    const real t140 = F_y2_hat_prev + t112*t65;
    const real t141 = dt_*(t102*t67 + t103*t76 + t115 + t117*t70 + t120*t61 + t140*t56 + t69*t84 + t71*t89 + t80*t93);
    const real t148 = t136 + v1_hat_prev;
    const real t149 = t141 + v2_hat_prev;
    const real t150 = t121 + v_hat_prev;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real x_hat = t134*(t100 + t103*t130 + t119 + t12*t127 + t121 + t123*t6 + t125*t9 + t13 + t130*t17 + t132*t33 + t132*t89 + t133*t65 + t133*t93 + 6*v_hat_prev) + x_hat_prev;
    const real y1_hat = t134*(t103*t137 + t109 + t123*t29 + t125*t27 + t136 + t137*t17 + t139*t33 + t139*t89 + t30 + t51 + 6*v1_hat_prev) + y1_hat_prev;
    const real y2_hat = t134*(t103*t142 + t116 + t123*t61 + t127*t59 + t141 + t142*t17 + t144*t65 + t144*t93 + t62 + t82 + 6*v2_hat_prev) + y2_hat_prev;
    const real v_hat = t134*(t0*(F_x_hat_prev + dt_*t103*t145) + t101*t151 + t102*t153 + t103*t161 + t110*t132 + t117*t133 + t118*t147 + t12*t149 + t120*t151 + t122*t95 + t123*t98 + t124*t23 + t125*t88 + t126*t55 + t127*t92 + t132*t52 + t133*t83 + t147*t21 + t148*t9 + t15*t153 + t150*t96 + t155*t31 + t155*t53 + t157*t63 + t157*t84 + t161*t17 + t162*t33 + t162*t89 + t163*t65 + t163*t93 + t99) + v_hat_prev;
    const real v1_hat = t134*(t101*t137 + t102*t169 + t103*t172 + t106*t166 + t107*t191 + t110*t167 + t120*t137 + t122*t35 + t123*t44 + t124*t37 + t125*t49 + t127*t41 + t135*t166 + t148*t38 + t15*t169 + t150*t29 + t167*t52 + t17*t172 + t171*t31 + t171*t53 + t173*t33 + t173*t89 + t174*t65 + t174*t93 + t24*(F_y1_hat_prev + dt_*t164*t89) + t24*(A1*p1 + p3*t39) + t50) + v1_hat_prev;
    const real v2_hat = t134*(t101*t142 + t102*t179 + t103*t182 + t113*t176 + t114*t192 + t117*t177 + t120*t142 + t122*t67 + t123*t76 + t125*t71 + t126*t69 + t127*t80 + t140*t176 + t149*t70 + t15*t179 + t150*t61 + t17*t182 + t177*t83 + t181*t63 + t181*t84 + t183*t33 + t183*t89 + t184*t65 + t184*t93 + t56*(F_y2_hat_prev + dt_*t175*t93) + t56*(p2*t72 + p4*t73) + t81) + v2_hat_prev;
    const real F_x_hat = F_x_hat_prev + t134*(t1*t145 + t103*t185 + t123*t145 + t17*t185);
    const real F_y1_hat = F_y1_hat_prev + t134*(t125*t164 + t164*t7 + t186*t33 + t186*t89);
    const real F_y2_hat = F_y2_hat_prev + t134*(t10*t175 + t127*t175 + t187*t65 + t187*t93);

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
    const real t2 = 2*zeta_obs + 1;
    const real t3 = t2/t_obs;
    const real t4 = -d1 - d2;
    const real t5 = t0*t4;
    const real t6 = t3 + t5;
    const real t8 = d1*t0;
    const real t9 = t8;
    const real t11 = d2*t0;
    const real t12 = t11;
    const real t18 = 1/(t_obs*t_obs*t_obs);
    const real t19 = m*t18;
    const real t22 = k1*t0;
    const real t23 = t22;
    const real t24 = 1/m1;
    const real t25 = -D1 - d1;
    const real t26 = t24*t25;
    const real t27 = t26 + t3;
    const real t28 = d1*t24;
    const real t29 = t28;
    const real t34 = k1*t24;
    const real t35 = t34;
    const real t36 = -t34;
    const real t37 = t36;
    const real t38 = t26;
    const real t39 = -A1*phi1;
    const real t40 = d2*t8;
    const real t41 = t24*t40;
    const real t42 = d1*t25/(m1*m1);
    const real t43 = t28*t6;
    const real t44 = t34 + t42 + t43;
    const real t45 = t26*t27;
    const real t46 = t2/(t_obs*t_obs);
    const real t47 = (d1*d1)*t24;
    const real t48 = t0*t47 + t46;
    const real t49 = t36 + t45 + t48;
    const real t54 = k2*t0;
    const real t55 = t54;
    const real t56 = 1/m2;
    const real t57 = -D2 - d2;
    const real t58 = t56*t57;
    const real t59 = t3 + t58;
    const real t60 = d2*t56;
    const real t61 = t60;
    const real t66 = k2*t56;
    const real t67 = t66;
    const real t68 = -t66;
    const real t69 = t68;
    const real t70 = t58;
    const real t71 = t60*t8;
    const real t72 = -A2;
    const real t73 = A2*phi2;
    const real t74 = d2*t57/(m2*m2);
    const real t75 = t6*t60;
    const real t76 = t66 + t74 + t75;
    const real t77 = (d2*d2)*t56;
    const real t78 = t0*t77;
    const real t79 = t58*t59;
    const real t80 = t46 + t68 + t78 + t79;
    const real t85 = t4/(m*m);
    const real t86 = d1*t85;
    const real t87 = t27*t8;
    const real t88 = t22 + t86 + t87;
    const real t90 = d2*t85;
    const real t91 = t11*t59;
    const real t92 = t54 + t90 + t91;
    const real t94 = t0*(-k1 - k2);
    const real t95 = t94;
    const real t96 = t5;
    const real t97 = t5*t6;
    const real t98 = t48 + t78 + t94 + t97;
    const real t104 = m1*t18;
    const real t111 = m2*t18;
    const real t128 = 2*t3;
    const real t129 = 2*t5;
    const real t130 = t128 + t129;
    const real t131 = 2*t8;
    const real t132 = t131;
    const real t133 = 2*t11;
    const real t137 = 2*t28;
    const real t138 = 2*t26;
    const real t139 = t128 + t138;
    const real t142 = 2*t60;
    const real t143 = 2*t58;
    const real t144 = t128 + t143;
    const real t145 = t19;
    const real t146 = 2*t0;
    const real t147 = t146;
    const real t151 = t129;
    const real t152 = 2*t94;
    const real t153 = t152;
    const real t154 = 2*t22;
    const real t155 = t154;
    const real t156 = 2*t54;
    const real t157 = t156;
    const real t158 = t146*t77;
    const real t159 = 2*t46;
    const real t160 = t146*t47 + t159;
    const real t161 = t152 + t158 + t160 + 2*t97;
    const real t162 = t154 + 2*t86 + 2*t87;
    const real t163 = t156 + 2*t90 + 2*t91;
    const real t164 = t104;
    const real t165 = 2*t24;
    const real t166 = t165;
    const real t167 = t138;
    const real t168 = 2*t34;
    const real t169 = t168;
    const real t170 = -t168;
    const real t171 = t170;
    const real t172 = t168 + 2*t42 + 2*t43;
    const real t173 = t160 + t170 + 2*t45;
    const real t174 = t165*t40;
    const real t175 = t111;
    const real t176 = 2*t56;
    const real t177 = t143;
    const real t178 = 2*t66;
    const real t179 = t178;
    const real t180 = -t178;
    const real t181 = t180;
    const real t182 = t178 + 2*t74 + 2*t75;
    const real t183 = t131*t60;
    const real t184 = t158 + t159 + t180 + 2*t79;
    const real t185 = 2*t19;
    const real t186 = 2*t104;
    const real t187 = 2*t111;
    const real t188 = (NHM_R(0.5))*t19;
    const real t189 = (NHM_R(0.5))*t104;
    const real t190 = (NHM_R(0.5))*t111;
    const real t191 = 4*t24;
    const real t192 = 4*t56;
    for (i = 0; i < 18; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t6;
    h->c[2] = t9;
    h->c[3] = t12;
    h->c[4] = t23;
    h->c[5] = t24;
    h->c[6] = t27;
    h->c[7] = t29;
    h->c[8] = t35;
    h->c[9] = t37;
    h->c[10] = t38;
    h->c[11] = t39;
    h->c[12] = t41;
    h->c[13] = t44;
    h->c[14] = t49;
    h->c[15] = t55;
    h->c[16] = t56;
    h->c[17] = t59;
    h->c[18] = t61;
    h->c[19] = t67;
    h->c[20] = t69;
    h->c[21] = t70;
    h->c[22] = t71;
    h->c[23] = t72;
    h->c[24] = t73;
    h->c[25] = t76;
    h->c[26] = t80;
    h->c[27] = t88;
    h->c[28] = t92;
    h->c[29] = t95;
    h->c[30] = t96;
    h->c[31] = t98;
    h->c[32] = t130;
    h->c[33] = t132;
    h->c[34] = t133;
    h->c[35] = t137;
    h->c[36] = t139;
    h->c[37] = t142;
    h->c[38] = t144;
    h->c[39] = t145;
    h->c[40] = t147;
    h->c[41] = t151;
    h->c[42] = t153;
    h->c[43] = t155;
    h->c[44] = t157;
    h->c[45] = t161;
    h->c[46] = t162;
    h->c[47] = t163;
    h->c[48] = t164;
    h->c[49] = t166;
    h->c[50] = t167;
    h->c[51] = t169;
    h->c[52] = t171;
    h->c[53] = t172;
    h->c[54] = t173;
    h->c[55] = t174;
    h->c[56] = t175;
    h->c[57] = t176;
    h->c[58] = t177;
    h->c[59] = t179;
    h->c[60] = t181;
    h->c[61] = t182;
    h->c[62] = t183;
    h->c[63] = t184;
    h->c[64] = t185;
    h->c[65] = t186;
    h->c[66] = t187;
    h->c[67] = t188;
    h->c[68] = t189;
    h->c[69] = t190;
    h->c[70] = t191;
    h->c[71] = t192;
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
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(y1_prev - (-y01), y01 - y1_prev), nhm_min2(y2_prev - (-y02), y02
        - y2_prev)), nhm_min2(nhm_min2(y1 - (-y01), y01 - y1), nhm_min2(y2 - (-y02), y02 - y2))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(p3_prev, ps - p3_prev), nhm_min2(p4_prev, ps -
        p4_prev)), nhm_min2(nhm_min2(p1_prev, ps - p1_prev), nhm_min2(p2_prev, ps - p2_prev))),
        nhm_min2(nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p4, ps - p4)), nhm_min2(nhm_min2(p1, ps -
        p1), nhm_min2(p2, ps - p2)))))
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
    const real t1 = -x_hat_prev + x_prev;
    const real t7 = -y1_hat_prev + y1_prev;
    const real t10 = -y2_hat_prev + y2_prev;
    const real t12 = h->c[3];
    const real t6 = h->c[1];
    const real t9 = h->c[2];
    const real t13 = t1*t6 + t10*t12 + t7*t9;
    const real t14 = (NHM_R(0.5))*dt_;
    const real t15 = t14*(t13 + v_hat_prev) + x_hat_prev;
    const real t16 = -NHM_R(0.5)*x - NHM_R(0.5)*x_prev;
    const real t17 = -t15 - t16;
    const real t188 = h->c[67];
    const real t20 = dt_*t188;
    const real t21 = F_x_hat_prev + t17*t20;
    const real t27 = h->c[6];
    const real t29 = h->c[7];
    const real t30 = t1*t29 + t27*t7;
    const real t31 = t14*(t30 + v1_hat_prev) + y1_hat_prev;
    const real t32 = -NHM_R(0.5)*y1 - NHM_R(0.5)*y1_prev;
    const real t33 = -t31 - t32;
    const real A1 = h->p[7]; /* [m^2] */
    const real t24 = h->c[5];
    const real t35 = h->c[8];
    const real t37 = h->c[9];
    const real t38 = h->c[10];
    const real t39 = h->c[11];
    const real t41 = h->c[12];
    const real t44 = h->c[13];
    const real t49 = h->c[14];
    const real t50 = F_y1_hat_prev*t24 + t1*t44 + t10*t41 + t24*(A1*p1_prev + p3_prev*t39) + t29*v_hat_prev + t35*x_hat_prev + t37*y1_hat_prev + t38*v1_hat_prev + t49*t7;
    const real t51 = dt_*t50;
    const real t52 = (NHM_R(0.5))*t51 + v1_hat_prev;
    const real t53 = t14*(t17*t29 + t27*t33 + t52) + y1_hat_prev;
    const real t59 = h->c[17];
    const real t61 = h->c[18];
    const real t62 = t1*t61 + t10*t59;
    const real t63 = t14*(t62 + v2_hat_prev) + y2_hat_prev;
    const real t64 = -NHM_R(0.5)*y2 - NHM_R(0.5)*y2_prev;
    const real t65 = -t63 - t64;
    const real t56 = h->c[16];
    const real t67 = h->c[19];
    const real t69 = h->c[20];
    const real t70 = h->c[21];
    const real t71 = h->c[22];
    const real t72 = h->c[23];
    const real t73 = h->c[24];
    const real t76 = h->c[25];
    const real t80 = h->c[26];
    const real t81 = F_y2_hat_prev*t56 + t1*t76 + t10*t80 + t56*(p2_prev*t72 + p4_prev*t73) + t61*v_hat_prev + t67*x_hat_prev + t69*y2_hat_prev + t7*t71 + t70*v2_hat_prev;
    const real t82 = dt_*t81;
    const real t83 = (NHM_R(0.5))*t82 + v2_hat_prev;
    const real t84 = t14*(t17*t61 + t59*t65 + t83) + y2_hat_prev;
    const real t89 = -t32 - t53;
    const real t93 = -t64 - t84;
    const real t0 = h->c[0];
    const real t23 = h->c[4];
    const real t55 = h->c[15];
    const real t88 = h->c[27];
    const real t92 = h->c[28];
    const real t95 = h->c[29];
    const real t96 = h->c[30];
    const real t98 = h->c[31];
    const real t99 = F_x_hat_prev*t0 + t1*t98 + t10*t92 + t12*v2_hat_prev + t23*y1_hat_prev + t55*y2_hat_prev + t7*t88 + t9*v1_hat_prev + t95*x_hat_prev + t96*v_hat_prev;
    const real t100 = dt_*t99;
    const real t101 = (NHM_R(0.5))*t100 + v_hat_prev;
    const real t102 = t14*(t101 + t12*t65 + t17*t6 + t33*t9) + x_hat_prev;
    const real t103 = -t102 - t16;
    const real t189 = h->c[68];
    const real t105 = dt_*t189;
    const real t106 = F_y1_hat_prev + t105*t7;
    const real t107 = A1*((NHM_R(0.5))*p1 + (NHM_R(0.5))*p1_prev) + t39*((NHM_R(0.5))*p3 + (NHM_R(0.5))*p3_prev);
    const real t108 = t107*t24;
    const real t109 = dt_*(t101*t29 + t106*t24 + t108 + t15*t35 + t17*t44 + t31*t37 + t33*t49 + t38*t52 + t41*t65);
    const real t110 = (NHM_R(0.5))*t109 + v1_hat_prev;
    const real t190 = h->c[69];
    const real t112 = dt_*t190;
    const real t113 = F_y2_hat_prev + t10*t112;
    const real t114 = t72*((NHM_R(0.5))*p2 + (NHM_R(0.5))*p2_prev) + t73*((NHM_R(0.5))*p4 + (NHM_R(0.5))*p4_prev);
    const real t115 = t114*t56;
    const real t116 = dt_*(t101*t61 + t113*t56 + t115 + t15*t67 + t17*t76 + t33*t71 + t63*t69 + t65*t80 + t70*t83);
    const real t117 = (NHM_R(0.5))*t116 + v2_hat_prev;
    const real t118 = F_x_hat_prev + t1*t20;
    const real t119 = dt_*(t0*t118 + t101*t96 + t12*t83 + t15*t95 + t17*t98 + t23*t31 + t33*t88 + t52*t9 + t55*t63 + t65*t92);
    const real t120 = (NHM_R(0.5))*t119 + v_hat_prev;
    const real t121 = dt_*(t0*t21 + t102*t95 + t103*t98 + t110*t9 + t117*t12 + t120*t96 + t23*t53 + t55*t84 + t88*t89 + t92*t93);
    const real t122 = dt_*(t103*t6 + t12*t93 + t120 + t89*t9) + x_hat_prev;
    const real t123 = -t122 + x;
    const real t124 = dt_*(t103*t29 + t110 + t27*t89) + y1_hat_prev;
    const real t125 = -t124 + y1;
    const real t126 = dt_*(t103*t61 + t117 + t59*t93) + y2_hat_prev;
    const real t127 = -t126 + y2;
    const real t134 = (NHM_R(0.16666666666666666))*dt_;
    const real t135 = F_y1_hat_prev + t105*t33;
    const real t136 = dt_*(t102*t35 + t103*t44 + t108 + t110*t38 + t120*t29 + t135*t24 + t37*t53 + t41*t93 + t49*t89);
    const real t140 = F_y2_hat_prev + t112*t65;
    const real t141 = dt_*(t102*t67 + t103*t76 + t115 + t117*t70 + t120*t61 + t140*t56 + t69*t84 + t71*t89 + t80*t93);
    const real t148 = t136 + v1_hat_prev;
    const real t149 = t141 + v2_hat_prev;
    const real t150 = t121 + v_hat_prev;

    /* xhat: observer state at this sample (its velocities are the estimates) */
    const real t130 = h->c[32];
    const real t132 = h->c[33];
    const real t133 = h->c[34];
    const real x_hat = t134*(t100 + t103*t130 + t119 + t12*t127 + t121 + t123*t6 + t125*t9 + t13 + t130*t17 + t132*t33 + t132*t89 + t133*t65 + t133*t93 + 6*v_hat_prev) + x_hat_prev;
    const real t137 = h->c[35];
    const real t139 = h->c[36];
    const real y1_hat = t134*(t103*t137 + t109 + t123*t29 + t125*t27 + t136 + t137*t17 + t139*t33 + t139*t89 + t30 + t51 + 6*v1_hat_prev) + y1_hat_prev;
    const real t142 = h->c[37];
    const real t144 = h->c[38];
    const real y2_hat = t134*(t103*t142 + t116 + t123*t61 + t127*t59 + t141 + t142*t17 + t144*t65 + t144*t93 + t62 + t82 + 6*v2_hat_prev) + y2_hat_prev;
    const real t145 = h->c[39];
    const real t147 = h->c[40];
    const real t151 = h->c[41];
    const real t153 = h->c[42];
    const real t155 = h->c[43];
    const real t157 = h->c[44];
    const real t161 = h->c[45];
    const real t162 = h->c[46];
    const real t163 = h->c[47];
    const real v_hat = t134*(t0*(F_x_hat_prev + dt_*t103*t145) + t101*t151 + t102*t153 + t103*t161 + t110*t132 + t117*t133 + t118*t147 + t12*t149 + t120*t151 + t122*t95 + t123*t98 + t124*t23 + t125*t88 + t126*t55 + t127*t92 + t132*t52 + t133*t83 + t147*t21 + t148*t9 + t15*t153 + t150*t96 + t155*t31 + t155*t53 + t157*t63 + t157*t84 + t161*t17 + t162*t33 + t162*t89 + t163*t65 + t163*t93 + t99) + v_hat_prev;
    const real t164 = h->c[48];
    const real t166 = h->c[49];
    const real t167 = h->c[50];
    const real t169 = h->c[51];
    const real t171 = h->c[52];
    const real t172 = h->c[53];
    const real t173 = h->c[54];
    const real t174 = h->c[55];
    const real t191 = h->c[70];
    const real v1_hat = t134*(t101*t137 + t102*t169 + t103*t172 + t106*t166 + t107*t191 + t110*t167 + t120*t137 + t122*t35 + t123*t44 + t124*t37 + t125*t49 + t127*t41 + t135*t166 + t148*t38 + t15*t169 + t150*t29 + t167*t52 + t17*t172 + t171*t31 + t171*t53 + t173*t33 + t173*t89 + t174*t65 + t174*t93 + t24*(F_y1_hat_prev + dt_*t164*t89) + t24*(A1*p1 + p3*t39) + t50) + v1_hat_prev;
    const real t175 = h->c[56];
    const real t176 = h->c[57];
    const real t177 = h->c[58];
    const real t179 = h->c[59];
    const real t181 = h->c[60];
    const real t182 = h->c[61];
    const real t183 = h->c[62];
    const real t184 = h->c[63];
    const real t192 = h->c[71];
    const real v2_hat = t134*(t101*t142 + t102*t179 + t103*t182 + t113*t176 + t114*t192 + t117*t177 + t120*t142 + t122*t67 + t123*t76 + t125*t71 + t126*t69 + t127*t80 + t140*t176 + t149*t70 + t15*t179 + t150*t61 + t17*t182 + t177*t83 + t181*t63 + t181*t84 + t183*t33 + t183*t89 + t184*t65 + t184*t93 + t56*(F_y2_hat_prev + dt_*t175*t93) + t56*(p2*t72 + p4*t73) + t81) + v2_hat_prev;
    const real t185 = h->c[64];
    const real F_x_hat = F_x_hat_prev + t134*(t1*t145 + t103*t185 + t123*t145 + t17*t185);
    const real t186 = h->c[65];
    const real F_y1_hat = F_y1_hat_prev + t134*(t125*t164 + t164*t7 + t186*t33 + t186*t89);
    const real t187 = h->c[66];
    const real F_y2_hat = F_y2_hat_prev + t134*(t10*t175 + t127*t175 + t187*t65 + t187*t93);

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
