/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_ctrl: Control law of our full design: spool inputs (saturated), adaptation, errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 14074 operations (sympy count_ops) before cse, 718 after, 498 of them
 * per call of nhm_ctrl_eval (the rest, of parameters only, in nhm_ctrl_hoist).
 * Parameter-only factors grouped before cse: yes (498 operations per call
 * grouped, 508 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_ctrl.h"


int nhm_ctrl(
    const real z[10], const real r[5], const real dhat[4], const real p[53],
    real u[2], real dhat_dot[4], real e[7])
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
    const real Fpre = p[41]; /* [N] */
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

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((((x + v) + y1) + (v1 + y2)) + ((v2 + p3) + (p4 + p1))) + ((((p2 + r_d0) + r_d1) + (r_d2
        + r_d3)) + ((r_d4 + FhatM) + (DhatM + FhatS)))) + (((((DhatS + m) + k1) + (k2 + d1)) + ((d2
        + m1) + (m2 + A1))) + ((((A2 + phi1) + phi2) + (y01 + y02)) + ((rho + beta) + (Cd + w))))) +
        ((((((Cd1 + Ad1) + Cd2) + (Ad2 + ps)) + ((D1 + D2) + (xv_max + C01))) + ((((C02 + c01) +
        c02) + (L1 + L2)) + ((L3 + L4) + (W2 + W3)))) + (((((W4 + L5) + L6) + (L7 + W6)) + ((W7 +
        Fpre) + (eps_f + gFM))) + ((((gFS + sF) + Fmax) + (Flay + gDM)) + ((gDS + sD) + (DmaxM +
        DmaxS))))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(d1,
        d2), m1)), nhm_min2(nhm_min2(nhm_min2(m2, A1), A2), nhm_min2(phi1, phi2))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y01, y02), rho), nhm_min2(beta, Cd)),
        nhm_min2(nhm_min2(nhm_min2(w, Cd1), Ad1), nhm_min2(Cd2, Ad2)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, xv_max), L1), nhm_min2(nhm_min2(L2, L3),
        L4)), nhm_min2(nhm_min2(nhm_min2(W2, W3), W4), nhm_min2(L5, L6))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(L7, W6), W7), nhm_min2(eps_f, Fmax)),
        nhm_min2(nhm_min2(nhm_min2(Flay, DmaxM), DmaxS), nhm_min2(y01 - NHM_FABS(y1), y02 -
        NHM_FABS(y2)))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(D1, D2)),
        nhm_min2(nhm_min2(C01, C02), nhm_min2(c01, c02))), nhm_min2(nhm_min2(nhm_min2(gFM, gFS),
        nhm_min2(sF, gDM)), nhm_min2(nhm_min2(gDS, sD), nhm_min2(nhm_min2(nhm_min2(p3, p4),
        nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4), nhm_max2(p1, p2)))))))))) {
        /* NaN or Inf anywhere would propagate silently into the outputs */
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 4) ||
            !nhm_all_finite(p, 53)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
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
    }

    /* of parameters only (nhm_ctrl_hoist computes these once) */
    const real t0 = -xv_max;
    const real t2 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t3 = Cd*t2*w;
    const real t4 = d1*t3;
    const real t5 = m*m1;
    const real t6 = t5*y01;
    const real t9 = -ps;
    const real t16 = m*m2;
    const real t17 = t16*y02;
    const real t19 = -d2*t3;
    const real t25 = m2*y02;
    const real t27 = t3;
    const real t29 = m1*y01;
    const real t33 = beta*c01;
    const real t35 = beta*c02;
    const real t37 = A1*beta;
    const real t39 = (W6*W6);
    const real t42 = A2*beta;
    const real t43 = 1/k1;
    const real t44 = 1/k2;
    const real t48 = Ad1*Cd1*t2;
    const real t51 = Ad2*Cd2*t2;
    const real t53 = 1/m1;
    const real t54 = d1*t53;
    const real t55 = 1/m2;
    const real t56 = d2*t55;
    const real t57 = -t56;
    const real t58 = 1/m;
    const real t59 = d1*t58;
    const real t60 = -t59;
    const real t61 = d2*t58;
    const real t62 = -t61;
    const real t63 = k1*t58;
    const real t64 = -t63;
    const real t65 = k2*t58;
    const real t66 = -t65;
    const real t68 = (NHM_R(0.5))*t53 + (NHM_R(0.5))*t55;
    const real t69 = 1/Flay;
    const real t70 = -sF;
    const real t72 = -Fmax;
    const real t74 = D1*t53;
    const real t75 = A1*t53;
    const real t76 = t75;
    const real t77 = k1*t53;
    const real t78 = C01*t53;
    const real t79 = 1/eps_f;
    const real t80 = L1*t79;
    const real t81 = t80;
    const real t82 = -t80;
    const real t83 = (NHM_R(0.5))*L5*t79;
    const real t84 = Fpre*t83;
    const real t90 = D2*t55;
    const real t91 = t56;
    const real t92 = k2*t55;
    const real t93 = t92;
    const real t94 = A2*t55;
    const real t95 = t57;
    const real t96 = -t92;
    const real t97 = t96;
    const real t98 = C02*t55;
    const real t102 = t78*t79;
    const real t104 = t79*t98;
    const real t106 = t78*t80;
    const real t107 = t80*t98;
    const real t108 = t78*t83;
    const real t109 = t83*t98;
    const real t114 = L1 + L2;
    const real t115 = L3 + t114;
    const real t116 = d1*t33;
    const real t118 = d2*t35;
    const real t120 = d1*t37;
    const real t123 = d2*t42;
    const real t128 = (W2*W2);
    const real t130 = t60 + t62;
    const real t131 = t114 + t130;
    const real t132 = -t131;
    const real t133 = (d1*d1)*t53*t58;
    const real t134 = t133 + t64;
    const real t135 = (d2*d2)*t55*t58;
    const real t136 = t135 + t66;
    const real t137 = (W3*W3);
    const real t138 = L1*L2 + t128;
    const real t139 = t137 + t138;
    const real t140 = t59*t74;
    const real t141 = t61*t90;
    const real t142 = t54*t63;
    const real t143 = t59*t78;
    const real t144 = t143*t83;
    const real t145 = t61*t98;
    const real t146 = t145*t83;
    const real t147 = t56*t65;
    const real t148 = -t114;
    const real t149 = L1*t137;
    const real t150 = -t138;
    const real t151 = t143*t80;
    const real t152 = t145*t80;
    const real t153 = (NHM_R(0.5))*t58*(t54 + t56);
    const real t156 = t138 + t64 + t66;
    const real t162 = 10/DmaxM;
    const real t163 = -sD;
    const real t165 = 10/DmaxS;
    const real t167 = -t5;
    const real t168 = -t9;
    const real t169 = -t16;
    const real t170 = -m2;
    const real t171 = -m1;
    const real t172 = -t33;
    const real t173 = -t35;
    const real t174 = -Fpre*(t43 + t44);
    const real t175 = -t72;
    const real t176 = -t83;
    const real t177 = t43*t84 + t44*t84;
    const real t178 = -t78;
    const real t179 = -t54;
    const real t180 = -t74;
    const real t181 = -t77;
    const real t182 = -phi1*t75;
    const real t183 = -t79;
    const real t184 = -t94;
    const real t185 = phi2*t94;
    const real t186 = -t90;
    const real t187 = -phi1;
    const real t188 = -phi2;
    const real t189 = -t98;
    const real t190 = -t118;
    const real t191 = -t116;
    const real t192 = d1*t48;
    const real t193 = -d2*t51;
    const real t194 = -L1;
    const real t195 = A1*t54;
    const real t196 = -A2*t56;
    const real t197 = -t143;
    const real t198 = -t133;
    const real t199 = -t140;
    const real t200 = -t135;
    const real t201 = -t141;
    const real t202 = -t142;
    const real t203 = -t147;
    const real t204 = -L3*t150 + t149;
    const real t205 = t102*t59;
    const real t206 = t104*t61;
    const real t207 = -L3*t148 + t139;
    const real t208 = t136 + t141;
    const real t209 = -(W4*W4);
    const real t210 = -t153;
    const real t211 = -t115 - t130;
    const real t212 = -L4;
    const real t213 = -L3*t131 + t132*(-t59 - t61) - t134 - t136 - t139;
    const real t214 = t134 + t140;
    const real t215 = -t151;
    const real t216 = -t152;
    const real t217 = -L3*t156 + t132*(-t63 - t65) - t142 - t147 - t149;
    const real t218 = -t144;
    const real t219 = -t146;
    const real t220 = phi2*t123;
    const real t221 = phi1*t120;
    const real t222 = -t107;
    const real t223 = -t104;
    const real t224 = -t56 - t90;
    const real t225 = -L5 - L6;
    const real t226 = -L7;
    const real t227 = -L5*L6 - t39;
    const real t228 = -(W7*W7);
    const real t229 = -t54 - t57;
    const real t230 = t54 + t74;
    const real t231 = -t106;
    const real t232 = -t77 - t96;
    const real t233 = -t108;
    const real t234 = -t109;
    const real t235 = -t68;
    const real t236 = -phi2*t42;
    const real t237 = -t42;
    const real t238 = phi1*t37;

    /* common subexpressions */
    const real t1 = NHM_SQRT(p3);
    const real t7 = 1/(t167*y1 + t6);
    const real t8 = t4*t7;
    const real t10 = NHM_SQRT(-p1 + t168);
    const real t11 = 1/(t5*y1 + t6);
    const real t12 = t11*t4;
    const real t13 = t1*t8 + t10*t12;
    const real t14 = 1/t13;
    const real t15 = NHM_SQRT(p4);
    const real t18 = 1/(t16*y2 + t17);
    const real t20 = t18*t19;
    const real t21 = NHM_SQRT(-p2 + t168);
    const real t22 = 1/(t169*y2 + t17);
    const real t23 = t19*t22;
    const real t24 = t15*t20 + t21*t23;
    const real t26 = 1/(m2*y2 + t25);
    const real t28 = 1/(t170*y2 + t25);
    const real t30 = 1/(t171*y1 + t29);
    const real t31 = 1/(m1*y1 + t29);
    const real t32 = t14*(t1*t27*t30 + t10*t27*t31);
    const real t34 = p1*t33;
    const real t36 = p2*t35;
    const real t38 = v1 - v2;
    const real t40 = p3*t172;
    const real t41 = p4*t173;
    const real t45 = t174 + y1 - y2;
    const real t46 = L5*t45 + t38;
    const real t47 = nhm_ssqrt(p1 - p3);
    const real t49 = t47*t48;
    const real t50 = nhm_ssqrt(p2 - p4);
    const real t52 = t50*t51;
    const real t67 = t58*(d1*v1 + d2*v2 + k1*y1 + k2*y2) + t60*v + t62*v + t64*x + t66*x;
    const real t71 = FhatS*t70 + gFS*t46;
    const real t73 = nhm_fmax(0, t71)*nhm_fmin(1, nhm_fmax(0, t69*(-FhatS + t175))) + nhm_fmin(0, t71)*nhm_fmin(1, nhm_fmax(0, t69*(FhatS + Fmax)));
    const real t85 = t176*y1 + t177 + t83*y2;
    const nhm_tanh_sech2_pair t86 = nhm_tanh_sech2(r_d0*t81 + r_d1*t79 + t82*x + t85);
    const real t87 = t86.t;
    const real t88 = t178*t87 + t179*v1 + t180*v1 + t181*y1 + t54*v + t77*x;
    const real t89 = p1*t76 + p3*t182 + t88;
    const nhm_tanh_sech2_pair t99 = nhm_tanh_sech2(r_d0*t82 + r_d1*t183 + t81*x + t85);
    const real t100 = t99.t;
    const real t101 = p2*t184 + p4*t185 + t100*t98 + t186*v2 + t91*v + t93*x + t95*v2 + t97*y2;
    const real t103 = t86.s;
    const real t105 = t99.s;
    const real t110 = p1 + p3*t187;
    const real t111 = p2 + p4*t188;
    const real t112 = t100*t189 + t110*t76 + t111*t94 + t88 + t90*v2 + t91*v2 + t93*y2 + t95*v + t97*x;
    const real t113 = FhatS*t68 + L5*t38 + L6*t46 + t112 + t39*t45;
    const real t117 = p1*t116;
    const real t119 = p4*t118;
    const real t121 = p2*t190;
    const real t122 = p3*t191;
    const real t124 = t192*t47;
    const real t125 = t193*t50;
    const real t126 = -r_d0 + x;
    const real t127 = L1*t126 - r_d1 + v;
    const real t129 = L1*v + L2*t127 + r_d1*t194 - r_d2 + t126*t128 + t67;
    const real t154 = FhatM*t70 + gFM*t129;
    const real t155 = nhm_fmax(0, t154)*nhm_fmin(1, nhm_fmax(0, t69*(-FhatM + t175))) + nhm_fmin(0, t154)*nhm_fmin(1, nhm_fmax(0, t69*(FhatM + Fmax)));
    const real t157 = t100*t145 + t133*v + t135*v + t142*x + t147*x + t197*t87 + t198*v1 + t199*v1 + t200*v2 + t201*v2 + t202*y1 + t203*y2 + t58*(t110*t195 + t111*t196) + t63*v1 + t65*v2;
    const real t158 = FhatM*t153 + L3*t129 + r_d1*t150 + r_d2*t148 - r_d3 + t127*t137 + t131*t67 + t156*v + t157;
    const real t159 = -DhatM + r_d1*(t103*t151 + t105*t152 + t204) + r_d2*(t103*t205 + t105*t206 + t207) + r_d3*t115 + r_d4 + t101*t208 + t11*t117 + t11*t120*v1 + t11*t122 + t11*t124 + t117*t7 + t119*t18 + t119*t22 + t121*t18 + t121*t22 + t122*t7 + t123*t22*v2 + t124*t7 + t125*t18 + t125*t22 + t129*t209 + t155*t210 + t157*t211 + t158*t212 + t18*t220*v2 + t213*t67 + t214*t89 + t221*t7*v1 + v*(t103*t215 + t105*t216 + t217) + v1*(t103*t218 + t105*t146 + t142) + v2*(t103*t144 + t105*t219 + t147);
    const real t160 = (-DhatS + r_d1*(t103*t106 + t105*t222) + r_d2*(t102*t103 + t105*t223) + t101*t224 + t112*t225 + t113*t226 - t159*t32 + t227*t38 + t228*t46 + t229*t67 + t230*t89 + t235*t73 + t236*t26*v2 + t237*t28*v2 + t238*t30*v1 + t26*t36 + t26*t41 + t26*t52 + t28*t36 + t28*t41 + t28*t52 + t30*t34 + t30*t40 + t30*t49 + t31*t34 + t31*t37*v1 + t31*t40 + t31*t49 + v*(t103*t231 + t105*t107 + t232) + v1*(t103*t233 + t105*t234 + t77) + v2*(t103*t108 + t105*t109 + t96))/(t15*t26*t27 + t21*t27*t28 - t24*t32);
    const real t161 = t14*(t159 - t160*t24);
    const real t164 = DhatM*t163 + gDM*t158;
    const real t166 = DhatS*t163 + gDS*t113;

    /* u: spool positions */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, t13*nhm_fmin(0, t161)/(NHM_SQRT(p1)*t12 + t8*NHM_SQRT(-p3 + t168)) + nhm_fmax(0, t161)));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, t24*nhm_fmin(0, t160)/(NHM_SQRT(p2)*t23 + t20*NHM_SQRT(-p4 + t168)) + nhm_fmax(0, t160)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dFhatM = t155;
    const real dDhatM = nhm_fmax(0, t164)*nhm_fmin(1, nhm_fmax(0, t162*(-DhatM + DmaxM))) + nhm_fmin(0, t164)*nhm_fmin(1, nhm_fmax(0, t162*(DhatM + DmaxM)));
    const real dFhatS = t73;
    const real dDhatS = nhm_fmax(0, t166)*nhm_fmin(1, nhm_fmax(0, t165*(-DhatS + DmaxS))) + nhm_fmin(0, t166)*nhm_fmin(1, nhm_fmax(0, t165*(DhatS + DmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t126;
    const real e2 = t127;
    const real e3 = t129;
    const real e4 = t158;
    const real e5 = t45;
    const real e6 = t46;
    const real e7 = t113;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((u1 + u2) + (dFhatM + dDhatM)) + ((dFhatS + dDhatS) + e1)) + (((e2 + e3) + e4) + ((e5 +
        e6) + e7)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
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
        !isfinite(e7))) {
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

int nhm_ctrl_hoist(nhm_ctrl_hoisted *h, const real p[53])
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
    const real Fpre = p[41]; /* [N] */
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
    int i;
    /* the checks of nhm_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = ((((((m + k1) + (k2 + d1)) + ((d2 + m1) + m2)) + (((A1 + A2) + (phi1 + phi2)) + ((y01 + y02)
        + rho))) + ((((beta + Cd) + (w + Cd1)) + ((Ad1 + Cd2) + Ad2)) + (((ps + D1) + D2) + ((xv_max
        + C01) + C02)))) + (((((c01 + c02) + (L1 + L2)) + ((L3 + L4) + W2)) + (((W3 + W4) + L5) +
        ((L6 + L7) + W6))) + ((((W7 + Fpre) + (eps_f + gFM)) + ((gFS + sF) + Fmax)) + (((Flay + gDM)
        + gDS) + ((sD + DmaxM) + DmaxS)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(d1, d2)),
        nhm_min2(nhm_min2(nhm_min2(m1, m2), A1), nhm_min2(A2, phi1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(phi2, y01), y02), nhm_min2(rho, beta)),
        nhm_min2(nhm_min2(nhm_min2(Cd, w), Cd1), nhm_min2(Ad1, Cd2)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(Ad2, ps), xv_max), nhm_min2(L1, L2)),
        nhm_min2(nhm_min2(nhm_min2(L3, L4), W2), nhm_min2(W3, W4))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(L5, L6), L7), nhm_min2(W6, W7)),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax), Flay), nhm_min2(DmaxM, DmaxS))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(D1, D2)),
        nhm_min2(nhm_min2(C01, C02), c01)), nhm_min2(nhm_min2(nhm_min2(c02, gFM), nhm_min2(gFS,
        sF)), nhm_min2(nhm_min2(gDM, gDS), sD))))))) {
        if (!nhm_all_finite(p, 53)) {
            return NHM_ERR_NONFINITE_INPUT;
        }
        if (!(0 < m) || /* m > 0 */
            !(0 < k1) || /* k1 > 0 */
            !(0 < k2) || /* k2 > 0 */
            !(0 < d1) || /* d1 > 0 */
            !(0 < d2) || /* d2 > 0 */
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
    }
    const real t0 = -xv_max;
    const real t2 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t3 = Cd*t2*w;
    const real t4 = d1*t3;
    const real t5 = m*m1;
    const real t6 = t5*y01;
    const real t9 = -ps;
    const real t16 = m*m2;
    const real t17 = t16*y02;
    const real t19 = -d2*t3;
    const real t25 = m2*y02;
    const real t27 = t3;
    const real t29 = m1*y01;
    const real t33 = beta*c01;
    const real t35 = beta*c02;
    const real t37 = A1*beta;
    const real t39 = (W6*W6);
    const real t42 = A2*beta;
    const real t43 = 1/k1;
    const real t44 = 1/k2;
    const real t48 = Ad1*Cd1*t2;
    const real t51 = Ad2*Cd2*t2;
    const real t53 = 1/m1;
    const real t54 = d1*t53;
    const real t55 = 1/m2;
    const real t56 = d2*t55;
    const real t57 = -t56;
    const real t58 = 1/m;
    const real t59 = d1*t58;
    const real t60 = -t59;
    const real t61 = d2*t58;
    const real t62 = -t61;
    const real t63 = k1*t58;
    const real t64 = -t63;
    const real t65 = k2*t58;
    const real t66 = -t65;
    const real t68 = (NHM_R(0.5))*t53 + (NHM_R(0.5))*t55;
    const real t69 = 1/Flay;
    const real t70 = -sF;
    const real t72 = -Fmax;
    const real t74 = D1*t53;
    const real t75 = A1*t53;
    const real t76 = t75;
    const real t77 = k1*t53;
    const real t78 = C01*t53;
    const real t79 = 1/eps_f;
    const real t80 = L1*t79;
    const real t81 = t80;
    const real t82 = -t80;
    const real t83 = (NHM_R(0.5))*L5*t79;
    const real t84 = Fpre*t83;
    const real t90 = D2*t55;
    const real t91 = t56;
    const real t92 = k2*t55;
    const real t93 = t92;
    const real t94 = A2*t55;
    const real t95 = t57;
    const real t96 = -t92;
    const real t97 = t96;
    const real t98 = C02*t55;
    const real t102 = t78*t79;
    const real t104 = t79*t98;
    const real t106 = t78*t80;
    const real t107 = t80*t98;
    const real t108 = t78*t83;
    const real t109 = t83*t98;
    const real t114 = L1 + L2;
    const real t115 = L3 + t114;
    const real t116 = d1*t33;
    const real t118 = d2*t35;
    const real t120 = d1*t37;
    const real t123 = d2*t42;
    const real t128 = (W2*W2);
    const real t130 = t60 + t62;
    const real t131 = t114 + t130;
    const real t132 = -t131;
    const real t133 = (d1*d1)*t53*t58;
    const real t134 = t133 + t64;
    const real t135 = (d2*d2)*t55*t58;
    const real t136 = t135 + t66;
    const real t137 = (W3*W3);
    const real t138 = L1*L2 + t128;
    const real t139 = t137 + t138;
    const real t140 = t59*t74;
    const real t141 = t61*t90;
    const real t142 = t54*t63;
    const real t143 = t59*t78;
    const real t144 = t143*t83;
    const real t145 = t61*t98;
    const real t146 = t145*t83;
    const real t147 = t56*t65;
    const real t148 = -t114;
    const real t149 = L1*t137;
    const real t150 = -t138;
    const real t151 = t143*t80;
    const real t152 = t145*t80;
    const real t153 = (NHM_R(0.5))*t58*(t54 + t56);
    const real t156 = t138 + t64 + t66;
    const real t162 = 10/DmaxM;
    const real t163 = -sD;
    const real t165 = 10/DmaxS;
    const real t167 = -t5;
    const real t168 = -t9;
    const real t169 = -t16;
    const real t170 = -m2;
    const real t171 = -m1;
    const real t172 = -t33;
    const real t173 = -t35;
    const real t174 = -Fpre*(t43 + t44);
    const real t175 = -t72;
    const real t176 = -t83;
    const real t177 = t43*t84 + t44*t84;
    const real t178 = -t78;
    const real t179 = -t54;
    const real t180 = -t74;
    const real t181 = -t77;
    const real t182 = -phi1*t75;
    const real t183 = -t79;
    const real t184 = -t94;
    const real t185 = phi2*t94;
    const real t186 = -t90;
    const real t187 = -phi1;
    const real t188 = -phi2;
    const real t189 = -t98;
    const real t190 = -t118;
    const real t191 = -t116;
    const real t192 = d1*t48;
    const real t193 = -d2*t51;
    const real t194 = -L1;
    const real t195 = A1*t54;
    const real t196 = -A2*t56;
    const real t197 = -t143;
    const real t198 = -t133;
    const real t199 = -t140;
    const real t200 = -t135;
    const real t201 = -t141;
    const real t202 = -t142;
    const real t203 = -t147;
    const real t204 = -L3*t150 + t149;
    const real t205 = t102*t59;
    const real t206 = t104*t61;
    const real t207 = -L3*t148 + t139;
    const real t208 = t136 + t141;
    const real t209 = -(W4*W4);
    const real t210 = -t153;
    const real t211 = -t115 - t130;
    const real t212 = -L4;
    const real t213 = -L3*t131 + t132*(-t59 - t61) - t134 - t136 - t139;
    const real t214 = t134 + t140;
    const real t215 = -t151;
    const real t216 = -t152;
    const real t217 = -L3*t156 + t132*(-t63 - t65) - t142 - t147 - t149;
    const real t218 = -t144;
    const real t219 = -t146;
    const real t220 = phi2*t123;
    const real t221 = phi1*t120;
    const real t222 = -t107;
    const real t223 = -t104;
    const real t224 = -t56 - t90;
    const real t225 = -L5 - L6;
    const real t226 = -L7;
    const real t227 = -L5*L6 - t39;
    const real t228 = -(W7*W7);
    const real t229 = -t54 - t57;
    const real t230 = t54 + t74;
    const real t231 = -t106;
    const real t232 = -t77 - t96;
    const real t233 = -t108;
    const real t234 = -t109;
    const real t235 = -t68;
    const real t236 = -phi2*t42;
    const real t237 = -t42;
    const real t238 = phi1*t37;
    for (i = 0; i < 53; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t4;
    h->c[2] = t5;
    h->c[3] = t6;
    h->c[4] = t16;
    h->c[5] = t17;
    h->c[6] = t19;
    h->c[7] = t25;
    h->c[8] = t27;
    h->c[9] = t29;
    h->c[10] = t33;
    h->c[11] = t35;
    h->c[12] = t37;
    h->c[13] = t39;
    h->c[14] = t48;
    h->c[15] = t51;
    h->c[16] = t54;
    h->c[17] = t58;
    h->c[18] = t60;
    h->c[19] = t62;
    h->c[20] = t63;
    h->c[21] = t64;
    h->c[22] = t65;
    h->c[23] = t66;
    h->c[24] = t68;
    h->c[25] = t69;
    h->c[26] = t70;
    h->c[27] = t76;
    h->c[28] = t77;
    h->c[29] = t79;
    h->c[30] = t81;
    h->c[31] = t82;
    h->c[32] = t83;
    h->c[33] = t90;
    h->c[34] = t91;
    h->c[35] = t93;
    h->c[36] = t94;
    h->c[37] = t95;
    h->c[38] = t96;
    h->c[39] = t97;
    h->c[40] = t98;
    h->c[41] = t102;
    h->c[42] = t106;
    h->c[43] = t107;
    h->c[44] = t108;
    h->c[45] = t109;
    h->c[46] = t115;
    h->c[47] = t116;
    h->c[48] = t118;
    h->c[49] = t120;
    h->c[50] = t123;
    h->c[51] = t128;
    h->c[52] = t131;
    h->c[53] = t133;
    h->c[54] = t135;
    h->c[55] = t137;
    h->c[56] = t142;
    h->c[57] = t144;
    h->c[58] = t145;
    h->c[59] = t146;
    h->c[60] = t147;
    h->c[61] = t148;
    h->c[62] = t150;
    h->c[63] = t151;
    h->c[64] = t152;
    h->c[65] = t153;
    h->c[66] = t156;
    h->c[67] = t162;
    h->c[68] = t163;
    h->c[69] = t165;
    h->c[70] = t167;
    h->c[71] = t168;
    h->c[72] = t169;
    h->c[73] = t170;
    h->c[74] = t171;
    h->c[75] = t172;
    h->c[76] = t173;
    h->c[77] = t174;
    h->c[78] = t175;
    h->c[79] = t176;
    h->c[80] = t177;
    h->c[81] = t178;
    h->c[82] = t179;
    h->c[83] = t180;
    h->c[84] = t181;
    h->c[85] = t182;
    h->c[86] = t183;
    h->c[87] = t184;
    h->c[88] = t185;
    h->c[89] = t186;
    h->c[90] = t187;
    h->c[91] = t188;
    h->c[92] = t189;
    h->c[93] = t190;
    h->c[94] = t191;
    h->c[95] = t192;
    h->c[96] = t193;
    h->c[97] = t194;
    h->c[98] = t195;
    h->c[99] = t196;
    h->c[100] = t197;
    h->c[101] = t198;
    h->c[102] = t199;
    h->c[103] = t200;
    h->c[104] = t201;
    h->c[105] = t202;
    h->c[106] = t203;
    h->c[107] = t204;
    h->c[108] = t205;
    h->c[109] = t206;
    h->c[110] = t207;
    h->c[111] = t208;
    h->c[112] = t209;
    h->c[113] = t210;
    h->c[114] = t211;
    h->c[115] = t212;
    h->c[116] = t213;
    h->c[117] = t214;
    h->c[118] = t215;
    h->c[119] = t216;
    h->c[120] = t217;
    h->c[121] = t218;
    h->c[122] = t219;
    h->c[123] = t220;
    h->c[124] = t221;
    h->c[125] = t222;
    h->c[126] = t223;
    h->c[127] = t224;
    h->c[128] = t225;
    h->c[129] = t226;
    h->c[130] = t227;
    h->c[131] = t228;
    h->c[132] = t229;
    h->c[133] = t230;
    h->c[134] = t231;
    h->c[135] = t232;
    h->c[136] = t233;
    h->c[137] = t234;
    h->c[138] = t235;
    h->c[139] = t236;
    h->c[140] = t237;
    h->c[141] = t238;
    return NHM_OK;
}

int nhm_ctrl_eval(
    const nhm_ctrl_hoisted *h,
    const real z[10], const real r[5], const real dhat[4],
    real u[2], real dhat_dot[4], real e[7])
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
    const real r_d0 = r[0]; /* [m] */
    const real r_d1 = r[1]; /* [m/s^1] */
    const real r_d2 = r[2]; /* [m/s^2] */
    const real r_d3 = r[3]; /* [m/s^3] */
    const real r_d4 = r[4]; /* [m/s^4] */
    const real FhatM = dhat[0]; /* [N] */
    const real DhatM = dhat[1]; /* [m/s^4] */
    const real FhatS = dhat[2]; /* [N] */
    const real DhatS = dhat[3]; /* [m/s^3] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    /* the checks of nhm_ctrl but those of p (done by nhm_ctrl_hoist), in its order */
    const real nhm_in = (((((x + v) + y1) + (v1 + y2)) + (((v2 + p3) + p4) + (p1 + p2))) + ((((r_d0 + r_d1) + r_d2)
        + (r_d3 + r_d4)) + ((FhatM + DhatM) + (FhatS + DhatS))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4),
        nhm_max2(p1, p2))))))) {
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 5) ||
            !nhm_all_finite(dhat, 4)) {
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
    const real t1 = NHM_SQRT(p3);
    const real t167 = h->c[70];
    const real t6 = h->c[3];
    const real t7 = 1/(t167*y1 + t6);
    const real t4 = h->c[1];
    const real t8 = t4*t7;
    const real t168 = h->c[71];
    const real t10 = NHM_SQRT(-p1 + t168);
    const real t5 = h->c[2];
    const real t11 = 1/(t5*y1 + t6);
    const real t12 = t11*t4;
    const real t13 = t1*t8 + t10*t12;
    const real t14 = 1/t13;
    const real t15 = NHM_SQRT(p4);
    const real t16 = h->c[4];
    const real t17 = h->c[5];
    const real t18 = 1/(t16*y2 + t17);
    const real t19 = h->c[6];
    const real t20 = t18*t19;
    const real t21 = NHM_SQRT(-p2 + t168);
    const real t169 = h->c[72];
    const real t22 = 1/(t169*y2 + t17);
    const real t23 = t19*t22;
    const real t24 = t15*t20 + t21*t23;
    const real m2 = h->p[6]; /* [kg] */
    const real t25 = h->c[7];
    const real t26 = 1/(m2*y2 + t25);
    const real t170 = h->c[73];
    const real t28 = 1/(t170*y2 + t25);
    const real t171 = h->c[74];
    const real t29 = h->c[9];
    const real t30 = 1/(t171*y1 + t29);
    const real m1 = h->p[5]; /* [kg] */
    const real t31 = 1/(m1*y1 + t29);
    const real t27 = h->c[8];
    const real t32 = t14*(t1*t27*t30 + t10*t27*t31);
    const real t33 = h->c[10];
    const real t34 = p1*t33;
    const real t35 = h->c[11];
    const real t36 = p2*t35;
    const real t38 = v1 - v2;
    const real t172 = h->c[75];
    const real t40 = p3*t172;
    const real t173 = h->c[76];
    const real t41 = p4*t173;
    const real t174 = h->c[77];
    const real t45 = t174 + y1 - y2;
    const real L5 = h->p[36]; /* [1/s] */
    const real t46 = L5*t45 + t38;
    const real t47 = nhm_ssqrt(p1 - p3);
    const real t48 = h->c[14];
    const real t49 = t47*t48;
    const real t50 = nhm_ssqrt(p2 - p4);
    const real t51 = h->c[15];
    const real t52 = t50*t51;
    const real d1 = h->p[3]; /* [N s/m] */
    const real d2 = h->p[4]; /* [N s/m] */
    const real k1 = h->p[1]; /* [N/m] */
    const real k2 = h->p[2]; /* [N/m] */
    const real t58 = h->c[17];
    const real t60 = h->c[18];
    const real t62 = h->c[19];
    const real t64 = h->c[21];
    const real t66 = h->c[23];
    const real t67 = t58*(d1*v1 + d2*v2 + k1*y1 + k2*y2) + t60*v + t62*v + t64*x + t66*x;
    const real gFS = h->p[44]; /* [N/m] */
    const real t70 = h->c[26];
    const real t71 = FhatS*t70 + gFS*t46;
    const real Fmax = h->p[46]; /* [N] */
    const real t175 = h->c[78];
    const real t69 = h->c[25];
    const real t73 = nhm_fmax(0, t71)*nhm_fmin(1, nhm_fmax(0, t69*(-FhatS + t175))) + nhm_fmin(0, t71)*nhm_fmin(1, nhm_fmax(0, t69*(FhatS + Fmax)));
    const real t176 = h->c[79];
    const real t177 = h->c[80];
    const real t83 = h->c[32];
    const real t85 = t176*y1 + t177 + t83*y2;
    const real t79 = h->c[29];
    const real t81 = h->c[30];
    const real t82 = h->c[31];
    const nhm_tanh_sech2_pair t86 = nhm_tanh_sech2(r_d0*t81 + r_d1*t79 + t82*x + t85);
    const real t87 = t86.t;
    const real t178 = h->c[81];
    const real t179 = h->c[82];
    const real t180 = h->c[83];
    const real t181 = h->c[84];
    const real t54 = h->c[16];
    const real t77 = h->c[28];
    const real t88 = t178*t87 + t179*v1 + t180*v1 + t181*y1 + t54*v + t77*x;
    const real t182 = h->c[85];
    const real t76 = h->c[27];
    const real t89 = p1*t76 + p3*t182 + t88;
    const real t183 = h->c[86];
    const nhm_tanh_sech2_pair t99 = nhm_tanh_sech2(r_d0*t82 + r_d1*t183 + t81*x + t85);
    const real t100 = t99.t;
    const real t184 = h->c[87];
    const real t185 = h->c[88];
    const real t186 = h->c[89];
    const real t91 = h->c[34];
    const real t93 = h->c[35];
    const real t95 = h->c[37];
    const real t97 = h->c[39];
    const real t98 = h->c[40];
    const real t101 = p2*t184 + p4*t185 + t100*t98 + t186*v2 + t91*v + t93*x + t95*v2 + t97*y2;
    const real t103 = t86.s;
    const real t105 = t99.s;
    const real t187 = h->c[90];
    const real t110 = p1 + p3*t187;
    const real t188 = h->c[91];
    const real t111 = p2 + p4*t188;
    const real t189 = h->c[92];
    const real t90 = h->c[33];
    const real t94 = h->c[36];
    const real t112 = t100*t189 + t110*t76 + t111*t94 + t88 + t90*v2 + t91*v2 + t93*y2 + t95*v + t97*x;
    const real L6 = h->p[37]; /* [1/s] */
    const real t39 = h->c[13];
    const real t68 = h->c[24];
    const real t113 = FhatS*t68 + L5*t38 + L6*t46 + t112 + t39*t45;
    const real t116 = h->c[47];
    const real t117 = p1*t116;
    const real t118 = h->c[48];
    const real t119 = p4*t118;
    const real t190 = h->c[93];
    const real t121 = p2*t190;
    const real t191 = h->c[94];
    const real t122 = p3*t191;
    const real t192 = h->c[95];
    const real t124 = t192*t47;
    const real t193 = h->c[96];
    const real t125 = t193*t50;
    const real t126 = -r_d0 + x;
    const real L1 = h->p[29]; /* [1/s] */
    const real t127 = L1*t126 - r_d1 + v;
    const real L2 = h->p[30]; /* [1/s] */
    const real t128 = h->c[51];
    const real t194 = h->c[97];
    const real t129 = L1*v + L2*t127 + r_d1*t194 - r_d2 + t126*t128 + t67;
    const real gFM = h->p[43]; /* [N s/m] */
    const real t154 = FhatM*t70 + gFM*t129;
    const real t155 = nhm_fmax(0, t154)*nhm_fmin(1, nhm_fmax(0, t69*(-FhatM + t175))) + nhm_fmin(0, t154)*nhm_fmin(1, nhm_fmax(0, t69*(FhatM + Fmax)));
    const real t133 = h->c[53];
    const real t135 = h->c[54];
    const real t142 = h->c[56];
    const real t145 = h->c[58];
    const real t147 = h->c[60];
    const real t195 = h->c[98];
    const real t196 = h->c[99];
    const real t197 = h->c[100];
    const real t198 = h->c[101];
    const real t199 = h->c[102];
    const real t200 = h->c[103];
    const real t201 = h->c[104];
    const real t202 = h->c[105];
    const real t203 = h->c[106];
    const real t63 = h->c[20];
    const real t65 = h->c[22];
    const real t157 = t100*t145 + t133*v + t135*v + t142*x + t147*x + t197*t87 + t198*v1 + t199*v1 + t200*v2 + t201*v2 + t202*y1 + t203*y2 + t58*(t110*t195 + t111*t196) + t63*v1 + t65*v2;
    const real L3 = h->p[31]; /* [1/s] */
    const real t131 = h->c[52];
    const real t137 = h->c[55];
    const real t148 = h->c[61];
    const real t150 = h->c[62];
    const real t153 = h->c[65];
    const real t156 = h->c[66];
    const real t158 = FhatM*t153 + L3*t129 + r_d1*t150 + r_d2*t148 - r_d3 + t127*t137 + t131*t67 + t156*v + t157;
    const real t115 = h->c[46];
    const real t120 = h->c[49];
    const real t123 = h->c[50];
    const real t144 = h->c[57];
    const real t146 = h->c[59];
    const real t151 = h->c[63];
    const real t152 = h->c[64];
    const real t204 = h->c[107];
    const real t205 = h->c[108];
    const real t206 = h->c[109];
    const real t207 = h->c[110];
    const real t208 = h->c[111];
    const real t209 = h->c[112];
    const real t210 = h->c[113];
    const real t211 = h->c[114];
    const real t212 = h->c[115];
    const real t213 = h->c[116];
    const real t214 = h->c[117];
    const real t215 = h->c[118];
    const real t216 = h->c[119];
    const real t217 = h->c[120];
    const real t218 = h->c[121];
    const real t219 = h->c[122];
    const real t220 = h->c[123];
    const real t221 = h->c[124];
    const real t159 = -DhatM + r_d1*(t103*t151 + t105*t152 + t204) + r_d2*(t103*t205 + t105*t206 + t207) + r_d3*t115 + r_d4 + t101*t208 + t11*t117 + t11*t120*v1 + t11*t122 + t11*t124 + t117*t7 + t119*t18 + t119*t22 + t121*t18 + t121*t22 + t122*t7 + t123*t22*v2 + t124*t7 + t125*t18 + t125*t22 + t129*t209 + t155*t210 + t157*t211 + t158*t212 + t18*t220*v2 + t213*t67 + t214*t89 + t221*t7*v1 + v*(t103*t215 + t105*t216 + t217) + v1*(t103*t218 + t105*t146 + t142) + v2*(t103*t144 + t105*t219 + t147);
    const real t102 = h->c[41];
    const real t106 = h->c[42];
    const real t107 = h->c[43];
    const real t108 = h->c[44];
    const real t109 = h->c[45];
    const real t222 = h->c[125];
    const real t223 = h->c[126];
    const real t224 = h->c[127];
    const real t225 = h->c[128];
    const real t226 = h->c[129];
    const real t227 = h->c[130];
    const real t228 = h->c[131];
    const real t229 = h->c[132];
    const real t230 = h->c[133];
    const real t231 = h->c[134];
    const real t232 = h->c[135];
    const real t233 = h->c[136];
    const real t234 = h->c[137];
    const real t235 = h->c[138];
    const real t236 = h->c[139];
    const real t237 = h->c[140];
    const real t238 = h->c[141];
    const real t37 = h->c[12];
    const real t96 = h->c[38];
    const real t160 = (-DhatS + r_d1*(t103*t106 + t105*t222) + r_d2*(t102*t103 + t105*t223) + t101*t224 + t112*t225 + t113*t226 - t159*t32 + t227*t38 + t228*t46 + t229*t67 + t230*t89 + t235*t73 + t236*t26*v2 + t237*t28*v2 + t238*t30*v1 + t26*t36 + t26*t41 + t26*t52 + t28*t36 + t28*t41 + t28*t52 + t30*t34 + t30*t40 + t30*t49 + t31*t34 + t31*t37*v1 + t31*t40 + t31*t49 + v*(t103*t231 + t105*t107 + t232) + v1*(t103*t233 + t105*t234 + t77) + v2*(t103*t108 + t105*t109 + t96))/(t15*t26*t27 + t21*t27*t28 - t24*t32);
    const real t161 = t14*(t159 - t160*t24);
    const real gDM = h->p[48]; /* [1/s^2] */
    const real t163 = h->c[68];
    const real t164 = DhatM*t163 + gDM*t158;
    const real gDS = h->p[49]; /* [1/s^2] */
    const real t166 = DhatS*t163 + gDS*t113;

    /* u: spool positions */
    const real t0 = h->c[0];
    const real xv_max = h->p[24]; /* [m] */
    const real u1 = nhm_fmax(t0, nhm_fmin(xv_max, t13*nhm_fmin(0, t161)/(NHM_SQRT(p1)*t12 + t8*NHM_SQRT(-p3 + t168)) + nhm_fmax(0, t161)));
    const real u2 = nhm_fmax(t0, nhm_fmin(xv_max, t24*nhm_fmin(0, t160)/(NHM_SQRT(p2)*t23 + t20*NHM_SQRT(-p4 + t168)) + nhm_fmax(0, t160)));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dFhatM = t155;
    const real DmaxM = h->p[51]; /* [m/s^4] */
    const real t162 = h->c[67];
    const real dDhatM = nhm_fmax(0, t164)*nhm_fmin(1, nhm_fmax(0, t162*(-DhatM + DmaxM))) + nhm_fmin(0, t164)*nhm_fmin(1, nhm_fmax(0, t162*(DhatM + DmaxM)));
    const real dFhatS = t73;
    const real DmaxS = h->p[52]; /* [m/s^3] */
    const real t165 = h->c[69];
    const real dDhatS = nhm_fmax(0, t166)*nhm_fmin(1, nhm_fmax(0, t165*(-DhatS + DmaxS))) + nhm_fmin(0, t166)*nhm_fmin(1, nhm_fmax(0, t165*(DhatS + DmaxS)));

    /* e: tracking and virtual-control errors */
    const real e1 = t126;
    const real e2 = t127;
    const real e3 = t129;
    const real e4 = t158;
    const real e5 = t45;
    const real e6 = t46;
    const real e7 = t113;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((u1 + u2) + (dFhatM + dDhatM)) + ((dFhatS + dDhatS) + e1)) + (((e2 + e3) + e4) + ((e5 +
        e6) + e7)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(u1) ||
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
        !isfinite(e7))) {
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
