/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:c97cdbbf26578538
 *   emitter    nhm_sym/emit/c.py sha256:7bb3a25dada857af
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_ctrl: Control law of the paper design: spool inputs, adaptation and errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 39853 operations (sympy count_ops) before cse, 1264 after. */

#include "nhm_paper_ctrl.h"

int nhm_paper_ctrl(
    const real z[10], const real r[6], const real dhat[6], const real p[46],
    real u[2], real dhat_dot[6], real e[8])
{
    /* z: measured state */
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

    /* r: reference and its time derivatives r, r', ..., r^(n) */
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real r_d4 = r[4]; /* [m/s^4] */
    const real r_d5 = r[5]; /* [m/s^5] */

    /* dhat: adaptive estimates, units of the error rate they bound */
    const real Dhat1 = dhat[0]; /* [] */
    const real Dhat2 = dhat[1]; /* [] */
    const real Dhat3 = dhat[2]; /* [] */
    const real Dhat4 = dhat[3]; /* [] */
    const real Dhat5 = dhat[4]; /* [] */
    const real Dhat6 = dhat[5]; /* [] */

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
    const real D1 = p[22]; /* [N s/m] */
    const real D2 = p[23]; /* [N s/m] */
    const real C01 = p[24]; /* [N] */
    const real C02 = p[25]; /* [N] */
    const real c01 = p[26]; /* [m^3/(s Pa)] */
    const real c02 = p[27]; /* [m^3/(s Pa)] */
    const real L1 = p[28]; /* [1/s] */
    const real L2 = p[29]; /* [1/s] */
    const real L3 = p[30]; /* [1/s] */
    const real L4 = p[31]; /* [1/s] */
    const real L5 = p[32]; /* [1/s] */
    const real L6 = p[33]; /* [1/s] */
    const real L7 = p[34]; /* [1/s] */
    const real L8 = p[35]; /* [1/s] */
    const real L9 = p[36]; /* [1/s] */
    const real q1 = p[37]; /* [see Dhat] */
    const real q2 = p[38]; /* [see Dhat] */
    const real q3 = p[39]; /* [see Dhat] */
    const real q4 = p[40]; /* [see Dhat] */
    const real q5 = p[41]; /* [see Dhat] */
    const real q6 = p[42]; /* [see Dhat] */
    const real eps_v = p[43]; /* [m/s] */
    const real eps_vel = p[44]; /* [m/s] */
    const real eps_p = p[45]; /* [Pa] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((((x + v) + y1) + (v1 + y2)) + ((v2 + p3) + (p4 + p1))) + (((p2 + r_d0) + (r_d1 + r_d2))
        + ((r_d3 + r_d4) + (r_d5 + Dhat1)))) + (((((Dhat2 + Dhat3) + Dhat4) + (Dhat5 + Dhat6)) + ((m
        + k1) + (k2 + d1))) + (((d2 + m1) + (m2 + A1)) + ((A2 + phi1) + (phi2 + y01))))) + ((((((y02
        + rho) + beta) + (Cd + w)) + ((Cd1 + Ad1) + (Cd2 + Ad2))) + (((ps + D1) + (D2 + C01)) +
        ((C02 + c01) + (c02 + L1)))) + (((((L2 + L3) + L4) + (L5 + L6)) + ((L7 + L8) + (L9 + q1))) +
        (((q2 + q3) + (q4 + q5)) + ((q6 + eps_v) + (eps_vel + eps_p))))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(m1,
        m2), A1)), nhm_min2(nhm_min2(nhm_min2(A2, phi1), phi2), nhm_min2(y01, y02))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1)),
        nhm_min2(nhm_min2(nhm_min2(Ad1, Cd2), Ad2), nhm_min2(ps, L1)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(L2, L3), L4), nhm_min2(nhm_min2(L5, L6), L7)),
        nhm_min2(nhm_min2(nhm_min2(L8, L9), q1), nhm_min2(q2, q3))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q4, q5), q6), nhm_min2(eps_v, eps_vel)),
        nhm_min2(nhm_min2(nhm_min2(eps_p, y1 - (-y01)), y01 - y1), nhm_min2(y2 - (-y02), y02 -
        y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(1 - phi2, D1)),
        nhm_min2(nhm_min2(D2, C01), nhm_min2(C02, c01))), nhm_min2(nhm_min2(nhm_min2(nhm_min2(c02,
        p3), ps - p3), nhm_min2(p4, ps - p4)), nhm_min2(nhm_min2(p1, ps - p1), nhm_min2(p2, ps -
        p2)))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 6) ||
            !nhm_all_finite(dhat, 6) ||
            !nhm_all_finite(p, 46)) {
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
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= C02) || /* C02 >= 0 */
            !(0 <= c01) || /* c01 >= 0 */
            !(0 <= c02) || /* c02 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < L4) || /* L4 > 0 */
            !(0 < L5) || /* L5 > 0 */
            !(0 < L6) || /* L6 > 0 */
            !(0 < L7) || /* L7 > 0 */
            !(0 < L8) || /* L8 > 0 */
            !(0 < L9) || /* L9 > 0 */
            !(0 < q1) || /* q1 > 0 */
            !(0 < q2) || /* q2 > 0 */
            !(0 < q3) || /* q3 > 0 */
            !(0 < q4) || /* q4 > 0 */
            !(0 < q5) || /* q5 > 0 */
            !(0 < q6) || /* q6 > 0 */
            !(0 < eps_v) || /* eps_v > 0 */
            !(0 < eps_vel) || /* eps_vel > 0 */
            !(0 < eps_p)) { /* eps_p > 0 */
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

    /* common subexpressions */
    const real t0 = -ps;
    const real t1 = A1*y01;
    const real t2 = A1*y1;
    const real t3 = 1/(t1 + t2);
    const real t4 = beta*t3;
    const real t5 = NHM_R(1.4142135623730951);
    const real t6 = NHM_SQRT(1/rho);
    const real t7 = t5*t6;
    const real t8 = t4*t7;
    const real t9 = Cd*w;
    const real t10 = 1/(phi1*t1 - phi1*t2);
    const real t11 = beta*t10;
    const real t12 = phi1*t11;
    const real t13 = t7*t9;
    const real t14 = 1/k1;
    const real t15 = m*t14;
    const real t16 = m1/A1;
    const real t17 = A1*v1;
    const real t18 = beta*c01;
    const real t19 = t18*t3;
    const real t20 = Ad1*Cd1*nhm_ssqrt(p1 - p3);
    const real t21 = t10*t18;
    const real t22 = r_d3*t15;
    const real t23 = 1/m;
    const real t24 = r_d0 - x;
    const real t25 = -t24;
    const real t26 = L1*t25 - r_d1 + v;
    const real t27 = 1/eps_vel;
    const real t28 = t26*t27;
    const real t29 = nhm_sech2(t28);
    const real t30 = t27*t29;
    const real t31 = Dhat1*t30;
    const real t32 = L1 + L2 + t31;
    const real t33 = t15*t32;
    const real t34 = L1*L2 + L1*t31 + 1;
    const real t35 = t15*t34;
    const real t36 = 1/q1;
    const real t37 = NHM_TANH(t28);
    const real t38 = (t37*t37);
    const real t39 = k1*t23;
    const real t40 = k2*t23;
    const real t41 = -t39 - t40;
    const real t42 = -t34 - t41;
    const real t43 = t15*t42;
    const real t44 = d1*t23;
    const real t45 = d2*t23;
    const real t46 = t39*x + t40*x + t44*v + t45*v;
    const real t47 = k1*t23*y1 - t46;
    const real t48 = -t44 - t45;
    const real t49 = t32 + t48;
    const real t50 = -t49;
    const real t51 = t15*t50;
    const real t52 = Dhat1*t37;
    const real t53 = L1*r_d1;
    const real t54 = L1*v;
    const real t55 = r_d2 + t24 + t46 + t53 - t54;
    const real t56 = t15*(-L2*t26 - t52 + t55);
    const real t57 = -t56 + y1;
    const real t58 = L3*t57 + k1*t23*t26 + m*t14*t26*t36*t38 - r_d1*t35 - r_d2*t33 - t22 - t43*v - t47*t51 + v1;
    const real t59 = 1/m1;
    const real t60 = A1*t59;
    const real t61 = t27*t58;
    const real t62 = Dhat2*t27*nhm_sech2(t61);
    const real t63 = L3*t15;
    const real t64 = t33 + t63;
    const real t65 = 1/eps_v;
    const real t66 = t65*v1;
    const real t67 = d1*t59;
    const real t68 = k1*t59;
    const real t69 = C01*t59*NHM_TANH(t66) + D1*t59*v1 + p3*phi1*t60 - t67*v + t67*v1 - t68*x + t68*y1;
    const real t70 = -t67;
    const real t71 = L3 + t49;
    const real t72 = NHM_TANH(t61);
    const real t73 = t58/q2;
    const real t74 = -t64;
    const real t75 = 4*t29;
    const real t76 = t15*t75;
    const real t77 = t47*t76;
    const real t78 = 1/(eps_vel*eps_vel);
    const real t79 = t52*t78;
    const real t80 = t36*t37;
    const real t81 = t28*t29;
    const real t82 = t80*t81;
    const real t83 = t76*t79;
    const real t84 = t15*t36;
    const real t85 = t38*t84;
    const real t86 = t32*t63 + t35 + t39 + t85;
    const real t87 = -t68;
    const real t88 = 2*t78;
    const real t89 = t29*t88;
    const real t90 = t52*t89;
    const real t91 = r_d2*t90;
    const real t92 = t53*t90;
    const real t93 = -t44 - t45;
    const real t94 = t15*t47*t90;
    const real t95 = t15*t91;
    const real t96 = 2*t15;
    const real t97 = t82*t96;
    const real t98 = -t15*t54*t90 + t15*t92 - t94 + t95 + t97;
    const real t99 = -L3*m*t14*t50 - m*t14*t42 - m*t14*t50*t93 + t39 + t85 + t98;
    const real t100 = -t99;
    const real t101 = t15*t37;
    const real t102 = t15*t30;
    const real t103 = -L1*m*r_d1*t14*t27*t29 - m*r_d2*t14*t27*t29 + t102*t47 + t102*t54 + t37*t63;
    const real t104 = t30*t63;
    const real t105 = t101*t89;
    const real t106 = r_d2*t105;
    const real t107 = (L1*L1);
    const real t108 = t105*t107;
    const real t109 = t105*t47;
    const real t110 = L1*t104 + L1*t106 - L1*t109 + r_d1*t108 - t108*v;
    const real t111 = L1*t102;
    const real t112 = t104 + t105*t53 - t105*t54 + t106 - t109 + t111;
    const real t113 = -t39 - t40;
    const real t114 = -t102*t113 - t110;
    const real t115 = -t102*t93 - t112;
    const real t116 = t26*t80;
    const real t117 = L1*t39;
    const real t118 = L1*t85;
    const real t119 = L1*t94;
    const real t120 = t15*t90;
    const real t121 = t107*t120;
    const real t122 = t121*v;
    const real t123 = L1*t95;
    const real t124 = r_d1*t121;
    const real t125 = L1*t97;
    const real t126 = t117 + t118 - t119 - t122 + t123 + t124 + t125;
    const real t127 = L3*t35 + t126;
    const real t128 = t86 + t98;
    const real t129 = -L3*m*t14*t42 - m*t113*t14*t50 + t126;
    const real t130 = -t103;
    const real t131 = t130*t80;
    const real t132 = p1 - t16*(-Dhat2*t72 - L4*t58 + r_d1*t127 + r_d2*t128 + r_d3*t64 + r_d4*t15 + t100*t47 - t129*v + t131*t26 + t56 + t69 - t71*v1 - y1);
    const real t133 = 1/eps_p;
    const real t134 = NHM_TANH(t132*t133);
    const real t135 = t90*v1;
    const real t136 = L1*t135;
    const real t137 = t22*t90;
    const real t138 = L1*t137;
    const real t139 = L1*t131;
    const real t140 = t130*t36*t81;
    const real t141 = L1*t140;
    const real t142 = -t127;
    const real t143 = (t29*t29);
    const real t144 = 1/(eps_vel*eps_vel*eps_vel);
    const real t145 = r_d2*t144;
    const real t146 = t143*t145;
    const real t147 = Dhat1*t96;
    const real t148 = t146*t147;
    const real t149 = (L1*L1*L1);
    const real t150 = t143*t144;
    const real t151 = t147*t150;
    const real t152 = t149*t151;
    const real t153 = t143*t26*t88;
    const real t154 = t153*t84;
    const real t155 = t63*t90;
    const real t156 = 4*t80;
    const real t157 = t102*t156;
    const real t158 = t145*t38;
    const real t159 = Dhat1*t158;
    const real t160 = t159*t76;
    const real t161 = t144*t38;
    const real t162 = Dhat1*t161;
    const real t163 = t162*t76;
    const real t164 = r_d1*t163;
    const real t165 = t149*v;
    const real t166 = t75*t78;
    const real t167 = t166*t26*t85;
    const real t168 = t151*t47;
    const real t169 = t162*t77;
    const real t170 = -r_d1*t152 - t107*t148 - t107*t154 + t107*t155 - t107*t157 + t107*t160 + t107*t167 + t107*t168 - t107*t169 + t149*t164 + t152*v - t163*t165;
    const real t171 = t107*t151;
    const real t172 = L1*t76;
    const real t173 = t107*v;
    const real t174 = t166*t26;
    const real t175 = -L1*t148 - L1*t154 + L1*t155 + L1*t168 - L1*t169 - r_d1*t171 + t107*t164 - t111*t156 + t118*t174 + t121 + t159*t172 - t163*t173 + t171*v;
    const real t176 = t113*t120;
    const real t177 = -L1*t176 - t170;
    const real t178 = t120*t93;
    const real t179 = L1*t178 + t175;
    const real t180 = -t179;
    const real t181 = t172*t79;
    const real t182 = -t148 - t151*t53 + t151*t54 - t154 + t155 - t157 + t160 + t163*t53 - t163*t54 + t167 + t168 - t169 + t181;
    const real t183 = -t175 - t176;
    const real t184 = -t178 - t182;
    const real t185 = -t128;
    const real t186 = t176 + t179;
    const real t187 = A2*y02;
    const real t188 = A2*y2;
    const real t189 = 1/(phi2*t187 + phi2*t188);
    const real t190 = beta*phi2*t189;
    const real t191 = 1/(t187 - t188);
    const real t192 = beta*t191;
    const real t193 = 1/k2;
    const real t194 = m*t193;
    const real t195 = 1/A2;
    const real t196 = m2*t195;
    const real t197 = A2*v2;
    const real t198 = beta*c02;
    const real t199 = nhm_ssqrt(p2 - p4);
    const real t200 = 1/m2;
    const real t201 = r_d3*t194;
    const real t202 = Dhat4*t30;
    const real t203 = L1 + L6 + t202;
    const real t204 = t194*t203;
    const real t205 = L1*L6 + L1*t202 + 1;
    const real t206 = t194*t205;
    const real t207 = 1/q4;
    const real t208 = -t205 - t41;
    const real t209 = t194*t208;
    const real t210 = k2*t23*y2 - t46;
    const real t211 = t203 + t48;
    const real t212 = -t211;
    const real t213 = t194*t212;
    const real t214 = Dhat4*t37;
    const real t215 = t194*(-L6*t26 - t214 + t55);
    const real t216 = -t215 + y2;
    const real t217 = L7*t216 + k2*t23*t26 + m*t193*t207*t26*t38 - r_d1*t206 - r_d2*t204 - t201 - t209*v - t210*t213 + v2;
    const real t218 = t217*t27;
    const real t219 = Dhat5*t27*nhm_sech2(t218);
    const real t220 = L7*t194;
    const real t221 = t204 + t220;
    const real t222 = A2*t200;
    const real t223 = t65*v2;
    const real t224 = d2*t200;
    const real t225 = k2*t200;
    const real t226 = C02*t200*NHM_TANH(t223) + D2*t200*v2 - p4*phi2*t222 - t224*v + t224*v2 - t225*x + t225*y2;
    const real t227 = -t224;
    const real t228 = L7 + t211;
    const real t229 = 1/q5;
    const real t230 = NHM_TANH(t218);
    const real t231 = -t221;
    const real t232 = t194*t210;
    const real t233 = t166*t214;
    const real t234 = t207*t37;
    const real t235 = t234*t81;
    const real t236 = t194*t233;
    const real t237 = t194*t207;
    const real t238 = t237*t38;
    const real t239 = t203*t220 + t206 + t238 + t40;
    const real t240 = -t225;
    const real t241 = t214*t89;
    const real t242 = r_d2*t241;
    const real t243 = t241*t53;
    const real t244 = t194*t210*t241;
    const real t245 = t194*t242;
    const real t246 = 2*t194;
    const real t247 = t235*t246;
    const real t248 = -t194*t241*t54 + t194*t243 - t244 + t245 + t247;
    const real t249 = -L7*m*t193*t212 - m*t193*t208 - m*t193*t212*t93 + t238 + t248 + t40;
    const real t250 = -t249;
    const real t251 = t194*t37;
    const real t252 = t194*t30;
    const real t253 = -L1*m*r_d1*t193*t27*t29 - m*r_d2*t193*t27*t29 + t210*t252 + t220*t37 + t252*t54;
    const real t254 = t220*t30;
    const real t255 = t251*t89;
    const real t256 = r_d2*t255;
    const real t257 = t107*t255;
    const real t258 = t210*t255;
    const real t259 = L1*t254 + L1*t256 - L1*t258 + r_d1*t257 - t257*v;
    const real t260 = L1*t252;
    const real t261 = t254 + t255*t53 - t255*t54 + t256 - t258 + t260;
    const real t262 = -t113*t252 - t259;
    const real t263 = -t252*t93 - t261;
    const real t264 = t234*t26;
    const real t265 = L1*t40;
    const real t266 = L1*t238;
    const real t267 = L1*t244;
    const real t268 = t194*t241;
    const real t269 = t107*t268;
    const real t270 = t269*v;
    const real t271 = L1*t245;
    const real t272 = r_d1*t269;
    const real t273 = L1*t247;
    const real t274 = t265 + t266 - t267 - t270 + t271 + t272 + t273;
    const real t275 = L7*t206 + t274;
    const real t276 = t239 + t248;
    const real t277 = -L7*m*t193*t208 - m*t113*t193*t212 + t274;
    const real t278 = -t253;
    const real t279 = t234*t278;
    const real t280 = p2 + t196*(-Dhat5*t230 - L8*t217 + r_d1*t275 + r_d2*t276 + r_d3*t221 + r_d4*t194 + t210*t250 + t215 + t226 - t228*v2 + t26*t279 - t277*v - y2);
    const real t281 = NHM_TANH(t133*t280);
    const real t282 = t241*v2;
    const real t283 = L1*t282;
    const real t284 = t201*t241;
    const real t285 = L1*t284;
    const real t286 = L1*t279;
    const real t287 = t207*t278*t81;
    const real t288 = L1*t287;
    const real t289 = -t275;
    const real t290 = Dhat4*t246;
    const real t291 = t146*t290;
    const real t292 = t150*t290;
    const real t293 = t149*t292;
    const real t294 = t153*t237;
    const real t295 = t220*t241;
    const real t296 = 4*t234;
    const real t297 = t252*t296;
    const real t298 = Dhat4*t75;
    const real t299 = t158*t298;
    const real t300 = t194*t299;
    const real t301 = t161*t298;
    const real t302 = t194*t301;
    const real t303 = r_d1*t302;
    const real t304 = t166*t238*t26;
    const real t305 = t210*t292;
    const real t306 = t232*t301;
    const real t307 = -r_d1*t293 - t107*t291 - t107*t294 + t107*t295 - t107*t297 + t107*t300 + t107*t304 + t107*t305 - t107*t306 + t149*t303 - t165*t302 + t293*v;
    const real t308 = t107*t292;
    const real t309 = L1*t194;
    const real t310 = -L1*t291 - L1*t294 + L1*t295 + L1*t305 - L1*t306 - r_d1*t308 + t107*t303 - t173*t302 + t174*t266 - t260*t296 + t269 + t299*t309 + t308*v;
    const real t311 = t113*t268;
    const real t312 = -L1*t311 - t307;
    const real t313 = t268*t93;
    const real t314 = L1*t313 + t310;
    const real t315 = -t314;
    const real t316 = t233*t309;
    const real t317 = -t291 - t292*t53 + t292*t54 - t294 + t295 - t297 + t300 + t302*t53 - t302*t54 + t304 + t305 - t306 + t316;
    const real t318 = -t310 - t311;
    const real t319 = -t313 - t317;
    const real t320 = -t276;
    const real t321 = t311 + t314;

    /* u: spool positions */
    const real u1 = (-Dhat3*t134 - L5*t132 + p1*t19 - p3*t19 + phi1*(p1*t21 - p3*t21 + t11*t20*t7 + t12*t17) + r_d1*t16*(-L4*t142 + r_d1*t170 + r_d2*t175 + t110*t116 - t136 + t138 - t139 - t141 - t142*t62 + t177*v + t180*t47 + t35) + r_d2*t16*(-L4*t185 + r_d1*t175 + r_d2*t182 + t112*t116 + t127 - t131 - t135 + t137 - t140 + t183*v + t184*t47 - t185*t62 + t33) + r_d3*t16*(-L4*t74 + r_d2*t83 + 3*t15*t82 + t15 + t53*t83 - t54*t83 - t62*t74 - t77*t79 + t86) + r_d4*t16*(L4*t15 + t15*t62 + t64) + r_d5*t15*t16 + t116*t16*(-L4*t103 + r_d1*t110 + r_d2*t112 - t101 - t103*t62 + t114*v + t115*t47 + t22*t30 - t30*v1) + t16*t47*(-L4*t99 + r_d1*t180 + r_d2*t184 + t100*t93 + t113*t51 + t115*t116 - t117 - t118 + t119 + t122 - t123 - t124 - t125 + t131 + t135 - t137 + t140 + t186*v + t42*t63 + t47*(t182 + t83*t93) + t51 - t62*t99 + t70) - t16*(t72*t72)*t73 + t16*v*(-L4*t129 + r_d1*t177 + r_d2*t183 + t100*t113 + t114*t116 - t129*t62 + t136 - t138 + t139 + t141 + t186*t47 + t43 + t87 + v*(t113*t181 + t170)) + t16*v1*(2*Dhat1*L1*t29*t37*t78*v + 2*Dhat1*t29*t37*t47*t78 - L4*t71 + k1*t100*t23 - t62*t71 - t82 - t87 - t91 - t92 - 1) + t16*(A1*p1*t59 - t69)*(C01*t59*t65*nhm_sech2(t66) + D1*t59 - L4 - t62 - t70 - t71) + t17*t4 + t20*t8 - t58*t60)/(NHM_SQRT(p3)*t12*t13 + t8*t9*NHM_SQRT(-p1 - t0));
    const real u2 = (A2*t200*t217 + Ad2*Cd2*beta*t191*t199*t5*t6 - Dhat6*t281 - L9*t280 + beta*c02*p2*t191 + m2*t195*t217*t229*(t230*t230) - p4*t191*t198 + phi2*(Ad2*Cd2*beta*t189*t199*t5*t6 + beta*c02*p2*t189 - p4*t189*t198 - t190*t197) - r_d1*t196*(-L8*t289 + r_d1*t307 + r_d2*t310 + t206 + t210*t315 - t219*t289 + t259*t264 - t283 + t285 - t286 - t288 + t312*v) - r_d2*t196*(-L8*t320 + r_d1*t310 + r_d2*t317 + t204 + t210*t319 - t219*t320 + t261*t264 + t275 - t279 - t282 + t284 - t287 + t318*v) - r_d3*t196*(-L8*t231 + r_d2*t236 + 3*t194*t235 + t194 - t219*t231 - t232*t233 + t236*t53 - t236*t54 + t239) - r_d4*t196*(L8*t194 + t194*t219 + t221) - r_d5*t194*t196 - t192*t197 - t196*t210*(-L8*t249 + r_d1*t315 + r_d2*t319 + t113*t213 + t208*t220 + t210*(t236*t93 + t317) + t213 - t219*t249 + t227 + t250*t93 + t263*t264 - t265 - t266 + t267 + t270 - t271 - t272 - t273 + t279 + t282 - t284 + t287 + t321*v) - t196*t264*(-L8*t253 + r_d1*t259 + r_d2*t261 + t201*t30 + t210*t263 - t219*t253 - t251 + t262*v - t30*v2) - t196*v*(-L8*t277 + r_d1*t312 + r_d2*t318 + t113*t250 + t209 + t210*t321 - t219*t277 + t240 + t262*t264 + t283 - t285 + t286 + t288 + v*(t113*t316 + t307)) - t196*v2*(2*Dhat4*L1*t29*t37*t78*v + 2*Dhat4*t210*t29*t37*t78 - L8*t228 + k2*t23*t250 - t219*t228 - t235 - t240 - t242 - t243 - 1) - t196*(-p2*t222 - t226)*(C02*t200*t65*nhm_sech2(t223) + D2*t200 - L8 - t219 - t227 - t228))/(NHM_SQRT(p4)*t13*t190 + t192*t7*t9*NHM_SQRT(-p2 - t0));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t116;
    const real dDhat2 = t72*t73;
    const real dDhat3 = t132*t134/q3;
    const real dDhat4 = t264;
    const real dDhat5 = t217*t229*t230;
    const real dDhat6 = t280*t281/q6;

    /* e: tracking and virtual-control errors */
    const real e1 = t25;
    const real e2 = t26;
    const real e3 = t57;
    const real e4 = t58;
    const real e9 = t132;
    const real e5 = t216;
    const real e6 = t217;
    const real e10 = t280;

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((u1 + u2) + (dDhat1 + dDhat2)) + ((dDhat3 + dDhat4) + (dDhat5 + dDhat6))) + (((e1 + e2) +
        (e3 + e4)) + ((e9 + e5) + (e6 + e10))));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dDhat1) ||
        !isfinite(dDhat2) ||
        !isfinite(dDhat3) ||
        !isfinite(dDhat4) ||
        !isfinite(dDhat5) ||
        !isfinite(dDhat6) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3) ||
        !isfinite(e4) ||
        !isfinite(e9) ||
        !isfinite(e5) ||
        !isfinite(e6) ||
        !isfinite(e10))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dDhat1;
    dhat_dot[1] = dDhat2;
    dhat_dot[2] = dDhat3;
    dhat_dot[3] = dDhat4;
    dhat_dot[4] = dDhat5;
    dhat_dot[5] = dDhat6;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    e[3] = e4;
    e[4] = e9;
    e[5] = e5;
    e[6] = e6;
    e[7] = e10;
    return NHM_OK;
}
