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
/* nhm_virtual: Virtual controls of our design and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 1883 operations (sympy count_ops) before cse, 406 after, 276 of them
 * per call of nhm_virtual_eval (the rest, of parameters only, in nhm_virtual_hoist).
 * Parameter-only factors grouped before cse: no (332 operations per call
 * grouped, 276 not; the form with fewer is emitted, a tie ungrouped). */

#include "nhm_virtual.h"


int nhm_virtual(
    const real z[10], const real r[5], const real dhat[4], const real p[53],
    real xd[10])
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
    const real FhatS = dhat[2]; /* [N] */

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
    const real ps = p[21]; /* [Pa] */
    const real D1 = p[22]; /* [N s/m] */
    const real D2 = p[23]; /* [N s/m] */
    const real C01 = p[25]; /* [N] */
    const real C02 = p[26]; /* [N] */
    const real L1 = p[29]; /* [1/s] */
    const real L2 = p[30]; /* [1/s] */
    const real L3 = p[31]; /* [1/s] */
    const real W2 = p[33]; /* [rad/s] */
    const real W3 = p[34]; /* [rad/s] */
    const real L5 = p[36]; /* [1/s] */
    const real L6 = p[37]; /* [1/s] */
    const real W6 = p[39]; /* [rad/s] */
    const real Fpre = p[41]; /* [N] */
    const real eps_f = p[42]; /* [m/s] */
    const real gFM = p[43]; /* [N s/m] */
    const real gFS = p[44]; /* [N/m] */
    const real sF = p[45]; /* [1/s] */
    const real Fmax = p[46]; /* [N] */
    const real Flay = p[47]; /* [N] */

    /* Checks, fast path, without a branch per element: the sum of every input element is
     * finite unless one is NaN or +-Inf (or the sum overflows: a false alarm), and every
     * parameter rule and domain bound is a difference whose sign decides it exactly, so
     * the minimum of the strict ones must be > 0 and that of the others >= 0. Passing it
     * implies passing every check below; failing it, the checks below run one by one, in
     * order, and return the status of the first that fails. */
    const real nhm_in = (((((((x + v) + y1) + (v1 + y2)) + ((v2 + p3) + (p4 + p1))) + ((((p2 + r_d0) + r_d1) + (r_d2
        + r_d3)) + ((r_d4 + FhatM) + (dhat[1] + FhatS)))) + (((((dhat[3] + m) + k1) + (k2 + d1)) +
        ((d2 + m1) + (m2 + A1))) + ((((A2 + phi1) + phi2) + (y01 + y02)) + ((p[13] + p[14]) + (p[15]
        + p[16]))))) + ((((((p[17] + p[18]) + p[19]) + (p[20] + ps)) + ((D1 + D2) + (p[24] + C01)))
        + ((((C02 + p[27]) + p[28]) + (L1 + L2)) + ((L3 + p[32]) + (W2 + W3)))) + (((((p[35] + L5) +
        L6) + (p[38] + W6)) + ((p[40] + Fpre) + (eps_f + gFM))) + ((((gFS + sF) + Fmax) + (Flay +
        p[48])) + ((p[49] + p[50]) + (p[51] + p[52]))))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(nhm_min2(d1,
        d2), m1)), nhm_min2(nhm_min2(nhm_min2(m2, A1), A2), nhm_min2(phi1, phi2))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y01, y02), p[13]), nhm_min2(p[14], p[15])),
        nhm_min2(nhm_min2(nhm_min2(p[16], p[17]), p[18]), nhm_min2(p[19], p[20])))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, p[24]), L1), nhm_min2(nhm_min2(L2, L3),
        p[32])), nhm_min2(nhm_min2(nhm_min2(W2, W3), p[35]), nhm_min2(L5, L6))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(p[38], W6), p[40]), nhm_min2(eps_f, Fmax)),
        nhm_min2(nhm_min2(nhm_min2(Flay, p[51]), p[52]), nhm_min2(y01 - NHM_FABS(y1), y02 -
        NHM_FABS(y2)))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(D1, D2)),
        nhm_min2(nhm_min2(C01, C02), nhm_min2(p[27], p[28]))), nhm_min2(nhm_min2(nhm_min2(gFM, gFS),
        nhm_min2(sF, p[48])), nhm_min2(nhm_min2(p[49], p[50]), nhm_min2(nhm_min2(nhm_min2(p3, p4),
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
            !(0 < p[13]) || /* rho > 0 */
            !(0 < p[14]) || /* beta > 0 */
            !(0 < p[15]) || /* Cd > 0 */
            !(0 < p[16]) || /* w > 0 */
            !(0 < p[17]) || /* Cd1 > 0 */
            !(0 < p[18]) || /* Ad1 > 0 */
            !(0 < p[19]) || /* Cd2 > 0 */
            !(0 < p[20]) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 < p[24]) || /* xv_max > 0 */
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= C02) || /* C02 >= 0 */
            !(0 <= p[27]) || /* c01 >= 0 */
            !(0 <= p[28]) || /* c02 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < p[32]) || /* L4 > 0 */
            !(0 < W2) || /* W2 > 0 */
            !(0 < W3) || /* W3 > 0 */
            !(0 < p[35]) || /* W4 > 0 */
            !(0 < L5) || /* L5 > 0 */
            !(0 < L6) || /* L6 > 0 */
            !(0 < p[38]) || /* L7 > 0 */
            !(0 < W6) || /* W6 > 0 */
            !(0 < p[40]) || /* W7 > 0 */
            !(0 < eps_f) || /* eps_f > 0 */
            !(0 <= gFM) || /* gFM >= 0 */
            !(0 <= gFS) || /* gFS >= 0 */
            !(0 <= sF) || /* sF >= 0 */
            !(0 < Fmax) || /* Fmax > 0 */
            !(0 < Flay) || /* Flay > 0 */
            !(0 <= p[48]) || /* gDM >= 0 */
            !(0 <= p[49]) || /* gDS >= 0 */
            !(0 <= p[50]) || /* sD >= 0 */
            !(0 < p[51]) || /* DmaxM > 0 */
            !(0 < p[52])) { /* DmaxS > 0 */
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

    /* of parameters only (nhm_virtual_hoist computes these once) */
    const real t3 = 1/m;
    const real t4 = d1*t3;
    const real t5 = d2*t3;
    const real t6 = k1*t3;
    const real t8 = k2*t3;
    const real t12 = (W2*W2);
    const real t14 = L1 + L2;
    const real t15 = L1*L2 + t12;
    const real t16 = -t6;
    const real t17 = -t8;
    const real t18 = t15 + t16 + t17;
    const real t19 = -t4 - t5;
    const real t20 = t14 + t19;
    const real t21 = -t20;
    const real t30 = (W3*W3);
    const real t33 = 1/m1;
    const real t34 = d1*t33;
    const real t35 = 1/m2;
    const real t36 = d2*t35;
    const real t37 = (NHM_R(0.5))*t3*(t34 + t36);
    const real t38 = (d1*d1)*t3*t33;
    const real t40 = (d2*d2)*t3*t35;
    const real t44 = 1/eps_f;
    const real t46 = L1*t44;
    const real t49 = L5*t44;
    const real t50 = (NHM_R(0.5))*t49;
    const real t51 = 1/k1;
    const real t52 = Fpre*t50;
    const real t53 = 1/k2;
    const real t56 = C01*t33;
    const real t59 = D1*t33;
    const real t62 = D2*t35;
    const real t65 = t34*t6;
    const real t67 = t36*t8;
    const real t70 = C02*t35;
    const real t75 = L3 + t14;
    const real t76 = t16 + t38;
    const real t80 = k1*t33;
    const real t83 = A1*t33;
    const real t85 = t17 + t40;
    const real t86 = A2*t35;
    const real t87 = k2*t35;
    const real t90 = t15 + t30;
    const real t92 = (NHM_R(0.5))*t33;
    const real t96 = (NHM_R(0.5))*t35;
    const real t106 = 1/Flay;
    const real t108 = -Fmax;
    const real t115 = t92 + t96;
    const real t117 = (W6*W6);
    const real t122 = -t87;
    const real t123 = -L1;
    const real t124 = -L2;
    const real t125 = -t12;
    const real t126 = -t3;
    const real t127 = -t18;
    const real t128 = t51*t52 + t52*t53;
    const real t129 = -t50;
    const real t130 = -t83;
    const real t131 = A1*t33;
    const real t132 = -t36;
    const real t133 = -t87;
    const real t134 = -t86;
    const real t135 = A2*phi2*t35;
    const real t136 = C01*t49*t92;
    const real t137 = C02*t49*t96;
    const real t138 = L1*t30;
    const real t139 = -sF;
    const real t140 = -phi2;
    const real t141 = -Fpre*(t51 + t53);
    const real t142 = -t37;
    const real t143 = -L3;
    const real t144 = -t30;
    const real t145 = L3*t15;
    const real t146 = L3*t14 + t90;
    const real t147 = -L3*t20 + t21*(-t4 - t5) - t76 - t85 - t90;
    const real t148 = t4*t59 + t76;
    const real t149 = t5*t62 + t85;
    const real t150 = -L3*t18 + t21*(-t6 - t8) - t65 - t67;
    const real t151 = -t19 - t75;
    const real t152 = A1*t34;
    const real t153 = -A2*t36;
    const real t154 = -t108;
    const real t155 = -t115;
    const real t156 = -L6;
    const real t157 = -t117;
    const real t158 = -L5*L6 - t117;
    const real t159 = -t34 + t36;
    const real t160 = t34 + t59;
    const real t161 = -t36 - t62;
    const real t162 = -t122 - t80;
    const real t163 = -L5 - L6;

    /* common subexpressions */
    const real t0 = -r_d0 + x;
    const real t1 = L1*t0 - r_d1;
    const real t2 = L1*r_d1 + r_d2 + t123*v;
    const real t7 = t6*x;
    const real t9 = t8*x;
    const real t10 = t4*v + t5*v + t7 + t9;
    const real t11 = t1 + v;
    const real t13 = t0*t125 + t11*t124 + t2;
    const real t22 = d1*v1;
    const real t23 = d2*v2;
    const real t24 = k1*y1;
    const real t25 = k2*y2;
    const real t26 = t10 + t126*(t22 + t23 + t24 + t25);
    const real t27 = -t26;
    const real t28 = r_d1*t15 + r_d2*t14 + r_d3 + t127*v + t21*t27;
    const real t29 = -t13 - t26;
    const real t31 = t6*v1;
    const real t32 = t8*v2;
    const real t39 = t38*v1;
    const real t41 = t40*v2;
    const real t42 = t38*v;
    const real t43 = t40*v;
    const real t45 = r_d1*t44;
    const real t47 = r_d0*t46;
    const real t48 = t46*x;
    const real t54 = t128 + t129*y1 + t50*y2;
    const nhm_tanh_sech2_pair t55 = nhm_tanh_sech2(t45 + t47 - t48 + t54);
    const real t57 = t56*t55.t;
    const real t58 = t4*t57;
    const real t60 = t59*v1;
    const real t61 = t4*t60;
    const real t63 = t62*v2;
    const real t64 = t5*t63;
    const real t66 = t65*y1;
    const real t68 = t67*y2;
    const nhm_tanh_sech2_pair t69 = nhm_tanh_sech2(-t45 - t47 + t48 + t54);
    const real t71 = t70*t69.t;
    const real t72 = t5*t71;
    const real t73 = t34*t7;
    const real t74 = t36*t9;
    const real t77 = t22*t33;
    const real t78 = t24*t33;
    const real t79 = t34*v;
    const real t81 = t80*x;
    const real t82 = p3*phi1;
    const real t84 = p1*t131 + t130*t82 - t57 - t60 - t77 - t78 + t79 + t81;
    const real t88 = t132*v + t133*x + t23*t35 + t25*t35 + t63 - t71;
    const real t89 = p2*t134 + p4*t135 - t88;
    const real t91 = t55.s;
    const real t93 = t136*t91;
    const real t94 = t4*t93;
    const real t95 = t69.s;
    const real t97 = t137*t95;
    const real t98 = t5*t97;
    const real t99 = t56*t91;
    const real t100 = t44*t99;
    const real t101 = t70*t95;
    const real t102 = t101*t44;
    const real t103 = t46*t99;
    const real t104 = t101*t46;
    const real t105 = t103*t4 + t104*t5 + t138;
    const real t107 = FhatM*t139 + gFM*t29;
    const real t109 = p1 - t82;
    const real t110 = p2 + p4*t140;
    const real t111 = t141 + y1 - y2;
    const real t112 = L5*t111;
    const real t113 = v1 - v2;
    const real t114 = L5*t113;
    const real t116 = t112 + t113;
    const real t118 = -t57 - t60 - t77 - t78 + t79 + t81 + t88;
    const real t119 = FhatS*t139 + gFS*t116;
    const real t120 = t103 - t104;
    const real t121 = t93 + t97;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real vd = -t1;
    const real vd_dot = t2;
    const real zetad = t10 + t13;
    const real zetad_dot = t28;
    const real F_Dd = FhatM*t142 + t11*t144 + t143*t29 + t28 - t31 - t32 + t39 + t41 - t42 - t43 + t58 + t61 + t64 + t66 + t68 - t72 - t73 - t74;
    const real F_Dd_dot = r_d1*(t105 + t145) + r_d2*(t100*t4 + t102*t5 + t146) + r_d3*t75 + r_d4 + t142*(nhm_fmax(0, t107)*nhm_fmin(1, nhm_fmax(0, t106*(-FhatM + t154))) + nhm_fmin(0, t107)*nhm_fmin(1, nhm_fmax(0, t106*(FhatM + Fmax)))) + t147*t27 + t148*t84 + t149*t89 + t151*(t3*(t109*t152 + t110*t153) + t31 + t32 - t39 - t41 + t42 + t43 - t58 - t61 - t64 - t66 - t68 + t72 + t73 + t74) + v*(-t105 + t150) + v1*(t65 - t94 + t98) + v2*(t67 + t94 - t98);
    const real sigma_dotd = -t112;
    const real sigma_dotd_dot = -t114;
    const real F_Sd = FhatS*t155 + t111*t157 - t114 + t116*t156 - t118;
    const real F_Sd_dot = r_d1*t120 + r_d2*(t100 - t102) + t113*t158 + t155*(nhm_fmax(0, t119)*nhm_fmin(1, nhm_fmax(0, t106*(-FhatS + t154))) + nhm_fmin(0, t119)*nhm_fmin(1, nhm_fmax(0, t106*(FhatS + Fmax)))) + t159*t27 + t160*t84 + t161*t89 + t163*(t109*t83 + t110*t86 + t118) + v*(-t120 + t162) + v1*(-t121 + t80) + v2*(t121 + t122);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((vd + vd_dot) + zetad) + (zetad_dot + F_Dd)) + (((F_Dd_dot + sigma_dotd) +
        sigma_dotd_dot) + (F_Sd + F_Sd_dot)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(vd) ||
        !isfinite(vd_dot) ||
        !isfinite(zetad) ||
        !isfinite(zetad_dot) ||
        !isfinite(F_Dd) ||
        !isfinite(F_Dd_dot) ||
        !isfinite(sigma_dotd) ||
        !isfinite(sigma_dotd_dot) ||
        !isfinite(F_Sd) ||
        !isfinite(F_Sd_dot))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xd[0] = vd;
    xd[1] = vd_dot;
    xd[2] = zetad;
    xd[3] = zetad_dot;
    xd[4] = F_Dd;
    xd[5] = F_Dd_dot;
    xd[6] = sigma_dotd;
    xd[7] = sigma_dotd_dot;
    xd[8] = F_Sd;
    xd[9] = F_Sd_dot;
    return NHM_OK;
}

