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
/* nhm_paper_ctrl: Control law of the paper design: spool inputs, adaptation and errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 39853 operations (sympy count_ops) before cse, 1304 after, 1116 of them
 * per call of nhm_paper_ctrl_eval (the rest, of parameters only, in nhm_paper_ctrl_hoist).
 * Parameter-only factors grouped before cse: no (1380 operations per call
 * grouped, 1116 not; the form with fewer is emitted, a tie ungrouped). */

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
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(nhm_min2(A1, A2), phi1), nhm_min2(phi2, y01))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y02, rho), beta), nhm_min2(Cd, w)),
        nhm_min2(nhm_min2(nhm_min2(Cd1, Ad1), Cd2), nhm_min2(Ad2, ps)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(L1, L2), L3), nhm_min2(L4, L5)),
        nhm_min2(nhm_min2(nhm_min2(L6, L7), L8), nhm_min2(L9, q1))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q2, q3), q4), nhm_min2(q5, q6)),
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

    /* of parameters only (nhm_paper_ctrl_hoist computes these once) */
    const real t0 = -ps;
    const real t1 = A1*y01;
    const real t5 = NHM_R(1.4142135623730951);
    const real t6 = NHM_SQRT(1/rho);
    const real t7 = t5*t6;
    const real t9 = Cd*w;
    const real t13 = t7*t9;
    const real t14 = 1/k1;
    const real t15 = m*t14;
    const real t16 = m1/A1;
    const real t18 = beta*c01;
    const real t23 = 1/m;
    const real t27 = 1/eps_vel;
    const real t37 = 1/q1;
    const real t40 = k1*t23;
    const real t41 = k2*t23;
    const real t42 = -t40 - t41;
    const real t45 = d1*t23;
    const real t46 = d2*t23;
    const real t49 = -t45 - t46;
    const real t60 = 1/m1;
    const real t61 = A1*t60;
    const real t64 = L3*t15;
    const real t66 = 1/eps_v;
    const real t68 = d1*t60;
    const real t69 = k1*t60;
    const real t71 = -t68;
    const real t79 = 1/(eps_vel*eps_vel);
    const real t85 = t15*t37;
    const real t88 = -t69;
    const real t89 = 2*t79;
    const real t94 = -t45 - t46;
    const real t97 = 2*t15;
    const real t108 = (L1*L1);
    const real t114 = -t40 - t41;
    const real t118 = L1*t40;
    const real t134 = 1/eps_p;
    const real t145 = 1/(eps_vel*eps_vel*eps_vel);
    const real t151 = (L1*L1*L1);
    const real t200 = A2*y02;
    const real t206 = 1/k2;
    const real t207 = m*t206;
    const real t208 = 1/A2;
    const real t209 = m2*t208;
    const real t211 = beta*c02;
    const real t213 = 1/m2;
    const real t220 = 1/q4;
    const real t233 = L7*t207;
    const real t235 = A2*t213;
    const real t237 = d2*t213;
    const real t238 = k2*t213;
    const real t240 = -t237;
    const real t242 = 1/q5;
    const real t250 = t207*t220;
    const real t253 = -t238;
    const real t259 = 2*t207;
    const real t278 = L1*t41;
    const real t333 = L1*t207;
    const real t347 = phi1*t1;
    const real t348 = -phi1;
    const real t349 = Ad1*Cd1;
    const real t350 = L1 + L2;
    const real t351 = L1*L2 + 1;
    const real t352 = -t42;
    const real t353 = k1*t23;
    const real t354 = -L2;
    const real t355 = m*t14*t37;
    const real t356 = -t68;
    const real t357 = -t69;
    const real t358 = C01*t60;
    const real t359 = D1*t60;
    const real t360 = phi1*t61;
    const real t361 = 1/q2;
    const real t362 = -t15;
    const real t363 = -m*t14;
    const real t364 = -L3*m*t14;
    const real t365 = -m*t14*t94;
    const real t366 = -m*t14*t27;
    const real t367 = -L1*m*t14*t27;
    const real t368 = -L1;
    const real t369 = -t114;
    const real t370 = -t94;
    const real t371 = -m*t114*t14;
    const real t372 = -t16;
    const real t373 = -L4;
    const real t374 = phi2*t200;
    const real t375 = beta*phi2;
    const real t376 = L1 + L6;
    const real t377 = L1*L6 + 1;
    const real t378 = k2*t23;
    const real t379 = -L6;
    const real t380 = m*t206*t220;
    const real t381 = -t237;
    const real t382 = -t238;
    const real t383 = C02*t213;
    const real t384 = D2*t213;
    const real t385 = -phi2*t235;
    const real t386 = -t207;
    const real t387 = -m*t206;
    const real t388 = -L7*m*t206;
    const real t389 = -m*t206*t94;
    const real t390 = -m*t206*t27;
    const real t391 = -L1*m*t206*t27;
    const real t392 = -m*t114*t206;
    const real t393 = -L8;
    const real t394 = -t0;
    const real t395 = -L5;
    const real t396 = -t61;
    const real t397 = 3*t15;
    const real t398 = L4*t15;
    const real t399 = t15*t16;
    const real t400 = -t118 + t71;
    const real t401 = -t88 - 1;
    const real t402 = 2*t79;
    const real t403 = 2*L1*t79;
    const real t404 = A1*t60;
    const real t405 = D1*t60 - L4 - t71;
    const real t406 = C01*t60*t66;
    const real t407 = t7*t9;
    const real t408 = -t211;
    const real t409 = beta*c02;
    const real t410 = Ad2*Cd2*beta*t5*t6;
    const real t411 = -L9;
    const real t412 = A2*t213;
    const real t413 = -t209;
    const real t414 = 3*t207;
    const real t415 = L8*t207;
    const real t416 = -t207*t209;
    const real t417 = t240 - t278;
    const real t418 = -t253 - 1;
    const real t419 = -t235;
    const real t420 = D2*t213 - L8 - t240;
    const real t421 = C02*t213*t66;
    const real t422 = m2*t208*t242;
    const real t423 = 1/q3;
    const real t424 = 1/q6;

    /* common subexpressions */
    const real t2 = A1*y1;
    const real t3 = 1/(t1 + t2);
    const real t4 = beta*t3;
    const real t8 = t4*t7;
    const real t10 = 1/(t2*t348 + t347);
    const real t11 = beta*t10;
    const real t12 = phi1*t11;
    const real t17 = A1*v1;
    const real t19 = t18*t3;
    const real t20 = t349*nhm_ssqrt(p1 - p3);
    const real t21 = t10*t18;
    const real t22 = r_d3*t15;
    const real t24 = r_d0 - x;
    const real t25 = -t24;
    const real t26 = L1*t25 - r_d1 + v;
    const real t28 = t26*t27;
    const nhm_tanh_sech2_pair t29 = nhm_tanh_sech2(t28);
    const real t30 = t29.s;
    const real t31 = t27*t30;
    const real t32 = Dhat1*t31;
    const real t33 = t32 + t350;
    const real t34 = t15*t33;
    const real t35 = L1*t32 + t351;
    const real t36 = t15*t35;
    const real t38 = t29.t;
    const real t39 = (t38*t38);
    const real t43 = -t35 + t352;
    const real t44 = t15*t43;
    const real t47 = t40*x + t41*x + t45*v + t46*v;
    const real t48 = t353*y1 - t47;
    const real t50 = t33 + t49;
    const real t51 = -t50;
    const real t52 = t15*t51;
    const real t53 = Dhat1*t38;
    const real t54 = L1*r_d1;
    const real t55 = L1*v;
    const real t56 = r_d2 + t24 + t47 + t54 - t55;
    const real t57 = t15*(t26*t354 - t53 + t56);
    const real t58 = -t57 + y1;
    const real t59 = L3*t58 - r_d1*t36 - r_d2*t34 - t22 + t26*t353 + t26*t355*t39 - t44*v - t48*t52 + v1;
    const real t62 = t27*t59;
    const real t63 = Dhat2*t27*nhm_sech2(t62);
    const real t65 = t34 + t64;
    const nhm_tanh_sech2_pair t67 = nhm_tanh_sech2(t66*v1);
    const real t70 = p3*t360 + t356*v + t357*x + t358*t67.t + t359*v1 + t68*v1 + t69*y1;
    const real t72 = L3 + t50;
    const real t73 = NHM_TANH(t62);
    const real t74 = t361*t59;
    const real t75 = -t65;
    const real t76 = 4*t30;
    const real t77 = t15*t76;
    const real t78 = t48*t77;
    const real t80 = t53*t79;
    const real t81 = t37*t38;
    const real t82 = t28*t30;
    const real t83 = t81*t82;
    const real t84 = t77*t80;
    const real t86 = t39*t85;
    const real t87 = t33*t64 + t36 + t40 + t86;
    const real t90 = t30*t89;
    const real t91 = t53*t90;
    const real t92 = r_d2*t91;
    const real t93 = t54*t91;
    const real t95 = t15*t48*t91;
    const real t96 = t15*t92;
    const real t98 = t83*t97;
    const real t99 = t15*t93 + t362*t55*t91 - t95 + t96 + t98;
    const real t100 = t363*t43 + t364*t51 + t365*t51 + t40 + t86 + t99;
    const real t101 = -t100;
    const real t102 = t15*t38;
    const real t103 = t15*t31;
    const real t104 = r_d1*t30*t367 + r_d2*t30*t366 + t103*t48 + t103*t55 + t38*t64;
    const real t105 = t31*t64;
    const real t106 = t102*t90;
    const real t107 = r_d2*t106;
    const real t109 = t106*t108;
    const real t110 = t106*t48;
    const real t111 = L1*t105 + L1*t107 + r_d1*t109 - t109*v + t110*t368;
    const real t112 = L1*t103;
    const real t113 = t105 + t106*t54 - t106*t55 + t107 - t110 + t112;
    const real t115 = t103*t369 - t111;
    const real t116 = t103*t370 - t113;
    const real t117 = t26*t81;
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
    const real t130 = t127 + t364*t43 + t371*t51;
    const real t131 = -t104;
    const real t132 = t131*t81;
    const real t133 = p1 + t372*(-Dhat2*t73 + r_d1*t128 + r_d2*t129 + r_d3*t65 + r_d4*t15 + t101*t48 - t130*v + t132*t26 + t373*t59 + t57 + t70 - t72*v1 - y1);
    const real t135 = NHM_TANH(t133*t134);
    const real t136 = t91*v1;
    const real t137 = L1*t136;
    const real t138 = t22*t91;
    const real t139 = L1*t138;
    const real t140 = L1*t132;
    const real t141 = t131*t37*t82;
    const real t142 = L1*t141;
    const real t143 = -t128;
    const real t144 = (t30*t30);
    const real t146 = r_d2*t145;
    const real t147 = t144*t146;
    const real t148 = Dhat1*t97;
    const real t149 = t147*t148;
    const real t150 = t108*t149;
    const real t152 = t144*t145;
    const real t153 = t148*t152;
    const real t154 = t151*t153;
    const real t155 = r_d1*t154;
    const real t156 = t154*v;
    const real t157 = t144*t26*t89;
    const real t158 = t157*t85;
    const real t159 = t108*t158;
    const real t160 = t64*t91;
    const real t161 = t108*t160;
    const real t162 = 4*t81;
    const real t163 = t103*t162;
    const real t164 = t108*t163;
    const real t165 = t146*t39;
    const real t166 = Dhat1*t165;
    const real t167 = t166*t77;
    const real t168 = t108*t167;
    const real t169 = t145*t39;
    const real t170 = Dhat1*t169;
    const real t171 = t170*t77;
    const real t172 = r_d1*t171;
    const real t173 = t151*t172;
    const real t174 = t151*v;
    const real t175 = t171*t174;
    const real t176 = t76*t79;
    const real t177 = t176*t26*t86;
    const real t178 = t108*t177;
    const real t179 = t153*t48;
    const real t180 = t108*t179;
    const real t181 = t170*t78;
    const real t182 = t108*t181;
    const real t183 = t108*t153;
    const real t184 = L1*t77;
    const real t185 = t108*v;
    const real t186 = t176*t26;
    const real t187 = L1*t160 + L1*t179 - r_d1*t183 + t108*t172 - t112*t162 + t119*t186 + t122 + t149*t368 + t158*t368 + t166*t184 - t171*t185 + t181*t368 + t183*v;
    const real t188 = t114*t121;
    const real t189 = -t150 - t155 + t156 - t159 + t161 - t164 + t168 + t173 - t175 + t178 + t180 - t182;
    const real t190 = t188*t368 - t189;
    const real t191 = t121*t94;
    const real t192 = L1*t191 + t187;
    const real t193 = -t192;
    const real t194 = t184*t80;
    const real t195 = -t149 - t153*t54 + t153*t55 - t158 + t160 - t163 + t167 + t171*t54 - t171*t55 + t177 + t179 - t181 + t194;
    const real t196 = -t187 - t188;
    const real t197 = -t191 - t195;
    const real t198 = -t129;
    const real t199 = t188 + t192;
    const real t201 = A2*y2;
    const real t202 = 1/(phi2*t201 + t374);
    const real t203 = t202*t375;
    const real t204 = 1/(t200 - t201);
    const real t205 = beta*t204;
    const real t210 = A2*v2;
    const real t212 = nhm_ssqrt(p2 - p4);
    const real t214 = r_d3*t207;
    const real t215 = Dhat4*t31;
    const real t216 = t215 + t376;
    const real t217 = t207*t216;
    const real t218 = L1*t215 + t377;
    const real t219 = t207*t218;
    const real t221 = -t218 + t352;
    const real t222 = t207*t221;
    const real t223 = t378*y2 - t47;
    const real t224 = t216 + t49;
    const real t225 = -t224;
    const real t226 = t207*t225;
    const real t227 = Dhat4*t38;
    const real t228 = t207*(-t227 + t26*t379 + t56);
    const real t229 = -t228 + y2;
    const real t230 = L7*t229 - r_d1*t219 - r_d2*t217 - t214 - t222*v - t223*t226 + t26*t378 + t26*t380*t39 + v2;
    const real t231 = t230*t27;
    const real t232 = Dhat5*t27*nhm_sech2(t231);
    const real t234 = t217 + t233;
    const nhm_tanh_sech2_pair t236 = nhm_tanh_sech2(t66*v2);
    const real t239 = p4*t385 + t237*v2 + t238*y2 + t381*v + t382*x + t383*t236.t + t384*v2;
    const real t241 = L7 + t224;
    const real t243 = NHM_TANH(t231);
    const real t244 = -t234;
    const real t245 = t207*t223;
    const real t246 = t176*t227;
    const real t247 = t220*t38;
    const real t248 = t247*t82;
    const real t249 = t207*t246;
    const real t251 = t250*t39;
    const real t252 = t216*t233 + t219 + t251 + t41;
    const real t254 = t227*t90;
    const real t255 = r_d2*t254;
    const real t256 = t254*t54;
    const real t257 = t207*t223*t254;
    const real t258 = t207*t255;
    const real t260 = t248*t259;
    const real t261 = t207*t256 + t254*t386*t55 - t257 + t258 + t260;
    const real t262 = t221*t387 + t225*t388 + t225*t389 + t251 + t261 + t41;
    const real t263 = -t262;
    const real t264 = t207*t38;
    const real t265 = t207*t31;
    const real t266 = r_d1*t30*t391 + r_d2*t30*t390 + t223*t265 + t233*t38 + t265*t55;
    const real t267 = t233*t31;
    const real t268 = t264*t90;
    const real t269 = r_d2*t268;
    const real t270 = t108*t268;
    const real t271 = t223*t268;
    const real t272 = L1*t267 + L1*t269 + r_d1*t270 - t270*v + t271*t368;
    const real t273 = L1*t265;
    const real t274 = t267 + t268*t54 - t268*t55 + t269 - t271 + t273;
    const real t275 = t265*t369 - t272;
    const real t276 = t265*t370 - t274;
    const real t277 = t247*t26;
    const real t279 = L1*t251;
    const real t280 = L1*t257;
    const real t281 = t207*t254;
    const real t282 = t108*t281;
    const real t283 = t282*v;
    const real t284 = L1*t258;
    const real t285 = r_d1*t282;
    const real t286 = L1*t260;
    const real t287 = t278 + t279 - t280 - t283 + t284 + t285 + t286;
    const real t288 = L7*t219 + t287;
    const real t289 = t252 + t261;
    const real t290 = t221*t388 + t225*t392 + t287;
    const real t291 = -t266;
    const real t292 = t247*t291;
    const real t293 = p2 + t209*(-Dhat5*t243 + r_d1*t288 + r_d2*t289 + r_d3*t234 + r_d4*t207 + t223*t263 + t228 + t230*t393 + t239 - t241*v2 + t26*t292 - t290*v - y2);
    const real t294 = NHM_TANH(t134*t293);
    const real t295 = t254*v2;
    const real t296 = L1*t295;
    const real t297 = t214*t254;
    const real t298 = L1*t297;
    const real t299 = L1*t292;
    const real t300 = t220*t291*t82;
    const real t301 = L1*t300;
    const real t302 = -t288;
    const real t303 = Dhat4*t259;
    const real t304 = t147*t303;
    const real t305 = t108*t304;
    const real t306 = t152*t303;
    const real t307 = t151*t306;
    const real t308 = r_d1*t307;
    const real t309 = t307*v;
    const real t310 = t157*t250;
    const real t311 = t108*t310;
    const real t312 = t233*t254;
    const real t313 = t108*t312;
    const real t314 = 4*t247;
    const real t315 = t265*t314;
    const real t316 = t108*t315;
    const real t317 = Dhat4*t76;
    const real t318 = t165*t317;
    const real t319 = t207*t318;
    const real t320 = t108*t319;
    const real t321 = t169*t317;
    const real t322 = t207*t321;
    const real t323 = r_d1*t322;
    const real t324 = t151*t323;
    const real t325 = t174*t322;
    const real t326 = t176*t251*t26;
    const real t327 = t108*t326;
    const real t328 = t223*t306;
    const real t329 = t108*t328;
    const real t330 = t245*t321;
    const real t331 = t108*t330;
    const real t332 = t108*t306;
    const real t334 = L1*t312 + L1*t328 - r_d1*t332 + t108*t323 - t185*t322 + t186*t279 - t273*t314 + t282 + t304*t368 + t310*t368 + t318*t333 + t330*t368 + t332*v;
    const real t335 = t114*t281;
    const real t336 = -t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t331;
    const real t337 = t335*t368 - t336;
    const real t338 = t281*t94;
    const real t339 = L1*t338 + t334;
    const real t340 = -t339;
    const real t341 = t246*t333;
    const real t342 = -t304 - t306*t54 + t306*t55 - t310 + t312 - t315 + t319 + t322*t54 - t322*t55 + t326 + t328 - t330 + t341;
    const real t343 = -t334 - t335;
    const real t344 = -t338 - t342;
    const real t345 = -t289;
    const real t346 = t335 + t339;

    /* u: spool positions */
    const real u1 = (-Dhat3*t135 + p1*t19 - p3*t19 + phi1*(p1*t21 - p3*t21 + t11*t20*t7 + t12*t17) + r_d1*t16*(r_d1*(-t150 - t155 + t156 - t159 + t161 - t164 + t168 + t173 - t175 + t178 + t180 - t182) + r_d2*t187 + t111*t117 - t137 + t139 - t140 - t142 + t143*t373 - t143*t63 + t190*v + t193*t48 + t36) + r_d2*t16*(r_d1*t187 + r_d2*t195 + t113*t117 + t128 - t132 - t136 + t138 - t141 + t196*v + t197*t48 + t198*t373 - t198*t63 + t34) + r_d3*t16*(r_d2*t84 + t15 + t373*t75 + t397*t83 + t54*t84 - t55*t84 - t63*t75 - t78*t80 + t87) + r_d4*t16*(t15*t63 + t398 + t65) + r_d5*t399 + t117*t16*(r_d1*t111 + r_d2*t113 - t102 + t104*t373 - t104*t63 + t115*v + t116*t48 + t22*t31 - t31*v1) + t133*t395 + t16*t48*(r_d1*t193 + r_d2*t197 + t100*t373 - t100*t63 + t101*t94 + t114*t52 + t116*t117 - t119 + t120 + t123 - t124 - t125 - t126 + t132 + t136 - t138 + t141 + t199*v + t400 + t43*t64 + t48*(t195 + t84*t94) + t52) + t16*v*(r_d1*t190 + r_d2*t196 + t101*t114 + t115*t117 + t130*t373 - t130*t63 + t137 - t139 + t140 + t142 + t199*t48 + t44 + t88 + v*(t114*t194 + t189)) + t16*v1*(Dhat1*t30*t38*t402*t48 + Dhat1*t30*t38*t403*v + t101*t353 + t373*t72 + t401 - t63*t72 - t83 - t92 - t93) + t16*(p1*t404 - t70)*(t405 + t406*t67.s - t63 - t72) + t17*t4 + t20*t8 + t372*(t73*t73)*t74 + t396*t59)/(NHM_SQRT(p3)*t12*t13 + t8*t9*NHM_SQRT(-p1 + t394));
    const real u2 = (-Dhat6*t294 + p2*t204*t409 + p4*t204*t408 + phi2*(p2*t202*t409 + p4*t202*t408 + t202*t212*t410 - t203*t210) + r_d1*t413*(r_d1*(-t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t331) + r_d2*t334 + t219 + t223*t340 - t232*t302 + t272*t277 - t296 + t298 - t299 - t301 + t302*t393 + t337*v) + r_d2*t413*(r_d1*t334 + r_d2*t342 + t217 + t223*t344 - t232*t345 + t274*t277 + t288 - t292 - t295 + t297 - t300 + t343*v + t345*t393) + r_d3*t413*(r_d2*t249 + t207 - t232*t244 + t244*t393 - t245*t246 + t248*t414 + t249*t54 - t249*t55 + t252) + r_d4*t413*(t207*t232 + t234 + t415) + r_d5*t416 + t204*t212*t410 - t205*t210 + t223*t413*(r_d1*t340 + r_d2*t344 + t114*t226 + t221*t233 + t223*(t249*t94 + t342) + t226 - t232*t262 + t262*t393 + t263*t94 + t276*t277 - t279 + t280 + t283 - t284 - t285 - t286 + t292 + t295 - t297 + t300 + t346*v + t417) + t230*(t243*t243)*t422 + t230*t412 + t277*t413*(r_d1*t272 + r_d2*t274 + t214*t31 + t223*t276 - t232*t266 - t264 + t266*t393 + t275*v - t31*v2) + t293*t411 + t413*v*(r_d1*t337 + r_d2*t343 + t114*t263 + t222 + t223*t346 - t232*t290 + t253 + t275*t277 + t290*t393 + t296 - t298 + t299 + t301 + v*(t114*t341 + t336)) + t413*v2*(Dhat4*t223*t30*t38*t402 + Dhat4*t30*t38*t403*v - t232*t241 + t241*t393 - t248 - t255 - t256 + t263*t378 + t418) + t413*(p2*t419 - t239)*(-t232 - t241 + t420 + t421*t236.s))/(NHM_SQRT(p4)*t13*t203 + t205*t407*NHM_SQRT(-p2 + t394));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t117;
    const real dDhat2 = t73*t74;
    const real dDhat3 = t133*t135*t423;
    const real dDhat4 = t277;
    const real dDhat5 = t230*t242*t243;
    const real dDhat6 = t293*t294*t424;

    /* e: tracking and virtual-control errors */
    const real e1 = t25;
    const real e2 = t26;
    const real e3 = t58;
    const real e4 = t59;
    const real e9 = t133;
    const real e5 = t229;
    const real e6 = t230;
    const real e10 = t293;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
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

