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
/* nhm_paper_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 61592 operations (sympy count_ops) before cse, 1261 after. */

#include "nhm_paper_virtual.h"

int nhm_paper_virtual(
    const real z[10], const real r[6], const real dhat[6], const real p[46],
    real xd[14])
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
    const real q4 = p[40]; /* [see Dhat] */
    const real q5 = p[41]; /* [see Dhat] */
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
        (((q2 + p[39]) + (q4 + q5)) + ((p[42] + eps_v) + (eps_vel + eps_p))))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(m1,
        m2), A1)), nhm_min2(nhm_min2(nhm_min2(A2, phi1), phi2), nhm_min2(y01, y02))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(rho, beta), Cd), nhm_min2(w, Cd1)),
        nhm_min2(nhm_min2(nhm_min2(Ad1, Cd2), Ad2), nhm_min2(ps, L1)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(L2, L3), L4), nhm_min2(nhm_min2(L5, L6), L7)),
        nhm_min2(nhm_min2(nhm_min2(L8, L9), q1), nhm_min2(q2, p[39]))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q4, q5), p[42]), nhm_min2(eps_v, eps_vel)),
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
            !(0 < p[39]) || /* q3 > 0 */
            !(0 < q4) || /* q4 > 0 */
            !(0 < q5) || /* q5 > 0 */
            !(0 < p[42]) || /* q6 > 0 */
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
    const real t0 = r_d0 - x;
    const real t1 = -L1*t0 - r_d1;
    const real t2 = L1*r_d1;
    const real t3 = L1*v;
    const real t4 = r_d2 + t2 - t3;
    const real t5 = 1/eps_vel;
    const real t6 = t1 + v;
    const real t7 = t5*t6;
    const real t8 = NHM_TANH(t7);
    const real t9 = Dhat1*t8;
    const real t10 = 1/m;
    const real t11 = d1*t10;
    const real t12 = d2*t10;
    const real t13 = k1*t10;
    const real t14 = k2*t10;
    const real t15 = t11*v + t12*v + t13*x + t14*x;
    const real t16 = t0 + t15 + t4;
    const real t17 = 1/k1;
    const real t18 = m*t17;
    const real t19 = t18*(-L2*t6 + t16 - t9);
    const real t20 = r_d3*t18;
    const real t21 = nhm_sech2(t7);
    const real t22 = t21*t5;
    const real t23 = Dhat1*t22;
    const real t24 = L1 + L2 + t23;
    const real t25 = t18*t24;
    const real t26 = L1*L2 + L1*t23 + 1;
    const real t27 = t18*t26;
    const real t28 = (t8*t8);
    const real t29 = 1/q1;
    const real t30 = t18*t29;
    const real t31 = t28*t30;
    const real t32 = t31*t6;
    const real t33 = -t13 - t14;
    const real t34 = -t26 - t33;
    const real t35 = t18*t34;
    const real t36 = k1*t10*y1 - t15;
    const real t37 = -t11 - t12;
    const real t38 = t24 + t37;
    const real t39 = -t38;
    const real t40 = t18*t39;
    const real t41 = r_d1*t27 + r_d2*t25 + t20 - t32 + t35*v + t36*t40;
    const real t42 = -L3*(-t19 + y1) - t13*t6 + t41;
    const real t43 = L3*t18;
    const real t44 = t25 + t43;
    const real t45 = L3 + t38;
    const real t46 = t18*t22;
    const real t47 = -L1*m*r_d1*t17*t21*t5 - m*r_d2*t17*t21*t5 + t3*t46 + t36*t46 + t43*t8;
    const real t48 = -t47;
    const real t49 = t29*t8;
    const real t50 = t48*t49;
    const real t51 = L1*t13;
    const real t52 = L1*t31;
    const real t53 = 1/(eps_vel*eps_vel);
    const real t54 = 2*t53;
    const real t55 = t21*t54;
    const real t56 = t55*t9;
    const real t57 = t18*t36*t56;
    const real t58 = L1*t57;
    const real t59 = (L1*L1);
    const real t60 = t18*t56;
    const real t61 = t59*t60;
    const real t62 = t61*v;
    const real t63 = r_d2*t56;
    const real t64 = t18*t63;
    const real t65 = L1*t64;
    const real t66 = r_d1*t61;
    const real t67 = t21*t7;
    const real t68 = t49*t67;
    const real t69 = 2*t18;
    const real t70 = t68*t69;
    const real t71 = L1*t70;
    const real t72 = t51 + t52 - t58 - t62 + t65 + t66 + t71;
    const real t73 = L3*t27 + t72;
    const real t74 = t13 + t24*t43 + t27 + t31;
    const real t75 = t2*t56;
    const real t76 = -t18*t3*t56 + t18*t75 - t57 + t64 + t70;
    const real t77 = t74 + t76;
    const real t78 = -t13 - t14;
    const real t79 = -L3*m*t17*t34 - m*t17*t39*t78 + t72;
    const real t80 = -t11 - t12;
    const real t81 = -L3*m*t17*t39 - m*t17*t34 - m*t17*t39*t80 + t13 + t31 + t76;
    const real t82 = -t81;
    const real t83 = r_d1*t73 + r_d2*t77 + r_d3*t44 + r_d4*t18 + t36*t82 - t45*v1 + t50*t6 - t79*v;
    const real t84 = -t42 + v1;
    const real t85 = t5*t84;
    const real t86 = NHM_TANH(t85);
    const real t87 = 1/eps_v;
    const real t88 = t87*v1;
    const real t89 = 1/m1;
    const real t90 = d1*t89;
    const real t91 = k1*t89;
    const real t92 = A1*t89;
    const real t93 = C01*t89*NHM_TANH(t88) + D1*t89*v1 + p3*phi1*t92 - t90*v + t90*v1 - t91*x + t91*y1;
    const real t94 = m1/A1;
    const real t95 = t94*(-Dhat2*t86 - L4*t84 + t19 + t83 + t93 - y1);
    const real t96 = NHM_SQRT(p3);
    const real t97 = -ps;
    const real t98 = A1*y01;
    const real t99 = A1*y1;
    const real t100 = 1/(t98 + t99);
    const real t101 = beta*t100;
    const real t102 = NHM_R(1.4142135623730951);
    const real t103 = NHM_SQRT(1/rho);
    const real t104 = t102*t103;
    const real t105 = t101*t104;
    const real t106 = Cd*w;
    const real t107 = 1/(phi1*t98 - phi1*t99);
    const real t108 = beta*t107;
    const real t109 = phi1*t108;
    const real t110 = t104*t106;
    const real t111 = beta*c01;
    const real t112 = t107*t111;
    const real t113 = A1*v1;
    const real t114 = t104*t108;
    const real t115 = Ad1*Cd1*nhm_ssqrt(p1 - p3);
    const real t116 = p1*t112 - p3*t112 + t109*t113 + t114*t115;
    const real t117 = 1/eps_p;
    const real t118 = p1 - t95;
    const real t119 = t100*t111;
    const real t120 = t56*v1;
    const real t121 = L1*t120;
    const real t122 = t20*t56;
    const real t123 = L1*t122;
    const real t124 = L1*t50;
    const real t125 = t29*t48*t67;
    const real t126 = L1*t125;
    const real t127 = t22*t43;
    const real t128 = t18*t8;
    const real t129 = t128*t55;
    const real t130 = r_d2*t129;
    const real t131 = t129*t59;
    const real t132 = t129*t36;
    const real t133 = L1*t127 + L1*t130 - L1*t132 + r_d1*t131 - t131*v;
    const real t134 = t49*t6;
    const real t135 = -t73;
    const real t136 = (t21*t21);
    const real t137 = 1/(eps_vel*eps_vel*eps_vel);
    const real t138 = r_d2*t137;
    const real t139 = t136*t138;
    const real t140 = Dhat1*t69;
    const real t141 = t139*t140;
    const real t142 = (L1*L1*L1);
    const real t143 = t136*t137;
    const real t144 = t140*t143;
    const real t145 = t142*t144;
    const real t146 = t136*t54*t6;
    const real t147 = t146*t30;
    const real t148 = t43*t56;
    const real t149 = 4*t49;
    const real t150 = t149*t46;
    const real t151 = 4*t21;
    const real t152 = t151*t18;
    const real t153 = t138*t28;
    const real t154 = Dhat1*t153;
    const real t155 = t152*t154;
    const real t156 = t137*t28;
    const real t157 = Dhat1*t156;
    const real t158 = t152*t157;
    const real t159 = r_d1*t158;
    const real t160 = t142*v;
    const real t161 = t151*t53;
    const real t162 = t161*t32;
    const real t163 = t144*t36;
    const real t164 = t152*t36;
    const real t165 = t157*t164;
    const real t166 = -r_d1*t145 - t141*t59 + t142*t159 + t145*v - t147*t59 + t148*t59 - t150*t59 + t155*t59 - t158*t160 + t162*t59 + t163*t59 - t165*t59;
    const real t167 = t144*t59;
    const real t168 = L1*t46;
    const real t169 = L1*t152;
    const real t170 = t59*v;
    const real t171 = -L1*t141 - L1*t147 + L1*t148 + L1*t162 + L1*t163 - L1*t165 - r_d1*t167 - t149*t168 + t154*t169 - t158*t170 + t159*t59 + t167*v + t61;
    const real t172 = t60*t78;
    const real t173 = -L1*t172 - t166;
    const real t174 = Dhat2*t5*nhm_sech2(t85);
    const real t175 = t60*t80;
    const real t176 = L1*t175 + t171;
    const real t177 = -t176;
    const real t178 = t53*t9;
    const real t179 = t169*t178;
    const real t180 = -t141 - t144*t2 + t144*t3 - t147 + t148 - t150 + t155 + t158*t2 - t158*t3 + t162 + t163 - t165 + t179;
    const real t181 = -t171 - t172;
    const real t182 = -t175 - t180;
    const real t183 = -t77;
    const real t184 = t127 + t129*t2 - t129*t3 + t130 - t132 + t168;
    const real t185 = -t44;
    const real t186 = t152*t178;
    const real t187 = -t91;
    const real t188 = -t133 - t46*t78;
    const real t189 = t172 + t176;
    const real t190 = -t90;
    const real t191 = -t184 - t46*t80;
    const real t192 = r_d1*t94*(-L4*t135 + r_d1*t166 + r_d2*t171 - t121 + t123 - t124 - t126 + t133*t134 - t135*t174 + t173*v + t177*t36 + t27) + r_d2*t94*(-L4*t183 + r_d1*t171 + r_d2*t180 - t120 + t122 - t125 + t134*t184 - t174*t183 + t181*v + t182*t36 + t25 - t50 + t73) + r_d3*t94*(-L4*t185 + r_d2*t186 - t164*t178 - t174*t185 + 3*t18*t68 + t18 + t186*t2 - t186*t3 + t74) + r_d4*t94*(L4*t18 + t174*t18 + t44) + r_d5*t18*t94 + t134*t94*(-L4*t47 + r_d1*t133 + r_d2*t184 - t128 - t174*t47 + t188*v + t191*t36 + t20*t22 - t22*v1) + t36*t94*(-L4*t81 + r_d1*t177 + r_d2*t182 + t120 - t122 + t125 + t134*t191 - t174*t81 + t189*v + t190 + t34*t43 + t36*(t180 + t186*t80) + t40*t78 + t40 + t50 - t51 - t52 + t58 + t62 - t65 - t66 - t71 + t80*t82) + t94*v*(-L4*t79 + r_d1*t173 + r_d2*t181 + t121 - t123 + t124 + t126 + t134*t188 - t174*t79 + t187 + t189*t36 + t35 + t78*t82 + v*(t166 + t179*t78)) + t94*v1*(2*Dhat1*L1*t21*t53*t8*v + 2*Dhat1*t21*t36*t53*t8 - L4*t45 + k1*t10*t82 - t174*t45 - t187 - t63 - t68 - t75 - 1) + t94*(A1*p1*t89 - t93)*(C01*t87*t89*nhm_sech2(t88) + D1*t89 - L4 - t174 - t190 - t45) - t84*(t86*t86)*t94/q2;
    const real t193 = Dhat4*t8;
    const real t194 = 1/k2;
    const real t195 = m*t194;
    const real t196 = t195*(-L6*t6 + t16 - t193);
    const real t197 = r_d3*t195;
    const real t198 = Dhat4*t22;
    const real t199 = L1 + L6 + t198;
    const real t200 = t195*t199;
    const real t201 = L1*L6 + L1*t198 + 1;
    const real t202 = t195*t201;
    const real t203 = 1/q4;
    const real t204 = t195*t203;
    const real t205 = t204*t28;
    const real t206 = t205*t6;
    const real t207 = -t201 - t33;
    const real t208 = t195*t207;
    const real t209 = k2*t10*y2 - t15;
    const real t210 = t199 + t37;
    const real t211 = -t210;
    const real t212 = t195*t211;
    const real t213 = r_d1*t202 + r_d2*t200 + t197 - t206 + t208*v + t209*t212;
    const real t214 = -L7*(-t196 + y2) - t14*t6 + t213;
    const real t215 = L7*t195;
    const real t216 = t200 + t215;
    const real t217 = L7 + t210;
    const real t218 = t195*t22;
    const real t219 = -L1*m*r_d1*t194*t21*t5 - m*r_d2*t194*t21*t5 + t209*t218 + t215*t8 + t218*t3;
    const real t220 = -t219;
    const real t221 = t203*t8;
    const real t222 = t220*t221;
    const real t223 = L1*t14;
    const real t224 = L1*t205;
    const real t225 = t193*t55;
    const real t226 = t195*t209*t225;
    const real t227 = L1*t226;
    const real t228 = t195*t225;
    const real t229 = t228*t59;
    const real t230 = t229*v;
    const real t231 = r_d2*t225;
    const real t232 = t195*t231;
    const real t233 = L1*t232;
    const real t234 = r_d1*t229;
    const real t235 = t221*t67;
    const real t236 = 2*t195;
    const real t237 = t235*t236;
    const real t238 = L1*t237;
    const real t239 = t223 + t224 - t227 - t230 + t233 + t234 + t238;
    const real t240 = L7*t202 + t239;
    const real t241 = t14 + t199*t215 + t202 + t205;
    const real t242 = t2*t225;
    const real t243 = -t195*t225*t3 + t195*t242 - t226 + t232 + t237;
    const real t244 = t241 + t243;
    const real t245 = -L7*m*t194*t207 - m*t194*t211*t78 + t239;
    const real t246 = -L7*m*t194*t211 - m*t194*t207 - m*t194*t211*t80 + t14 + t205 + t243;
    const real t247 = -t246;
    const real t248 = r_d1*t240 + r_d2*t244 + r_d3*t216 + r_d4*t195 + t209*t247 - t217*v2 + t222*t6 - t245*v;
    const real t249 = -t214 + v2;
    const real t250 = t249*t5;
    const real t251 = NHM_TANH(t250);
    const real t252 = t87*v2;
    const real t253 = 1/m2;
    const real t254 = d2*t253;
    const real t255 = k2*t253;
    const real t256 = A2*t253;
    const real t257 = C02*t253*NHM_TANH(t252) + D2*t253*v2 - p4*phi2*t256 - t254*v + t254*v2 - t255*x + t255*y2;
    const real t258 = 1/A2;
    const real t259 = m2*t258;
    const real t260 = t259*(-Dhat5*t251 - L8*t249 + t196 + t248 + t257 - y2);
    const real t261 = NHM_SQRT(p4);
    const real t262 = A2*y02;
    const real t263 = A2*y2;
    const real t264 = 1/(phi2*t262 + phi2*t263);
    const real t265 = beta*t264;
    const real t266 = phi2*t265;
    const real t267 = 1/(t262 - t263);
    const real t268 = beta*t267;
    const real t269 = p2 + t260;
    const real t270 = beta*c02;
    const real t271 = A2*v2;
    const real t272 = nhm_ssqrt(p2 - p4);
    const real t273 = -Ad2*Cd2*beta*t102*t103*t264*t272 - beta*c02*p2*t264 + p4*t264*t270 + t266*t271;
    const real t274 = t225*v2;
    const real t275 = L1*t274;
    const real t276 = t197*t225;
    const real t277 = L1*t276;
    const real t278 = L1*t222;
    const real t279 = t203*t220*t67;
    const real t280 = L1*t279;
    const real t281 = t215*t22;
    const real t282 = t195*t8;
    const real t283 = t282*t55;
    const real t284 = r_d2*t283;
    const real t285 = t283*t59;
    const real t286 = t209*t283;
    const real t287 = L1*t281 + L1*t284 - L1*t286 + r_d1*t285 - t285*v;
    const real t288 = t221*t6;
    const real t289 = -t240;
    const real t290 = Dhat4*t236;
    const real t291 = t139*t290;
    const real t292 = t143*t290;
    const real t293 = t142*t292;
    const real t294 = t146*t204;
    const real t295 = t215*t225;
    const real t296 = 4*t221;
    const real t297 = t218*t296;
    const real t298 = Dhat4*t151;
    const real t299 = t153*t298;
    const real t300 = t195*t299;
    const real t301 = t156*t298;
    const real t302 = t195*t301;
    const real t303 = r_d1*t302;
    const real t304 = t161*t206;
    const real t305 = t209*t292;
    const real t306 = t195*t209;
    const real t307 = t301*t306;
    const real t308 = -r_d1*t293 + t142*t303 - t160*t302 - t291*t59 + t293*v - t294*t59 + t295*t59 - t297*t59 + t300*t59 + t304*t59 + t305*t59 - t307*t59;
    const real t309 = t292*t59;
    const real t310 = L1*t218;
    const real t311 = L1*t195;
    const real t312 = -L1*t291 - L1*t294 + L1*t295 + L1*t304 + L1*t305 - L1*t307 - r_d1*t309 - t170*t302 + t229 - t296*t310 + t299*t311 + t303*t59 + t309*v;
    const real t313 = t228*t78;
    const real t314 = -L1*t313 - t308;
    const real t315 = Dhat5*t5*nhm_sech2(t250);
    const real t316 = t228*t80;
    const real t317 = L1*t316 + t312;
    const real t318 = -t317;
    const real t319 = t161*t193;
    const real t320 = t311*t319;
    const real t321 = -t2*t292 + t2*t302 - t291 + t292*t3 - t294 + t295 - t297 - t3*t302 + t300 + t304 + t305 - t307 + t320;
    const real t322 = -t312 - t313;
    const real t323 = -t316 - t321;
    const real t324 = -t244;
    const real t325 = t2*t283 + t281 - t283*t3 + t284 - t286 + t310;
    const real t326 = -t216;
    const real t327 = t195*t319;
    const real t328 = -t255;
    const real t329 = -t218*t78 - t287;
    const real t330 = t313 + t317;
    const real t331 = -t254;
    const real t332 = -t218*t80 - t325;
    const real t333 = -m2*t249*(t251*t251)*t258/q5 + r_d1*t259*(-L8*t289 + r_d1*t308 + r_d2*t312 + t202 + t209*t318 - t275 + t277 - t278 - t280 + t287*t288 - t289*t315 + t314*v) + r_d2*t259*(-L8*t324 + r_d1*t312 + r_d2*t321 + t200 + t209*t323 - t222 + t240 - t274 + t276 - t279 + t288*t325 - t315*t324 + t322*v) + r_d3*t259*(-L8*t326 + r_d2*t327 + 3*t195*t235 + t195 + t2*t327 + t241 - t3*t327 - t306*t319 - t315*t326) + r_d4*t259*(L8*t195 + t195*t315 + t216) + r_d5*t195*t259 + t209*t259*(-L8*t246 + r_d1*t318 + r_d2*t323 + t207*t215 + t209*(t321 + t327*t80) + t212*t78 + t212 + t222 - t223 - t224 + t227 + t230 - t233 - t234 - t238 - t246*t315 + t247*t80 + t274 - t276 + t279 + t288*t332 + t330*v + t331) + t259*t288*(-L8*t219 + r_d1*t287 + r_d2*t325 + t197*t22 + t209*t332 - t219*t315 - t22*v2 - t282 + t329*v) + t259*v*(-L8*t245 + r_d1*t314 + r_d2*t322 + t208 + t209*t330 - t245*t315 + t247*t78 + t275 - t277 + t278 + t280 + t288*t329 + t328 + v*(t308 + t320*t78)) + t259*v2*(2*Dhat4*L1*t21*t53*t8*v + 2*Dhat4*t209*t21*t53*t8 - L8*t217 + k2*t10*t247 - t217*t315 - t231 - t235 - t242 - t328 - 1) + t259*(-p2*t256 - t257)*(C02*t253*t87*nhm_sech2(t252) + D2*t253 - L8 - t217 - t315 - t331);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = -t1;
    const real z2d_dot = t4;
    const real z3d = t19;
    const real z3d_dot = t41;
    const real z4d = t42;
    const real z4d_dot = t83;
    const real z9d = t95;
    const real z9d_dot = phi1*(-t106*t114*t96*(-Dhat3*NHM_TANH(t117*t118) - L5*t118 + p1*t119 - p3*t119 + phi1*t116 + t101*t113 + t105*t115 + t192 - t84*t92)/(t105*t106*NHM_SQRT(-p1 - t97) + t109*t110*t96) + t116) + t192;
    const real z5d = t196;
    const real z5d_dot = t213;
    const real z6d = t214;
    const real z6d_dot = t248;
    const real z10d = -t260;
    const real z10d_dot = phi2*(-t104*t106*t261*t265*(A2*t249*t253 + Ad2*Cd2*beta*t102*t103*t267*t272 - Dhat6*NHM_TANH(t117*t269) - L9*t269 + beta*c02*p2*t267 - p4*t267*t270 - phi2*t273 - t268*t271 - t333)/(t104*t106*t268*NHM_SQRT(-p2 - t97) + t110*t261*t266) - t273) - t333;

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((z2d + z2d_dot) + (z3d + z3d_dot)) + ((z4d + z4d_dot) + z9d)) + (((z9d_dot + z5d) +
        (z5d_dot + z6d)) + ((z6d_dot + z10d) + z10d_dot)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(z2d) ||
        !isfinite(z2d_dot) ||
        !isfinite(z3d) ||
        !isfinite(z3d_dot) ||
        !isfinite(z4d) ||
        !isfinite(z4d_dot) ||
        !isfinite(z9d) ||
        !isfinite(z9d_dot) ||
        !isfinite(z5d) ||
        !isfinite(z5d_dot) ||
        !isfinite(z6d) ||
        !isfinite(z6d_dot) ||
        !isfinite(z10d) ||
        !isfinite(z10d_dot))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xd[0] = z2d;
    xd[1] = z2d_dot;
    xd[2] = z3d;
    xd[3] = z3d_dot;
    xd[4] = z4d;
    xd[5] = z4d_dot;
    xd[6] = z9d;
    xd[7] = z9d_dot;
    xd[8] = z5d;
    xd[9] = z5d_dot;
    xd[10] = z6d;
    xd[11] = z6d_dot;
    xd[12] = z10d;
    xd[13] = z10d_dot;
    return NHM_OK;
}