int nhm_virtual_hoist(nhm_virtual_hoisted *h, const real p[53])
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
    const real ps = p[21]; /* [Pa] */
    const real D1 = p[22]; /* [N s/m] */
    const real D2 = p[23]; /* [N s/m] */
    const real C01 = p[25]; /* [N] */
    const real C02 = p[26]; /* [N] */
    const real L1 = p[29]; /* [1/s] */
    const real L2 = p[30]; /* [1/s] */
    const real L3 = p[31]; /* [1/s] */
    const real W2 = p[33]; /* [rad/s] */
    const real W3 = p[34]; /* [rad/s] */
    const real L5 = p[36]; /* [1/s] */
    const real L6 = p[37]; /* [1/s] */
    const real W6 = p[39]; /* [rad/s] */
    const real Fpre = p[41]; /* [N] */
    const real eps_f = p[42]; /* [m/s] */
    const real gFM = p[43]; /* [N s/m] */
    const real gFS = p[44]; /* [N/m] */
    const real sF = p[45]; /* [1/s] */
    const real Fmax = p[46]; /* [N] */
    const real Flay = p[47]; /* [N] */
    int i;
    /* the checks of nhm_virtual on p, in its order: fast path, then one by one */
    const real nhm_in = ((((((m + k1) + (k2 + d1)) + ((d2 + m1) + m2)) + (((A1 + A2) + (phi1 + phi2)) + ((y01 + y02)
        + p[13]))) + ((((p[14] + p[15]) + (p[16] + p[17])) + ((p[18] + p[19]) + p[20])) + (((ps +
        D1) + D2) + ((p[24] + C01) + C02)))) + (((((p[27] + p[28]) + (L1 + L2)) + ((L3 + p[32]) +
        W2)) + (((W3 + p[35]) + L5) + ((L6 + p[38]) + W6))) + ((((p[40] + Fpre) + (eps_f + gFM)) +
        ((gFS + sF) + Fmax)) + (((Flay + p[48]) + p[49]) + ((p[50] + p[51]) + p[52])))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(d1, d2)),
        nhm_min2(nhm_min2(nhm_min2(m1, m2), A1), nhm_min2(A2, phi1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(phi2, y01), y02), nhm_min2(p[13], p[14])),
        nhm_min2(nhm_min2(nhm_min2(p[15], p[16]), p[17]), nhm_min2(p[18], p[19])))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(p[20], ps), p[24]), nhm_min2(L1, L2)),
        nhm_min2(nhm_min2(nhm_min2(L3, p[32]), W2), nhm_min2(W3, p[35]))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(L5, L6), p[38]), nhm_min2(W6, p[40])),
        nhm_min2(nhm_min2(nhm_min2(eps_f, Fmax), Flay), nhm_min2(p[51], p[52]))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), nhm_min2(D1, D2)),
        nhm_min2(nhm_min2(C01, C02), p[27])), nhm_min2(nhm_min2(nhm_min2(p[28], gFM), nhm_min2(gFS,
        sF)), nhm_min2(nhm_min2(p[48], p[49]), p[50]))))))) {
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
            !(0 < p[13]) || /* rho > 0 */
            !(0 < p[14]) || /* beta > 0 */
            !(0 < p[15]) || /* Cd > 0 */
            !(0 < p[16]) || /* w > 0 */
            !(0 < p[17]) || /* Cd1 > 0 */
            !(0 < p[18]) || /* Ad1 > 0 */
            !(0 < p[19]) || /* Cd2 > 0 */
            !(0 < p[20]) || /* Ad2 > 0 */
            !(0 < ps) || /* ps > 0 */
            !(0 <= D1) || /* D1 >= 0 */
            !(0 <= D2) || /* D2 >= 0 */
            !(0 < p[24]) || /* xv_max > 0 */
            !(0 <= C01) || /* C01 >= 0 */
            !(0 <= C02) || /* C02 >= 0 */
            !(0 <= p[27]) || /* c01 >= 0 */
            !(0 <= p[28]) || /* c02 >= 0 */
            !(0 < L1) || /* L1 > 0 */
            !(0 < L2) || /* L2 > 0 */
            !(0 < L3) || /* L3 > 0 */
            !(0 < p[32]) || /* L4 > 0 */
            !(0 < W2) || /* W2 > 0 */
            !(0 < W3) || /* W3 > 0 */
            !(0 < p[35]) || /* W4 > 0 */
            !(0 < L5) || /* L5 > 0 */
            !(0 < L6) || /* L6 > 0 */
            !(0 < p[38]) || /* L7 > 0 */
            !(0 < W6) || /* W6 > 0 */
            !(0 < p[40]) || /* W7 > 0 */
            !(0 < eps_f) || /* eps_f > 0 */
            !(0 <= gFM) || /* gFM >= 0 */
            !(0 <= gFS) || /* gFS >= 0 */
            !(0 <= sF) || /* sF >= 0 */
            !(0 < Fmax) || /* Fmax > 0 */
            !(0 < Flay) || /* Flay > 0 */
            !(0 <= p[48]) || /* gDM >= 0 */
            !(0 <= p[49]) || /* gDS >= 0 */
            !(0 <= p[50]) || /* sD >= 0 */
            !(0 < p[51]) || /* DmaxM > 0 */
            !(0 < p[52])) { /* DmaxS > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t3 = 1/m;
    const real t4 = d1*t3;
    const real t5 = d2*t3;
    const real t6 = k1*t3;
    const real t8 = k2*t3;
    const real t12 = (W2*W2);
    const real t14 = L1 + L2;
    const real t15 = L1*L2 + t12;
    const real t16 = -t6;
    const real t17 = -t8;
    const real t18 = t15 + t16 + t17;
    const real t19 = -t4 - t5;
    const real t20 = t14 + t19;
    const real t21 = -t20;
    const real t30 = (W3*W3);
    const real t33 = 1/m1;
    const real t34 = d1*t33;
    const real t35 = 1/m2;
    const real t36 = d2*t35;
    const real t37 = (NHM_R(0.5))*t3*(t34 + t36);
    const real t38 = (d1*d1)*t3*t33;
    const real t40 = (d2*d2)*t3*t35;
    const real t44 = 1/eps_f;
    const real t46 = L1*t44;
    const real t49 = L5*t44;
    const real t50 = (NHM_R(0.5))*t49;
    const real t51 = 1/k1;
    const real t52 = Fpre*t50;
    const real t53 = 1/k2;
    const real t56 = C01*t33;
    const real t59 = D1*t33;
    const real t62 = D2*t35;
    const real t65 = t34*t6;
    const real t67 = t36*t8;
    const real t70 = C02*t35;
    const real t75 = L3 + t14;
    const real t76 = t16 + t38;
    const real t80 = k1*t33;
    const real t83 = A1*t33;
    const real t85 = t17 + t40;
    const real t86 = A2*t35;
    const real t87 = k2*t35;
    const real t90 = t15 + t30;
    const real t92 = (NHM_R(0.5))*t33;
    const real t96 = (NHM_R(0.5))*t35;
    const real t106 = 1/Flay;
    const real t108 = -Fmax;
    const real t115 = t92 + t96;
    const real t117 = (W6*W6);
    const real t122 = -t87;
    const real t123 = -L1;
    const real t124 = -L2;
    const real t125 = -t12;
    const real t126 = -t3;
    const real t127 = -t18;
    const real t128 = t51*t52 + t52*t53;
    const real t129 = -t50;
    const real t130 = -t83;
    const real t131 = A1*t33;
    const real t132 = -t36;
    const real t133 = -t87;
    const real t134 = -t86;
    const real t135 = A2*phi2*t35;
    const real t136 = C01*t49*t92;
    const real t137 = C02*t49*t96;
    const real t138 = L1*t30;
    const real t139 = -sF;
    const real t140 = -phi2;
    const real t141 = -Fpre*(t51 + t53);
    const real t142 = -t37;
    const real t143 = -L3;
    const real t144 = -t30;
    const real t145 = L3*t15;
    const real t146 = L3*t14 + t90;
    const real t147 = -L3*t20 + t21*(-t4 - t5) - t76 - t85 - t90;
    const real t148 = t4*t59 + t76;
    const real t149 = t5*t62 + t85;
    const real t150 = -L3*t18 + t21*(-t6 - t8) - t65 - t67;
    const real t151 = -t19 - t75;
    const real t152 = A1*t34;
    const real t153 = -A2*t36;
    const real t154 = -t108;
    const real t155 = -t115;
    const real t156 = -L6;
    const real t157 = -t117;
    const real t158 = -L5*L6 - t117;
    const real t159 = -t34 + t36;
    const real t160 = t34 + t59;
    const real t161 = -t36 - t62;
    const real t162 = -t122 - t80;
    const real t163 = -L5 - L6;
    for (i = 0; i < 53; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t3;
    h->c[1] = t4;
    h->c[2] = t5;
    h->c[3] = t6;
    h->c[4] = t8;
    h->c[5] = t14;
    h->c[6] = t15;
    h->c[7] = t21;
    h->c[8] = t33;
    h->c[9] = t34;
    h->c[10] = t35;
    h->c[11] = t36;
    h->c[12] = t38;
    h->c[13] = t40;
    h->c[14] = t44;
    h->c[15] = t46;
    h->c[16] = t50;
    h->c[17] = t56;
    h->c[18] = t59;
    h->c[19] = t62;
    h->c[20] = t65;
    h->c[21] = t67;
    h->c[22] = t70;
    h->c[23] = t75;
    h->c[24] = t80;
    h->c[25] = t83;
    h->c[26] = t86;
    h->c[27] = t106;
    h->c[28] = t122;
    h->c[29] = t123;
    h->c[30] = t124;
    h->c[31] = t125;
    h->c[32] = t126;
    h->c[33] = t127;
    h->c[34] = t128;
    h->c[35] = t129;
    h->c[36] = t130;
    h->c[37] = t131;
    h->c[38] = t132;
    h->c[39] = t133;
    h->c[40] = t134;
    h->c[41] = t135;
    h->c[42] = t136;
    h->c[43] = t137;
    h->c[44] = t138;
    h->c[45] = t139;
    h->c[46] = t140;
    h->c[47] = t141;
    h->c[48] = t142;
    h->c[49] = t143;
    h->c[50] = t144;
    h->c[51] = t145;
    h->c[52] = t146;
    h->c[53] = t147;
    h->c[54] = t148;
    h->c[55] = t149;
    h->c[56] = t150;
    h->c[57] = t151;
    h->c[58] = t152;
    h->c[59] = t153;
    h->c[60] = t154;
    h->c[61] = t155;
    h->c[62] = t156;
    h->c[63] = t157;
    h->c[64] = t158;
    h->c[65] = t159;
    h->c[66] = t160;
    h->c[67] = t161;
    h->c[68] = t162;
    h->c[69] = t163;
    return NHM_OK;
}

int nhm_virtual_eval(
    const nhm_virtual_hoisted *h,
    const real z[10], const real r[5], const real dhat[4],
    real xd[10])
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
    const real FhatS = dhat[2]; /* [N] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    /* the checks of nhm_virtual but those of p (done by nhm_virtual_hoist), in its order */
    const real nhm_in = (((((x + v) + y1) + (v1 + y2)) + (((v2 + p3) + p4) + (p1 + p2))) + ((((r_d0 + r_d1) + r_d2)
        + (r_d3 + r_d4)) + ((FhatM + dhat[1]) + (FhatS + dhat[3]))));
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
    const real t0 = -r_d0 + x;
    const real L1 = h->p[29]; /* [1/s] */
    const real t1 = L1*t0 - r_d1;
    const real t123 = h->c[29];
    const real t2 = L1*r_d1 + r_d2 + t123*v;
    const real t6 = h->c[3];
    const real t7 = t6*x;
    const real t8 = h->c[4];
    const real t9 = t8*x;
    const real t4 = h->c[1];
    const real t5 = h->c[2];
    const real t10 = t4*v + t5*v + t7 + t9;
    const real t11 = t1 + v;
    const real t124 = h->c[30];
    const real t125 = h->c[31];
    const real t13 = t0*t125 + t11*t124 + t2;
    const real d1 = h->p[3]; /* [N s/m] */
    const real t22 = d1*v1;
    const real d2 = h->p[4]; /* [N s/m] */
    const real t23 = d2*v2;
    const real k1 = h->p[1]; /* [N/m] */
    const real t24 = k1*y1;
    const real k2 = h->p[2]; /* [N/m] */
    const real t25 = k2*y2;
    const real t126 = h->c[32];
    const real t26 = t10 + t126*(t22 + t23 + t24 + t25);
    const real t27 = -t26;
    const real t127 = h->c[33];
    const real t14 = h->c[5];
    const real t15 = h->c[6];
    const real t21 = h->c[7];
    const real t28 = r_d1*t15 + r_d2*t14 + r_d3 + t127*v + t21*t27;
    const real t29 = -t13 - t26;
    const real t31 = t6*v1;
    const real t32 = t8*v2;
    const real t38 = h->c[12];
    const real t39 = t38*v1;
    const real t40 = h->c[13];
    const real t41 = t40*v2;
    const real t42 = t38*v;
    const real t43 = t40*v;
    const real t44 = h->c[14];
    const real t45 = r_d1*t44;
    const real t46 = h->c[15];
    const real t47 = r_d0*t46;
    const real t48 = t46*x;
    const real t128 = h->c[34];
    const real t129 = h->c[35];
    const real t50 = h->c[16];
    const real t54 = t128 + t129*y1 + t50*y2;
    const nhm_tanh_sech2_pair t55 = nhm_tanh_sech2(t45 + t47 - t48 + t54);
    const real t56 = h->c[17];
    const real t57 = t56*t55.t;
    const real t58 = t4*t57;
    const real t59 = h->c[18];
    const real t60 = t59*v1;
    const real t61 = t4*t60;
    const real t62 = h->c[19];
    const real t63 = t62*v2;
    const real t64 = t5*t63;
    const real t65 = h->c[20];
    const real t66 = t65*y1;
    const real t67 = h->c[21];
    const real t68 = t67*y2;
    const nhm_tanh_sech2_pair t69 = nhm_tanh_sech2(-t45 - t47 + t48 + t54);
    const real t70 = h->c[22];
    const real t71 = t70*t69.t;
    const real t72 = t5*t71;
    const real t34 = h->c[9];
    const real t73 = t34*t7;
    const real t36 = h->c[11];
    const real t74 = t36*t9;
    const real t33 = h->c[8];
    const real t77 = t22*t33;
    const real t78 = t24*t33;
    const real t79 = t34*v;
    const real t80 = h->c[24];
    const real t81 = t80*x;
    const real phi1 = h->p[9]; /* [1] */
    const real t82 = p3*phi1;
    const real t130 = h->c[36];
    const real t131 = h->c[37];
    const real t84 = p1*t131 + t130*t82 - t57 - t60 - t77 - t78 + t79 + t81;
    const real t132 = h->c[38];
    const real t133 = h->c[39];
    const real t35 = h->c[10];
    const real t88 = t132*v + t133*x + t23*t35 + t25*t35 + t63 - t71;
    const real t134 = h->c[40];
    const real t135 = h->c[41];
    const real t89 = p2*t134 + p4*t135 - t88;
    const real t91 = t55.s;
    const real t136 = h->c[42];
    const real t93 = t136*t91;
    const real t94 = t4*t93;
    const real t95 = t69.s;
    const real t137 = h->c[43];
    const real t97 = t137*t95;
    const real t98 = t5*t97;
    const real t99 = t56*t91;
    const real t100 = t44*t99;
    const real t101 = t70*t95;
    const real t102 = t101*t44;
    const real t103 = t46*t99;
    const real t104 = t101*t46;
    const real t138 = h->c[44];
    const real t105 = t103*t4 + t104*t5 + t138;
    const real gFM = h->p[43]; /* [N s/m] */
    const real t139 = h->c[45];
    const real t107 = FhatM*t139 + gFM*t29;
    const real t109 = p1 - t82;
    const real t140 = h->c[46];
    const real t110 = p2 + p4*t140;
    const real t141 = h->c[47];
    const real t111 = t141 + y1 - y2;
    const real L5 = h->p[36]; /* [1/s] */
    const real t112 = L5*t111;
    const real t113 = v1 - v2;
    const real t114 = L5*t113;
    const real t116 = t112 + t113;
    const real t118 = -t57 - t60 - t77 - t78 + t79 + t81 + t88;
    const real gFS = h->p[44]; /* [N/m] */
    const real t119 = FhatS*t139 + gFS*t116;
    const real t120 = t103 - t104;
    const real t121 = t93 + t97;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real vd = -t1;
    const real vd_dot = t2;
    const real zetad = t10 + t13;
    const real zetad_dot = t28;
    const real t142 = h->c[48];
    const real t143 = h->c[49];
    const real t144 = h->c[50];
    const real F_Dd = FhatM*t142 + t11*t144 + t143*t29 + t28 - t31 - t32 + t39 + t41 - t42 - t43 + t58 + t61 + t64 + t66 + t68 - t72 - t73 - t74;
    const real Fmax = h->p[46]; /* [N] */
    const real t106 = h->c[27];
    const real t145 = h->c[51];
    const real t146 = h->c[52];
    const real t147 = h->c[53];
    const real t148 = h->c[54];
    const real t149 = h->c[55];
    const real t150 = h->c[56];
    const real t151 = h->c[57];
    const real t152 = h->c[58];
    const real t153 = h->c[59];
    const real t154 = h->c[60];
    const real t3 = h->c[0];
    const real t75 = h->c[23];
    const real F_Dd_dot = r_d1*(t105 + t145) + r_d2*(t100*t4 + t102*t5 + t146) + r_d3*t75 + r_d4 + t142*(nhm_fmax(0, t107)*nhm_fmin(1, nhm_fmax(0, t106*(-FhatM + t154))) + nhm_fmin(0, t107)*nhm_fmin(1, nhm_fmax(0, t106*(FhatM + Fmax)))) + t147*t27 + t148*t84 + t149*t89 + t151*(t3*(t109*t152 + t110*t153) + t31 + t32 - t39 - t41 + t42 + t43 - t58 - t61 - t64 - t66 - t68 + t72 + t73 + t74) + v*(-t105 + t150) + v1*(t65 - t94 + t98) + v2*(t67 + t94 - t98);
    const real sigma_dotd = -t112;
    const real sigma_dotd_dot = -t114;
    const real t155 = h->c[61];
    const real t156 = h->c[62];
    const real t157 = h->c[63];
    const real F_Sd = FhatS*t155 + t111*t157 - t114 + t116*t156 - t118;
    const real t122 = h->c[28];
    const real t158 = h->c[64];
    const real t159 = h->c[65];
    const real t160 = h->c[66];
    const real t161 = h->c[67];
    const real t162 = h->c[68];
    const real t163 = h->c[69];
    const real t83 = h->c[25];
    const real t86 = h->c[26];
    const real F_Sd_dot = r_d1*t120 + r_d2*(t100 - t102) + t113*t158 + t155*(nhm_fmax(0, t119)*nhm_fmin(1, nhm_fmax(0, t106*(-FhatS + t154))) + nhm_fmin(0, t119)*nhm_fmin(1, nhm_fmax(0, t106*(FhatS + Fmax)))) + t159*t27 + t160*t84 + t161*t89 + t163*(t109*t83 + t110*t86 + t118) + v*(-t120 + t162) + v1*(-t121 + t80) + v2*(t121 + t122);

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
    const real nhm_out = ((((vd + vd_dot) + zetad) + (zetad_dot + F_Dd)) + (((F_Dd_dot + sigma_dotd) +
        sigma_dotd_dot) + (F_Sd + F_Sd_dot)));
    if (NHM_UNLIKELY(!(nhm_out - nhm_out == 0)) && (!isfinite(vd) ||
        !isfinite(vd_dot) ||
        !isfinite(zetad) ||
        !isfinite(zetad_dot) ||
        !isfinite(F_Dd) ||
        !isfinite(F_Dd_dot) ||
        !isfinite(sigma_dotd) ||
        !isfinite(sigma_dotd_dot) ||
        !isfinite(F_Sd) ||
        !isfinite(F_Sd_dot))) {
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    xd[0] = vd;
    xd[1] = vd_dot;
    xd[2] = zetad;
    xd[3] = zetad_dot;
    xd[4] = F_Dd;
    xd[5] = F_Dd_dot;
    xd[6] = sigma_dotd;
    xd[7] = sigma_dotd_dot;
    xd[8] = F_Sd;
    xd[9] = F_Sd_dot;
    return NHM_OK;
}
