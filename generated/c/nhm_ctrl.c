/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:c0e5e03524bd7f39
 *   emitter    nhm_sym/emit/c.py sha256:f09aed7b95b4cdce
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_ctrl: Control law of our full design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 13104 operations (sympy count_ops) before cse, 646 after. */

#include "nhm_ctrl.h"

int nhm_ctrl(
    const real z[10], const real r[5], const real dhat[4], const real p[53],
    real u[2], real dhat_dot[4], real e[7])
{
    /* NaN or Inf anywhere would propagate silently into the outputs */
    if (!nhm_all_finite(z, 10) ||
        !nhm_all_finite(r, 5) ||
        !nhm_all_finite(dhat, 4) ||
        !nhm_all_finite(p, 53)) {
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

    /* dhat: adaptive estimates: friction forces (N) and error-rate biases, signed, projected */
    const real FhatM = dhat[0]; /* [N] */
    const real DhatM = dhat[1]; /* [m/s^4] */
    const real FhatS = dhat[2]; /* [N] */
    const real DhatS = dhat[3]; /* [m/s^3] */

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
    const real xv_max = p[24]; /* [m] */
    const real C01 = p[25]; /* [N] */
    const real C02 = p[26]; /* [N] */
    const real c01 = p[27]; /* [m^3/(s Pa)] */
    const real c02 = p[28]; /* [m^3/(s Pa)] */
    const real L1 = p[29]; /* [1/s] */
    const real L2 = p[30]; /* [1/s] */
    const real L3 = p[31]; /* [1/s] */
    const real L4 = p[32]; /* [1/s] */
    const real W2 = p[33]; /* [rad/s] */
    const real W3 = p[34]; /* [rad/s] */
    const real W4 = p[35]; /* [rad/s] */
    const real L5 = p[36]; /* [1/s] */
    const real L6 = p[37]; /* [1/s] */
    const real L7 = p[38]; /* [1/s] */
    const real W6 = p[39]; /* [rad/s] */
    const real W7 = p[40]; /* [rad/s] */
    const real sigma_r = p[41]; /* [m] */
    const real eps_f = p[42]; /* [m/s] */
    const real gFM = p[43]; /* [N s/m] */
    const real gFS = p[44]; /* [N/m] */
    const real sF = p[45]; /* [1/s] */
    const real Fmax = p[46]; /* [N] */
    const real Flay = p[47]; /* [N] */
    const real gDM = p[48]; /* [1/s^2] */
    const real gDS = p[49]; /* [1/s^2] */
    const real sD = p[50]; /* [1/s] */
    const real DmaxM = p[51]; /* [m/s^4] */
    const real DmaxS = p[52]; /* [m/s^3] */

    /* parameters: a non-physical value (a zero mass, a negative leakage, ...) would give
     * plausible-looking numbers or a division by zero; refused before anything is computed */
    if (!(0 < m) || /* m > 0 */
        !(0 < k1) || /* k1 > 0 */
        !(0 < k2) || /* k2 > 0 */
        !(0 < d1) || /* d1 > 0: the law drives the mass through the dampers: F_D = (d1 f1/m1 - d2 f2/m2)/m */
        !(0 < d2) || /* d2 > 0: the law drives the mass through the dampers: F_D = (d1 f1/m1 - d2 f2/m2)/m */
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
        !(0 < xv_max) || /* xv_max > 0 */
        !(0 <= C01) || /* C01 >= 0 */
        !(0 <= C02) || /* C02 >= 0 */
        !(0 <= c01) || /* c01 >= 0 */
        !(0 <= c02) || /* c02 >= 0 */
        !(0 < L1) || /* L1 > 0 */
        !(0 < L2) || /* L2 > 0 */
        !(0 < L3) || /* L3 > 0 */
        !(0 < L4) || /* L4 > 0 */
        !(0 < W2) || /* W2 > 0 */
        !(0 < W3) || /* W3 > 0 */
        !(0 < W4) || /* W4 > 0 */
        !(0 < L5) || /* L5 > 0 */
        !(0 < L6) || /* L6 > 0 */
        !(0 < L7) || /* L7 > 0 */
        !(0 < W6) || /* W6 > 0 */
        !(0 < W7) || /* W7 > 0 */
        !(0 < eps_f) || /* eps_f > 0 */
        !(0 <= gFM) || /* gFM >= 0 */
        !(0 <= gFS) || /* gFS >= 0 */
        !(0 <= sF) || /* sF >= 0 */
        !(0 < Fmax) || /* Fmax > 0 */
        !(0 < Flay) || /* Flay > 0 */
        !(0 <= gDM) || /* gDM >= 0 */
        !(0 <= gDS) || /* gDS >= 0 */
        !(0 <= sD) || /* sD >= 0 */
        !(0 < DmaxM) || /* DmaxM > 0 */
        !(0 < DmaxS)) { /* DmaxS > 0 */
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
    const real t0 = -xv_max;
    const real t1 = NHM_R(1.4142135623730951)*NHM_SQRT(1/rho);
    const real t2 = Cd*w;
    const real t3 = NHM_SQRT(p3)*t2;
    const real t4 = m1*y01;
    const real t5 = m*t4;
    const real t6 = m1*y1;
    const real t7 = m*t6;
    const real t8 = beta/(t5 - t7);
    const real t9 = d1*t8;
    const real t10 = -ps;
    const real t11 = t1*t2;
    const real t12 = t11*NHM_SQRT(-p1 - t10);
    const real t13 = beta/(t5 + t7);
    const real t14 = d1*t13;
    const real t15 = t1*t3*t9 + t12*t14;
    const real t16 = 1/t15;
    const real t17 = beta*t11;
    const real t18 = NHM_SQRT(p4)*t17;
    const real t19 = m2*y02;
    const real t20 = m*t19;
    const real t21 = m2*y2;
    const real t22 = m*t21;
    const real t23 = 1/(t20 + t22);
    const real t24 = d2*t23;
    const real t25 = t17*NHM_SQRT(-p2 - t10);
    const real t26 = 1/(t20 - t22);
    const real t27 = d2*t26;
    const real t28 = -t18*t24 - t25*t27;
    const real t29 = 1/(t19 + t21);
    const real t30 = 1/(t19 - t21);
    const real t31 = beta/(t4 - t6);
    const real t32 = t1*t31;
    const real t33 = beta/(t4 + t6);
    const real t34 = t16*(t12*t33 + t3*t32);
    const real t35 = A1*v1;
    const real t36 = c01*p1;
    const real t37 = beta*c02;
    const real t38 = p2*t37;
    const real t39 = c01*p3;
    const real t40 = p4*t37;
    const real t41 = A2*beta;
    const real t42 = t41*v2;
    const real t43 = v1 - v2;
    const real t44 = (W6*W6);
    const real t45 = -sigma_r + y1 - y2;
    const real t46 = L5*t45 + t43;
    const real t47 = Ad1*Cd1*nhm_ssqrt(p1 - p3);
    const real t48 = t1*t47;
    const real t49 = Ad2*Cd2*beta*t1*nhm_ssqrt(p2 - p4);
    const real t50 = 1/m1;
    const real t51 = d1*t50;
    const real t52 = 1/m2;
    const real t53 = d2*t52;
    const real t54 = 1/m;
    const real t55 = d1*t54;
    const real t56 = d2*t54;
    const real t57 = k1*t54;
    const real t58 = k2*t54;
    const real t59 = d1*v1;
    const real t60 = d2*v2;
    const real t61 = k1*y1;
    const real t62 = k2*y2;
    const real t63 = -t54*(t59 + t60 + t61 + t62) + t55*v + t56*v + t57*x + t58*x;
    const real t64 = -t63;
    const real t65 = 1/eps_f;
    const real t66 = L5*t65;
    const real t67 = (NHM_R(0.5))*t66;
    const real t68 = sigma_r*t67;
    const real t69 = t67*y2;
    const real t70 = t67*y1;
    const real t71 = L1*t65;
    const real t72 = r_d0*t71 + r_d1*t65 - t71*x;
    const real t73 = t68 + t69 - t70 + t72;
    const real t74 = 1/(NHM_COSH(t73)*NHM_COSH(t73));
    const real t75 = C01*t50;
    const real t76 = t74*t75;
    const real t77 = t65*t76;
    const real t78 = -t68 - t69 + t70 + t72;
    const real t79 = 1/(NHM_COSH(t78)*NHM_COSH(t78));
    const real t80 = C02*t52;
    const real t81 = t79*t80;
    const real t82 = t65*t81;
    const real t83 = D1*t50;
    const real t84 = t83*v1;
    const real t85 = t50*t59;
    const real t86 = t50*t61;
    const real t87 = p3*phi1;
    const real t88 = A1*t50;
    const real t89 = t75*NHM_TANH(t73);
    const real t90 = A1*p1*t50 + d1*t50*v + k1*t50*x - t84 - t85 - t86 - t87*t88 - t89;
    const real t91 = t71*t76;
    const real t92 = t71*t81;
    const real t93 = t91 - t92;
    const real t94 = D2*t52;
    const real t95 = A2*t52;
    const real t96 = t80*NHM_TANH(t78);
    const real t97 = t94*v2;
    const real t98 = k2*t52;
    const real t99 = t52*t60 + t52*t62 - t53*v + t96 + t97 - t98*x;
    const real t100 = A2*p4*phi2*t52 - p2*t95 - t99;
    const real t101 = (NHM_R(0.5))*t50;
    const real t102 = (NHM_R(0.5))*t52;
    const real t103 = t101 + t102;
    const real t104 = 1/Flay;
    const real t105 = -FhatS*sF + gFS*(t103*t103)*t46;
    const real t106 = -Fmax;
    const real t107 = nhm_fmax(0, t105)*nhm_fmin(1, nhm_fmax(0, t104*(-FhatS - t106))) + nhm_fmin(0, t105)*nhm_fmin(1, nhm_fmax(0, t104*(FhatS + Fmax)));
    const real t108 = k1*t50;
    const real t109 = C01*t101*t66*t74;
    const real t110 = C02*t102*t66*t79;
    const real t111 = t109 + t110;
    const real t112 = -t98;
    const real t113 = p1 - t87;
    const real t114 = p2 - p4*phi2;
    const real t115 = t108*x + t113*t88 + t114*t95 + t51*v - t84 - t85 - t86 - t89 + t99;
    const real t116 = FhatS*t103 + L5*t43 + L6*t46 + t115 + t44*t45;
    const real t117 = L1 + L2;
    const real t118 = L3 + t117;
    const real t119 = A1*t59;
    const real t120 = d1*t36;
    const real t121 = d2*t40;
    const real t122 = t41*t60;
    const real t123 = d1*t39;
    const real t124 = d2*t38;
    const real t125 = -r_d0 + x;
    const real t126 = L1*t125 - r_d1 + v;
    const real t127 = (W2*W2);
    const real t128 = -L1*r_d1 + L1*v + L2*t126 - r_d2 + t125*t127 - t63;
    const real t129 = -t57;
    const real t130 = (d1*d1);
    const real t131 = t130*t50*t54;
    const real t132 = t129 + t131;
    const real t133 = -t58;
    const real t134 = (d2*d2);
    const real t135 = t134*t52*t54;
    const real t136 = t133 + t135;
    const real t137 = t51*t57;
    const real t138 = t109*t55;
    const real t139 = t110*t56;
    const real t140 = t53*t58;
    const real t141 = (W3*W3);
    const real t142 = L1*L2 + t127;
    const real t143 = t141 + t142;
    const real t144 = L1*t141 + t55*t91 + t56*t92;
    const real t145 = -t55 - t56;
    const real t146 = t117 + t145;
    const real t147 = -t146;
    const real t148 = t129 + t133 + t142;
    const real t149 = t51 + t53;
    const real t150 = -FhatM*sF + (NHM_R(0.25))*gFM*t128*(t149*t149)/(m*m);
    const real t151 = nhm_fmax(0, t150)*nhm_fmin(1, nhm_fmax(0, t104*(-FhatM - t106))) + nhm_fmin(0, t150)*nhm_fmin(1, nhm_fmax(0, t104*(FhatM + Fmax)));
    const real t152 = -d1*k1*t50*t54*x - d2*k2*t52*t54*x - k1*t54*v1 - k2*t54*v2 - t130*t50*t54*v + t131*v1 - t134*t52*t54*v + t135*v2 + t137*y1 + t140*y2 - t54*(A1*t113*t51 - A2*t114*t53) + t55*t84 + t55*t89 + t56*t96 + t56*t97;
    const real t153 = (NHM_R(0.5))*FhatM*t149*t54 + L3*t128 - r_d1*t142 - r_d2*t117 - r_d3 + t126*t141 - t147*t64 + t148*v - t152;
    const real t154 = -DhatM - L4*t153 - (W4*W4)*t128 + phi1*t119*t8 + phi2*t122*t23 + r_d1*(L3*t142 + t144) + r_d2*(L3*t117 + t143 + t55*t77 + t56*t82) + r_d3*t118 + r_d4 + t100*(t136 + t56*t94) + t119*t13 + t120*t13 + t120*t8 + t121*t23 + t121*t26 + t122*t26 - t123*t13 - t123*t8 - t124*t23 - t124*t26 + t14*t48 - NHM_R(0.5)*t149*t151*t54 - t152*(-t118 - t145) - t24*t49 - t27*t49 + t48*t9 + t64*(-L3*t146 - t132 - t136 - t143 + t147*(-t55 - t56)) + t90*(t132 + t55*t83) + v*(-L3*t148 - t137 - t140 - t144 + t147*(-t57 - t58)) + v1*(t137 - t138 + t139) + v2*(t138 - t139 + t140);
    const real t155 = (-DhatS - L7*t116 - (W7*W7)*t46 + phi1*t31*t35 - phi2*t29*t42 + r_d1*t93 + r_d2*(t77 - t82) + t100*(-t53 - t94) - t103*t107 + t115*(-L5 - L6) - t154*t34 + t29*t38 - t29*t40 + t29*t49 + t30*t38 - t30*t40 - t30*t42 + t30*t49 + t31*t36 - t31*t39 + t32*t47 + t33*t35 + t33*t36 - t33*t39 + t33*t48 + t43*(-L5*L6 - t44) + t64*(-t51 + t53) + t90*(t51 + t83) + v*(-t108 - t112 - t93) + v1*(t108 - t111) + v2*(t111 + t112))/(t18*t29 + t25*t30 - t28*t34);
    const real t156 = t16*(t154 - t155*t28);
    const real t157 = d1*t11;
    const real t158 = 10/DmaxM;
    const real t159 = -DhatM*sD + gDM*t153;
    const real t160 = 10/DmaxS;
    const real t161 = -DhatS*sD + gDS*t116;

    /* u: spool positions */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, t15*nhm_fmin(0, t156)/(NHM_SQRT(p1)*t13*t157 + t157*t8*NHM_SQRT(-p3 - t10)) + nhm_fmax(0, t156)));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, t28*nhm_fmin(0, t155)/(-NHM_SQRT(p2)*t17*t27 - t17*t24*NHM_SQRT(-p4 - t10)) + nhm_fmax(0, t155)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dFhatM = t151;
    const real dDhatM = nhm_fmax(0, t159)*nhm_fmin(1, nhm_fmax(0, t158*(-DhatM + DmaxM))) + nhm_fmin(0, t159)*nhm_fmin(1, nhm_fmax(0, t158*(DhatM + DmaxM)));
    const real dFhatS = t107;
    const real dDhatS = nhm_fmax(0, t161)*nhm_fmin(1, nhm_fmax(0, t160*(-DhatS + DmaxS))) + nhm_fmin(0, t161)*nhm_fmin(1, nhm_fmax(0, t160*(DhatS + DmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t125;
    const real e2 = t126;
    const real e3 = t128;
    const real e4 = t153;
    const real e5 = t45;
    const real e6 = t46;
    const real e7 = t116;

    /* defensive: outputs are written all together or not at all */
    if (!isfinite(u1) ||
        !isfinite(u2) ||
        !isfinite(dFhatM) ||
        !isfinite(dDhatM) ||
        !isfinite(dFhatS) ||
        !isfinite(dDhatS) ||
        !isfinite(e1) ||
        !isfinite(e2) ||
        !isfinite(e3) ||
        !isfinite(e4) ||
        !isfinite(e5) ||
        !isfinite(e6) ||
        !isfinite(e7)) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    u[0] = u1;
    u[1] = u2;
    dhat_dot[0] = dFhatM;
    dhat_dot[1] = dDhatM;
    dhat_dot[2] = dFhatS;
    dhat_dot[3] = dDhatS;
    e[0] = e1;
    e[1] = e2;
    e[2] = e3;
    e[3] = e4;
    e[4] = e5;
    e[5] = e6;
    e[6] = e7;
    return NHM_OK;
}
