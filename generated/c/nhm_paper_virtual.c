/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 61592 operations (sympy count_ops) before cse, 1311 after, 1117 of them
 * per call of nhm_paper_virtual_eval (the rest, of parameters only, in nhm_paper_virtual_hoist).
 * Parameter-only factors grouped before cse: no (1416 operations per call
 * grouped, 1117 not; the form with fewer is emitted, a tie ungrouped). */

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
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(nhm_min2(A1, A2), phi1), nhm_min2(phi2, y01))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y02, rho), beta), nhm_min2(Cd, w)),
        nhm_min2(nhm_min2(nhm_min2(Cd1, Ad1), Cd2), nhm_min2(Ad2, ps)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(L1, L2), L3), nhm_min2(L4, L5)),
        nhm_min2(nhm_min2(nhm_min2(L6, L7), L8), nhm_min2(L9, q1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q2, p[39]), q4), nhm_min2(q5, p[42])),
        nhm_min2(nhm_min2(nhm_min2(eps_v, eps_vel), eps_p), nhm_min2(y01 - NHM_FABS(y1), y02 -
        NHM_FABS(y2)))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(nhm_min2(1 - phi2, D1),
        D2)), nhm_min2(nhm_min2(nhm_min2(C01, C02), c01), nhm_min2(nhm_min2(c02,
        nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2))), ps - nhm_max2(nhm_max2(p3, p4), nhm_max2(p1,
        p2))))))))) {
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

    /* of parameters only (nhm_paper_virtual_hoist computes these once) */
    const real t5 = 1/eps_vel;
    const real t11 = 1/m;
    const real t12 = d1*t11;
    const real t13 = d2*t11;
    const real t14 = k1*t11;
    const real t15 = k2*t11;
    const real t18 = 1/k1;
    const real t19 = m*t18;
    const real t30 = 1/q1;
    const real t31 = t19*t30;
    const real t34 = -t14 - t15;
    const real t38 = -t12 - t13;
    const real t44 = L3*t19;
    const real t52 = L1*t14;
    const real t54 = 1/(eps_vel*eps_vel);
    const real t55 = 2*t54;
    const real t60 = (L1*L1);
    const real t70 = 2*t19;
    const real t79 = -t14 - t15;
    const real t81 = -t12 - t13;
    const real t88 = 1/eps_v;
    const real t90 = 1/m1;
    const real t91 = d1*t90;
    const real t92 = k1*t90;
    const real t93 = A1*t90;
    const real t95 = m1/A1;
    const real t98 = -ps;
    const real t99 = A1*y01;
    const real t103 = NHM_R(1.4142135623730951);
    const real t104 = NHM_SQRT(1/rho);
    const real t105 = t103*t104;
    const real t107 = Cd*w;
    const real t111 = t105*t107;
    const real t112 = beta*c01;
    const real t118 = 1/eps_p;
    const real t138 = 1/(eps_vel*eps_vel*eps_vel);
    const real t144 = (L1*L1*L1);
    const real t200 = -t92;
    const real t203 = -t91;
    const real t207 = 1/k2;
    const real t208 = m*t207;
    const real t216 = 1/q4;
    const real t217 = t208*t216;
    const real t228 = L7*t208;
    const real t236 = L1*t15;
    const real t249 = 2*t208;
    const real t266 = 1/m2;
    const real t267 = d2*t266;
    const real t268 = k2*t266;
    const real t269 = A2*t266;
    const real t271 = 1/A2;
    const real t272 = m2*t271;
    const real t275 = A2*y02;
    const real t283 = beta*c02;
    const real t335 = L1*t208;
    const real t353 = -t268;
    const real t356 = -t267;
    const real t359 = -L1;
    const real t360 = -L2;
    const real t361 = L1 + L2;
    const real t362 = L1*L2 + 1;
    const real t363 = -t34;
    const real t364 = k1*t11;
    const real t365 = -L3;
    const real t366 = -t14;
    const real t367 = -m*t18*t5;
    const real t368 = -L1*m*t18*t5;
    const real t369 = -t19;
    const real t370 = -L3*m*t18;
    const real t371 = -m*t18*t79;
    const real t372 = -m*t18;
    const real t373 = -m*t18*t81;
    const real t374 = -t91;
    const real t375 = -t92;
    const real t376 = C01*t90;
    const real t377 = D1*t90;
    const real t378 = phi1*t93;
    const real t379 = -L4;
    const real t380 = phi1*t99;
    const real t381 = -phi1;
    const real t382 = Ad1*Cd1;
    const real t383 = -t79;
    const real t384 = -t81;
    const real t385 = 3*t19;
    const real t386 = L4*t19;
    const real t387 = t19*t95;
    const real t388 = t203 - t52;
    const real t389 = -t200 - 1;
    const real t390 = 2*t54;
    const real t391 = 2*L1*t54;
    const real t392 = A1*t90;
    const real t393 = D1*t90 - L4 - t203;
    const real t394 = C01*t88*t90;
    const real t395 = -t95/q2;
    const real t396 = -L6;
    const real t397 = L1 + L6;
    const real t398 = L1*L6 + 1;
    const real t399 = k2*t11;
    const real t400 = -L7;
    const real t401 = -t15;
    const real t402 = -m*t207*t5;
    const real t403 = -L1*m*t207*t5;
    const real t404 = -t208;
    const real t405 = -L7*m*t207;
    const real t406 = -m*t207*t79;
    const real t407 = -m*t207;
    const real t408 = -m*t207*t81;
    const real t409 = -t267;
    const real t410 = -t268;
    const real t411 = C02*t266;
    const real t412 = D2*t266;
    const real t413 = -phi2*t269;
    const real t414 = -L8;
    const real t415 = phi2*t275;
    const real t416 = -beta*c02;
    const real t417 = -Ad2*Cd2*beta*t103*t104;
    const real t418 = 3*t208;
    const real t419 = L8*t208;
    const real t420 = t208*t272;
    const real t421 = -t236 + t356;
    const real t422 = -t353 - 1;
    const real t423 = -t269;
    const real t424 = D2*t266 - L8 - t356;
    const real t425 = C02*t266*t88;
    const real t426 = -m2*t271/q5;
    const real t427 = -t107;
    const real t428 = -t98;
    const real t429 = -L5;
    const real t430 = -t93;
    const real t431 = -t105*t107;
    const real t432 = t105*t107;
    const real t433 = -L9;
    const real t434 = -phi2;
    const real t435 = A2*t266;
    const real t436 = -t283;
    const real t437 = beta*c02;
    const real t438 = Ad2*Cd2*beta*t103*t104;

    /* common subexpressions */
    const real t0 = r_d0 - x;
    const real t1 = -r_d1 + t0*t359;
    const real t2 = L1*r_d1;
    const real t3 = L1*v;
    const real t4 = r_d2 + t2 - t3;
    const real t6 = t1 + v;
    const real t7 = t5*t6;
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(t7);
    const real t9 = t8.t;
    const real t10 = Dhat1*t9;
    const real t16 = t12*v + t13*v + t14*x + t15*x;
    const real t17 = t0 + t16 + t4;
    const real t20 = t19*(-t10 + t17 + t360*t6);
    const real t21 = r_d3*t19;
    const real t22 = t8.s;
    const real t23 = t22*t5;
    const real t24 = Dhat1*t23;
    const real t25 = t24 + t361;
    const real t26 = t19*t25;
    const real t27 = L1*t24 + t362;
    const real t28 = t19*t27;
    const real t29 = (t9*t9);
    const real t32 = t29*t31;
    const real t33 = t32*t6;
    const real t35 = -t27 + t363;
    const real t36 = t19*t35;
    const real t37 = -t16 + t364*y1;
    const real t39 = t25 + t38;
    const real t40 = -t39;
    const real t41 = t19*t40;
    const real t42 = r_d1*t28 + r_d2*t26 + t21 - t33 + t36*v + t37*t41;
    const real t43 = t365*(-t20 + y1) + t366*t6 + t42;
    const real t45 = t26 + t44;
    const real t46 = L3 + t39;
    const real t47 = t19*t23;
    const real t48 = r_d1*t22*t368 + r_d2*t22*t367 + t3*t47 + t37*t47 + t44*t9;
    const real t49 = -t48;
    const real t50 = t30*t9;
    const real t51 = t49*t50;
    const real t53 = L1*t32;
    const real t56 = t22*t55;
    const real t57 = t10*t56;
    const real t58 = t19*t37*t57;
    const real t59 = L1*t58;
    const real t61 = t19*t57;
    const real t62 = t60*t61;
    const real t63 = t62*v;
    const real t64 = r_d2*t57;
    const real t65 = t19*t64;
    const real t66 = L1*t65;
    const real t67 = r_d1*t62;
    const real t68 = t22*t7;
    const real t69 = t50*t68;
    const real t71 = t69*t70;
    const real t72 = L1*t71;
    const real t73 = t52 + t53 - t59 - t63 + t66 + t67 + t72;
    const real t74 = L3*t28 + t73;
    const real t75 = t14 + t25*t44 + t28 + t32;
    const real t76 = t2*t57;
    const real t77 = t19*t76 + t3*t369*t57 - t58 + t65 + t71;
    const real t78 = t75 + t77;
    const real t80 = t35*t370 + t371*t40 + t73;
    const real t82 = t14 + t32 + t35*t372 + t370*t40 + t373*t40 + t77;
    const real t83 = -t82;
    const real t84 = r_d1*t74 + r_d2*t78 + r_d3*t45 + r_d4*t19 + t37*t83 - t46*v1 + t51*t6 - t80*v;
    const real t85 = -t43 + v1;
    const real t86 = t5*t85;
    const real t87 = NHM_TANH(t86);
    const nhm_tanh_sech2_pair t89 = nhm_tanh_sech2(t88*v1);
    const real t94 = p3*t378 + t374*v + t375*x + t376*t89.t + t377*v1 + t91*v1 + t92*y1;
    const real t96 = t95*(-Dhat2*t87 + t20 + t379*t85 + t84 + t94 - y1);
    const real t97 = NHM_SQRT(p3);
    const real t100 = A1*y1;
    const real t101 = 1/(t100 + t99);
    const real t102 = beta*t101;
    const real t106 = t102*t105;
    const real t108 = 1/(t100*t381 + t380);
    const real t109 = beta*t108;
    const real t110 = phi1*t109;
    const real t113 = t108*t112;
    const real t114 = A1*v1;
    const real t115 = t105*t109;
    const real t116 = t382*nhm_ssqrt(p1 - p3);
    const real t117 = p1*t113 - p3*t113 + t110*t114 + t115*t116;
    const real t119 = p1 - t96;
    const real t120 = t101*t112;
    const real t121 = t57*v1;
    const real t122 = L1*t121;
    const real t123 = t21*t57;
    const real t124 = L1*t123;
    const real t125 = L1*t51;
    const real t126 = t30*t49*t68;
    const real t127 = L1*t126;
    const real t128 = t23*t44;
    const real t129 = t19*t9;
    const real t130 = t129*t56;
    const real t131 = r_d2*t130;
    const real t132 = t130*t60;
    const real t133 = t130*t37;
    const real t134 = L1*t128 + L1*t131 + r_d1*t132 - t132*v + t133*t359;
    const real t135 = t50*t6;
    const real t136 = -t74;
    const real t137 = (t22*t22);
    const real t139 = r_d2*t138;
    const real t140 = t137*t139;
    const real t141 = Dhat1*t70;
    const real t142 = t140*t141;
    const real t143 = t142*t60;
    const real t145 = t137*t138;
    const real t146 = t141*t145;
    const real t147 = t144*t146;
    const real t148 = r_d1*t147;
    const real t149 = t147*v;
    const real t150 = t137*t55*t6;
    const real t151 = t150*t31;
    const real t152 = t151*t60;
    const real t153 = t44*t57;
    const real t154 = t153*t60;
    const real t155 = 4*t50;
    const real t156 = t155*t47;
    const real t157 = t156*t60;
    const real t158 = 4*t22;
    const real t159 = t158*t19;
    const real t160 = t139*t29;
    const real t161 = Dhat1*t160;
    const real t162 = t159*t161;
    const real t163 = t162*t60;
    const real t164 = t138*t29;
    const real t165 = Dhat1*t164;
    const real t166 = t159*t165;
    const real t167 = r_d1*t166;
    const real t168 = t144*t167;
    const real t169 = t144*v;
    const real t170 = t166*t169;
    const real t171 = t158*t54;
    const real t172 = t171*t33;
    const real t173 = t172*t60;
    const real t174 = t146*t37;
    const real t175 = t174*t60;
    const real t176 = t159*t37;
    const real t177 = t165*t176;
    const real t178 = t177*t60;
    const real t179 = t146*t60;
    const real t180 = L1*t47;
    const real t181 = L1*t159;
    const real t182 = t60*v;
    const real t183 = L1*t153 + L1*t172 + L1*t174 - r_d1*t179 + t142*t359 + t151*t359 - t155*t180 + t161*t181 - t166*t182 + t167*t60 + t177*t359 + t179*v + t62;
    const real t184 = t61*t79;
    const real t185 = -t143 - t148 + t149 - t152 + t154 - t157 + t163 + t168 - t170 + t173 + t175 - t178;
    const real t186 = t184*t359 - t185;
    const real t187 = Dhat2*t5*nhm_sech2(t86);
    const real t188 = t61*t81;
    const real t189 = L1*t188 + t183;
    const real t190 = -t189;
    const real t191 = t10*t54;
    const real t192 = t181*t191;
    const real t193 = -t142 - t146*t2 + t146*t3 - t151 + t153 - t156 + t162 + t166*t2 - t166*t3 + t172 + t174 - t177 + t192;
    const real t194 = -t183 - t184;
    const real t195 = -t188 - t193;
    const real t196 = -t78;
    const real t197 = t128 + t130*t2 - t130*t3 + t131 - t133 + t180;
    const real t198 = -t45;
    const real t199 = t159*t191;
    const real t201 = -t134 + t383*t47;
    const real t202 = t184 + t189;
    const real t204 = -t197 + t384*t47;
    const real t205 = r_d1*t95*(r_d1*(-t143 - t148 + t149 - t152 + t154 - t157 + t163 + t168 - t170 + t173 + t175 - t178) + r_d2*t183 - t122 + t124 - t125 - t127 + t134*t135 - t136*t187 + t136*t379 + t186*v + t190*t37 + t28) + r_d2*t95*(r_d1*t183 + r_d2*t193 - t121 + t123 - t126 + t135*t197 - t187*t196 + t194*v + t195*t37 + t196*t379 + t26 - t51 + t74) + r_d3*t95*(r_d2*t199 - t176*t191 - t187*t198 + t19 + t198*t379 + t199*t2 - t199*t3 + t385*t69 + t75) + r_d4*t95*(t187*t19 + t386 + t45) + r_d5*t387 + t135*t95*(r_d1*t134 + r_d2*t197 - t129 - t187*t48 + t201*v + t204*t37 + t21*t23 - t23*v1 + t379*t48) + t37*t95*(r_d1*t190 + r_d2*t195 + t121 - t123 + t126 + t135*t204 - t187*t82 + t202*v + t35*t44 + t37*(t193 + t199*t81) + t379*t82 + t388 + t41*t79 + t41 + t51 - t53 + t59 + t63 - t66 - t67 - t72 + t81*t83) + t395*t85*(t87*t87) + t95*v*(r_d1*t186 + r_d2*t194 + t122 - t124 + t125 + t127 + t135*t201 - t187*t80 + t200 + t202*t37 + t36 + t379*t80 + t79*t83 + v*(t185 + t192*t79)) + t95*v1*(Dhat1*t22*t37*t390*t9 + Dhat1*t22*t391*t9*v - t187*t46 + t364*t83 + t379*t46 + t389 - t64 - t69 - t76) + t95*(p1*t392 - t94)*(-t187 + t393 + t394*t89.s - t46);
    const real t206 = Dhat4*t9;
    const real t209 = t208*(t17 - t206 + t396*t6);
    const real t210 = r_d3*t208;
    const real t211 = Dhat4*t23;
    const real t212 = t211 + t397;
    const real t213 = t208*t212;
    const real t214 = L1*t211 + t398;
    const real t215 = t208*t214;
    const real t218 = t217*t29;
    const real t219 = t218*t6;
    const real t220 = -t214 + t363;
    const real t221 = t208*t220;
    const real t222 = -t16 + t399*y2;
    const real t223 = t212 + t38;
    const real t224 = -t223;
    const real t225 = t208*t224;
    const real t226 = r_d1*t215 + r_d2*t213 + t210 - t219 + t221*v + t222*t225;
    const real t227 = t226 + t400*(-t209 + y2) + t401*t6;
    const real t229 = t213 + t228;
    const real t230 = L7 + t223;
    const real t231 = t208*t23;
    const real t232 = r_d1*t22*t403 + r_d2*t22*t402 + t222*t231 + t228*t9 + t231*t3;
    const real t233 = -t232;
    const real t234 = t216*t9;
    const real t235 = t233*t234;
    const real t237 = L1*t218;
    const real t238 = t206*t56;
    const real t239 = t208*t222*t238;
    const real t240 = L1*t239;
    const real t241 = t208*t238;
    const real t242 = t241*t60;
    const real t243 = t242*v;
    const real t244 = r_d2*t238;
    const real t245 = t208*t244;
    const real t246 = L1*t245;
    const real t247 = r_d1*t242;
    const real t248 = t234*t68;
    const real t250 = t248*t249;
    const real t251 = L1*t250;
    const real t252 = t236 + t237 - t240 - t243 + t246 + t247 + t251;
    const real t253 = L7*t215 + t252;
    const real t254 = t15 + t212*t228 + t215 + t218;
    const real t255 = t2*t238;
    const real t256 = t208*t255 + t238*t3*t404 - t239 + t245 + t250;
    const real t257 = t254 + t256;
    const real t258 = t220*t405 + t224*t406 + t252;
    const real t259 = t15 + t218 + t220*t407 + t224*t405 + t224*t408 + t256;
    const real t260 = -t259;
    const real t261 = r_d1*t253 + r_d2*t257 + r_d3*t229 + r_d4*t208 + t222*t260 - t230*v2 + t235*t6 - t258*v;
    const real t262 = -t227 + v2;
    const real t263 = t262*t5;
    const real t264 = NHM_TANH(t263);
    const nhm_tanh_sech2_pair t265 = nhm_tanh_sech2(t88*v2);
    const real t270 = p4*t413 + t267*v2 + t268*y2 + t409*v + t410*x + t411*t265.t + t412*v2;
    const real t273 = t272*(-Dhat5*t264 + t209 + t261 + t262*t414 + t270 - y2);
    const real t274 = NHM_SQRT(p4);
    const real t276 = A2*y2;
    const real t277 = 1/(phi2*t276 + t415);
    const real t278 = beta*t277;
    const real t279 = phi2*t278;
    const real t280 = 1/(t275 - t276);
    const real t281 = beta*t280;
    const real t282 = p2 + t273;
    const real t284 = A2*v2;
    const real t285 = nhm_ssqrt(p2 - p4);
    const real t286 = p2*t277*t416 + p4*t277*t283 + t277*t285*t417 + t279*t284;
    const real t287 = t238*v2;
    const real t288 = L1*t287;
    const real t289 = t210*t238;
    const real t290 = L1*t289;
    const real t291 = L1*t235;
    const real t292 = t216*t233*t68;
    const real t293 = L1*t292;
    const real t294 = t228*t23;
    const real t295 = t208*t9;
    const real t296 = t295*t56;
    const real t297 = r_d2*t296;
    const real t298 = t296*t60;
    const real t299 = t222*t296;
    const real t300 = L1*t294 + L1*t297 + r_d1*t298 - t298*v + t299*t359;
    const real t301 = t234*t6;
    const real t302 = -t253;
    const real t303 = Dhat4*t249;
    const real t304 = t140*t303;
    const real t305 = t304*t60;
    const real t306 = t145*t303;
    const real t307 = t144*t306;
    const real t308 = r_d1*t307;
    const real t309 = t307*v;
    const real t310 = t150*t217;
    const real t311 = t310*t60;
    const real t312 = t228*t238;
    const real t313 = t312*t60;
    const real t314 = 4*t234;
    const real t315 = t231*t314;
    const real t316 = t315*t60;
    const real t317 = Dhat4*t158;
    const real t318 = t160*t317;
    const real t319 = t208*t318;
    const real t320 = t319*t60;
    const real t321 = t164*t317;
    const real t322 = t208*t321;
    const real t323 = r_d1*t322;
    const real t324 = t144*t323;
    const real t325 = t169*t322;
    const real t326 = t171*t219;
    const real t327 = t326*t60;
    const real t328 = t222*t306;
    const real t329 = t328*t60;
    const real t330 = t208*t222;
    const real t331 = t321*t330;
    const real t332 = t331*t60;
    const real t333 = t306*t60;
    const real t334 = L1*t231;
    const real t336 = L1*t312 + L1*t326 + L1*t328 - r_d1*t333 - t182*t322 + t242 + t304*t359 + t310*t359 - t314*t334 + t318*t335 + t323*t60 + t331*t359 + t333*v;
    const real t337 = t241*t79;
    const real t338 = -t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t332;
    const real t339 = t337*t359 - t338;
    const real t340 = Dhat5*t5*nhm_sech2(t263);
    const real t341 = t241*t81;
    const real t342 = L1*t341 + t336;
    const real t343 = -t342;
    const real t344 = t171*t206;
    const real t345 = t335*t344;
    const real t346 = -t2*t306 + t2*t322 + t3*t306 - t3*t322 - t304 - t310 + t312 - t315 + t319 + t326 + t328 - t331 + t345;
    const real t347 = -t336 - t337;
    const real t348 = -t341 - t346;
    const real t349 = -t257;
    const real t350 = t2*t296 + t294 - t296*t3 + t297 - t299 + t334;
    const real t351 = -t229;
    const real t352 = t208*t344;
    const real t354 = t231*t383 - t300;
    const real t355 = t337 + t342;
    const real t357 = t231*t384 - t350;
    const real t358 = r_d1*t272*(r_d1*(-t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t332) + r_d2*t336 + t215 + t222*t343 - t288 + t290 - t291 - t293 + t300*t301 - t302*t340 + t302*t414 + t339*v) + r_d2*t272*(r_d1*t336 + r_d2*t346 + t213 + t222*t348 - t235 + t253 - t287 + t289 - t292 + t301*t350 - t340*t349 + t347*v + t349*t414) + r_d3*t272*(r_d2*t352 + t2*t352 + t208 + t248*t418 + t254 - t3*t352 - t330*t344 - t340*t351 + t351*t414) + r_d4*t272*(t208*t340 + t229 + t419) + r_d5*t420 + t222*t272*(r_d1*t343 + r_d2*t348 + t220*t228 + t222*(t346 + t352*t81) + t225*t79 + t225 + t235 - t237 + t240 + t243 - t246 - t247 - t251 - t259*t340 + t259*t414 + t260*t81 + t287 - t289 + t292 + t301*t357 + t355*v + t421) + t262*(t264*t264)*t426 + t272*t301*(r_d1*t300 + r_d2*t350 + t210*t23 + t222*t357 - t23*v2 - t232*t340 + t232*t414 - t295 + t354*v) + t272*v*(r_d1*t339 + r_d2*t347 + t221 + t222*t355 - t258*t340 + t258*t414 + t260*t79 + t288 - t290 + t291 + t293 + t301*t354 + t353 + v*(t338 + t345*t79)) + t272*v2*(Dhat4*t22*t222*t390*t9 + Dhat4*t22*t391*t9*v - t230*t340 + t230*t414 - t244 - t248 - t255 + t260*t399 + t422) + t272*(p2*t423 - t270)*(-t230 - t340 + t424 + t425*t265.s);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = -t1;
    const real z2d_dot = t4;
    const real z3d = t20;
    const real z3d_dot = t42;
    const real z4d = t43;
    const real z4d_dot = t84;
    const real z9d = t96;
    const real z9d_dot = phi1*(t115*t427*t97*(-Dhat3*NHM_TANH(t118*t119) + p1*t120 - p3*t120 + phi1*t117 + t102*t114 + t106*t116 + t119*t429 + t205 + t430*t85)/(t106*t107*NHM_SQRT(-p1 + t428) + t110*t111*t97) + t117) + t205;
    const real z5d = t209;
    const real z5d_dot = t226;
    const real z6d = t227;
    const real z6d_dot = t261;
    const real z10d = -t273;
    const real z10d_dot = phi2*(t274*t278*t431*(-Dhat6*NHM_TANH(t118*t282) + p2*t280*t437 + p4*t280*t436 + t262*t435 + t280*t285*t438 - t281*t284 + t282*t433 + t286*t434 - t358)/(t111*t274*t279 + t281*t432*NHM_SQRT(-p2 + t428)) - t286) - t358;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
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

int nhm_paper_virtual_hoist(nhm_paper_virtual_hoisted *h, const real p[46])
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
    int i;
    /* the checks of nhm_paper_virtual on p, in its order: fast path, then one by one */
    const real nhm_in = ((((((m + k1) + k2) + ((d1 + d2) + m1)) + (((m2 + A1) + A2) + ((phi1 + phi2) + y01))) +
        ((((y02 + rho) + beta) + ((Cd + w) + Cd1)) + (((Ad1 + Cd2) + Ad2) + (ps + D1)))) + (((((D2 +
        C01) + C02) + ((c01 + c02) + L1)) + (((L2 + L3) + L4) + ((L5 + L6) + L7))) + ((((L8 + L9) +
        q1) + ((q2 + p[39]) + q4)) + (((q5 + p[42]) + eps_v) + (eps_vel + eps_p)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(nhm_min2(A1, A2), phi1), nhm_min2(phi2, y01))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y02, rho), beta), nhm_min2(Cd, w)),
        nhm_min2(nhm_min2(Cd1, Ad1), nhm_min2(Cd2, Ad2)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, L1), L2), nhm_min2(L3, L4)),
        nhm_min2(nhm_min2(nhm_min2(L5, L6), L7), nhm_min2(L8, L9))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q1, q2), p[39]), nhm_min2(q4, q5)),
        nhm_min2(nhm_min2(p[42], eps_v), nhm_min2(eps_vel, eps_p))))))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(nhm_min2(d1, d2), 1 - phi1), nhm_min2(1 - phi2, D1)),
        nhm_min2(nhm_min2(nhm_min2(D2, C01), C02), nhm_min2(c01, c02))))))) {
        if (!nhm_all_finite(p, 46)) {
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
    }
    const real t5 = 1/eps_vel;
    const real t11 = 1/m;
    const real t12 = d1*t11;
    const real t13 = d2*t11;
    const real t14 = k1*t11;
    const real t15 = k2*t11;
    const real t18 = 1/k1;
    const real t19 = m*t18;
    const real t30 = 1/q1;
    const real t31 = t19*t30;
    const real t34 = -t14 - t15;
    const real t38 = -t12 - t13;
    const real t44 = L3*t19;
    const real t52 = L1*t14;
    const real t54 = 1/(eps_vel*eps_vel);
    const real t55 = 2*t54;
    const real t60 = (L1*L1);
    const real t70 = 2*t19;
    const real t79 = -t14 - t15;
    const real t81 = -t12 - t13;
    const real t88 = 1/eps_v;
    const real t90 = 1/m1;
    const real t91 = d1*t90;
    const real t92 = k1*t90;
    const real t93 = A1*t90;
    const real t95 = m1/A1;
    const real t98 = -ps;
    const real t99 = A1*y01;
    const real t103 = NHM_R(1.4142135623730951);
    const real t104 = NHM_SQRT(1/rho);
    const real t105 = t103*t104;
    const real t107 = Cd*w;
    const real t111 = t105*t107;
    const real t112 = beta*c01;
    const real t118 = 1/eps_p;
    const real t138 = 1/(eps_vel*eps_vel*eps_vel);
    const real t144 = (L1*L1*L1);
    const real t200 = -t92;
    const real t203 = -t91;
    const real t207 = 1/k2;
    const real t208 = m*t207;
    const real t216 = 1/q4;
    const real t217 = t208*t216;
    const real t228 = L7*t208;
    const real t236 = L1*t15;
    const real t249 = 2*t208;
    const real t266 = 1/m2;
    const real t267 = d2*t266;
    const real t268 = k2*t266;
    const real t269 = A2*t266;
    const real t271 = 1/A2;
    const real t272 = m2*t271;
    const real t275 = A2*y02;
    const real t283 = beta*c02;
    const real t335 = L1*t208;
    const real t353 = -t268;
    const real t356 = -t267;
    const real t359 = -L1;
    const real t360 = -L2;
    const real t361 = L1 + L2;
    const real t362 = L1*L2 + 1;
    const real t363 = -t34;
    const real t364 = k1*t11;
    const real t365 = -L3;
    const real t366 = -t14;
    const real t367 = -m*t18*t5;
    const real t368 = -L1*m*t18*t5;
    const real t369 = -t19;
    const real t370 = -L3*m*t18;
    const real t371 = -m*t18*t79;
    const real t372 = -m*t18;
    const real t373 = -m*t18*t81;
    const real t374 = -t91;
    const real t375 = -t92;
    const real t376 = C01*t90;
    const real t377 = D1*t90;
    const real t378 = phi1*t93;
    const real t379 = -L4;
    const real t380 = phi1*t99;
    const real t381 = -phi1;
    const real t382 = Ad1*Cd1;
    const real t383 = -t79;
    const real t384 = -t81;
    const real t385 = 3*t19;
    const real t386 = L4*t19;
    const real t387 = t19*t95;
    const real t388 = t203 - t52;
    const real t389 = -t200 - 1;
    const real t390 = 2*t54;
    const real t391 = 2*L1*t54;
    const real t392 = A1*t90;
    const real t393 = D1*t90 - L4 - t203;
    const real t394 = C01*t88*t90;
    const real t395 = -t95/q2;
    const real t396 = -L6;
    const real t397 = L1 + L6;
    const real t398 = L1*L6 + 1;
    const real t399 = k2*t11;
    const real t400 = -L7;
    const real t401 = -t15;
    const real t402 = -m*t207*t5;
    const real t403 = -L1*m*t207*t5;
    const real t404 = -t208;
    const real t405 = -L7*m*t207;
    const real t406 = -m*t207*t79;
    const real t407 = -m*t207;
    const real t408 = -m*t207*t81;
    const real t409 = -t267;
    const real t410 = -t268;
    const real t411 = C02*t266;
    const real t412 = D2*t266;
    const real t413 = -phi2*t269;
    const real t414 = -L8;
    const real t415 = phi2*t275;
    const real t416 = -beta*c02;
    const real t417 = -Ad2*Cd2*beta*t103*t104;
    const real t418 = 3*t208;
    const real t419 = L8*t208;
    const real t420 = t208*t272;
    const real t421 = -t236 + t356;
    const real t422 = -t353 - 1;
    const real t423 = -t269;
    const real t424 = D2*t266 - L8 - t356;
    const real t425 = C02*t266*t88;
    const real t426 = -m2*t271/q5;
    const real t427 = -t107;
    const real t428 = -t98;
    const real t429 = -L5;
    const real t430 = -t93;
    const real t431 = -t105*t107;
    const real t432 = t105*t107;
    const real t433 = -L9;
    const real t434 = -phi2;
    const real t435 = A2*t266;
    const real t436 = -t283;
    const real t437 = beta*c02;
    const real t438 = Ad2*Cd2*beta*t103*t104;
    for (i = 0; i < 46; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t5;
    h->c[1] = t12;
    h->c[2] = t13;
    h->c[3] = t14;
    h->c[4] = t15;
    h->c[5] = t19;
    h->c[6] = t30;
    h->c[7] = t31;
    h->c[8] = t38;
    h->c[9] = t44;
    h->c[10] = t52;
    h->c[11] = t54;
    h->c[12] = t55;
    h->c[13] = t60;
    h->c[14] = t70;
    h->c[15] = t79;
    h->c[16] = t81;
    h->c[17] = t88;
    h->c[18] = t91;
    h->c[19] = t92;
    h->c[20] = t95;
    h->c[21] = t99;
    h->c[22] = t105;
    h->c[23] = t107;
    h->c[24] = t111;
    h->c[25] = t112;
    h->c[26] = t118;
    h->c[27] = t138;
    h->c[28] = t144;
    h->c[29] = t200;
    h->c[30] = t208;
    h->c[31] = t216;
    h->c[32] = t217;
    h->c[33] = t228;
    h->c[34] = t236;
    h->c[35] = t249;
    h->c[36] = t267;
    h->c[37] = t268;
    h->c[38] = t272;
    h->c[39] = t275;
    h->c[40] = t283;
    h->c[41] = t335;
    h->c[42] = t353;
    h->c[43] = t359;
    h->c[44] = t360;
    h->c[45] = t361;
    h->c[46] = t362;
    h->c[47] = t363;
    h->c[48] = t364;
    h->c[49] = t365;
    h->c[50] = t366;
    h->c[51] = t367;
    h->c[52] = t368;
    h->c[53] = t369;
    h->c[54] = t370;
    h->c[55] = t371;
    h->c[56] = t372;
    h->c[57] = t373;
    h->c[58] = t374;
    h->c[59] = t375;
    h->c[60] = t376;
    h->c[61] = t377;
    h->c[62] = t378;
    h->c[63] = t379;
    h->c[64] = t380;
    h->c[65] = t381;
    h->c[66] = t382;
    h->c[67] = t383;
    h->c[68] = t384;
    h->c[69] = t385;
    h->c[70] = t386;
    h->c[71] = t387;
    h->c[72] = t388;
    h->c[73] = t389;
    h->c[74] = t390;
    h->c[75] = t391;
    h->c[76] = t392;
    h->c[77] = t393;
    h->c[78] = t394;
    h->c[79] = t395;
    h->c[80] = t396;
    h->c[81] = t397;
    h->c[82] = t398;
    h->c[83] = t399;
    h->c[84] = t400;
    h->c[85] = t401;
    h->c[86] = t402;
    h->c[87] = t403;
    h->c[88] = t404;
    h->c[89] = t405;
    h->c[90] = t406;
    h->c[91] = t407;
    h->c[92] = t408;
    h->c[93] = t409;
    h->c[94] = t410;
    h->c[95] = t411;
    h->c[96] = t412;
    h->c[97] = t413;
    h->c[98] = t414;
    h->c[99] = t415;
    h->c[100] = t416;
    h->c[101] = t417;
    h->c[102] = t418;
    h->c[103] = t419;
    h->c[104] = t420;
    h->c[105] = t421;
    h->c[106] = t422;
    h->c[107] = t423;
    h->c[108] = t424;
    h->c[109] = t425;
    h->c[110] = t426;
    h->c[111] = t427;
    h->c[112] = t428;
    h->c[113] = t429;
    h->c[114] = t430;
    h->c[115] = t431;
    h->c[116] = t432;
    h->c[117] = t433;
    h->c[118] = t434;
    h->c[119] = t435;
    h->c[120] = t436;
    h->c[121] = t437;
    h->c[122] = t438;
    return NHM_OK;
}

int nhm_paper_virtual_eval(
    const nhm_paper_virtual_hoisted *h,
    const real z[10], const real r[6], const real dhat[6],
    real xd[14])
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
    const real r_d5 = r[5]; /* [m/s^5] */
    const real Dhat1 = dhat[0]; /* [] */
    const real Dhat2 = dhat[1]; /* [] */
    const real Dhat3 = dhat[2]; /* [] */
    const real Dhat4 = dhat[3]; /* [] */
    const real Dhat5 = dhat[4]; /* [] */
    const real Dhat6 = dhat[5]; /* [] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    /* the checks of nhm_paper_virtual but those of p (done by nhm_paper_virtual_hoist), in its order */
    const real nhm_in = (((((x + v) + y1) + ((v1 + y2) + v2)) + (((p3 + p4) + p1) + (p2 + r_d0))) + ((((r_d1 + r_d2)
        + r_d3) + ((r_d4 + r_d5) + Dhat1)) + (((Dhat2 + Dhat3) + Dhat4) + (Dhat5 + Dhat6))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(y01 - NHM_FABS(y1), y02 - NHM_FABS(y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, p4), nhm_min2(p1, p2)), ps - nhm_max2(nhm_max2(p3, p4),
        nhm_max2(p1, p2))))))) {
        if (!nhm_all_finite(z, 10) ||
            !nhm_all_finite(r, 6) ||
            !nhm_all_finite(dhat, 6)) {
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
    const real t0 = r_d0 - x;
    const real t359 = h->c[43];
    const real t1 = -r_d1 + t0*t359;
    const real L1 = h->p[28]; /* [1/s] */
    const real t2 = L1*r_d1;
    const real t3 = L1*v;
    const real t4 = r_d2 + t2 - t3;
    const real t6 = t1 + v;
    const real t5 = h->c[0];
    const real t7 = t5*t6;
    const nhm_tanh_sech2_pair t8 = nhm_tanh_sech2(t7);
    const real t9 = t8.t;
    const real t10 = Dhat1*t9;
    const real t12 = h->c[1];
    const real t13 = h->c[2];
    const real t14 = h->c[3];
    const real t15 = h->c[4];
    const real t16 = t12*v + t13*v + t14*x + t15*x;
    const real t17 = t0 + t16 + t4;
    const real t19 = h->c[5];
    const real t360 = h->c[44];
    const real t20 = t19*(-t10 + t17 + t360*t6);
    const real t21 = r_d3*t19;
    const real t22 = t8.s;
    const real t23 = t22*t5;
    const real t24 = Dhat1*t23;
    const real t361 = h->c[45];
    const real t25 = t24 + t361;
    const real t26 = t19*t25;
    const real t362 = h->c[46];
    const real t27 = L1*t24 + t362;
    const real t28 = t19*t27;
    const real t29 = (t9*t9);
    const real t31 = h->c[7];
    const real t32 = t29*t31;
    const real t33 = t32*t6;
    const real t363 = h->c[47];
    const real t35 = -t27 + t363;
    const real t36 = t19*t35;
    const real t364 = h->c[48];
    const real t37 = -t16 + t364*y1;
    const real t38 = h->c[8];
    const real t39 = t25 + t38;
    const real t40 = -t39;
    const real t41 = t19*t40;
    const real t42 = r_d1*t28 + r_d2*t26 + t21 - t33 + t36*v + t37*t41;
    const real t365 = h->c[49];
    const real t366 = h->c[50];
    const real t43 = t365*(-t20 + y1) + t366*t6 + t42;
    const real t44 = h->c[9];
    const real t45 = t26 + t44;
    const real L3 = h->p[30]; /* [1/s] */
    const real t46 = L3 + t39;
    const real t47 = t19*t23;
    const real t367 = h->c[51];
    const real t368 = h->c[52];
    const real t48 = r_d1*t22*t368 + r_d2*t22*t367 + t3*t47 + t37*t47 + t44*t9;
    const real t49 = -t48;
    const real t30 = h->c[6];
    const real t50 = t30*t9;
    const real t51 = t49*t50;
    const real t53 = L1*t32;
    const real t55 = h->c[12];
    const real t56 = t22*t55;
    const real t57 = t10*t56;
    const real t58 = t19*t37*t57;
    const real t59 = L1*t58;
    const real t61 = t19*t57;
    const real t60 = h->c[13];
    const real t62 = t60*t61;
    const real t63 = t62*v;
    const real t64 = r_d2*t57;
    const real t65 = t19*t64;
    const real t66 = L1*t65;
    const real t67 = r_d1*t62;
    const real t68 = t22*t7;
    const real t69 = t50*t68;
    const real t70 = h->c[14];
    const real t71 = t69*t70;
    const real t72 = L1*t71;
    const real t52 = h->c[10];
    const real t73 = t52 + t53 - t59 - t63 + t66 + t67 + t72;
    const real t74 = L3*t28 + t73;
    const real t75 = t14 + t25*t44 + t28 + t32;
    const real t76 = t2*t57;
    const real t369 = h->c[53];
    const real t77 = t19*t76 + t3*t369*t57 - t58 + t65 + t71;
    const real t78 = t75 + t77;
    const real t370 = h->c[54];
    const real t371 = h->c[55];
    const real t80 = t35*t370 + t371*t40 + t73;
    const real t372 = h->c[56];
    const real t373 = h->c[57];
    const real t82 = t14 + t32 + t35*t372 + t370*t40 + t373*t40 + t77;
    const real t83 = -t82;
    const real t84 = r_d1*t74 + r_d2*t78 + r_d3*t45 + r_d4*t19 + t37*t83 - t46*v1 + t51*t6 - t80*v;
    const real t85 = -t43 + v1;
    const real t86 = t5*t85;
    const real t87 = NHM_TANH(t86);
    const real t88 = h->c[17];
    const nhm_tanh_sech2_pair t89 = nhm_tanh_sech2(t88*v1);
    const real t374 = h->c[58];
    const real t375 = h->c[59];
    const real t376 = h->c[60];
    const real t377 = h->c[61];
    const real t378 = h->c[62];
    const real t91 = h->c[18];
    const real t92 = h->c[19];
    const real t94 = p3*t378 + t374*v + t375*x + t376*t89.t + t377*v1 + t91*v1 + t92*y1;
    const real t379 = h->c[63];
    const real t95 = h->c[20];
    const real t96 = t95*(-Dhat2*t87 + t20 + t379*t85 + t84 + t94 - y1);
    const real t97 = NHM_SQRT(p3);
    const real A1 = h->p[7]; /* [m^2] */
    const real t100 = A1*y1;
    const real t99 = h->c[21];
    const real t101 = 1/(t100 + t99);
    const real beta = h->p[14]; /* [Pa] */
    const real t102 = beta*t101;
    const real t105 = h->c[22];
    const real t106 = t102*t105;
    const real t380 = h->c[64];
    const real t381 = h->c[65];
    const real t108 = 1/(t100*t381 + t380);
    const real t109 = beta*t108;
    const real phi1 = h->p[9]; /* [1] */
    const real t110 = phi1*t109;
    const real t112 = h->c[25];
    const real t113 = t108*t112;
    const real t114 = A1*v1;
    const real t115 = t105*t109;
    const real t382 = h->c[66];
    const real t116 = t382*nhm_ssqrt(p1 - p3);
    const real t117 = p1*t113 - p3*t113 + t110*t114 + t115*t116;
    const real t119 = p1 - t96;
    const real t120 = t101*t112;
    const real t121 = t57*v1;
    const real t122 = L1*t121;
    const real t123 = t21*t57;
    const real t124 = L1*t123;
    const real t125 = L1*t51;
    const real t126 = t30*t49*t68;
    const real t127 = L1*t126;
    const real t128 = t23*t44;
    const real t129 = t19*t9;
    const real t130 = t129*t56;
    const real t131 = r_d2*t130;
    const real t132 = t130*t60;
    const real t133 = t130*t37;
    const real t134 = L1*t128 + L1*t131 + r_d1*t132 - t132*v + t133*t359;
    const real t135 = t50*t6;
    const real t136 = -t74;
    const real t137 = (t22*t22);
    const real t138 = h->c[27];
    const real t139 = r_d2*t138;
    const real t140 = t137*t139;
    const real t141 = Dhat1*t70;
    const real t142 = t140*t141;
    const real t143 = t142*t60;
    const real t145 = t137*t138;
    const real t146 = t141*t145;
    const real t144 = h->c[28];
    const real t147 = t144*t146;
    const real t148 = r_d1*t147;
    const real t149 = t147*v;
    const real t150 = t137*t55*t6;
    const real t151 = t150*t31;
    const real t152 = t151*t60;
    const real t153 = t44*t57;
    const real t154 = t153*t60;
    const real t155 = 4*t50;
    const real t156 = t155*t47;
    const real t157 = t156*t60;
    const real t158 = 4*t22;
    const real t159 = t158*t19;
    const real t160 = t139*t29;
    const real t161 = Dhat1*t160;
    const real t162 = t159*t161;
    const real t163 = t162*t60;
    const real t164 = t138*t29;
    const real t165 = Dhat1*t164;
    const real t166 = t159*t165;
    const real t167 = r_d1*t166;
    const real t168 = t144*t167;
    const real t169 = t144*v;
    const real t170 = t166*t169;
    const real t54 = h->c[11];
    const real t171 = t158*t54;
    const real t172 = t171*t33;
    const real t173 = t172*t60;
    const real t174 = t146*t37;
    const real t175 = t174*t60;
    const real t176 = t159*t37;
    const real t177 = t165*t176;
    const real t178 = t177*t60;
    const real t179 = t146*t60;
    const real t180 = L1*t47;
    const real t181 = L1*t159;
    const real t182 = t60*v;
    const real t183 = L1*t153 + L1*t172 + L1*t174 - r_d1*t179 + t142*t359 + t151*t359 - t155*t180 + t161*t181 - t166*t182 + t167*t60 + t177*t359 + t179*v + t62;
    const real t79 = h->c[15];
    const real t184 = t61*t79;
    const real t185 = -t143 - t148 + t149 - t152 + t154 - t157 + t163 + t168 - t170 + t173 + t175 - t178;
    const real t186 = t184*t359 - t185;
    const real t187 = Dhat2*t5*nhm_sech2(t86);
    const real t81 = h->c[16];
    const real t188 = t61*t81;
    const real t189 = L1*t188 + t183;
    const real t190 = -t189;
    const real t191 = t10*t54;
    const real t192 = t181*t191;
    const real t193 = -t142 - t146*t2 + t146*t3 - t151 + t153 - t156 + t162 + t166*t2 - t166*t3 + t172 + t174 - t177 + t192;
    const real t194 = -t183 - t184;
    const real t195 = -t188 - t193;
    const real t196 = -t78;
    const real t197 = t128 + t130*t2 - t130*t3 + t131 - t133 + t180;
    const real t198 = -t45;
    const real t199 = t159*t191;
    const real t383 = h->c[67];
    const real t201 = -t134 + t383*t47;
    const real t202 = t184 + t189;
    const real t384 = h->c[68];
    const real t204 = -t197 + t384*t47;
    const real t200 = h->c[29];
    const real t385 = h->c[69];
    const real t386 = h->c[70];
    const real t387 = h->c[71];
    const real t388 = h->c[72];
    const real t389 = h->c[73];
    const real t390 = h->c[74];
    const real t391 = h->c[75];
    const real t392 = h->c[76];
    const real t393 = h->c[77];
    const real t394 = h->c[78];
    const real t395 = h->c[79];
    const real t205 = r_d1*t95*(r_d1*(-t143 - t148 + t149 - t152 + t154 - t157 + t163 + t168 - t170 + t173 + t175 - t178) + r_d2*t183 - t122 + t124 - t125 - t127 + t134*t135 - t136*t187 + t136*t379 + t186*v + t190*t37 + t28) + r_d2*t95*(r_d1*t183 + r_d2*t193 - t121 + t123 - t126 + t135*t197 - t187*t196 + t194*v + t195*t37 + t196*t379 + t26 - t51 + t74) + r_d3*t95*(r_d2*t199 - t176*t191 - t187*t198 + t19 + t198*t379 + t199*t2 - t199*t3 + t385*t69 + t75) + r_d4*t95*(t187*t19 + t386 + t45) + r_d5*t387 + t135*t95*(r_d1*t134 + r_d2*t197 - t129 - t187*t48 + t201*v + t204*t37 + t21*t23 - t23*v1 + t379*t48) + t37*t95*(r_d1*t190 + r_d2*t195 + t121 - t123 + t126 + t135*t204 - t187*t82 + t202*v + t35*t44 + t37*(t193 + t199*t81) + t379*t82 + t388 + t41*t79 + t41 + t51 - t53 + t59 + t63 - t66 - t67 - t72 + t81*t83) + t395*t85*(t87*t87) + t95*v*(r_d1*t186 + r_d2*t194 + t122 - t124 + t125 + t127 + t135*t201 - t187*t80 + t200 + t202*t37 + t36 + t379*t80 + t79*t83 + v*(t185 + t192*t79)) + t95*v1*(Dhat1*t22*t37*t390*t9 + Dhat1*t22*t391*t9*v - t187*t46 + t364*t83 + t379*t46 + t389 - t64 - t69 - t76) + t95*(p1*t392 - t94)*(-t187 + t393 + t394*t89.s - t46);
    const real t206 = Dhat4*t9;
    const real t208 = h->c[30];
    const real t396 = h->c[80];
    const real t209 = t208*(t17 - t206 + t396*t6);
    const real t210 = r_d3*t208;
    const real t211 = Dhat4*t23;
    const real t397 = h->c[81];
    const real t212 = t211 + t397;
    const real t213 = t208*t212;
    const real t398 = h->c[82];
    const real t214 = L1*t211 + t398;
    const real t215 = t208*t214;
    const real t217 = h->c[32];
    const real t218 = t217*t29;
    const real t219 = t218*t6;
    const real t220 = -t214 + t363;
    const real t221 = t208*t220;
    const real t399 = h->c[83];
    const real t222 = -t16 + t399*y2;
    const real t223 = t212 + t38;
    const real t224 = -t223;
    const real t225 = t208*t224;
    const real t226 = r_d1*t215 + r_d2*t213 + t210 - t219 + t221*v + t222*t225;
    const real t400 = h->c[84];
    const real t401 = h->c[85];
    const real t227 = t226 + t400*(-t209 + y2) + t401*t6;
    const real t228 = h->c[33];
    const real t229 = t213 + t228;
    const real L7 = h->p[34]; /* [1/s] */
    const real t230 = L7 + t223;
    const real t231 = t208*t23;
    const real t402 = h->c[86];
    const real t403 = h->c[87];
    const real t232 = r_d1*t22*t403 + r_d2*t22*t402 + t222*t231 + t228*t9 + t231*t3;
    const real t233 = -t232;
    const real t216 = h->c[31];
    const real t234 = t216*t9;
    const real t235 = t233*t234;
    const real t237 = L1*t218;
    const real t238 = t206*t56;
    const real t239 = t208*t222*t238;
    const real t240 = L1*t239;
    const real t241 = t208*t238;
    const real t242 = t241*t60;
    const real t243 = t242*v;
    const real t244 = r_d2*t238;
    const real t245 = t208*t244;
    const real t246 = L1*t245;
    const real t247 = r_d1*t242;
    const real t248 = t234*t68;
    const real t249 = h->c[35];
    const real t250 = t248*t249;
    const real t251 = L1*t250;
    const real t236 = h->c[34];
    const real t252 = t236 + t237 - t240 - t243 + t246 + t247 + t251;
    const real t253 = L7*t215 + t252;
    const real t254 = t15 + t212*t228 + t215 + t218;
    const real t255 = t2*t238;
    const real t404 = h->c[88];
    const real t256 = t208*t255 + t238*t3*t404 - t239 + t245 + t250;
    const real t257 = t254 + t256;
    const real t405 = h->c[89];
    const real t406 = h->c[90];
    const real t258 = t220*t405 + t224*t406 + t252;
    const real t407 = h->c[91];
    const real t408 = h->c[92];
    const real t259 = t15 + t218 + t220*t407 + t224*t405 + t224*t408 + t256;
    const real t260 = -t259;
    const real t261 = r_d1*t253 + r_d2*t257 + r_d3*t229 + r_d4*t208 + t222*t260 - t230*v2 + t235*t6 - t258*v;
    const real t262 = -t227 + v2;
    const real t263 = t262*t5;
    const real t264 = NHM_TANH(t263);
    const nhm_tanh_sech2_pair t265 = nhm_tanh_sech2(t88*v2);
    const real t267 = h->c[36];
    const real t268 = h->c[37];
    const real t409 = h->c[93];
    const real t410 = h->c[94];
    const real t411 = h->c[95];
    const real t412 = h->c[96];
    const real t413 = h->c[97];
    const real t270 = p4*t413 + t267*v2 + t268*y2 + t409*v + t410*x + t411*t265.t + t412*v2;
    const real t272 = h->c[38];
    const real t414 = h->c[98];
    const real t273 = t272*(-Dhat5*t264 + t209 + t261 + t262*t414 + t270 - y2);
    const real t274 = NHM_SQRT(p4);
    const real A2 = h->p[8]; /* [m^2] */
    const real t276 = A2*y2;
    const real phi2 = h->p[10]; /* [1] */
    const real t415 = h->c[99];
    const real t277 = 1/(phi2*t276 + t415);
    const real t278 = beta*t277;
    const real t279 = phi2*t278;
    const real t275 = h->c[39];
    const real t280 = 1/(t275 - t276);
    const real t281 = beta*t280;
    const real t282 = p2 + t273;
    const real t284 = A2*v2;
    const real t285 = nhm_ssqrt(p2 - p4);
    const real t283 = h->c[40];
    const real t416 = h->c[100];
    const real t417 = h->c[101];
    const real t286 = p2*t277*t416 + p4*t277*t283 + t277*t285*t417 + t279*t284;
    const real t287 = t238*v2;
    const real t288 = L1*t287;
    const real t289 = t210*t238;
    const real t290 = L1*t289;
    const real t291 = L1*t235;
    const real t292 = t216*t233*t68;
    const real t293 = L1*t292;
    const real t294 = t228*t23;
    const real t295 = t208*t9;
    const real t296 = t295*t56;
    const real t297 = r_d2*t296;
    const real t298 = t296*t60;
    const real t299 = t222*t296;
    const real t300 = L1*t294 + L1*t297 + r_d1*t298 - t298*v + t299*t359;
    const real t301 = t234*t6;
    const real t302 = -t253;
    const real t303 = Dhat4*t249;
    const real t304 = t140*t303;
    const real t305 = t304*t60;
    const real t306 = t145*t303;
    const real t307 = t144*t306;
    const real t308 = r_d1*t307;
    const real t309 = t307*v;
    const real t310 = t150*t217;
    const real t311 = t310*t60;
    const real t312 = t228*t238;
    const real t313 = t312*t60;
    const real t314 = 4*t234;
    const real t315 = t231*t314;
    const real t316 = t315*t60;
    const real t317 = Dhat4*t158;
    const real t318 = t160*t317;
    const real t319 = t208*t318;
    const real t320 = t319*t60;
    const real t321 = t164*t317;
    const real t322 = t208*t321;
    const real t323 = r_d1*t322;
    const real t324 = t144*t323;
    const real t325 = t169*t322;
    const real t326 = t171*t219;
    const real t327 = t326*t60;
    const real t328 = t222*t306;
    const real t329 = t328*t60;
    const real t330 = t208*t222;
    const real t331 = t321*t330;
    const real t332 = t331*t60;
    const real t333 = t306*t60;
    const real t334 = L1*t231;
    const real t335 = h->c[41];
    const real t336 = L1*t312 + L1*t326 + L1*t328 - r_d1*t333 - t182*t322 + t242 + t304*t359 + t310*t359 - t314*t334 + t318*t335 + t323*t60 + t331*t359 + t333*v;
    const real t337 = t241*t79;
    const real t338 = -t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t332;
    const real t339 = t337*t359 - t338;
    const real t340 = Dhat5*t5*nhm_sech2(t263);
    const real t341 = t241*t81;
    const real t342 = L1*t341 + t336;
    const real t343 = -t342;
    const real t344 = t171*t206;
    const real t345 = t335*t344;
    const real t346 = -t2*t306 + t2*t322 + t3*t306 - t3*t322 - t304 - t310 + t312 - t315 + t319 + t326 + t328 - t331 + t345;
    const real t347 = -t336 - t337;
    const real t348 = -t341 - t346;
    const real t349 = -t257;
    const real t350 = t2*t296 + t294 - t296*t3 + t297 - t299 + t334;
    const real t351 = -t229;
    const real t352 = t208*t344;
    const real t354 = t231*t383 - t300;
    const real t355 = t337 + t342;
    const real t357 = t231*t384 - t350;
    const real t353 = h->c[42];
    const real t418 = h->c[102];
    const real t419 = h->c[103];
    const real t420 = h->c[104];
    const real t421 = h->c[105];
    const real t422 = h->c[106];
    const real t423 = h->c[107];
    const real t424 = h->c[108];
    const real t425 = h->c[109];
    const real t426 = h->c[110];
    const real t358 = r_d1*t272*(r_d1*(-t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t332) + r_d2*t336 + t215 + t222*t343 - t288 + t290 - t291 - t293 + t300*t301 - t302*t340 + t302*t414 + t339*v) + r_d2*t272*(r_d1*t336 + r_d2*t346 + t213 + t222*t348 - t235 + t253 - t287 + t289 - t292 + t301*t350 - t340*t349 + t347*v + t349*t414) + r_d3*t272*(r_d2*t352 + t2*t352 + t208 + t248*t418 + t254 - t3*t352 - t330*t344 - t340*t351 + t351*t414) + r_d4*t272*(t208*t340 + t229 + t419) + r_d5*t420 + t222*t272*(r_d1*t343 + r_d2*t348 + t220*t228 + t222*(t346 + t352*t81) + t225*t79 + t225 + t235 - t237 + t240 + t243 - t246 - t247 - t251 - t259*t340 + t259*t414 + t260*t81 + t287 - t289 + t292 + t301*t357 + t355*v + t421) + t262*(t264*t264)*t426 + t272*t301*(r_d1*t300 + r_d2*t350 + t210*t23 + t222*t357 - t23*v2 - t232*t340 + t232*t414 - t295 + t354*v) + t272*v*(r_d1*t339 + r_d2*t347 + t221 + t222*t355 - t258*t340 + t258*t414 + t260*t79 + t288 - t290 + t291 + t293 + t301*t354 + t353 + v*(t338 + t345*t79)) + t272*v2*(Dhat4*t22*t222*t390*t9 + Dhat4*t22*t391*t9*v - t230*t340 + t230*t414 - t244 - t248 - t255 + t260*t399 + t422) + t272*(p2*t423 - t270)*(-t230 - t340 + t424 + t425*t265.s);

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = -t1;
    const real z2d_dot = t4;
    const real z3d = t20;
    const real z3d_dot = t42;
    const real z4d = t43;
    const real z4d_dot = t84;
    const real z9d = t96;
    const real t107 = h->c[23];
    const real t111 = h->c[24];
    const real t118 = h->c[26];
    const real t427 = h->c[111];
    const real t428 = h->c[112];
    const real t429 = h->c[113];
    const real t430 = h->c[114];
    const real z9d_dot = phi1*(t115*t427*t97*(-Dhat3*NHM_TANH(t118*t119) + p1*t120 - p3*t120 + phi1*t117 + t102*t114 + t106*t116 + t119*t429 + t205 + t430*t85)/(t106*t107*NHM_SQRT(-p1 + t428) + t110*t111*t97) + t117) + t205;
    const real z5d = t209;
    const real z5d_dot = t226;
    const real z6d = t227;
    const real z6d_dot = t261;
    const real z10d = -t273;
    const real t431 = h->c[115];
    const real t432 = h->c[116];
    const real t433 = h->c[117];
    const real t434 = h->c[118];
    const real t435 = h->c[119];
    const real t436 = h->c[120];
    const real t437 = h->c[121];
    const real t438 = h->c[122];
    const real z10d_dot = phi2*(t274*t278*t431*(-Dhat6*NHM_TANH(t118*t282) + p2*t280*t437 + p4*t280*t436 + t262*t435 + t280*t285*t438 - t281*t284 + t282*t433 + t286*t434 - t358)/(t111*t274*t279 + t281*t432*NHM_SQRT(-p2 + t428)) - t286) - t358;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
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
