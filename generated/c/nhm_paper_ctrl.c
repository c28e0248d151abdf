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
/* nhm_paper_ctrl: Control law of the paper design: spool inputs, adaptation and errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 39853 operations (sympy count_ops) before cse, 1271 after. */

#include "nhm_paper_ctrl.h"

int nhm_paper_ctrl(
    const real z[10], const real r[6], const real dhat[6], const real p[46],
    real u[2], real dhat_dot[6], real e[8])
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
    const real q3 = p[39]; /* [see Dhat] */
    const real q4 = p[40]; /* [see Dhat] */
    const real q5 = p[41]; /* [see Dhat] */
    const real q6 = p[42]; /* [see Dhat] */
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
    const real t29 = NHM_COSH(t28);
    const real t30 = 1/(t29*t29);
    const real t31 = t27*t30;
    const real t32 = Dhat1*t31;
    const real t33 = L1 + L2 + t32;
    const real t34 = t15*t33;
    const real t35 = L1*L2 + L1*t32 + 1;
    const real t36 = t15*t35;
    const real t37 = 1/q1;
    const real t38 = NHM_TANH(t28);
    const real t39 = (t38*t38);
    const real t40 = k1*t23;
    const real t41 = k2*t23;
    const real t42 = -t40 - t41;
    const real t43 = -t35 - t42;
    const real t44 = t15*t43;
    const real t45 = d1*t23;
    const real t46 = d2*t23;
    const real t47 = t40*x + t41*x + t45*v + t46*v;
    const real t48 = k1*t23*y1 - t47;
    const real t49 = -t45 - t46;
    const real t50 = t33 + t49;
    const real t51 = -t50;
    const real t52 = t15*t51;
    const real t53 = Dhat1*t38;
    const real t54 = L1*r_d1;
    const real t55 = L1*v;
    const real t56 = r_d2 + t24 + t47 + t54 - t55;
    const real t57 = t15*(-L2*t26 - t53 + t56);
    const real t58 = -t57 + y1;
    const real t59 = L3*t58 + k1*t23*t26 + m*t14*t26*t37*t39 - r_d1*t36 - r_d2*t34 - t22 - t44*v - t48*t52 + v1;
    const real t60 = 1/m1;
    const real t61 = A1*t60;
    const real t62 = t27*t59;
    const real t63 = Dhat2*t27/(NHM_COSH(t62)*NHM_COSH(t62));
    const real t64 = L3*t15;
    const real t65 = t34 + t64;
    const real t66 = 1/eps_v;
    const real t67 = t66*v1;
    const real t68 = d1*t60;
    const real t69 = k1*t60;
    const real t70 = C01*t60*NHM_TANH(t67) + D1*t60*v1 + p3*phi1*t61 - t68*v + t68*v1 - t69*x + t69*y1;
    const real t71 = -t68;
    const real t72 = L3 + t50;
    const real t73 = NHM_TANH(t62);
    const real t74 = t59/q2;
    const real t75 = -t65;
    const real t76 = 4*t30;
    const real t77 = t15*t76;
    const real t78 = t48*t77;
    const real t79 = 1/(eps_vel*eps_vel);
    const real t80 = t53*t79;
    const real t81 = t37*t38;
    const real t82 = t28*t30;
    const real t83 = t81*t82;
    const real t84 = t77*t80;
    const real t85 = t15*t37;
    const real t86 = t39*t85;
    const real t87 = t33*t64 + t36 + t40 + t86;
    const real t88 = -t69;
    const real t89 = 2*t79;
    const real t90 = t30*t89;
    const real t91 = t53*t90;
    const real t92 = r_d2*t91;
    const real t93 = t54*t91;
    const real t94 = -t45 - t46;
    const real t95 = t15*t48*t91;
    const real t96 = t15*t92;
    const real t97 = 2*t15;
    const real t98 = t83*t97;
    const real t99 = -t15*t55*t91 + t15*t93 - t95 + t96 + t98;
    const real t100 = -L3*m*t14*t51 - m*t14*t43 - m*t14*t51*t94 + t40 + t86 + t99;
    const real t101 = -t100;
    const real t102 = t15*t38;
    const real t103 = t15*t31;
    const real t104 = -L1*m*r_d1*t14*t27*t30 - m*r_d2*t14*t27*t30 + t103*t48 + t103*t55 + t38*t64;
    const real t105 = t31*t64;
    const real t106 = t102*t90;
    const real t107 = r_d2*t106;
    const real t108 = (L1*L1);
    const real t109 = t106*t108;
    const real t110 = t106*t48;
    const real t111 = L1*t105 + L1*t107 - L1*t110 + r_d1*t109 - t109*v;
    const real t112 = L1*t103;
    const real t113 = t105 + t106*t54 - t106*t55 + t107 - t110 + t112;
    const real t114 = -t40 - t41;
    const real t115 = -t103*t114 - t111;
    const real t116 = -t103*t94 - t113;
    const real t117 = t26*t81;
    const real t118 = L1*t40;
    const real t119 = L1*t86;
    const real t120 = L1*t95;
    const real t121 = t15*t91;
    const real t122 = t108*t121;
    const real t123 = t122*v;
    const real t124 = L1*t96;
    const real t125 = r_d1*t122;
    const real t126 = L1*t98;
    const real t127 = t118 + t119 - t120 - t123 + t124 + t125 + t126;
    const real t128 = L3*t36 + t127;
    const real t129 = t87 + t99;
    const real t130 = -L3*m*t14*t43 - m*t114*t14*t51 + t127;
    const real t131 = -t104;
    const real t132 = t131*t81;
    const real t133 = p1 - t16*(-Dhat2*t73 - L4*t59 + r_d1*t128 + r_d2*t129 + r_d3*t65 + r_d4*t15 + t101*t48 - t130*v + t132*t26 + t57 + t70 - t72*v1 - y1);
    const real t134 = 1/eps_p;
    const real t135 = NHM_TANH(t133*t134);
    const real t136 = t91*v1;
    const real t137 = L1*t136;
    const real t138 = t22*t91;
    const real t139 = L1*t138;
    const real t140 = L1*t132;
    const real t141 = t131*t37*t82;
    const real t142 = L1*t141;
    const real t143 = -t128;
    const real t144 = 1/(t29*t29*t29*t29);
    const real t145 = 1/(eps_vel*eps_vel*eps_vel);
    const real t146 = r_d2*t145;
    const real t147 = t144*t146;
    const real t148 = Dhat1*t97;
    const real t149 = t147*t148;
    const real t150 = (L1*L1*L1);
    const real t151 = t144*t145;
    const real t152 = t148*t151;
    const real t153 = t150*t152;
    const real t154 = t144*t26*t89;
    const real t155 = t154*t85;
    const real t156 = t64*t91;
    const real t157 = 4*t81;
    const real t158 = t103*t157;
    const real t159 = t146*t39;
    const real t160 = Dhat1*t159;
    const real t161 = t160*t77;
    const real t162 = t145*t39;
    const real t163 = Dhat1*t162;
    const real t164 = t163*t77;
    const real t165 = r_d1*t164;
    const real t166 = t150*v;
    const real t167 = t76*t79;
    const real t168 = t167*t26*t86;
    const real t169 = t152*t48;
    const real t170 = t163*t78;
    const real t171 = -r_d1*t153 - t108*t149 - t108*t155 + t108*t156 - t108*t158 + t108*t161 + t108*t168 + t108*t169 - t108*t170 + t150*t165 + t153*v - t164*t166;
    const real t172 = t108*t152;
    const real t173 = L1*t77;
    const real t174 = t108*v;
    const real t175 = t167*t26;
    const real t176 = -L1*t149 - L1*t155 + L1*t156 + L1*t169 - L1*t170 - r_d1*t172 + t108*t165 - t112*t157 + t119*t175 + t122 + t160*t173 - t164*t174 + t172*v;
    const real t177 = t114*t121;
    const real t178 = -L1*t177 - t171;
    const real t179 = t121*t94;
    const real t180 = L1*t179 + t176;
    const real t181 = -t180;
    const real t182 = t173*t80;
    const real t183 = -t149 - t152*t54 + t152*t55 - t155 + t156 - t158 + t161 + t164*t54 - t164*t55 + t168 + t169 - t170 + t182;
    const real t184 = -t176 - t177;
    const real t185 = -t179 - t183;
    const real t186 = -t129;
    const real t187 = t177 + t180;
    const real t188 = A2*y02;
    const real t189 = A2*y2;
    const real t190 = 1/(phi2*t188 + phi2*t189);
    const real t191 = beta*phi2*t190;
    const real t192 = 1/(t188 - t189);
    const real t193 = beta*t192;
    const real t194 = 1/k2;
    const real t195 = m*t194;
    const real t196 = 1/A2;
    const real t197 = m2*t196;
    const real t198 = A2*v2;
    const real t199 = beta*c02;
    const real t200 = nhm_ssqrt(p2 - p4);
    const real t201 = 1/m2;
    const real t202 = r_d3*t195;
    const real t203 = Dhat4*t31;
    const real t204 = L1 + L6 + t203;
    const real t205 = t195*t204;
    const real t206 = L1*L6 + L1*t203 + 1;
    const real t207 = t195*t206;
    const real t208 = 1/q4;
    const real t209 = -t206 - t42;
    const real t210 = t195*t209;
    const real t211 = k2*t23*y2 - t47;
    const real t212 = t204 + t49;
    const real t213 = -t212;
    const real t214 = t195*t213;
    const real t215 = Dhat4*t38;
    const real t216 = t195*(-L6*t26 - t215 + t56);
    const real t217 = -t216 + y2;
    const real t218 = L7*t217 + k2*t23*t26 + m*t194*t208*t26*t39 - r_d1*t207 - r_d2*t205 - t202 - t210*v - t211*t214 + v2;
    const real t219 = t218*t27;
    const real t220 = Dhat5*t27/(NHM_COSH(t219)*NHM_COSH(t219));
    const real t221 = L7*t195;
    const real t222 = t205 + t221;
    const real t223 = A2*t201;
    const real t224 = t66*v2;
    const real t225 = d2*t201;
    const real t226 = k2*t201;
    const real t227 = C02*t201*NHM_TANH(t224) + D2*t201*v2 - p4*phi2*t223 - t225*v + t225*v2 - t226*x + t226*y2;
    const real t228 = -t225;
    const real t229 = L7 + t212;
    const real t230 = 1/q5;
    const real t231 = NHM_TANH(t219);
    const real t232 = -t222;
    const real t233 = t195*t211;
    const real t234 = t167*t215;
    const real t235 = t208*t38;
    const real t236 = t235*t82;
    const real t237 = t195*t234;
    const real t238 = t195*t208;
    const real t239 = t238*t39;
    const real t240 = t204*t221 + t207 + t239 + t41;
    const real t241 = -t226;
    const real t242 = t215*t90;
    const real t243 = r_d2*t242;
    const real t244 = t242*t54;
    const real t245 = t195*t211*t242;
    const real t246 = t195*t243;
    const real t247 = 2*t195;
    const real t248 = t236*t247;
    const real t249 = -t195*t242*t55 + t195*t244 - t245 + t246 + t248;
    const real t250 = -L7*m*t194*t213 - m*t194*t209 - m*t194*t213*t94 + t239 + t249 + t41;
    const real t251 = -t250;
    const real t252 = t195*t38;
    const real t253 = t195*t31;
    const real t254 = -L1*m*r_d1*t194*t27*t30 - m*r_d2*t194*t27*t30 + t211*t253 + t221*t38 + t253*t55;
    const real t255 = t221*t31;
    const real t256 = t252*t90;
    const real t257 = r_d2*t256;
    const real t258 = t108*t256;
    const real t259 = t211*t256;
    const real t260 = L1*t255 + L1*t257 - L1*t259 + r_d1*t258 - t258*v;
    const real t261 = L1*t253;
    const real t262 = t255 + t256*t54 - t256*t55 + t257 - t259 + t261;
    const real t263 = -t114*t253 - t260;
    const real t264 = -t253*t94 - t262;
    const real t265 = t235*t26;
    const real t266 = L1*t41;
    const real t267 = L1*t239;
    const real t268 = L1*t245;
    const real t269 = t195*t242;
    const real t270 = t108*t269;
    const real t271 = t270*v;
    const real t272 = L1*t246;
    const real t273 = r_d1*t270;
    const real t274 = L1*t248;
    const real t275 = t266 + t267 - t268 - t271 + t272 + t273 + t274;
    const real t276 = L7*t207 + t275;
    const real t277 = t240 + t249;
    const real t278 = -L7*m*t194*t209 - m*t114*t194*t213 + t275;
    const real t279 = -t254;
    const real t280 = t235*t279;
    const real t281 = p2 + t197*(-Dhat5*t231 - L8*t218 + r_d1*t276 + r_d2*t277 + r_d3*t222 + r_d4*t195 + t211*t251 + t216 + t227 - t229*v2 + t26*t280 - t278*v - y2);
    const real t282 = NHM_TANH(t134*t281);
    const real t283 = t242*v2;
    const real t284 = L1*t283;
    const real t285 = t202*t242;
    const real t286 = L1*t285;
    const real t287 = L1*t280;
    const real t288 = t208*t279*t82;
    const real t289 = L1*t288;
    const real t290 = -t276;
    const real t291 = Dhat4*t247;
    const real t292 = t147*t291;
    const real t293 = t151*t291;
    const real t294 = t150*t293;
    const real t295 = t154*t238;
    const real t296 = t221*t242;
    const real t297 = 4*t235;
    const real t298 = t253*t297;
    const real t299 = Dhat4*t76;
    const real t300 = t159*t299;
    const real t301 = t195*t300;
    const real t302 = t162*t299;
    const real t303 = t195*t302;
    const real t304 = r_d1*t303;
    const real t305 = t167*t239*t26;
    const real t306 = t211*t293;
    const real t307 = t233*t302;
    const real t308 = -r_d1*t294 - t108*t292 - t108*t295 + t108*t296 - t108*t298 + t108*t301 + t108*t305 + t108*t306 - t108*t307 + t150*t304 - t166*t303 + t294*v;
    const real t309 = t108*t293;
    const real t310 = L1*t195;
    const real t311 = -L1*t292 - L1*t295 + L1*t296 + L1*t306 - L1*t307 - r_d1*t309 + t108*t304 - t174*t303 + t175*t267 - t261*t297 + t270 + t300*t310 + t309*v;
    const real t312 = t114*t269;
    const real t313 = -L1*t312 - t308;
    const real t314 = t269*t94;
    const real t315 = L1*t314 + t311;
    const real t316 = -t315;
    const real t317 = t234*t310;
    const real t318 = -t292 - t293*t54 + t293*t55 - t295 + t296 - t298 + t301 + t303*t54 - t303*t55 + t305 + t306 - t307 + t317;
    const real t319 = -t311 - t312;
    const real t320 = -t314 - t318;
    const real t321 = -t277;
    const real t322 = t312 + t315;

    /* u: spool positions */
    const real u1 = (-Dhat3*t135 - L5*t133 + p1*t19 - p3*t19 + phi1*(p1*t21 - p3*t21 + t11*t20*t7 + t12*t17) + r_d1*t16*(-L4*t143 + r_d1*t171 + r_d2*t176 + t111*t117 - t137 + t139 - t140 - t142 - t143*t63 + t178*v + t181*t48 + t36) + r_d2*t16*(-L4*t186 + r_d1*t176 + r_d2*t183 + t113*t117 + t128 - t132 - t136 + t138 - t141 + t184*v + t185*t48 - t186*t63 + t34) + r_d3*t16*(-L4*t75 + r_d2*t84 + 3*t15*t83 + t15 + t54*t84 - t55*t84 - t63*t75 - t78*t80 + t87) + r_d4*t16*(L4*t15 + t15*t63 + t65) + r_d5*t15*t16 + t117*t16*(-L4*t104 + r_d1*t111 + r_d2*t113 - t102 - t104*t63 + t115*v + t116*t48 + t22*t31 - t31*v1) + t16*t48*(-L4*t100 + r_d1*t181 + r_d2*t185 - t100*t63 + t101*t94 + t114*t52 + t116*t117 - t118 - t119 + t120 + t123 - t124 - t125 - t126 + t132 + t136 - t138 + t141 + t187*v + t43*t64 + t48*(t183 + t84*t94) + t52 + t71) - t16*(t73*t73)*t74 + t16*v*(-L4*t130 + r_d1*t178 + r_d2*t184 + t101*t114 + t115*t117 - t130*t63 + t137 - t139 + t140 + t142 + t187*t48 + t44 + t88 + v*(t114*t182 + t171)) + t16*v1*(2*Dhat1*L1*t30*t38*t79*v + 2*Dhat1*t30*t38*t48*t79 - L4*t72 + k1*t101*t23 - t63*t72 - t83 - t88 - t92 - t93 - 1) + t16*(A1*p1*t60 - t70)*(C01*t60*t66/(NHM_COSH(t67)*NHM_COSH(t67)) + D1*t60 - L4 - t63 - t71 - t72) + t17*t4 + t20*t8 - t59*t61)/(NHM_SQRT(p3)*t12*t13 + t8*t9*NHM_SQRT(-p1 - t0));
    const real u2 = (A2*t201*t218 + Ad2*Cd2*beta*t192*t200*t5*t6 - Dhat6*t282 - L9*t281 + beta*c02*p2*t192 + m2*t196*t218*t230*(t231*t231) - p4*t192*t199 + phi2*(Ad2*Cd2*beta*t190*t200*t5*t6 + beta*c02*p2*t190 - p4*t190*t199 - t191*t198) - r_d1*t197*(-L8*t290 + r_d1*t308 + r_d2*t311 + t207 + t211*t316 - t220*t290 + t260*t265 - t284 + t286 - t287 - t289 + t313*v) - r_d2*t197*(-L8*t321 + r_d1*t311 + r_d2*t318 + t205 + t211*t320 - t220*t321 + t262*t265 + t276 - t280 - t283 + t285 - t288 + t319*v) - r_d3*t197*(-L8*t232 + r_d2*t237 + 3*t195*t236 + t195 - t220*t232 - t233*t234 + t237*t54 - t237*t55 + t240) - r_d4*t197*(L8*t195 + t195*t220 + t222) - r_d5*t195*t197 - t193*t198 - t197*t211*(-L8*t250 + r_d1*t316 + r_d2*t320 + t114*t214 + t209*t221 + t211*(t237*t94 + t318) + t214 - t220*t250 + t228 + t251*t94 + t264*t265 - t266 - t267 + t268 + t271 - t272 - t273 - t274 + t280 + t283 - t285 + t288 + t322*v) - t197*t265*(-L8*t254 + r_d1*t260 + r_d2*t262 + t202*t31 + t211*t264 - t220*t254 - t252 + t263*v - t31*v2) - t197*v*(-L8*t278 + r_d1*t313 + r_d2*t319 + t114*t251 + t210 + t211*t322 - t220*t278 + t241 + t263*t265 + t284 - t286 + t287 + t289 + v*(t114*t317 + t308)) - t197*v2*(2*Dhat4*L1*t30*t38*t79*v + 2*Dhat4*t211*t30*t38*t79 - L8*t229 + k2*t23*t251 - t220*t229 - t236 - t241 - t243 - t244 - 1) - t197*(-p2*t223 - t227)*(C02*t201*t66/(NHM_COSH(t224)*NHM_COSH(t224)) + D2*t201 - L8 - t220 - t228 - t229))/(NHM_SQRT(p4)*t13*t191 + t193*t7*t9*NHM_SQRT(-p2 - t0));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t117;
    const real dDhat2 = t73*t74;
    const real dDhat3 = t133*t135/q3;
    const real dDhat4 = t265;
    const real dDhat5 = t218*t230*t231;
    const real dDhat6 = t281*t282/q6;

    /* e: tracking and virtual-control errors */
    const real e1 = t25;
    const real e2 = t26;
    const real e3 = t58;
    const real e4 = t59;
    const real e9 = t133;
    const real e5 = t217;
    const real e6 = t218;
    const real e10 = t281;

    /* defensive: outputs are written all together or not at all */
    if (!isfinite(u1) ||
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
        !isfinite(e10)) {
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