int nhm_paper_ctrl_hoist(nhm_paper_ctrl_hoisted *h, const real p[46])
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
    const real q3 = p[39]; /* [see Dhat] */
    const real q4 = p[40]; /* [see Dhat] */
    const real q5 = p[41]; /* [see Dhat] */
    const real q6 = p[42]; /* [see Dhat] */
    const real eps_v = p[43]; /* [m/s] */
    const real eps_vel = p[44]; /* [m/s] */
    const real eps_p = p[45]; /* [Pa] */
    int i;
    /* the checks of nhm_paper_ctrl on p, in its order: fast path, then one by one */
    const real nhm_in = ((((((m + k1) + k2) + ((d1 + d2) + m1)) + (((m2 + A1) + A2) + ((phi1 + phi2) + y01))) +
        ((((y02 + rho) + beta) + ((Cd + w) + Cd1)) + (((Ad1 + Cd2) + Ad2) + (ps + D1)))) + (((((D2 +
        C01) + C02) + ((c01 + c02) + L1)) + (((L2 + L3) + L4) + ((L5 + L6) + L7))) + ((((L8 + L9) +
        q1) + ((q2 + q3) + q4)) + (((q5 + q6) + eps_v) + (eps_vel + eps_p)))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(m, k1), k2), nhm_min2(m1, m2)),
        nhm_min2(nhm_min2(nhm_min2(A1, A2), phi1), nhm_min2(phi2, y01))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(y02, rho), beta), nhm_min2(Cd, w)),
        nhm_min2(nhm_min2(Cd1, Ad1), nhm_min2(Cd2, Ad2)))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(nhm_min2(ps, L1), L2), nhm_min2(L3, L4)),
        nhm_min2(nhm_min2(nhm_min2(L5, L6), L7), nhm_min2(L8, L9))),
        nhm_min2(nhm_min2(nhm_min2(nhm_min2(q1, q2), q3), nhm_min2(q4, q5)), nhm_min2(nhm_min2(q6,
        eps_v), nhm_min2(eps_vel, eps_p))))))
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
            !(0 < q3) || /* q3 > 0 */
            !(0 < q4) || /* q4 > 0 */
            !(0 < q5) || /* q5 > 0 */
            !(0 < q6) || /* q6 > 0 */
            !(0 < eps_v) || /* eps_v > 0 */
            !(0 < eps_vel) || /* eps_vel > 0 */
            !(0 < eps_p)) { /* eps_p > 0 */
            return NHM_ERR_PARAM;
        }
    }
    const real t0 = -ps;
    const real t1 = A1*y01;
    const real t5 = NHM_R(1.4142135623730951);
    const real t6 = NHM_SQRT(1/rho);
    const real t7 = t5*t6;
    const real t9 = Cd*w;
    const real t13 = t7*t9;
    const real t14 = 1/k1;
    const real t15 = m*t14;
    const real t16 = m1/A1;
    const real t18 = beta*c01;
    const real t23 = 1/m;
    const real t27 = 1/eps_vel;
    const real t37 = 1/q1;
    const real t40 = k1*t23;
    const real t41 = k2*t23;
    const real t42 = -t40 - t41;
    const real t45 = d1*t23;
    const real t46 = d2*t23;
    const real t49 = -t45 - t46;
    const real t60 = 1/m1;
    const real t61 = A1*t60;
    const real t64 = L3*t15;
    const real t66 = 1/eps_v;
    const real t68 = d1*t60;
    const real t69 = k1*t60;
    const real t71 = -t68;
    const real t79 = 1/(eps_vel*eps_vel);
    const real t85 = t15*t37;
    const real t88 = -t69;
    const real t89 = 2*t79;
    const real t94 = -t45 - t46;
    const real t97 = 2*t15;
    const real t108 = (L1*L1);
    const real t114 = -t40 - t41;
    const real t118 = L1*t40;
    const real t134 = 1/eps_p;
    const real t145 = 1/(eps_vel*eps_vel*eps_vel);
    const real t151 = (L1*L1*L1);
    const real t200 = A2*y02;
    const real t206 = 1/k2;
    const real t207 = m*t206;
    const real t208 = 1/A2;
    const real t209 = m2*t208;
    const real t211 = beta*c02;
    const real t213 = 1/m2;
    const real t220 = 1/q4;
    const real t233 = L7*t207;
    const real t235 = A2*t213;
    const real t237 = d2*t213;
    const real t238 = k2*t213;
    const real t240 = -t237;
    const real t242 = 1/q5;
    const real t250 = t207*t220;
    const real t253 = -t238;
    const real t259 = 2*t207;
    const real t278 = L1*t41;
    const real t333 = L1*t207;
    const real t347 = phi1*t1;
    const real t348 = -phi1;
    const real t349 = Ad1*Cd1;
    const real t350 = L1 + L2;
    const real t351 = L1*L2 + 1;
    const real t352 = -t42;
    const real t353 = k1*t23;
    const real t354 = -L2;
    const real t355 = m*t14*t37;
    const real t356 = -t68;
    const real t357 = -t69;
    const real t358 = C01*t60;
    const real t359 = D1*t60;
    const real t360 = phi1*t61;
    const real t361 = 1/q2;
    const real t362 = -t15;
    const real t363 = -m*t14;
    const real t364 = -L3*m*t14;
    const real t365 = -m*t14*t94;
    const real t366 = -m*t14*t27;
    const real t367 = -L1*m*t14*t27;
    const real t368 = -L1;
    const real t369 = -t114;
    const real t370 = -t94;
    const real t371 = -m*t114*t14;
    const real t372 = -t16;
    const real t373 = -L4;
    const real t374 = phi2*t200;
    const real t375 = beta*phi2;
    const real t376 = L1 + L6;
    const real t377 = L1*L6 + 1;
    const real t378 = k2*t23;
    const real t379 = -L6;
    const real t380 = m*t206*t220;
    const real t381 = -t237;
    const real t382 = -t238;
    const real t383 = C02*t213;
    const real t384 = D2*t213;
    const real t385 = -phi2*t235;
    const real t386 = -t207;
    const real t387 = -m*t206;
    const real t388 = -L7*m*t206;
    const real t389 = -m*t206*t94;
    const real t390 = -m*t206*t27;
    const real t391 = -L1*m*t206*t27;
    const real t392 = -m*t114*t206;
    const real t393 = -L8;
    const real t394 = -t0;
    const real t395 = -L5;
    const real t396 = -t61;
    const real t397 = 3*t15;
    const real t398 = L4*t15;
    const real t399 = t15*t16;
    const real t400 = -t118 + t71;
    const real t401 = -t88 - 1;
    const real t402 = 2*t79;
    const real t403 = 2*L1*t79;
    const real t404 = A1*t60;
    const real t405 = D1*t60 - L4 - t71;
    const real t406 = C01*t60*t66;
    const real t407 = t7*t9;
    const real t408 = -t211;
    const real t409 = beta*c02;
    const real t410 = Ad2*Cd2*beta*t5*t6;
    const real t411 = -L9;
    const real t412 = A2*t213;
    const real t413 = -t209;
    const real t414 = 3*t207;
    const real t415 = L8*t207;
    const real t416 = -t207*t209;
    const real t417 = t240 - t278;
    const real t418 = -t253 - 1;
    const real t419 = -t235;
    const real t420 = D2*t213 - L8 - t240;
    const real t421 = C02*t213*t66;
    const real t422 = m2*t208*t242;
    const real t423 = 1/q3;
    const real t424 = 1/q6;
    for (i = 0; i < 46; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t7;
    h->c[2] = t9;
    h->c[3] = t13;
    h->c[4] = t15;
    h->c[5] = t16;
    h->c[6] = t18;
    h->c[7] = t27;
    h->c[8] = t37;
    h->c[9] = t40;
    h->c[10] = t41;
    h->c[11] = t45;
    h->c[12] = t46;
    h->c[13] = t49;
    h->c[14] = t64;
    h->c[15] = t66;
    h->c[16] = t68;
    h->c[17] = t69;
    h->c[18] = t79;
    h->c[19] = t85;
    h->c[20] = t88;
    h->c[21] = t89;
    h->c[22] = t94;
    h->c[23] = t97;
    h->c[24] = t108;
    h->c[25] = t114;
    h->c[26] = t118;
    h->c[27] = t134;
    h->c[28] = t145;
    h->c[29] = t151;
    h->c[30] = t200;
    h->c[31] = t207;
    h->c[32] = t209;
    h->c[33] = t220;
    h->c[34] = t233;
    h->c[35] = t237;
    h->c[36] = t238;
    h->c[37] = t242;
    h->c[38] = t250;
    h->c[39] = t253;
    h->c[40] = t259;
    h->c[41] = t278;
    h->c[42] = t333;
    h->c[43] = t347;
    h->c[44] = t348;
    h->c[45] = t349;
    h->c[46] = t350;
    h->c[47] = t351;
    h->c[48] = t352;
    h->c[49] = t353;
    h->c[50] = t354;
    h->c[51] = t355;
    h->c[52] = t356;
    h->c[53] = t357;
    h->c[54] = t358;
    h->c[55] = t359;
    h->c[56] = t360;
    h->c[57] = t361;
    h->c[58] = t362;
    h->c[59] = t363;
    h->c[60] = t364;
    h->c[61] = t365;
    h->c[62] = t366;
    h->c[63] = t367;
    h->c[64] = t368;
    h->c[65] = t369;
    h->c[66] = t370;
    h->c[67] = t371;
    h->c[68] = t372;
    h->c[69] = t373;
    h->c[70] = t374;
    h->c[71] = t375;
    h->c[72] = t376;
    h->c[73] = t377;
    h->c[74] = t378;
    h->c[75] = t379;
    h->c[76] = t380;
    h->c[77] = t381;
    h->c[78] = t382;
    h->c[79] = t383;
    h->c[80] = t384;
    h->c[81] = t385;
    h->c[82] = t386;
    h->c[83] = t387;
    h->c[84] = t388;
    h->c[85] = t389;
    h->c[86] = t390;
    h->c[87] = t391;
    h->c[88] = t392;
    h->c[89] = t393;
    h->c[90] = t394;
    h->c[91] = t395;
    h->c[92] = t396;
    h->c[93] = t397;
    h->c[94] = t398;
    h->c[95] = t399;
    h->c[96] = t400;
    h->c[97] = t401;
    h->c[98] = t402;
    h->c[99] = t403;
    h->c[100] = t404;
    h->c[101] = t405;
    h->c[102] = t406;
    h->c[103] = t407;
    h->c[104] = t408;
    h->c[105] = t409;
    h->c[106] = t410;
    h->c[107] = t411;
    h->c[108] = t412;
    h->c[109] = t413;
    h->c[110] = t414;
    h->c[111] = t415;
    h->c[112] = t416;
    h->c[113] = t417;
    h->c[114] = t418;
    h->c[115] = t419;
    h->c[116] = t420;
    h->c[117] = t421;
    h->c[118] = t422;
    h->c[119] = t423;
    h->c[120] = t424;
    return NHM_OK;
}

