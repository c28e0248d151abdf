/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:c0e5e03524bd7f39
 *   emitter    nhm_sym/emit/c.py sha256:f09aed7b95b4cdce
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 61592 operations (sympy count_ops) before cse, 1268 after. */

#include "nhm_paper_virtual.h"

int nhm_paper_virtual(
    const real z[10], const real r[6], const real dhat[6], const real p[46],
    real xd[14])
{
    /* NaN or Inf anywhere would propagate silently into the outputs */
    if (!nhm_all_finite(z, 10) ||
        !nhm_all_finite(r, 6) ||
        !nhm_all_finite(dhat, 6) ||
        !nhm_all_finite(p, 46)) {
        return NHM_ERR_NONFINITE_INPUT;
    }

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
    const real t21 = NHM_COSH(t7);
    const real t22 = 1/(t21*t21);
    const real t23 = t22*t5;
    const real t24 = Dhat1*t23;
    const real t25 = L1 + L2 + t24;
    const real t26 = t18*t25;
    const real t27 = L1*L2 + L1*t24 + 1;
    const real t28 = t18*t27;
    const real t29 = (t8*t8);
    const real t30 = 1/q1;
    const real t31 = t18*t30;
    const real t32 = t29*t31;
    const real t33 = t32*t6;
    const real t34 = -t13 - t14;
    const real t35 = -t27 - t34;
    const real t36 = t18*t35;
    const real t37 = k1*t10*y1 - t15;
    const real t38 = -t11 - t12;
    const real t39 = t25 + t38;
    const real t40 = -t39;
    const real t41 = t18*t40;
    const real t42 = r_d1*t28 + r_d2*t26 + t20 - t33 + t36*v + t37*t41;
    const real t43 = -L3*(-t19 + y1) - t13*t6 + t42;
    const real t44 = L3*t18;
    const real t45 = t26 + t44;
    const real t46 = L3 + t39;
    const real t47 = t18*t23;
    const real t48 = -L1*m*r_d1*t17*t22*t5 - m*r_d2*t17*t22*t5 + t3*t47 + t37*t47 + t44*t8;
    const real t49 = -t48;
    const real t50 = t30*t8;
    const real t51 = t49*t50;
    const real t52 = L1*t13;
    const real t53 = L1*t32;
    const real t54 = 1/(eps_vel*eps_vel);
    const real t55 = 2*t54;
    const real t56 = t22*t55;
    const real t57 = t56*t9;
    const real t58 = t18*t37*t57;
    const real t59 = L1*t58;
    const real t60 = (L1*L1);
    const real t61 = t18*t57;
    const real t62 = t60*t61;
    const real t63 = t62*v;
    const real t64 = r_d2*t57;
    const real t65 = t18*t64;
    const real t66 = L1*t65;
    const real t67 = r_d1*t62;
    const real t68 = t22*t7;
    const real t69 = t50*t68;
    const real t70 = 2*t18;
    const real t71 = t69*t70;
    const real t72 = L1*t71;
    const real t73 = t52 + t53 - t59 - t63 + t66 + t67 + t72;
    const real t74 = L3*t28 + t73;
    const real t75 = t13 + t25*t44 + t28 + t32;
    const real t76 = t2*t57;
    const real t77 = -t18*t3*t57 + t18*t76 - t58 + t65 + t71;
    const real t78 = t75 + t77;
    const real t79 = -t13 - t14;
    const real t80 = -L3*m*t17*t35 - m*t17*t40*t79 + t73;
    const real t81 = -t11 - t12;
    const real t82 = -L3*m*t17*t40 - m*t17*t35 - m*t17*t40*t81 + t13 + t32 + t77;
    const real t83 = -t82;
    const real t84 = r_d1*t74 + r_d2*t78 + r_d3*t45 + r_d4*t18 + t37*t83 - t46*v1 + t51*t6 - t80*v;
    const real t85 = -t43 + v1;
    const real t86 = t5*t85;
    const real t87 = NHM_TANH(t86);
    const real t88 = 1/eps_v;
    const real t89 = t88*v1;
    const real t90 = 1/m1;
    const real t91 = d1*t90;
    const real t92 = k1*t90;
    const real t93 = A1*t90;
    const real t94 = C01*t90*NHM_TANH(t89) + D1*t90*v1 + p3*phi1*t93 - t91*v + t91*v1 - t92*x + t92*y1;
    const real t95 = m1/A1;
    const real t96 = t95*(-Dhat2*t87 - L4*t85 + t19 + t84 + t94 - y1);
    const real t97 = NHM_SQRT(p3);
    const real t98 = -ps;
    const real t99 = A1*y01;
    const real t100 = A1*y1;
    const real t101 = 1/(t100 + t99);
    const real t102 = beta*t101;
    const real t103 = NHM_R(1.4142135623730951);
    const real t104 = NHM_SQRT(1/rho);
    const real t105 = t103*t104;
    const real t106 = t102*t105;
    const real t107 = Cd*w;
    const real t108 = 1/(-phi1*t100 + phi1*t99);
    const real t109 = beta*t108;
    const real t110 = phi1*t109;
    const real t111 = t105*t107;
    const real t112 = beta*c01;
    const real t113 = t108*t112;
    const real t114 = A1*v1;
    const real t115 = t105*t109;
    const real t116 = Ad1*Cd1*nhm_ssqrt(p1 - p3);
    const real t117 = p1*t113 - p3*t113 + t110*t114 + t115*t116;
    const real t118 = 1/eps_p;
    const real t119 = p1 - t96;
    const real t120 = t101*t112;
    const real t121 = t57*v1;
    const real t122 = L1*t121;
    const real t123 = t20*t57;
    const real t124 = L1*t123;
    const real t125 = L1*t51;
    const real t126 = t30*t49*t68;
    const real t127 = L1*t126;
    const real t128 = t23*t44;
    const real t129 = t18*t8;
    const real t130 = t129*t56;
    const real t131 = r_d2*t130;
    const real t132 = t130*t60;
    const real t133 = t130*t37;
    const real t134 = L1*t128 + L1*t131 - L1*t133 + r_d1*t132 - t132*v;
    const real t135 = t50*t6;
    const real t136 = -t74;
    const real t137 = 1/(t21*t21*t21*t21);
    const real t138 = 1/(eps_vel*eps_vel*eps_vel);
    const real t139 = r_d2*t138;
    const real t140 = t137*t139;
    const real t141 = Dhat1*t70;
    const real t142 = t140*t141;
    const real t143 = (L1*L1*L1);
    const real t144 = t137*t138;
    const real t145 = t141*t144;
    const real t146 = t143*t145;
    const real t147 = t137*t55*t6;
    const real t148 = t147*t31;
    const real t149 = t44*t57;
    const real t150 = 4*t50;
    const real t151 = t150*t47;
    const real t152 = 4*t22;
    const real t153 = t152*t18;
    const real t154 = t139*t29;
    const real t155 = Dhat1*t154;
    const real t156 = t153*t155;
    const real t157 = t138*t29;
    const real t158 = Dhat1*t157;
    const real t159 = t153*t158;
    const real t160 = r_d1*t159;
    const real t161 = t143*v;
    const real t162 = t152*t54;
    const real t163 = t162*t33;
    const real t164 = t145*t37;
    const real t165 = t153*t37;
    const real t166 = t158*t165;
    const real t167 = -r_d1*t146 - t142*t60 + t143*t160 + t146*v - t148*t60 + t149*t60 - t151*t60 + t156*t60 - t159*t161 + t163*t60 + t164*t60 - t166*t60;
    const real t168 = t145*t60;
    const real t169 = L1*t47;
    const real t170 = L1*t153;
    const real t171 = t60*v;
    const real t172 = -L1*t142 - L1*t148 + L1*t149 + L1*t163 + L1*t164 - L1*t166 - r_d1*t168 - t150*t169 + t155*t170 - t159*t171 + t160*t60 + t168*v + t62;
    const real t173 = t61*t79;
    const real t174 = -L1*t173 - t167;
    const real t175 = Dhat2*t5/(NHM_COSH(t86)*NHM_COSH(t86));
    const real t176 = t61*t81;
    const real t177 = L1*t176 + t172;
    const real t178 = -t177;
    const real t179 = t54*t9;
    const real t180 = t170*t179;
    const real t181 = -t142 - t145*t2 + t145*t3 - t148 + t149 - t151 + t156 + t159*t2 - t159*t3 + t163 + t164 - t166 + t180;
    const real t182 = -t172 - t173;
    const real t183 = -t176 - t181;
    const real t184 = -t78;
    const real t185 = t128 + t130*t2 - t130*t3 + t131 - t133 + t169;
    const real t186 = -t45;
    const real t187 = t153*t179;
    const real t188 = -t92;
    const real t189 = -t134 - t47*t79;
    const real t190 = t173 + t177;
    const real t191 = -t91;
    const real t192 = -t185 - t47*t81;
    const real t193 = r_d1*t95*(-L4*t136 + r_d1*t167 + r_d2*t172 - t122 + t124 - t125 - t127 + t134*t135 - t136*t175 + t174*v + t178*t37 + t28) + r_d2*t95*(-L4*t184 + r_d1*t172 + r_d2*t181 - t121 + t123 - t126 + t135*t185 - t175*t184 + t182*v + t183*t37 + t26 - t51 + t74) + r_d3*t95*(-L4*t186 + r_d2*t187 - t165*t179 - t175*t186 + 3*t18*t69 + t18 + t187*t2 - t187*t3 + t75) + r_d4*t95*(L4*t18 + t175*t18 + t45) + r_d5*t18*t95 + t135*t95*(-L4*t48 + r_d1*t134 + r_d2*t185 - t129 - t175*t48 + t189*v + t192*t37 + t20*t23 - t23*v1) + t37*t95*(-L4*t82 + r_d1*t178 + r_d2*t183 + t121 - t123 + t126 + t135*t192 - t175*t82 + t190*v + t191 + t35*t44 + t37*(t181 + t187*t81) + t41*t79 + t41 + t51 - t52 - t53 + t59 + t63 - t66 - t67 - t72 + t81*t83) + t95*v*(-L4*t80 + r_d1*t174 + r_d2*t182 + t122 - t124 + t125 + t127 + t135*t189 - t175*t80 + t188 + t190*t37 + t36 + t79*t83 + v*(t167 + t180*t79)) + t95*v1*(2*Dhat1*L1*t22*t54*t8*v + 2*Dhat1*t22*t37*t54*t8 - L4*t46 + k1*t10*t83 - t175*t46 - t188 - t64 - t69 - t76 - 1) + t95*(A1*p1*t90 - t94)*(C01*t88*t90/(NHM_COSH(t89)*NHM_COSH(t89)) + D1*t90 - L4 - t175 - t191 - t46) - t85*(t87*t87)*t95/q2;
    const real t194 = Dhat4*t8;
    const real t195 = 1/k2;
    const real t196 = m*t195;
    const real t197 = t196*(-L6*t6 + t16 - t194);
    const real t198 = r_d3*t196;
    const real t199 = Dhat4*t23;
    const real t200 = L1 + L6 + t199;
    const real t201 = t196*t200;
    const real t202 = L1*L6 + L1*t199 + 1;
    const real t203 = t196*t202;
    const real t204 = 1/q4;
    const real t205 = t196*t204;
    const real t206 = t205*t29;
    const real t207 = t206*t6;
    const real t208 = -t202 - t34;
    const real t209 = t196*t208;
    const real t210 = k2*t10*y2 - t15;
    const real t211 = t200 + t38;
    const real t212 = -t211;
    const real t213 = t196*t212;
    const real t214 = r_d1*t203 + r_d2*t201 + t198 - t207 + t209*v + t210*t213;
    const real t215 = -L7*(-t197 + y2) - t14*t6 + t214;
    const real t216 = L7*t196;
    const real t217 = t201 + t216;
    const real t218 = L7 + t211;
    const real t219 = t196*t23;
    const real t220 = -L1*m*r_d1*t195*t22*t5 - m*r_d2*t195*t22*t5 + t210*t219 + t216*t8 + t219*t3;
    const real t221 = -t220;
    const real t222 = t204*t8;
    const real t223 = t221*t222;
    const real t224 = L1*t14;
    const real t225 = L1*t206;
    const real t226 = t194*t56;
    const real t227 = t196*t210*t226;
    const real t228 = L1*t227;
    const real t229 = t196*t226;
    const real t230 = t229*t60;
    const real t231 = t230*v;
    const real t232 = r_d2*t226;
    const real t233 = t196*t232;
    const real t234 = L1*t233;
    const real t235 = r_d1*t230;
    const real t236 = t222*t68;
    const real t237 = 2*t196;
    const real t238 = t236*t237;
    const real t239 = L1*t238;
    const real t240 = t224 + t225 - t228 - t231 + t234 + t235 + t239;
    const real t241 = L7*t203 + t240;
    const real t242 = t14 + t200*t216 + t203 + t206;
    const real t243 = t2*t226;
    const real t244 = -t196*t226*t3 + t196*t243 - t227 + t233 + t238;
    const real t245 = t242 + t244;
    const real t246 = -L7*m*t195*t208 - m*t195*t212*t79 + t240;
    const real t247 = -L7*m*t195*t212 - m*t195*t208 - m*t195*t212*t81 + t14 + t206 + t244;
    const real t248 = -t247;
    const real t249 = r_d1*t241 + r_d2*t245 + r_d3*t217 + r_d4*t196 + t210*t248 - t218*v2 + t223*t6 - t246*v;
    const real t250 = -t215 + v2;
    const real t251 = t250*t5;
    const real t252 = NHM_TANH(t251);
    const real t253 = t88*v2;
    const real t254 = 1/m2;
    const real t255 = d2*t254;
    const real t256 = k2*t254;
    const real t257 = A2*t254;
    const real t258 = C02*t254*NHM_TANH(t253) + D2*t254*v2 - p4*phi2*t257 - t255*v + t255*v2 - t256*x + t256*y2;
    const real t259 = 1/A2;
    const real t260 = m2*t259;
    const real t261 = t260*(-Dhat5*t252 - L8*t250 + t197 + t249 + t258 - y2);
    const real t262 = NHM_SQRT(p4);
    const real t263 = A2*y02;
    const real t264 = A2*y2;
    const real t265 = 1/(phi2*t263 + phi2*t264);
    const real t266 = beta*t265;
    const real t267 = phi2*t266;
    const real t268 = 1/(t263 - t264);
    const real t269 = beta*t268;
    const real t270 = p2 + t261;
    const real t271 = beta*c02;
    const real t272 = A2*v2;
    const real t273 = nhm_ssqrt(p2 - p4);
    const real t274 = -Ad2*Cd2*beta*t103*t104*t265*t273 - beta*c02*p2*t265 + p4*t265*t271 + t267*t272;
    const real t275 = t226*v2;
    const real t276 = L1*t275;
    const real t277 = t198*t226;
    const real t278 = L1*t277;
    const real t279 = L1*t223;
    const real t280 = t204*t221*t68;
    const real t281 = L1*t280;
    const real t282 = t216*t23;
    const real t283 = t196*t8;
    const real t284 = t283*t56;
    const real t285 = r_d2*t284;
    const real t286 = t284*t60;
    const real t287 = t210*t284;
    const real t288 = L1*t282 + L1*t285 - L1*t287 + r_d1*t286 - t286*v;
    const real t289 = t222*t6;
    const real t290 = -t241;
    const real t291 = Dhat4*t237;
    const real t292 = t140*t291;
    const real t293 = t144*t291;
    const real t294 = t143*t293;
    const real t295 = t147*t205;
    const real t296 = t216*t226;
    const real t297 = 4*t222;
    const real t298 = t219*t297;
    const real t299 = Dhat4*t152;
    const real t300 = t154*t299;
    const real t301 = t196*t300;
    const real t302 = t157*t299;
    const real t303 = t196*t302;
    const real t304 = r_d1*t303;
    const real t305 = t162*t207;
    const real t306 = t210*t293;
    const real t307 = t196*t210;
    const real t308 = t302*t307;
    const real t309 = -r_d1*t294 + t143*t304 - t161*t303 - t292*t60 + t294*v - t295*t60 + t296*t60 - t298*t60 + t301*t60 + t305*t60 + t306*t60 - t308*t60;
    const real t310 = t293*t60;
    const real t311 = L1*t219;
    const real t312 = L1*t196;
    const real t313 = -L1*t292 - L1*t295 + L1*t296 + L1*t305 + L1*t306 - L1*t308 - r_d1*t310 - t171*t303 + t230 - t297*t311 + t300*t312 + t304*t60 + t310*v;
    const real t314 = t229*t79;
    const real t315 = -L1*t314 - t309;
    const real t316 = Dhat5*t5/(NHM_COSH(t251)*NHM_COSH(t251));
    const real t317 = t229*t81;
    const real t318 = L1*t317 + t313;
    const real t319 = -t318;
    const real t320 = t162*t194;
    const real t321 = t312*t320;
    const real t322 = -t2*t293 + t2*t303 - t292 + t293*t3 - t295 + t296 - t298 - t3*t303 + t301 + t305 + t306 - t308 + t321;
    const real t323 = -t313 - t314;
    const real t324 = -t317 - t322;
    const real t325 = -t245;
    const real t326 = t2*t284 + t282 - t284*t3 + t285 - t287 + t311;
    const real t327 = -t217;
    const real t328 = t196*t320;
    const real t329 = -t256;
    const real t330 = -t219*t79 - t288;
    const real t331 = t314 + t318;
    const real t332 = -t255;
    const real t333 = -t219*t81 - t326;
    const real t334 = -m2*t250*(t252*t252)*t259/q5 + r_d1*t260*(-L8*t290 + r_d1*t309 + r_d2*t313 + t203 + t210*t319 - t276 + t278 - t279 - t281 + t288*t289 - t290*t316 + t315*v) + r_d2*t260*(-L8*t325 + r_d1*t313 + r_d2*t322 + t201 + t210*t324 - t223 + t241 - t275 + t277 - t280 + t289*t326 - t316*t325 + t323*v) + r_d3*t260*(-L8*t327 + r_d2*t328 + 3*t196*t236 + t196 + t2*t328 + t242 - t3*t328 - t307*t320 - t316*t327) + r_d4*t260*(L8*t196 + t196*t316 + t217) + r_d5*t196*t260 + t210*t260*(-L8*t247 + r_d1*t319 + r_d2*t324 + t208*t216 + t210*(t322 + t328*t81) + t213*t79 + t213 + t223 - t224 - t225 + t228 + t231 - t234 - t235 - t239 - t247*t316 + t248*t81 + t275 - t277 + t280 + t289*t333 + t331*v + t332) + t260*t289*(-L8*t220 + r_d1*t288 + r_d2*t326 + t198*t23 + t210*t333 - t220*t316 - t23*v2 - t283 + t330*v) + t260*v*(-L8*t246 + r_d1*t315 + r_d2*t323 + t209 + t210*t331 - t246*t316 + t248*t79 + t276 - t278 + t279 + t281 + t289*t330 + t329 + v*(t309 + t321*t79)) + t260*v2*(2*Dhat4*L1*t22*t54*t8*v + 2*Dhat4*t210*t22*t54*t8 - L8*t218 + k2*t10*t248 - t218*t316 - t232 - t236 - t243 - t329 - 1) + t260*(-p2*t257 - t258)*(C02*t254*t88/(NHM_COSH(t253)*NHM_COSH(t253)) + D2*t254 - L8 - t218 - t316 - t332);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = -t1;
    const real z2d_dot = t4;
    const real z3d = t19;
    const real z3d_dot = t42;
    const real z4d = t43;
    const real z4d_dot = t84;
    const real z9d = t96;
    const real z9d_dot = phi1*(-t107*t115*t97*(-Dhat3*NHM_TANH(t118*t119) - L5*t119 + p1*t120 - p3*t120 + phi1*t117 + t102*t114 + t106*t116 + t193 - t85*t93)/(t106*t107*NHM_SQRT(-p1 - t98) + t110*t111*t97) + t117) + t193;
    const real z5d = t197;
    const real z5d_dot = t214;
    const real z6d = t215;
    const real z6d_dot = t249;
    const real z10d = -t261;
    const real z10d_dot = phi2*(-t105*t107*t262*t266*(A2*t250*t254 + Ad2*Cd2*beta*t103*t104*t268*t273 - Dhat6*NHM_TANH(t118*t270) - L9*t270 + beta*c02*p2*t268 - p4*t268*t271 - phi2*t274 - t269*t272 - t334)/(t105*t107*t269*NHM_SQRT(-p2 - t98) + t111*t262*t267) - t274) - t334;

    /* defensive: outputs are written all together or not at all */
    if (!isfinite(z2d) ||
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
        !isfinite(z10d_dot)) {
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
