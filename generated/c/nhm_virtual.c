/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design ours
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:1aa4e6a4285eb388
 *   emitter    nhm_sym/emit/c sha256:83c70e96967fec9d
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_virtual: Virtual controls of our design and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 1883 operations (sympy count_ops) before cse, 499 after, 332 of them
 * per call of nhm_virtual_eval (the rest, of parameters only, in nhm_virtual_hoist). */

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
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y01, y02), p[13]), nhm_min2(nhm_min2(p[14], p[15]),
        p[16])), nhm_min2(nhm_min2(nhm_min2(p[17], p[18]), p[19]), nhm_min2(p[20], ps)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(p[24], L1), L2), nhm_min2(nhm_min2(L3, p[32]),
        W2)), nhm_min2(nhm_min2(nhm_min2(W3, p[35]), L5), nhm_min2(L6, p[38]))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(W6, p[40]), eps_f), nhm_min2(nhm_min2(Fmax, Flay),
        p[51])), nhm_min2(nhm_min2(nhm_min2(p[52], y1 - (-y01)), y01 - y1), nhm_min2(y2 - (-y02),
        y02 - y2))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(1 - phi1, 1 - phi2), D1), nhm_min2(nhm_min2(D2,
        C01), C02)), nhm_min2(nhm_min2(nhm_min2(p[27], p[28]), gFM), nhm_min2(gFS, sF))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(p[48], p[49]), p[50]), nhm_min2(nhm_min2(p3, ps - p3),
        p4)), nhm_min2(nhm_min2(nhm_min2(ps - p4, p1), ps - p1), nhm_min2(p2, ps - p2)))))))) {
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
    const real t0 = -L1;
    const real t3 = 1/m;
    const real t4 = d1*t3;
    const real t5 = d2*t3;
    const real t6 = k1*t3;
    const real t7 = t6;
    const real t8 = k2*t3;
    const real t9 = t8;
    const real t10 = (W2*W2);
    const real t12 = L1 + L2;
    const real t13 = L1*L2 + t10;
    const real t14 = -t6;
    const real t15 = -t8;
    const real t16 = t13 + t14 + t15;
    const real t17 = -t4;
    const real t18 = -t5;
    const real t19 = t17 + t18;
    const real t20 = t12 + t19;
    const real t21 = -t20;
    const real t22 = t14;
    const real t23 = t15;
    const real t26 = 1/m1;
    const real t27 = d1*t26;
    const real t28 = 1/m2;
    const real t29 = d2*t28;
    const real t30 = -NHM_R(0.5)*t3*(t27 + t29);
    const real t31 = (d1*d1)*t26*t3;
    const real t32 = -t31;
    const real t33 = (d2*d2)*t28*t3;
    const real t34 = -t33;
    const real t35 = t31;
    const real t36 = D1*t26;
    const real t37 = t36*t4;
    const real t38 = t33;
    const real t39 = D2*t28;
    const real t40 = t39*t5;
    const real t41 = k1*t26;
    const real t42 = t4*t41;
    const real t43 = -t42;
    const real t44 = k2*t28;
    const real t45 = t44*t5;
    const real t46 = -t45;
    const real t47 = t42;
    const real t48 = t45;
    const real t49 = (W3*W3);
    const real t51 = C01*t26;
    const real t52 = t4*t51;
    const real t53 = 1/eps_f;
    const real t54 = L1*t53;
    const real t55 = t54;
    const real t56 = -t54;
    const real t57 = (NHM_R(0.5))*L5*t53;
    const real t58 = 1/k1;
    const real t59 = Fpre*t57;
    const real t60 = 1/k2;
    const real t64 = C02*t28;
    const real t65 = t5*t64;
    const real t68 = L3 + t12;
    const real t69 = t14 + t31;
    const real t70 = t15 + t33;
    const real t71 = t13 + t49;
    const real t72 = A1*t26;
    const real t73 = t72;
    const real t74 = t27;
    const real t75 = -t27;
    const real t76 = t41;
    const real t77 = -t41;
    const real t80 = A2*t28;
    const real t81 = t29;
    const real t82 = -t29;
    const real t83 = t82;
    const real t84 = t44;
    const real t85 = -t44;
    const real t86 = t85;
    const real t89 = t52*t57;
    const real t91 = t57*t65;
    const real t93 = t51*t53;
    const real t94 = t53*t64;
    const real t95 = L1*t49;
    const real t96 = t52*t54;
    const real t97 = t54*t65;
    const real t98 = 1/Flay;
    const real t99 = -sF;
    const real t101 = -Fmax;
    const real t104 = -L5;
    const real t108 = -NHM_R(0.5)*t26 - NHM_R(0.5)*t28;
    const real t110 = (W6*W6);
    const real t112 = t51*t54;
    const real t113 = t54*t64;
    const real t114 = t51*t57;
    const real t115 = t57*t64;
    const real t116 = -t57;
    const real t117 = t58*t59 + t59*t60;
    const real t118 = -t53;
    const real t119 = -t51;
    const real t120 = -t36;
    const real t121 = -phi1*t72;
    const real t122 = -t39;
    const real t123 = -t80;
    const real t124 = phi2*t80;
    const real t125 = -phi1;
    const real t126 = -phi2;
    const real t127 = -Fpre*(t58 + t60);
    const real t128 = -t10;
    const real t129 = -L2;
    const real t130 = -t49;
    const real t131 = -L3;
    const real t132 = -t65;
    const real t133 = L3*t13 + t95;
    const real t134 = t4*t93;
    const real t135 = t5*t94;
    const real t136 = L3*t12 + t71;
    const real t137 = -L3*t20 + t21*(-t4 - t5) - t69 - t70 - t71;
    const real t138 = -t101;
    const real t139 = t37 + t69;
    const real t140 = t40 + t70;
    const real t141 = -t96;
    const real t142 = -t97;
    const real t143 = -L3*t16 + t21*(-t6 - t8) - t42 - t45 - t95;
    const real t144 = -t89;
    const real t145 = -t91;
    const real t146 = -t19 - t68;
    const real t147 = A1*t27;
    const real t148 = -A2*t29;
    const real t149 = -t52;
    const real t150 = -t37;
    const real t151 = -t40;
    const real t152 = -t110;
    const real t153 = -L6;
    const real t154 = -t113;
    const real t155 = -t94;
    const real t156 = -L5*L6 - t110;
    const real t157 = -t27 - t82;
    const real t158 = t27 + t36;
    const real t159 = -t29 - t39;
    const real t160 = -t112;
    const real t161 = -t41 - t85;
    const real t162 = -t114;
    const real t163 = -t115;
    const real t164 = -L5 - L6;
    const real t165 = -t64;

    /* common subexpressions */
    const real t1 = -r_d0 + x;
    const real t2 = L1*r_d1 + r_d2 + t0*v;
    const real t11 = L1*t1 - r_d1 + v;
    const real t24 = t17*v + t18*v + t22*x + t23*x + t3*(d1*v1 + d2*v2 + k1*y1 + k2*y2);
    const real t25 = r_d1*t13 + r_d2*t12 + r_d3 - t16*v + t21*t24;
    const real t50 = L1*v + L2*t11 + r_d1*t0 - r_d2 + t1*t10 + t24;
    const real t61 = t116*y1 + t117 + t57*y2;
    const nhm_tanh_sech2_pair t62 = nhm_tanh_sech2(r_d0*t55 + r_d1*t53 + t56*x + t61);
    const real t63 = t62.t;
    const nhm_tanh_sech2_pair t66 = nhm_tanh_sech2(r_d0*t56 + r_d1*t118 + t55*x + t61);
    const real t67 = t66.t;
    const real t78 = t119*t63 + t120*v1 + t74*v + t75*v1 + t76*x + t77*y1;
    const real t79 = p1*t73 + p3*t121 + t78;
    const real t87 = t122*v2 + t64*t67 + t81*v + t83*v2 + t84*x + t86*y2;
    const real t88 = p2*t123 + p4*t124 + t87;
    const real t90 = t62.s;
    const real t92 = t66.s;
    const real t100 = FhatM*t99 + gFM*t50;
    const real t102 = p1 + p3*t125;
    const real t103 = p2 + p4*t126;
    const real t105 = t127 + y1 - y2;
    const real t106 = v1 - v2;
    const real t107 = t104*t106;
    const real t109 = L5*t105 + t106;
    const real t111 = FhatS*t99 + gFS*t109;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real vd = r_d1 + t0*t1;
    const real vd_dot = t2;
    const real zetad = t1*t128 + t11*t129 + t2 + t4*v + t5*v + t7*x + t9*x;
    const real zetad_dot = t25;
    const real F_Dd = FhatM*t30 + t11*t130 + t131*t50 + t132*t67 + t22*v1 + t23*v2 + t25 + t32*v + t34*v + t35*v1 + t37*v1 + t38*v2 + t40*v2 + t43*x + t46*x + t47*y1 + t48*y2 + t52*t63;
    const real F_Dd_dot = r_d1*(t133 + t90*t96 + t92*t97) + r_d2*(t134*t90 + t135*t92 + t136) + r_d3*t68 + r_d4 + t137*t24 + t139*t79 + t140*t88 + t146*(t149*t63 + t150*v1 + t151*v2 + t3*(t102*t147 + t103*t148) + t32*v1 + t34*v2 + t35*v + t38*v + t43*y1 + t46*y2 + t47*x + t48*x + t65*t67 + t7*v1 + t9*v2) + t30*(nhm_fmax(0, t100)*nhm_fmin(1, nhm_fmax(0, t98*(-FhatM + t138))) + nhm_fmin(0, t100)*nhm_fmin(1, nhm_fmax(0, t98*(FhatM + Fmax)))) + v*(t141*t90 + t142*t92 + t143) + v1*(t144*t90 + t42 + t91*t92) + v2*(t145*t92 + t45 + t89*t90);
    const real sigma_dotd = t104*t105;
    const real sigma_dotd_dot = t107;
    const real F_Sd = FhatS*t108 + t105*t152 + t107 + t109*t153 + t36*v1 + t51*t63 + t74*v1 + t75*v + t76*y1 + t77*x + t87;
    const real F_Sd_dot = r_d1*(t112*t90 + t154*t92) + r_d2*(t155*t92 + t90*t93) + t106*t156 + t108*(nhm_fmax(0, t111)*nhm_fmin(1, nhm_fmax(0, t98*(-FhatS + t138))) + nhm_fmin(0, t111)*nhm_fmin(1, nhm_fmax(0, t98*(FhatS + Fmax)))) + t157*t24 + t158*t79 + t159*t88 + t164*(t102*t73 + t103*t80 + t165*t67 + t39*v2 + t78 + t81*v2 + t83*v + t84*y2 + t86*x) + v*(t113*t92 + t160*t90 + t161) + v1*(t162*t90 + t163*t92 + t41) + v2*(t114*t90 + t115*t92 + t85);

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
    const real t0 = -L1;
    const real t3 = 1/m;
    const real t4 = d1*t3;
    const real t5 = d2*t3;
    const real t6 = k1*t3;
    const real t7 = t6;
    const real t8 = k2*t3;
    const real t9 = t8;
    const real t10 = (W2*W2);
    const real t12 = L1 + L2;
    const real t13 = L1*L2 + t10;
    const real t14 = -t6;
    const real t15 = -t8;
    const real t16 = t13 + t14 + t15;
    const real t17 = -t4;
    const real t18 = -t5;
    const real t19 = t17 + t18;
    const real t20 = t12 + t19;
    const real t21 = -t20;
    const real t22 = t14;
    const real t23 = t15;
    const real t26 = 1/m1;
    const real t27 = d1*t26;
    const real t28 = 1/m2;
    const real t29 = d2*t28;
    const real t30 = -NHM_R(0.5)*t3*(t27 + t29);
    const real t31 = (d1*d1)*t26*t3;
    const real t32 = -t31;
    const real t33 = (d2*d2)*t28*t3;
    const real t34 = -t33;
    const real t35 = t31;
    const real t36 = D1*t26;
    const real t37 = t36*t4;
    const real t38 = t33;
    const real t39 = D2*t28;
    const real t40 = t39*t5;
    const real t41 = k1*t26;
    const real t42 = t4*t41;
    const real t43 = -t42;
    const real t44 = k2*t28;
    const real t45 = t44*t5;
    const real t46 = -t45;
    const real t47 = t42;
    const real t48 = t45;
    const real t49 = (W3*W3);
    const real t51 = C01*t26;
    const real t52 = t4*t51;
    const real t53 = 1/eps_f;
    const real t54 = L1*t53;
    const real t55 = t54;
    const real t56 = -t54;
    const real t57 = (NHM_R(0.5))*L5*t53;
    const real t58 = 1/k1;
    const real t59 = Fpre*t57;
    const real t60 = 1/k2;
    const real t64 = C02*t28;
    const real t65 = t5*t64;
    const real t68 = L3 + t12;
    const real t69 = t14 + t31;
    const real t70 = t15 + t33;
    const real t71 = t13 + t49;
    const real t72 = A1*t26;
    const real t73 = t72;
    const real t74 = t27;
    const real t75 = -t27;
    const real t76 = t41;
    const real t77 = -t41;
    const real t80 = A2*t28;
    const real t81 = t29;
    const real t82 = -t29;
    const real t83 = t82;
    const real t84 = t44;
    const real t85 = -t44;
    const real t86 = t85;
    const real t89 = t52*t57;
    const real t91 = t57*t65;
    const real t93 = t51*t53;
    const real t94 = t53*t64;
    const real t95 = L1*t49;
    const real t96 = t52*t54;
    const real t97 = t54*t65;
    const real t98 = 1/Flay;
    const real t99 = -sF;
    const real t101 = -Fmax;
    const real t104 = -L5;
    const real t108 = -NHM_R(0.5)*t26 - NHM_R(0.5)*t28;
    const real t110 = (W6*W6);
    const real t112 = t51*t54;
    const real t113 = t54*t64;
    const real t114 = t51*t57;
    const real t115 = t57*t64;
    const real t116 = -t57;
    const real t117 = t58*t59 + t59*t60;
    const real t118 = -t53;
    const real t119 = -t51;
    const real t120 = -t36;
    const real t121 = -phi1*t72;
    const real t122 = -t39;
    const real t123 = -t80;
    const real t124 = phi2*t80;
    const real t125 = -phi1;
    const real t126 = -phi2;
    const real t127 = -Fpre*(t58 + t60);
    const real t128 = -t10;
    const real t129 = -L2;
    const real t130 = -t49;
    const real t131 = -L3;
    const real t132 = -t65;
    const real t133 = L3*t13 + t95;
    const real t134 = t4*t93;
    const real t135 = t5*t94;
    const real t136 = L3*t12 + t71;
    const real t137 = -L3*t20 + t21*(-t4 - t5) - t69 - t70 - t71;
    const real t138 = -t101;
    const real t139 = t37 + t69;
    const real t140 = t40 + t70;
    const real t141 = -t96;
    const real t142 = -t97;
    const real t143 = -L3*t16 + t21*(-t6 - t8) - t42 - t45 - t95;
    const real t144 = -t89;
    const real t145 = -t91;
    const real t146 = -t19 - t68;
    const real t147 = A1*t27;
    const real t148 = -A2*t29;
    const real t149 = -t52;
    const real t150 = -t37;
    const real t151 = -t40;
    const real t152 = -t110;
    const real t153 = -L6;
    const real t154 = -t113;
    const real t155 = -t94;
    const real t156 = -L5*L6 - t110;
    const real t157 = -t27 - t82;
    const real t158 = t27 + t36;
    const real t159 = -t29 - t39;
    const real t160 = -t112;
    const real t161 = -t41 - t85;
    const real t162 = -t114;
    const real t163 = -t115;
    const real t164 = -L5 - L6;
    const real t165 = -t64;
    for (i = 0; i < 53; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t0;
    h->c[1] = t3;
    h->c[2] = t4;
    h->c[3] = t5;
    h->c[4] = t7;
    h->c[5] = t9;
    h->c[6] = t10;
    h->c[7] = t12;
    h->c[8] = t13;
    h->c[9] = t16;
    h->c[10] = t17;
    h->c[11] = t18;
    h->c[12] = t21;
    h->c[13] = t22;
    h->c[14] = t23;
    h->c[15] = t30;
    h->c[16] = t32;
    h->c[17] = t34;
    h->c[18] = t35;
    h->c[19] = t36;
    h->c[20] = t37;
    h->c[21] = t38;
    h->c[22] = t39;
    h->c[23] = t40;
    h->c[24] = t41;
    h->c[25] = t42;
    h->c[26] = t43;
    h->c[27] = t45;
    h->c[28] = t46;
    h->c[29] = t47;
    h->c[30] = t48;
    h->c[31] = t51;
    h->c[32] = t52;
    h->c[33] = t53;
    h->c[34] = t55;
    h->c[35] = t56;
    h->c[36] = t57;
    h->c[37] = t64;
    h->c[38] = t65;
    h->c[39] = t68;
    h->c[40] = t73;
    h->c[41] = t74;
    h->c[42] = t75;
    h->c[43] = t76;
    h->c[44] = t77;
    h->c[45] = t80;
    h->c[46] = t81;
    h->c[47] = t83;
    h->c[48] = t84;
    h->c[49] = t85;
    h->c[50] = t86;
    h->c[51] = t89;
    h->c[52] = t91;
    h->c[53] = t93;
    h->c[54] = t96;
    h->c[55] = t97;
    h->c[56] = t98;
    h->c[57] = t99;
    h->c[58] = t104;
    h->c[59] = t108;
    h->c[60] = t112;
    h->c[61] = t113;
    h->c[62] = t114;
    h->c[63] = t115;
    h->c[64] = t116;
    h->c[65] = t117;
    h->c[66] = t118;
    h->c[67] = t119;
    h->c[68] = t120;
    h->c[69] = t121;
    h->c[70] = t122;
    h->c[71] = t123;
    h->c[72] = t124;
    h->c[73] = t125;
    h->c[74] = t126;
    h->c[75] = t127;
    h->c[76] = t128;
    h->c[77] = t129;
    h->c[78] = t130;
    h->c[79] = t131;
    h->c[80] = t132;
    h->c[81] = t133;
    h->c[82] = t134;
    h->c[83] = t135;
    h->c[84] = t136;
    h->c[85] = t137;
    h->c[86] = t138;
    h->c[87] = t139;
    h->c[88] = t140;
    h->c[89] = t141;
    h->c[90] = t142;
    h->c[91] = t143;
    h->c[92] = t144;
    h->c[93] = t145;
    h->c[94] = t146;
    h->c[95] = t147;
    h->c[96] = t148;
    h->c[97] = t149;
    h->c[98] = t150;
    h->c[99] = t151;
    h->c[100] = t152;
    h->c[101] = t153;
    h->c[102] = t154;
    h->c[103] = t155;
    h->c[104] = t156;
    h->c[105] = t157;
    h->c[106] = t158;
    h->c[107] = t159;
    h->c[108] = t160;
    h->c[109] = t161;
    h->c[110] = t162;
    h->c[111] = t163;
    h->c[112] = t164;
    h->c[113] = t165;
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
    const real k1 = h->p[1]; /* [N/m] */
    const real k2 = h->p[2]; /* [N/m] */
    const real d1 = h->p[3]; /* [N s/m] */
    const real d2 = h->p[4]; /* [N s/m] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    const real L1 = h->p[29]; /* [1/s] */
    const real L2 = h->p[30]; /* [1/s] */
    const real L5 = h->p[36]; /* [1/s] */
    const real gFM = h->p[43]; /* [N s/m] */
    const real gFS = h->p[44]; /* [N/m] */
    const real Fmax = h->p[46]; /* [N] */
    const real t0 = h->c[0];
    const real t3 = h->c[1];
    const real t4 = h->c[2];
    const real t5 = h->c[3];
    const real t7 = h->c[4];
    const real t9 = h->c[5];
    const real t10 = h->c[6];
    const real t12 = h->c[7];
    const real t13 = h->c[8];
    const real t16 = h->c[9];
    const real t17 = h->c[10];
    const real t18 = h->c[11];
    const real t21 = h->c[12];
    const real t22 = h->c[13];
    const real t23 = h->c[14];
    const real t30 = h->c[15];
    const real t32 = h->c[16];
    const real t34 = h->c[17];
    const real t35 = h->c[18];
    const real t36 = h->c[19];
    const real t37 = h->c[20];
    const real t38 = h->c[21];
    const real t39 = h->c[22];
    const real t40 = h->c[23];
    const real t41 = h->c[24];
    const real t42 = h->c[25];
    const real t43 = h->c[26];
    const real t45 = h->c[27];
    const real t46 = h->c[28];
    const real t47 = h->c[29];
    const real t48 = h->c[30];
    const real t51 = h->c[31];
    const real t52 = h->c[32];
    const real t53 = h->c[33];
    const real t55 = h->c[34];
    const real t56 = h->c[35];
    const real t57 = h->c[36];
    const real t64 = h->c[37];
    const real t65 = h->c[38];
    const real t68 = h->c[39];
    const real t73 = h->c[40];
    const real t74 = h->c[41];
    const real t75 = h->c[42];
    const real t76 = h->c[43];
    const real t77 = h->c[44];
    const real t80 = h->c[45];
    const real t81 = h->c[46];
    const real t83 = h->c[47];
    const real t84 = h->c[48];
    const real t85 = h->c[49];
    const real t86 = h->c[50];
    const real t89 = h->c[51];
    const real t91 = h->c[52];
    const real t93 = h->c[53];
    const real t96 = h->c[54];
    const real t97 = h->c[55];
    const real t98 = h->c[56];
    const real t99 = h->c[57];
    const real t104 = h->c[58];
    const real t108 = h->c[59];
    const real t112 = h->c[60];
    const real t113 = h->c[61];
    const real t114 = h->c[62];
    const real t115 = h->c[63];
    const real t116 = h->c[64];
    const real t117 = h->c[65];
    const real t118 = h->c[66];
    const real t119 = h->c[67];
    const real t120 = h->c[68];
    const real t121 = h->c[69];
    const real t122 = h->c[70];
    const real t123 = h->c[71];
    const real t124 = h->c[72];
    const real t125 = h->c[73];
    const real t126 = h->c[74];
    const real t127 = h->c[75];
    const real t128 = h->c[76];
    const real t129 = h->c[77];
    const real t130 = h->c[78];
    const real t131 = h->c[79];
    const real t132 = h->c[80];
    const real t133 = h->c[81];
    const real t134 = h->c[82];
    const real t135 = h->c[83];
    const real t136 = h->c[84];
    const real t137 = h->c[85];
    const real t138 = h->c[86];
    const real t139 = h->c[87];
    const real t140 = h->c[88];
    const real t141 = h->c[89];
    const real t142 = h->c[90];
    const real t143 = h->c[91];
    const real t144 = h->c[92];
    const real t145 = h->c[93];
    const real t146 = h->c[94];
    const real t147 = h->c[95];
    const real t148 = h->c[96];
    const real t149 = h->c[97];
    const real t150 = h->c[98];
    const real t151 = h->c[99];
    const real t152 = h->c[100];
    const real t153 = h->c[101];
    const real t154 = h->c[102];
    const real t155 = h->c[103];
    const real t156 = h->c[104];
    const real t157 = h->c[105];
    const real t158 = h->c[106];
    const real t159 = h->c[107];
    const real t160 = h->c[108];
    const real t161 = h->c[109];
    const real t162 = h->c[110];
    const real t163 = h->c[111];
    const real t164 = h->c[112];
    const real t165 = h->c[113];
    /* the checks of nhm_virtual but those of p (done by nhm_virtual_hoist), in its order */
    const real nhm_in = (((((x + v) + y1) + (v1 + y2)) + (((v2 + p3) + p4) + (p1 + p2))) + ((((r_d0 + r_d1) + r_d2)
        + (r_d3 + r_d4)) + ((FhatM + dhat[1]) + (FhatS + dhat[3]))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(y1 - (-y01), y01 - y1), nhm_min2(y2 - (-y02), y02 - y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p4, ps - p4)), nhm_min2(nhm_min2(p1, ps -
        p1), nhm_min2(p2, ps - p2))))))) {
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

    /* common subexpressions */
    const real t1 = -r_d0 + x;
    const real t2 = L1*r_d1 + r_d2 + t0*v;
    const real t11 = L1*t1 - r_d1 + v;
    const real t24 = t17*v + t18*v + t22*x + t23*x + t3*(d1*v1 + d2*v2 + k1*y1 + k2*y2);
    const real t25 = r_d1*t13 + r_d2*t12 + r_d3 - t16*v + t21*t24;
    const real t50 = L1*v + L2*t11 + r_d1*t0 - r_d2 + t1*t10 + t24;
    const real t61 = t116*y1 + t117 + t57*y2;
    const nhm_tanh_sech2_pair t62 = nhm_tanh_sech2(r_d0*t55 + r_d1*t53 + t56*x + t61);
    const real t63 = t62.t;
    const nhm_tanh_sech2_pair t66 = nhm_tanh_sech2(r_d0*t56 + r_d1*t118 + t55*x + t61);
    const real t67 = t66.t;
    const real t78 = t119*t63 + t120*v1 + t74*v + t75*v1 + t76*x + t77*y1;
    const real t79 = p1*t73 + p3*t121 + t78;
    const real t87 = t122*v2 + t64*t67 + t81*v + t83*v2 + t84*x + t86*y2;
    const real t88 = p2*t123 + p4*t124 + t87;
    const real t90 = t62.s;
    const real t92 = t66.s;
    const real t100 = FhatM*t99 + gFM*t50;
    const real t102 = p1 + p3*t125;
    const real t103 = p2 + p4*t126;
    const real t105 = t127 + y1 - y2;
    const real t106 = v1 - v2;
    const real t107 = t104*t106;
    const real t109 = L5*t105 + t106;
    const real t111 = FhatS*t99 + gFS*t109;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real vd = r_d1 + t0*t1;
    const real vd_dot = t2;
    const real zetad = t1*t128 + t11*t129 + t2 + t4*v + t5*v + t7*x + t9*x;
    const real zetad_dot = t25;
    const real F_Dd = FhatM*t30 + t11*t130 + t131*t50 + t132*t67 + t22*v1 + t23*v2 + t25 + t32*v + t34*v + t35*v1 + t37*v1 + t38*v2 + t40*v2 + t43*x + t46*x + t47*y1 + t48*y2 + t52*t63;
    const real F_Dd_dot = r_d1*(t133 + t90*t96 + t92*t97) + r_d2*(t134*t90 + t135*t92 + t136) + r_d3*t68 + r_d4 + t137*t24 + t139*t79 + t140*t88 + t146*(t149*t63 + t150*v1 + t151*v2 + t3*(t102*t147 + t103*t148) + t32*v1 + t34*v2 + t35*v + t38*v + t43*y1 + t46*y2 + t47*x + t48*x + t65*t67 + t7*v1 + t9*v2) + t30*(nhm_fmax(0, t100)*nhm_fmin(1, nhm_fmax(0, t98*(-FhatM + t138))) + nhm_fmin(0, t100)*nhm_fmin(1, nhm_fmax(0, t98*(FhatM + Fmax)))) + v*(t141*t90 + t142*t92 + t143) + v1*(t144*t90 + t42 + t91*t92) + v2*(t145*t92 + t45 + t89*t90);
    const real sigma_dotd = t104*t105;
    const real sigma_dotd_dot = t107;
    const real F_Sd = FhatS*t108 + t105*t152 + t107 + t109*t153 + t36*v1 + t51*t63 + t74*v1 + t75*v + t76*y1 + t77*x + t87;
    const real F_Sd_dot = r_d1*(t112*t90 + t154*t92) + r_d2*(t155*t92 + t90*t93) + t106*t156 + t108*(nhm_fmax(0, t111)*nhm_fmin(1, nhm_fmax(0, t98*(-FhatS + t138))) + nhm_fmin(0, t111)*nhm_fmin(1, nhm_fmax(0, t98*(FhatS + Fmax)))) + t157*t24 + t158*t79 + t159*t88 + t164*(t102*t73 + t103*t80 + t165*t67 + t39*v2 + t78 + t81*v2 + t83*v + t84*y2 + t86*x) + v*(t113*t92 + t160*t90 + t161) + v1*(t162*t90 + t163*t92 + t41) + v2*(t114*t90 + t115*t92 + t85);

    /* defensive: outputs are written all together or not at all; their sum is finite
     * unless one is not (or it overflows: then the per-element test decides) */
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