int nhm_paper_ctrl_eval(
    const nhm_paper_ctrl_hoisted *h,
    const real z[10], const real r[6], const real dhat[6],
    real u[2], real dhat_dot[6], real e[8])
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
    /* the checks of nhm_paper_ctrl but those of p (done by nhm_paper_ctrl_hoist), in its order */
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
    const real A1 = h->p[7]; /* [m^2] */
    const real t2 = A1*y1;
    const real t1 = h->c[0];
    const real t3 = 1/(t1 + t2);
    const real beta = h->p[14]; /* [Pa] */
    const real t4 = beta*t3;
    const real t7 = h->c[1];
    const real t8 = t4*t7;
    const real t347 = h->c[43];
    const real t348 = h->c[44];
    const real t10 = 1/(t2*t348 + t347);
    const real t11 = beta*t10;
    const real phi1 = h->p[9]; /* [1] */
    const real t12 = phi1*t11;
    const real t17 = A1*v1;
    const real t18 = h->c[6];
    const real t19 = t18*t3;
    const real t349 = h->c[45];
    const real t20 = t349*nhm_ssqrt(p1 - p3);
    const real t21 = t10*t18;
    const real t15 = h->c[4];
    const real t22 = r_d3*t15;
    const real t24 = r_d0 - x;
    const real t25 = -t24;
    const real L1 = h->p[28]; /* [1/s] */
    const real t26 = L1*t25 - r_d1 + v;
    const real t27 = h->c[7];
    const real t28 = t26*t27;
    const nhm_tanh_sech2_pair t29 = nhm_tanh_sech2(t28);
    const real t30 = t29.s;
    const real t31 = t27*t30;
    const real t32 = Dhat1*t31;
    const real t350 = h->c[46];
    const real t33 = t32 + t350;
    const real t34 = t15*t33;
    const real t351 = h->c[47];
    const real t35 = L1*t32 + t351;
    const real t36 = t15*t35;
    const real t38 = t29.t;
    const real t39 = (t38*t38);
    const real t352 = h->c[48];
    const real t43 = -t35 + t352;
    const real t44 = t15*t43;
    const real t40 = h->c[9];
    const real t41 = h->c[10];
    const real t45 = h->c[11];
    const real t46 = h->c[12];
    const real t47 = t40*x + t41*x + t45*v + t46*v;
    const real t353 = h->c[49];
    const real t48 = t353*y1 - t47;
    const real t49 = h->c[13];
    const real t50 = t33 + t49;
    const real t51 = -t50;
    const real t52 = t15*t51;
    const real t53 = Dhat1*t38;
    const real t54 = L1*r_d1;
    const real t55 = L1*v;
    const real t56 = r_d2 + t24 + t47 + t54 - t55;
    const real t354 = h->c[50];
    const real t57 = t15*(t26*t354 - t53 + t56);
    const real t58 = -t57 + y1;
    const real L3 = h->p[30]; /* [1/s] */
    const real t355 = h->c[51];
    const real t59 = L3*t58 - r_d1*t36 - r_d2*t34 - t22 + t26*t353 + t26*t355*t39 - t44*v - t48*t52 + v1;
    const real t62 = t27*t59;
    const real t63 = Dhat2*t27*nhm_sech2(t62);
    const real t64 = h->c[14];
    const real t65 = t34 + t64;
    const real t66 = h->c[15];
    const nhm_tanh_sech2_pair t67 = nhm_tanh_sech2(t66*v1);
    const real t356 = h->c[52];
    const real t357 = h->c[53];
    const real t358 = h->c[54];
    const real t359 = h->c[55];
    const real t360 = h->c[56];
    const real t68 = h->c[16];
    const real t69 = h->c[17];
    const real t70 = p3*t360 + t356*v + t357*x + t358*t67.t + t359*v1 + t68*v1 + t69*y1;
    const real t72 = L3 + t50;
    const real t73 = NHM_TANH(t62);
    const real t361 = h->c[57];
    const real t74 = t361*t59;
    const real t75 = -t65;
    const real t76 = 4*t30;
    const real t77 = t15*t76;
    const real t78 = t48*t77;
    const real t79 = h->c[18];
    const real t80 = t53*t79;
    const real t37 = h->c[8];
    const real t81 = t37*t38;
    const real t82 = t28*t30;
    const real t83 = t81*t82;
    const real t84 = t77*t80;
    const real t85 = h->c[19];
    const real t86 = t39*t85;
    const real t87 = t33*t64 + t36 + t40 + t86;
    const real t89 = h->c[21];
    const real t90 = t30*t89;
    const real t91 = t53*t90;
    const real t92 = r_d2*t91;
    const real t93 = t54*t91;
    const real t95 = t15*t48*t91;
    const real t96 = t15*t92;
    const real t97 = h->c[23];
    const real t98 = t83*t97;
    const real t362 = h->c[58];
    const real t99 = t15*t93 + t362*t55*t91 - t95 + t96 + t98;
    const real t363 = h->c[59];
    const real t364 = h->c[60];
    const real t365 = h->c[61];
    const real t100 = t363*t43 + t364*t51 + t365*t51 + t40 + t86 + t99;
    const real t101 = -t100;
    const real t102 = t15*t38;
    const real t103 = t15*t31;
    const real t366 = h->c[62];
    const real t367 = h->c[63];
    const real t104 = r_d1*t30*t367 + r_d2*t30*t366 + t103*t48 + t103*t55 + t38*t64;
    const real t105 = t31*t64;
    const real t106 = t102*t90;
    const real t107 = r_d2*t106;
    const real t108 = h->c[24];
    const real t109 = t106*t108;
    const real t110 = t106*t48;
    const real t368 = h->c[64];
    const real t111 = L1*t105 + L1*t107 + r_d1*t109 - t109*v + t110*t368;
    const real t112 = L1*t103;
    const real t113 = t105 + t106*t54 - t106*t55 + t107 - t110 + t112;
    const real t369 = h->c[65];
    const real t115 = t103*t369 - t111;
    const real t370 = h->c[66];
    const real t116 = t103*t370 - t113;
    const real t117 = t26*t81;
    const real t119 = L1*t86;
    const real t120 = L1*t95;
    const real t121 = t15*t91;
    const real t122 = t108*t121;
    const real t123 = t122*v;
    const real t124 = L1*t96;
    const real t125 = r_d1*t122;
    const real t126 = L1*t98;
    const real t118 = h->c[26];
    const real t127 = t118 + t119 - t120 - t123 + t124 + t125 + t126;
    const real t128 = L3*t36 + t127;
    const real t129 = t87 + t99;
    const real t371 = h->c[67];
    const real t130 = t127 + t364*t43 + t371*t51;
    const real t131 = -t104;
    const real t132 = t131*t81;
    const real t372 = h->c[68];
    const real t373 = h->c[69];
    const real t133 = p1 + t372*(-Dhat2*t73 + r_d1*t128 + r_d2*t129 + r_d3*t65 + r_d4*t15 + t101*t48 - t130*v + t132*t26 + t373*t59 + t57 + t70 - t72*v1 - y1);
    const real t134 = h->c[27];
    const real t135 = NHM_TANH(t133*t134);
    const real t136 = t91*v1;
    const real t137 = L1*t136;
    const real t138 = t22*t91;
    const real t139 = L1*t138;
    const real t140 = L1*t132;
    const real t141 = t131*t37*t82;
    const real t142 = L1*t141;
    const real t143 = -t128;
    const real t144 = (t30*t30);
    const real t145 = h->c[28];
    const real t146 = r_d2*t145;
    const real t147 = t144*t146;
    const real t148 = Dhat1*t97;
    const real t149 = t147*t148;
    const real t150 = t108*t149;
    const real t152 = t144*t145;
    const real t153 = t148*t152;
    const real t151 = h->c[29];
    const real t154 = t151*t153;
    const real t155 = r_d1*t154;
    const real t156 = t154*v;
    const real t157 = t144*t26*t89;
    const real t158 = t157*t85;
    const real t159 = t108*t158;
    const real t160 = t64*t91;
    const real t161 = t108*t160;
    const real t162 = 4*t81;
    const real t163 = t103*t162;
    const real t164 = t108*t163;
    const real t165 = t146*t39;
    const real t166 = Dhat1*t165;
    const real t167 = t166*t77;
    const real t168 = t108*t167;
    const real t169 = t145*t39;
    const real t170 = Dhat1*t169;
    const real t171 = t170*t77;
    const real t172 = r_d1*t171;
    const real t173 = t151*t172;
    const real t174 = t151*v;
    const real t175 = t171*t174;
    const real t176 = t76*t79;
    const real t177 = t176*t26*t86;
    const real t178 = t108*t177;
    const real t179 = t153*t48;
    const real t180 = t108*t179;
    const real t181 = t170*t78;
    const real t182 = t108*t181;
    const real t183 = t108*t153;
    const real t184 = L1*t77;
    const real t185 = t108*v;
    const real t186 = t176*t26;
    const real t187 = L1*t160 + L1*t179 - r_d1*t183 + t108*t172 - t112*t162 + t119*t186 + t122 + t149*t368 + t158*t368 + t166*t184 - t171*t185 + t181*t368 + t183*v;
    const real t114 = h->c[25];
    const real t188 = t114*t121;
    const real t189 = -t150 - t155 + t156 - t159 + t161 - t164 + t168 + t173 - t175 + t178 + t180 - t182;
    const real t190 = t188*t368 - t189;
    const real t94 = h->c[22];
    const real t191 = t121*t94;
    const real t192 = L1*t191 + t187;
    const real t193 = -t192;
    const real t194 = t184*t80;
    const real t195 = -t149 - t153*t54 + t153*t55 - t158 + t160 - t163 + t167 + t171*t54 - t171*t55 + t177 + t179 - t181 + t194;
    const real t196 = -t187 - t188;
    const real t197 = -t191 - t195;
    const real t198 = -t129;
    const real t199 = t188 + t192;
    const real A2 = h->p[8]; /* [m^2] */
    const real t201 = A2*y2;
    const real phi2 = h->p[10]; /* [1] */
    const real t374 = h->c[70];
    const real t202 = 1/(phi2*t201 + t374);
    const real t375 = h->c[71];
    const real t203 = t202*t375;
    const real t200 = h->c[30];
    const real t204 = 1/(t200 - t201);
    const real t205 = beta*t204;
    const real t210 = A2*v2;
    const real t212 = nhm_ssqrt(p2 - p4);
    const real t207 = h->c[31];
    const real t214 = r_d3*t207;
    const real t215 = Dhat4*t31;
    const real t376 = h->c[72];
    const real t216 = t215 + t376;
    const real t217 = t207*t216;
    const real t377 = h->c[73];
    const real t218 = L1*t215 + t377;
    const real t219 = t207*t218;
    const real t221 = -t218 + t352;
    const real t222 = t207*t221;
    const real t378 = h->c[74];
    const real t223 = t378*y2 - t47;
    const real t224 = t216 + t49;
    const real t225 = -t224;
    const real t226 = t207*t225;
    const real t227 = Dhat4*t38;
    const real t379 = h->c[75];
    const real t228 = t207*(-t227 + t26*t379 + t56);
    const real t229 = -t228 + y2;
    const real L7 = h->p[34]; /* [1/s] */
    const real t380 = h->c[76];
    const real t230 = L7*t229 - r_d1*t219 - r_d2*t217 - t214 - t222*v - t223*t226 + t26*t378 + t26*t380*t39 + v2;
    const real t231 = t230*t27;
    const real t232 = Dhat5*t27*nhm_sech2(t231);
    const real t233 = h->c[34];
    const real t234 = t217 + t233;
    const nhm_tanh_sech2_pair t236 = nhm_tanh_sech2(t66*v2);
    const real t237 = h->c[35];
    const real t238 = h->c[36];
    const real t381 = h->c[77];
    const real t382 = h->c[78];
    const real t383 = h->c[79];
    const real t384 = h->c[80];
    const real t385 = h->c[81];
    const real t239 = p4*t385 + t237*v2 + t238*y2 + t381*v + t382*x + t383*t236.t + t384*v2;
    const real t241 = L7 + t224;
    const real t243 = NHM_TANH(t231);
    const real t244 = -t234;
    const real t245 = t207*t223;
    const real t246 = t176*t227;
    const real t220 = h->c[33];
    const real t247 = t220*t38;
    const real t248 = t247*t82;
    const real t249 = t207*t246;
    const real t250 = h->c[38];
    const real t251 = t250*t39;
    const real t252 = t216*t233 + t219 + t251 + t41;
    const real t254 = t227*t90;
    const real t255 = r_d2*t254;
    const real t256 = t254*t54;
    const real t257 = t207*t223*t254;
    const real t258 = t207*t255;
    const real t259 = h->c[40];
    const real t260 = t248*t259;
    const real t386 = h->c[82];
    const real t261 = t207*t256 + t254*t386*t55 - t257 + t258 + t260;
    const real t387 = h->c[83];
    const real t388 = h->c[84];
    const real t389 = h->c[85];
    const real t262 = t221*t387 + t225*t388 + t225*t389 + t251 + t261 + t41;
    const real t263 = -t262;
    const real t264 = t207*t38;
    const real t265 = t207*t31;
    const real t390 = h->c[86];
    const real t391 = h->c[87];
    const real t266 = r_d1*t30*t391 + r_d2*t30*t390 + t223*t265 + t233*t38 + t265*t55;
    const real t267 = t233*t31;
    const real t268 = t264*t90;
    const real t269 = r_d2*t268;
    const real t270 = t108*t268;
    const real t271 = t223*t268;
    const real t272 = L1*t267 + L1*t269 + r_d1*t270 - t270*v + t271*t368;
    const real t273 = L1*t265;
    const real t274 = t267 + t268*t54 - t268*t55 + t269 - t271 + t273;
    const real t275 = t265*t369 - t272;
    const real t276 = t265*t370 - t274;
    const real t277 = t247*t26;
    const real t279 = L1*t251;
    const real t280 = L1*t257;
    const real t281 = t207*t254;
    const real t282 = t108*t281;
    const real t283 = t282*v;
    const real t284 = L1*t258;
    const real t285 = r_d1*t282;
    const real t286 = L1*t260;
    const real t278 = h->c[41];
    const real t287 = t278 + t279 - t280 - t283 + t284 + t285 + t286;
    const real t288 = L7*t219 + t287;
    const real t289 = t252 + t261;
    const real t392 = h->c[88];
    const real t290 = t221*t388 + t225*t392 + t287;
    const real t291 = -t266;
    const real t292 = t247*t291;
    const real t209 = h->c[32];
    const real t393 = h->c[89];
    const real t293 = p2 + t209*(-Dhat5*t243 + r_d1*t288 + r_d2*t289 + r_d3*t234 + r_d4*t207 + t223*t263 + t228 + t230*t393 + t239 - t241*v2 + t26*t292 - t290*v - y2);
    const real t294 = NHM_TANH(t134*t293);
    const real t295 = t254*v2;
    const real t296 = L1*t295;
    const real t297 = t214*t254;
    const real t298 = L1*t297;
    const real t299 = L1*t292;
    const real t300 = t220*t291*t82;
    const real t301 = L1*t300;
    const real t302 = -t288;
    const real t303 = Dhat4*t259;
    const real t304 = t147*t303;
    const real t305 = t108*t304;
    const real t306 = t152*t303;
    const real t307 = t151*t306;
    const real t308 = r_d1*t307;
    const real t309 = t307*v;
    const real t310 = t157*t250;
    const real t311 = t108*t310;
    const real t312 = t233*t254;
    const real t313 = t108*t312;
    const real t314 = 4*t247;
    const real t315 = t265*t314;
    const real t316 = t108*t315;
    const real t317 = Dhat4*t76;
    const real t318 = t165*t317;
    const real t319 = t207*t318;
    const real t320 = t108*t319;
    const real t321 = t169*t317;
    const real t322 = t207*t321;
    const real t323 = r_d1*t322;
    const real t324 = t151*t323;
    const real t325 = t174*t322;
    const real t326 = t176*t251*t26;
    const real t327 = t108*t326;
    const real t328 = t223*t306;
    const real t329 = t108*t328;
    const real t330 = t245*t321;
    const real t331 = t108*t330;
    const real t332 = t108*t306;
    const real t333 = h->c[42];
    const real t334 = L1*t312 + L1*t328 - r_d1*t332 + t108*t323 - t185*t322 + t186*t279 - t273*t314 + t282 + t304*t368 + t310*t368 + t318*t333 + t330*t368 + t332*v;
    const real t335 = t114*t281;
    const real t336 = -t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t331;
    const real t337 = t335*t368 - t336;
    const real t338 = t281*t94;
    const real t339 = L1*t338 + t334;
    const real t340 = -t339;
    const real t341 = t246*t333;
    const real t342 = -t304 - t306*t54 + t306*t55 - t310 + t312 - t315 + t319 + t322*t54 - t322*t55 + t326 + t328 - t330 + t341;
    const real t343 = -t334 - t335;
    const real t344 = -t338 - t342;
    const real t345 = -t289;
    const real t346 = t335 + t339;

    /* u: spool positions */
    const real t13 = h->c[3];
    const real t16 = h->c[5];
    const real t394 = h->c[90];
    const real t395 = h->c[91];
    const real t396 = h->c[92];
    const real t397 = h->c[93];
    const real t398 = h->c[94];
    const real t399 = h->c[95];
    const real t400 = h->c[96];
    const real t401 = h->c[97];
    const real t402 = h->c[98];
    const real t403 = h->c[99];
    const real t404 = h->c[100];
    const real t405 = h->c[101];
    const real t406 = h->c[102];
    const real t88 = h->c[20];
    const real t9 = h->c[2];
    const real u1 = (-Dhat3*t135 + p1*t19 - p3*t19 + phi1*(p1*t21 - p3*t21 + t11*t20*t7 + t12*t17) + r_d1*t16*(r_d1*(-t150 - t155 + t156 - t159 + t161 - t164 + t168 + t173 - t175 + t178 + t180 - t182) + r_d2*t187 + t111*t117 - t137 + t139 - t140 - t142 + t143*t373 - t143*t63 + t190*v + t193*t48 + t36) + r_d2*t16*(r_d1*t187 + r_d2*t195 + t113*t117 + t128 - t132 - t136 + t138 - t141 + t196*v + t197*t48 + t198*t373 - t198*t63 + t34) + r_d3*t16*(r_d2*t84 + t15 + t373*t75 + t397*t83 + t54*t84 - t55*t84 - t63*t75 - t78*t80 + t87) + r_d4*t16*(t15*t63 + t398 + t65) + r_d5*t399 + t117*t16*(r_d1*t111 + r_d2*t113 - t102 + t104*t373 - t104*t63 + t115*v + t116*t48 + t22*t31 - t31*v1) + t133*t395 + t16*t48*(r_d1*t193 + r_d2*t197 + t100*t373 - t100*t63 + t101*t94 + t114*t52 + t116*t117 - t119 + t120 + t123 - t124 - t125 - t126 + t132 + t136 - t138 + t141 + t199*v + t400 + t43*t64 + t48*(t195 + t84*t94) + t52) + t16*v*(r_d1*t190 + r_d2*t196 + t101*t114 + t115*t117 + t130*t373 - t130*t63 + t137 - t139 + t140 + t142 + t199*t48 + t44 + t88 + v*(t114*t194 + t189)) + t16*v1*(Dhat1*t30*t38*t402*t48 + Dhat1*t30*t38*t403*v + t101*t353 + t373*t72 + t401 - t63*t72 - t83 - t92 - t93) + t16*(p1*t404 - t70)*(t405 + t406*t67.s - t63 - t72) + t17*t4 + t20*t8 + t372*(t73*t73)*t74 + t396*t59)/(NHM_SQRT(p3)*t12*t13 + t8*t9*NHM_SQRT(-p1 + t394));
    const real t253 = h->c[39];
    const real t407 = h->c[103];
    const real t408 = h->c[104];
    const real t409 = h->c[105];
    const real t410 = h->c[106];
    const real t411 = h->c[107];
    const real t412 = h->c[108];
    const real t413 = h->c[109];
    const real t414 = h->c[110];
    const real t415 = h->c[111];
    const real t416 = h->c[112];
    const real t417 = h->c[113];
    const real t418 = h->c[114];
    const real t419 = h->c[115];
    const real t420 = h->c[116];
    const real t421 = h->c[117];
    const real t422 = h->c[118];
    const real u2 = (-Dhat6*t294 + p2*t204*t409 + p4*t204*t408 + phi2*(p2*t202*t409 + p4*t202*t408 + t202*t212*t410 - t203*t210) + r_d1*t413*(r_d1*(-t305 - t308 + t309 - t311 + t313 - t316 + t320 + t324 - t325 + t327 + t329 - t331) + r_d2*t334 + t219 + t223*t340 - t232*t302 + t272*t277 - t296 + t298 - t299 - t301 + t302*t393 + t337*v) + r_d2*t413*(r_d1*t334 + r_d2*t342 + t217 + t223*t344 - t232*t345 + t274*t277 + t288 - t292 - t295 + t297 - t300 + t343*v + t345*t393) + r_d3*t413*(r_d2*t249 + t207 - t232*t244 + t244*t393 - t245*t246 + t248*t414 + t249*t54 - t249*t55 + t252) + r_d4*t413*(t207*t232 + t234 + t415) + r_d5*t416 + t204*t212*t410 - t205*t210 + t223*t413*(r_d1*t340 + r_d2*t344 + t114*t226 + t221*t233 + t223*(t249*t94 + t342) + t226 - t232*t262 + t262*t393 + t263*t94 + t276*t277 - t279 + t280 + t283 - t284 - t285 - t286 + t292 + t295 - t297 + t300 + t346*v + t417) + t230*(t243*t243)*t422 + t230*t412 + t277*t413*(r_d1*t272 + r_d2*t274 + t214*t31 + t223*t276 - t232*t266 - t264 + t266*t393 + t275*v - t31*v2) + t293*t411 + t413*v*(r_d1*t337 + r_d2*t343 + t114*t263 + t222 + t223*t346 - t232*t290 + t253 + t275*t277 + t290*t393 + t296 - t298 + t299 + t301 + v*(t114*t341 + t336)) + t413*v2*(Dhat4*t223*t30*t38*t402 + Dhat4*t30*t38*t403*v - t232*t241 + t241*t393 - t248 - t255 - t256 + t263*t378 + t418) + t413*(p2*t419 - t239)*(-t232 - t241 + t420 + t421*t236.s))/(NHM_SQRT(p4)*t13*t203 + t205*t407*NHM_SQRT(-p2 + t394));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t117;
    const real dDhat2 = t73*t74;
    const real t423 = h->c[119];
    const real dDhat3 = t133*t135*t423;
    const real dDhat4 = t277;
    const real t242 = h->c[37];
    const real dDhat5 = t230*t242*t243;
    const real t424 = h->c[120];
    const real dDhat6 = t293*t294*t424;

    /* e: tracking and virtual-control errors */
    const real e1 = t25;
    const real e2 = t26;
    const real e3 = t58;
    const real e4 = t59;
    const real e9 = t133;
    const real e5 = t229;
    const real e6 = t230;
    const real e10 = t293;

    /* defensive: outputs are written all together or not at all; the sum of those that
     * are not an input element (which passed the input check) is finite unless one is not
     * (or it overflows: then the per-element test decides) */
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
