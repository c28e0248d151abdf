/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/function.c.jinja
 *   source     design paper
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:1aa4e6a4285eb388
 *   emitter    nhm_sym/emit/c sha256:83c70e96967fec9d
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_ctrl: Control law of the paper design: spool inputs, adaptation and errors.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 39853 operations (sympy count_ops) before cse, 1747 after, 1380 of them
 * per call of nhm_paper_ctrl_eval (the rest, of parameters only, in nhm_paper_ctrl_hoist). */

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

    /* of parameters only (nhm_paper_ctrl_hoist computes these once) */
    const real t0 = -ps;
    const real t2 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t3 = Cd*t2*w;
    const real t4 = t3;
    const real t5 = A1*phi1;
    const real t7 = m/k1;
    const real t8 = m1/A1;
    const real t9 = beta*c01;
    const real t13 = 1/m1;
    const real t14 = A1*t13;
    const real t15 = -t7;
    const real t16 = 1/m;
    const real t17 = k1*t16;
    const real t18 = t17;
    const real t22 = L1 + L2;
    const real t23 = 1/eps_vel;
    const real t29 = L1*L2 + 1;
    const real t30 = L1*t23;
    const real t31 = t30;
    const real t34 = 1/q1;
    const real t35 = t34*t7;
    const real t39 = -t17;
    const real t40 = k2*t16;
    const real t41 = -t40;
    const real t42 = t39 + t41;
    const real t43 = -t30;
    const real t46 = -L2;
    const real t48 = -L1;
    const real t49 = d1*t16;
    const real t50 = d2*t16;
    const real t51 = t40;
    const real t55 = -t49;
    const real t56 = -t50;
    const real t57 = t55 + t56;
    const real t58 = t22 + t57;
    const real t59 = -t23;
    const real t65 = t8;
    const real t66 = L3*t7;
    const real t67 = t7;
    const real t69 = t23*t7;
    const real t70 = t69;
    const real t73 = d1*t13;
    const real t74 = t73;
    const real t75 = k1*t13;
    const real t76 = t75;
    const real t77 = D1*t13;
    const real t78 = -t73;
    const real t79 = -t75;
    const real t80 = t79;
    const real t81 = t13*t5;
    const real t82 = 1/eps_v;
    const real t85 = C01*t13;
    const real t86 = -L4;
    const real t87 = t49 + t50;
    const real t88 = t48 + t87;
    const real t90 = 1/q2;
    const real t92 = t86;
    const real t94 = t23*t34;
    const real t95 = t7*t94;
    const real t98 = 1/(eps_vel*eps_vel);
    const real t99 = 4*t98;
    const real t100 = t7*t99;
    const real t101 = L1*t100;
    const real t109 = t66;
    const real t112 = 2*t98;
    const real t113 = -t112;
    const real t114 = L3 + t58;
    const real t116 = L1*t112;
    const real t117 = -t116;
    const real t119 = t116;
    const real t121 = -t94;
    const real t122 = t112;
    const real t123 = -t87;
    const real t124 = t123*t7;
    const real t126 = 2*t95;
    const real t127 = t116*t7;
    const real t128 = -t127;
    const real t129 = t112*t7;
    const real t130 = -t129;
    const real t131 = t127;
    const real t132 = t129;
    const real t137 = -t69;
    const real t138 = t30*t7;
    const real t142 = t30*t66;
    const real t144 = (L1*L1);
    const real t145 = t129*t144;
    const real t146 = t145;
    const real t148 = -t145;
    const real t152 = t23*t66;
    const real t154 = -t17 - t40;
    const real t155 = t154*t7;
    const real t159 = -t66;
    const real t163 = L1*t17;
    const real t164 = L1*t34;
    const real t165 = t164*t7;
    const real t166 = t30*t35;
    const real t167 = 2*t166;
    const real t177 = 1/eps_p;
    const real t181 = t30*t34;
    const real t186 = (L1*L1*L1);
    const real t187 = 1/(eps_vel*eps_vel*eps_vel);
    const real t188 = t187*t7;
    const real t189 = 2*t188;
    const real t190 = t186*t189;
    const real t191 = -t190;
    const real t195 = t144*t189;
    const real t196 = -t195;
    const real t198 = t190;
    const real t200 = t112*t35;
    const real t201 = t144*t200;
    const real t203 = t112*t66;
    const real t204 = t144*t203;
    const real t205 = 4*t95;
    const real t206 = t144*t205;
    const real t207 = 4*t188;
    const real t208 = t186*t207;
    const real t209 = t208;
    const real t212 = t144*t207;
    const real t213 = t212;
    const real t215 = -t208;
    const real t217 = t35*t99;
    const real t218 = t144*t217;
    const real t220 = t195;
    const real t222 = -t212;
    const real t225 = L1*t189;
    const real t226 = -t225;
    const real t227 = t112*t165;
    const real t228 = t116*t66;
    const real t229 = 4*t166;
    const real t230 = L1*t207;
    const real t231 = t230;
    const real t232 = t165*t99;
    const real t233 = t225;
    const real t234 = -t230;
    const real t237 = t116*t124;
    const real t240 = -t189;
    const real t241 = t207;
    const real t242 = t189;
    const real t243 = -t207;
    const real t245 = t112*t155;
    const real t250 = L1*t99;
    const real t253 = A2*phi2;
    const real t256 = m/k2;
    const real t257 = m2/A2;
    const real t258 = beta*c02;
    const real t262 = 1/m2;
    const real t263 = A2*t262;
    const real t264 = -t256;
    const real t265 = L1 + L6;
    const real t269 = L1*L6 + 1;
    const real t272 = 1/q4;
    const real t273 = t256*t272;
    const real t277 = -L6;
    const real t281 = t265 + t57;
    const real t286 = -t257;
    const real t287 = L7*t256;
    const real t288 = t256;
    const real t290 = t23*t256;
    const real t291 = t290;
    const real t294 = d2*t262;
    const real t295 = t294;
    const real t296 = k2*t262;
    const real t297 = t296;
    const real t298 = t253*t262;
    const real t299 = D2*t262;
    const real t300 = -t294;
    const real t301 = -t296;
    const real t302 = t301;
    const real t305 = C02*t262;
    const real t306 = -L8;
    const real t308 = 1/q5;
    const real t310 = t306;
    const real t312 = t23*t272;
    const real t313 = t256*t312;
    const real t314 = t256*t99;
    const real t315 = L1*t314;
    const real t322 = t287;
    const real t325 = L7 + t281;
    const real t329 = -t312;
    const real t330 = t123*t256;
    const real t332 = 2*t313;
    const real t333 = t116*t256;
    const real t334 = -t333;
    const real t335 = t112*t256;
    const real t336 = -t335;
    const real t337 = t333;
    const real t338 = t335;
    const real t341 = -t290;
    const real t342 = t256*t30;
    const real t346 = t287*t30;
    const real t347 = t144*t335;
    const real t348 = t347;
    const real t349 = -t347;
    const real t352 = t23*t287;
    const real t354 = t154*t256;
    const real t357 = -t287;
    const real t361 = L1*t40;
    const real t362 = L1*t272;
    const real t363 = t256*t362;
    const real t364 = t273*t30;
    const real t365 = 2*t364;
    const real t378 = t272*t30;
    const real t382 = t187*t256;
    const real t383 = 2*t382;
    const real t384 = t186*t383;
    const real t385 = -t384;
    const real t388 = t144*t383;
    const real t389 = -t388;
    const real t391 = t384;
    const real t393 = t112*t273;
    const real t394 = t144*t393;
    const real t395 = t112*t287;
    const real t396 = t144*t395;
    const real t397 = 4*t313;
    const real t398 = t144*t397;
    const real t399 = 4*t382;
    const real t400 = t186*t399;
    const real t401 = t400;
    const real t404 = t144*t399;
    const real t405 = t404;
    const real t407 = -t400;
    const real t409 = t273*t99;
    const real t410 = t144*t409;
    const real t411 = t388;
    const real t413 = -t404;
    const real t416 = L1*t383;
    const real t417 = -t416;
    const real t418 = t112*t363;
    const real t419 = t116*t287;
    const real t420 = 4*t364;
    const real t421 = L1*t399;
    const real t422 = t421;
    const real t423 = t363*t99;
    const real t424 = t416;
    const real t425 = -t421;
    const real t428 = t116*t330;
    const real t431 = -t383;
    const real t432 = t399;
    const real t433 = t383;
    const real t434 = -t399;
    const real t436 = t112*t354;
    const real t443 = A1*y01;
    const real t444 = t5*y01;
    const real t445 = -t5;
    const real t446 = -t9;
    const real t447 = Ad1*Cd1*t2;
    const real t448 = -t29 - t42;
    const real t449 = -t58;
    const real t450 = -t66;
    const real t451 = -t101;
    const real t452 = -t35;
    const real t453 = -t126;
    const real t454 = -t138;
    const real t455 = -t142;
    const real t456 = -t155*t23;
    const real t457 = -t152;
    const real t458 = -t124*t23;
    const real t459 = -t165;
    const real t460 = -t167;
    const real t461 = -t163;
    const real t462 = -t114;
    const real t463 = -t8;
    const real t464 = -t201;
    const real t465 = -t206;
    const real t466 = -t227;
    const real t467 = -t229;
    const real t468 = -t204;
    const real t469 = -t116*t155;
    const real t470 = -t218;
    const real t471 = -t228;
    const real t472 = -t232;
    const real t473 = -t237;
    const real t474 = -t200;
    const real t475 = -t205;
    const real t476 = -t245;
    const real t477 = -t203;
    const real t478 = -t112*t124;
    const real t479 = -t217;
    const real t480 = -t155;
    const real t481 = -t124;
    const real t482 = t253*y02;
    const real t483 = A2*y02;
    const real t484 = -A2;
    const real t485 = -t258;
    const real t486 = Ad2*Cd2*t2;
    const real t487 = -t269 - t42;
    const real t488 = -t281;
    const real t489 = -t287;
    const real t490 = -t315;
    const real t491 = -t273;
    const real t492 = -t332;
    const real t493 = -t342;
    const real t494 = -t346;
    const real t495 = -t23*t354;
    const real t496 = -t352;
    const real t497 = -t23*t330;
    const real t498 = -t363;
    const real t499 = -t365;
    const real t500 = -t361;
    const real t501 = -t298;
    const real t502 = -t325;
    const real t503 = -t394;
    const real t504 = -t398;
    const real t505 = -t418;
    const real t506 = -t420;
    const real t507 = -t410;
    const real t508 = -t396;
    const real t509 = -t116*t354;
    const real t510 = -t423;
    const real t511 = -t419;
    const real t512 = -t428;
    const real t513 = -t393;
    const real t514 = -t397;
    const real t515 = -t436;
    const real t516 = -t409;
    const real t517 = -t395;
    const real t518 = -t112*t330;
    const real t519 = -t354;
    const real t520 = -t330;
    const real t521 = -t0;
    const real t522 = phi1*t3;
    const real t523 = beta*t5;
    const real t524 = t7*t8;
    const real t525 = -L5;
    const real t526 = -t14;
    const real t527 = -t164;
    const real t528 = -t181;
    const real t529 = -t34;
    const real t530 = -t100;
    const real t531 = 3*t95;
    const real t532 = t17 + t7;
    const real t533 = L4*t7 + t66;
    const real t534 = A1*beta;
    const real t535 = t34*t8;
    const real t536 = t124*t99;
    const real t537 = -t163 - t73;
    const real t538 = -t8*t90;
    const real t539 = t155*t250;
    const real t540 = t75 - 1;
    const real t541 = t82*t85;
    const real t542 = -L3 + t46 + t73 + t77 + t86 + t88;
    const real t543 = -t81;
    const real t544 = -t85;
    const real t545 = -t77;
    const real t546 = phi2*t3;
    const real t547 = -beta*t253;
    const real t548 = -t256*t257;
    const real t549 = -L9;
    const real t550 = -t362;
    const real t551 = -t378;
    const real t552 = -t272;
    const real t553 = -t314;
    const real t554 = 3*t313;
    const real t555 = t256 + t40;
    const real t556 = L8*t256 + t287;
    const real t557 = -t257*t272;
    const real t558 = -A2*beta;
    const real t559 = t330*t99;
    const real t560 = -t294 - t361;
    const real t561 = t257*t308;
    const real t562 = t250*t354;
    const real t563 = t296 - 1;
    const real t564 = t305*t82;
    const real t565 = -L7 + t277 + t294 + t299 + t306 + t88;
    const real t566 = -t263;
    const real t567 = -t305;
    const real t568 = -t299;
    const real t569 = 1/q3;
    const real t570 = 1/q6;

    /* common subexpressions */
    const real t1 = 1/(A1*y1 + t443);
    const real t6 = 1/(t444 + t445*y1);
    const real t10 = p1*t9;
    const real t11 = p3*t446;
    const real t12 = t447*nhm_ssqrt(p1 - p3);
    const real t19 = r_d0 - x;
    const real t20 = -t19;
    const real t21 = L1*t20 - r_d1 + v;
    const nhm_tanh_sech2_pair t24 = nhm_tanh_sech2(t21*t23);
    const real t25 = t24.s;
    const real t26 = Dhat1*t25;
    const real t27 = t23*t26;
    const real t28 = t22 + t27;
    const real t32 = t26*t31 + t29;
    const real t33 = t15*t32;
    const real t36 = t24.t;
    const real t37 = (t36*t36);
    const real t38 = t35*t37;
    const real t44 = t26*t43 + t448;
    const real t45 = t15*t44;
    const real t47 = Dhat1*t36;
    const real t52 = L1*r_d1 + r_d2 + t18*x + t19 + t48*v + t49*v + t50*v + t51*x;
    const real t53 = t21*t46 - t47 + t52;
    const real t54 = t15*t53 + y1;
    const real t60 = t26*t59;
    const real t61 = t449 + t60;
    const real t62 = t39*x + t41*x + t55*v + t56*v;
    const real t63 = t18*y1 + t62;
    const real t64 = L3*t54 + r_d1*t33 + r_d2*t15*t28 + r_d3*t15 + t15*t61*t63 + t18*t21 + t21*t38 + t45*v + v1;
    const real t68 = t28*t67;
    const real t71 = t23*t64;
    const real t72 = Dhat2*nhm_sech2(t71);
    const nhm_tanh_sech2_pair t83 = nhm_tanh_sech2(t82*v1);
    const real t84 = t83.t;
    const real t89 = t59*t72;
    const real t91 = NHM_TANH(t71);
    const real t93 = t15*t28 + t450;
    const real t96 = t25*t36;
    const real t97 = t21*t96;
    const real t102 = t25*t47;
    const real t103 = t101*t102;
    const real t104 = r_d2*t25;
    const real t105 = t104*t47;
    const real t106 = t102*t451;
    const real t107 = t25*t63;
    const real t108 = t107*t47;
    const real t110 = t32*t67;
    const real t111 = t109*t28 + t110 + t38;
    const real t115 = t114 + t27;
    const real t118 = r_d1*t102;
    const real t120 = t102*v;
    const real t125 = t44*t67;
    const real t133 = t105*t130 + t108*t132 + t118*t128 + t120*t131 + t37*t452 + t39 + t453*t97;
    const real t134 = t109*t61 + t124*t61 + t125 + t133;
    const real t135 = t25*t59;
    const real t136 = r_d3*t25;
    const real t139 = t138*t25;
    const real t140 = t25*t454;
    const real t141 = r_d1*t140 + t104*t137 + t107*t70 + t109*t36 + t139*v;
    const real t143 = t104*t36;
    const real t147 = r_d1*t96;
    const real t149 = t96*v;
    const real t150 = t107*t36;
    const real t151 = t128*t150 + t131*t143 + t142*t25 + t146*t147 + t148*t149;
    const real t153 = t128*t149 + t130*t150 + t131*t147 + t132*t143 + t139 + t152*t25;
    const real t156 = t128*t143 + t131*t150 + t146*t149 + t147*t148 + t25*t455 + t25*t456;
    const real t157 = t128*t147 + t130*t143 + t131*t149 + t132*t150 + t140 + t25*t457 + t25*t458;
    const real t158 = t21*t36;
    const real t160 = r_d1*t139 + t104*t70 + t107*t137 + t140*v + t159*t36;
    const real t161 = t160*t36;
    const real t162 = t161*t34;
    const real t168 = t102*t146;
    const real t169 = t102*t148;
    const real t170 = r_d1*t168 + t105*t131 + t108*t128 + t163 + t165*t37 + t167*t97 + t169*v;
    const real t171 = t109*t32 + t170;
    const real t172 = t105*t132 + t108*t130 + t118*t131 + t120*t128 + t126*t97 + t17;
    const real t173 = r_d1*t169 + t105*t128 + t108*t131 + t168*v + t37*t459 + t460*t97;
    const real t174 = t173 + t461;
    const real t175 = t109*t44 + t155*t61;
    const real t176 = p1 + t463*(-Dhat2*t91 + p3*t81 + r_d1*t171 + r_d2*(t111 + t172) + r_d3*(t66 + t68) + r_d4*t67 + t134*t63 + t162*t21 + t53*t67 + t64*t92 + t74*v1 + t76*y1 + t77*v1 + t78*v + t80*x + t84*t85 + v*(t174 + t175) + v1*(t462 + t60) - y1);
    const real t178 = NHM_TANH(t176*t177);
    const real t179 = t102*v1;
    const real t180 = t136*t47;
    const real t182 = t21*t25;
    const real t183 = t160*t182;
    const real t184 = t158*t34;
    const real t185 = t159*t32 + t174;
    const real t192 = (t25*t25);
    const real t193 = Dhat1*t192;
    const real t194 = r_d1*t193;
    const real t197 = r_d2*t193;
    const real t199 = t193*v;
    const real t202 = t192*t21;
    const real t210 = t26*t37;
    const real t211 = r_d1*t210;
    const real t214 = r_d2*t210;
    const real t216 = t210*v;
    const real t219 = t182*t37;
    const real t221 = t193*t63;
    const real t223 = t210*t63;
    const real t224 = t102*t204 + t191*t194 + t196*t197 + t198*t199 + t202*t464 + t209*t211 + t213*t214 + t215*t216 + t218*t219 + t220*t221 + t222*t223 + t465*t96;
    const real t235 = t102*t228 + t168 + t194*t196 + t197*t226 + t199*t220 + t202*t466 + t211*t213 + t214*t231 + t216*t222 + t219*t232 + t221*t233 + t223*t234 + t467*t96;
    const real t236 = t102*t468 + t102*t469 + t191*t199 + t194*t198 + t196*t221 + t197*t220 + t201*t202 + t206*t96 + t209*t216 + t211*t215 + t213*t223 + t214*t222 + t219*t470;
    const real t238 = t102*t471 + t169 + t194*t220 + t196*t199 + t197*t233 + t202*t227 + t211*t222 + t213*t216 + t214*t234 + t219*t472 + t221*t226 + t223*t231 + t229*t96;
    const real t239 = t102*t473 + t238;
    const real t244 = t102*t203 + t103 + t194*t226 + t197*t240 + t199*t233 + t202*t474 + t211*t231 + t214*t241 + t216*t234 + t217*t219 + t221*t242 + t223*t243 + t475*t96;
    const real t246 = t102*t476 + t238;
    const real t247 = t102*t477 + t102*t478 + t106 + t194*t233 + t197*t242 + t199*t226 + t200*t202 + t205*t96 + t211*t234 + t214*t243 + t216*t231 + t219*t479 + t221*t240 + t223*t241;
    const real t248 = t133 + t159*t28 + t33;
    const real t249 = t159*t44 + t170 + t480*t61;
    const real t251 = t102*t237 + t102*t245 + t235;
    const real t252 = t159*t61 + t172 + t38 + t45 + t481*t61;
    const real t254 = 1/(t253*y2 + t482);
    const real t255 = 1/(t483 + t484*y2);
    const real t259 = p2*t258;
    const real t260 = p4*t485;
    const real t261 = t486*nhm_ssqrt(p2 - p4);
    const real t266 = Dhat4*t25;
    const real t267 = t23*t266;
    const real t268 = t265 + t267;
    const real t270 = t266*t31 + t269;
    const real t271 = t264*t270;
    const real t274 = t273*t37;
    const real t275 = t266*t43 + t487;
    const real t276 = t264*t275;
    const real t278 = Dhat4*t36;
    const real t279 = t21*t277 - t278 + t52;
    const real t280 = t264*t279 + y2;
    const real t282 = Dhat4*t135;
    const real t283 = t282 + t488;
    const real t284 = t51*y2 + t62;
    const real t285 = L7*t280 + r_d1*t271 + r_d2*t264*t268 + r_d3*t264 + t21*t274 + t21*t51 + t264*t283*t284 + t276*v + v2;
    const real t289 = t268*t288;
    const real t292 = t23*t285;
    const real t293 = Dhat5*nhm_sech2(t292);
    const nhm_tanh_sech2_pair t303 = nhm_tanh_sech2(t82*v2);
    const real t304 = t303.t;
    const real t307 = t293*t59;
    const real t309 = NHM_TANH(t292);
    const real t311 = t264*t268 + t489;
    const real t316 = t25*t278;
    const real t317 = t315*t316;
    const real t318 = t104*t278;
    const real t319 = t316*t490;
    const real t320 = t25*t284;
    const real t321 = t278*t320;
    const real t323 = t270*t288;
    const real t324 = t268*t322 + t274 + t323;
    const real t326 = t267 + t325;
    const real t327 = r_d1*t316;
    const real t328 = t316*v;
    const real t331 = t275*t288;
    const real t339 = t318*t336 + t321*t338 + t327*t334 + t328*t337 + t37*t491 + t41 + t492*t97;
    const real t340 = t283*t322 + t283*t330 + t331 + t339;
    const real t343 = t25*t342;
    const real t344 = t25*t493;
    const real t345 = r_d1*t344 + t104*t341 + t291*t320 + t322*t36 + t343*v;
    const real t350 = t284*t96;
    const real t351 = t143*t337 + t147*t348 + t149*t349 + t25*t346 + t334*t350;
    const real t353 = t143*t338 + t147*t337 + t149*t334 + t25*t352 + t336*t350 + t343;
    const real t355 = t143*t334 + t147*t349 + t149*t348 + t25*t494 + t25*t495 + t337*t350;
    const real t356 = t143*t336 + t147*t334 + t149*t337 + t25*t496 + t25*t497 + t338*t350 + t344;
    const real t358 = r_d1*t343 + t104*t291 + t320*t341 + t344*v + t357*t36;
    const real t359 = t358*t36;
    const real t360 = t272*t359;
    const real t366 = t316*t348;
    const real t367 = t316*t349;
    const real t368 = r_d1*t366 + t318*t337 + t321*t334 + t361 + t363*t37 + t365*t97 + t367*v;
    const real t369 = t270*t322 + t368;
    const real t370 = t318*t338 + t321*t336 + t327*t337 + t328*t334 + t332*t97 + t40;
    const real t371 = r_d1*t367 + t318*t334 + t321*t337 + t366*v + t37*t498 + t499*t97;
    const real t372 = t371 + t500;
    const real t373 = t275*t322 + t283*t354;
    const real t374 = p2 + t257*(-Dhat5*t309 + p4*t501 + r_d1*t369 + r_d2*(t324 + t370) + r_d3*(t287 + t289) + r_d4*t288 + t21*t360 + t279*t288 + t284*t340 + t285*t310 + t295*v2 + t297*y2 + t299*v2 + t300*v + t302*x + t304*t305 + v*(t372 + t373) + v2*(t282 + t502) - y2);
    const real t375 = NHM_TANH(t177*t374);
    const real t376 = t316*v2;
    const real t377 = t136*t278;
    const real t379 = t182*t358;
    const real t380 = t158*t272;
    const real t381 = t270*t357 + t372;
    const real t386 = Dhat4*t192;
    const real t387 = r_d1*t386;
    const real t390 = r_d2*t386;
    const real t392 = t386*v;
    const real t402 = t266*t37;
    const real t403 = r_d1*t402;
    const real t406 = Dhat4*t104*t37;
    const real t408 = t402*v;
    const real t412 = t284*t386;
    const real t414 = t284*t402;
    const real t415 = t202*t503 + t219*t410 + t316*t396 + t385*t387 + t389*t390 + t391*t392 + t401*t403 + t405*t406 + t407*t408 + t411*t412 + t413*t414 + t504*t96;
    const real t426 = t202*t505 + t219*t423 + t316*t419 + t366 + t387*t389 + t390*t417 + t392*t411 + t403*t405 + t406*t422 + t408*t413 + t412*t424 + t414*t425 + t506*t96;
    const real t427 = t202*t394 + t219*t507 + t316*t508 + t316*t509 + t385*t392 + t387*t391 + t389*t412 + t390*t411 + t398*t96 + t401*t408 + t403*t407 + t405*t414 + t406*t413;
    const real t429 = t202*t418 + t219*t510 + t316*t511 + t367 + t387*t411 + t389*t392 + t390*t424 + t403*t413 + t405*t408 + t406*t425 + t412*t417 + t414*t422 + t420*t96;
    const real t430 = t316*t512 + t429;
    const real t435 = t202*t513 + t219*t409 + t316*t395 + t317 + t387*t417 + t390*t431 + t392*t424 + t403*t422 + t406*t432 + t408*t425 + t412*t433 + t414*t434 + t514*t96;
    const real t437 = t316*t515 + t429;
    const real t438 = t202*t393 + t219*t516 + t316*t517 + t316*t518 + t319 + t387*t424 + t390*t433 + t392*t417 + t397*t96 + t403*t425 + t406*t434 + t408*t422 + t412*t431 + t414*t432;
    const real t439 = t268*t357 + t271 + t339;
    const real t440 = t275*t357 + t283*t519 + t368;
    const real t441 = t316*t428 + t316*t436 + t426;
    const real t442 = t274 + t276 + t283*t357 + t283*t520 + t370;

    /* u: spool positions */
    const real u1 = (-Dhat3*t178 + phi1*(t10*t6 + t11*t6 + t12*t6 + t523*t6*v1) + r_d1*t65*(r_d1*t224 + r_d2*t235 + t110 + t117*t179 + t131*t180 + t151*t184 + t161*t527 + t183*t528 + t185*t89 + t185*t92 + t236*v + t239*t63) + r_d2*t65*(r_d1*t235 + r_d2*t244 + t113*t179 + t121*t183 + t132*t180 + t153*t184 + t161*t529 + t171 + t246*v + t247*t63 + t248*t89 + t248*t92 + t68) + r_d3*t65*(r_d1*t103 + t100*t105 + t106*v + t108*t530 + t111 + t531*t97 + t532 + t89*t93 + t92*t93) + r_d4*t65*(t533 + t68 + t70*t72) + r_d5*t524 + t1*t10 + t1*t11 + t1*t12 + t1*t534*v1 + t158*t535*(r_d1*t151 + r_d2*t153 + t135*v1 + t136*t70 + t141*t89 + t141*t92 + t15*t36 + t156*v + t157*t63) + t176*t525 + t526*t64 + t538*t64*(t91*t91) + t63*t65*(r_d1*t239 + r_d2*t247 + t122*t179 + t123*t134 + t130*t180 + t157*t184 + t162 + t173 + t175 + t183*t94 + t251*v + t252*t89 + t252*t92 + t537 + t61*t67 + t63*(t102*t536 + t244)) + t65*v*(r_d1*t236 + r_d2*t246 + t119*t179 + t125 + t128*t180 + t134*t154 + t156*t184 + t161*t164 + t181*t183 + t249*t89 + t249*t92 + t251*t63 + t79 + v*(t102*t539 + t224)) + t65*v1*(t105*t113 + t108*t122 + t115*t89 + t115*t92 + t117*t118 + t119*t120 + t121*t97 + t134*t18 + t540) + t65*(t541*t83.s + t542 + t60 + t89)*(p1*t14 + p3*t543 + t544*t84 + t545*v1 + t74*v + t76*x + t78*v1 + t80*y1))/(NHM_SQRT(p3)*t522*t6 + t1*t4*NHM_SQRT(-p1 + t521));
    const real u2 = (-Dhat6*t375 + phi2*(t254*t259 + t254*t260 + t254*t261 + t254*t547*v2) + r_d1*t286*(r_d1*t415 + r_d2*t426 + t117*t376 + t284*t430 + t307*t381 + t310*t381 + t323 + t337*t377 + t351*t380 + t359*t550 + t379*t551 + t427*v) + r_d2*t286*(r_d1*t426 + r_d2*t435 + t113*t376 + t284*t438 + t289 + t307*t439 + t310*t439 + t329*t379 + t338*t377 + t353*t380 + t359*t552 + t369 + t437*v) + r_d3*t286*(r_d1*t317 + t307*t311 + t310*t311 + t314*t318 + t319*v + t321*t553 + t324 + t554*t97 + t555) + r_d4*t286*(t289 + t291*t293 + t556) + r_d5*t548 + t158*t557*(r_d1*t351 + r_d2*t353 + t135*v2 + t136*t291 + t264*t36 + t284*t356 + t307*t345 + t310*t345 + t355*v) + t255*t259 + t255*t260 + t255*t261 + t255*t558*v2 + t263*t285 + t284*t286*(r_d1*t430 + r_d2*t438 + t122*t376 + t123*t340 + t283*t288 + t284*(t316*t559 + t435) + t307*t442 + t310*t442 + t312*t379 + t336*t377 + t356*t380 + t360 + t371 + t373 + t441*v + t560) + t285*(t309*t309)*t561 + t286*v*(r_d1*t427 + r_d2*t437 + t119*t376 + t154*t340 + t284*t441 + t301 + t307*t440 + t310*t440 + t331 + t334*t377 + t355*t380 + t359*t362 + t378*t379 + v*(t316*t562 + t415)) + t286*v2*(t113*t318 + t117*t327 + t119*t328 + t122*t321 + t307*t326 + t310*t326 + t329*t97 + t340*t51 + t563) + t286*(t282 + t307 + t564*t303.s + t565)*(p2*t566 + p4*t298 + t295*v + t297*x + t300*v2 + t302*y2 + t304*t567 + t568*v2) + t374*t549)/(NHM_SQRT(p4)*t254*t546 + t255*t4*NHM_SQRT(-p2 + t521));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t184;
    const real dDhat2 = t64*t90*t91;
    const real dDhat3 = t176*t178*t569;
    const real dDhat4 = t380;
    const real dDhat5 = t285*t308*t309;
    const real dDhat6 = t374*t375*t570;

    /* e: tracking and virtual-control errors */
    const real e1 = t20;
    const real e2 = t21;
    const real e3 = t54;
    const real e4 = t64;
    const real e9 = t176;
    const real e5 = t280;
    const real e6 = t285;
    const real e10 = t374;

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
    const real t2 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t3 = Cd*t2*w;
    const real t4 = t3;
    const real t5 = A1*phi1;
    const real t7 = m/k1;
    const real t8 = m1/A1;
    const real t9 = beta*c01;
    const real t13 = 1/m1;
    const real t14 = A1*t13;
    const real t15 = -t7;
    const real t16 = 1/m;
    const real t17 = k1*t16;
    const real t18 = t17;
    const real t22 = L1 + L2;
    const real t23 = 1/eps_vel;
    const real t29 = L1*L2 + 1;
    const real t30 = L1*t23;
    const real t31 = t30;
    const real t34 = 1/q1;
    const real t35 = t34*t7;
    const real t39 = -t17;
    const real t40 = k2*t16;
    const real t41 = -t40;
    const real t42 = t39 + t41;
    const real t43 = -t30;
    const real t46 = -L2;
    const real t48 = -L1;
    const real t49 = d1*t16;
    const real t50 = d2*t16;
    const real t51 = t40;
    const real t55 = -t49;
    const real t56 = -t50;
    const real t57 = t55 + t56;
    const real t58 = t22 + t57;
    const real t59 = -t23;
    const real t65 = t8;
    const real t66 = L3*t7;
    const real t67 = t7;
    const real t69 = t23*t7;
    const real t70 = t69;
    const real t73 = d1*t13;
    const real t74 = t73;
    const real t75 = k1*t13;
    const real t76 = t75;
    const real t77 = D1*t13;
    const real t78 = -t73;
    const real t79 = -t75;
    const real t80 = t79;
    const real t81 = t13*t5;
    const real t82 = 1/eps_v;
    const real t85 = C01*t13;
    const real t86 = -L4;
    const real t87 = t49 + t50;
    const real t88 = t48 + t87;
    const real t90 = 1/q2;
    const real t92 = t86;
    const real t94 = t23*t34;
    const real t95 = t7*t94;
    const real t98 = 1/(eps_vel*eps_vel);
    const real t99 = 4*t98;
    const real t100 = t7*t99;
    const real t101 = L1*t100;
    const real t109 = t66;
    const real t112 = 2*t98;
    const real t113 = -t112;
    const real t114 = L3 + t58;
    const real t116 = L1*t112;
    const real t117 = -t116;
    const real t119 = t116;
    const real t121 = -t94;
    const real t122 = t112;
    const real t123 = -t87;
    const real t124 = t123*t7;
    const real t126 = 2*t95;
    const real t127 = t116*t7;
    const real t128 = -t127;
    const real t129 = t112*t7;
    const real t130 = -t129;
    const real t131 = t127;
    const real t132 = t129;
    const real t137 = -t69;
    const real t138 = t30*t7;
    const real t142 = t30*t66;
    const real t144 = (L1*L1);
    const real t145 = t129*t144;
    const real t146 = t145;
    const real t148 = -t145;
    const real t152 = t23*t66;
    const real t154 = -t17 - t40;
    const real t155 = t154*t7;
    const real t159 = -t66;
    const real t163 = L1*t17;
    const real t164 = L1*t34;
    const real t165 = t164*t7;
    const real t166 = t30*t35;
    const real t167 = 2*t166;
    const real t177 = 1/eps_p;
    const real t181 = t30*t34;
    const real t186 = (L1*L1*L1);
    const real t187 = 1/(eps_vel*eps_vel*eps_vel);
    const real t188 = t187*t7;
    const real t189 = 2*t188;
    const real t190 = t186*t189;
    const real t191 = -t190;
    const real t195 = t144*t189;
    const real t196 = -t195;
    const real t198 = t190;
    const real t200 = t112*t35;
    const real t201 = t144*t200;
    const real t203 = t112*t66;
    const real t204 = t144*t203;
    const real t205 = 4*t95;
    const real t206 = t144*t205;
    const real t207 = 4*t188;
    const real t208 = t186*t207;
    const real t209 = t208;
    const real t212 = t144*t207;
    const real t213 = t212;
    const real t215 = -t208;
    const real t217 = t35*t99;
    const real t218 = t144*t217;
    const real t220 = t195;
    const real t222 = -t212;
    const real t225 = L1*t189;
    const real t226 = -t225;
    const real t227 = t112*t165;
    const real t228 = t116*t66;
    const real t229 = 4*t166;
    const real t230 = L1*t207;
    const real t231 = t230;
    const real t232 = t165*t99;
    const real t233 = t225;
    const real t234 = -t230;
    const real t237 = t116*t124;
    const real t240 = -t189;
    const real t241 = t207;
    const real t242 = t189;
    const real t243 = -t207;
    const real t245 = t112*t155;
    const real t250 = L1*t99;
    const real t253 = A2*phi2;
    const real t256 = m/k2;
    const real t257 = m2/A2;
    const real t258 = beta*c02;
    const real t262 = 1/m2;
    const real t263 = A2*t262;
    const real t264 = -t256;
    const real t265 = L1 + L6;
    const real t269 = L1*L6 + 1;
    const real t272 = 1/q4;
    const real t273 = t256*t272;
    const real t277 = -L6;
    const real t281 = t265 + t57;
    const real t286 = -t257;
    const real t287 = L7*t256;
    const real t288 = t256;
    const real t290 = t23*t256;
    const real t291 = t290;
    const real t294 = d2*t262;
    const real t295 = t294;
    const real t296 = k2*t262;
    const real t297 = t296;
    const real t298 = t253*t262;
    const real t299 = D2*t262;
    const real t300 = -t294;
    const real t301 = -t296;
    const real t302 = t301;
    const real t305 = C02*t262;
    const real t306 = -L8;
    const real t308 = 1/q5;
    const real t310 = t306;
    const real t312 = t23*t272;
    const real t313 = t256*t312;
    const real t314 = t256*t99;
    const real t315 = L1*t314;
    const real t322 = t287;
    const real t325 = L7 + t281;
    const real t329 = -t312;
    const real t330 = t123*t256;
    const real t332 = 2*t313;
    const real t333 = t116*t256;
    const real t334 = -t333;
    const real t335 = t112*t256;
    const real t336 = -t335;
    const real t337 = t333;
    const real t338 = t335;
    const real t341 = -t290;
    const real t342 = t256*t30;
    const real t346 = t287*t30;
    const real t347 = t144*t335;
    const real t348 = t347;
    const real t349 = -t347;
    const real t352 = t23*t287;
    const real t354 = t154*t256;
    const real t357 = -t287;
    const real t361 = L1*t40;
    const real t362 = L1*t272;
    const real t363 = t256*t362;
    const real t364 = t273*t30;
    const real t365 = 2*t364;
    const real t378 = t272*t30;
    const real t382 = t187*t256;
    const real t383 = 2*t382;
    const real t384 = t186*t383;
    const real t385 = -t384;
    const real t388 = t144*t383;
    const real t389 = -t388;
    const real t391 = t384;
    const real t393 = t112*t273;
    const real t394 = t144*t393;
    const real t395 = t112*t287;
    const real t396 = t144*t395;
    const real t397 = 4*t313;
    const real t398 = t144*t397;
    const real t399 = 4*t382;
    const real t400 = t186*t399;
    const real t401 = t400;
    const real t404 = t144*t399;
    const real t405 = t404;
    const real t407 = -t400;
    const real t409 = t273*t99;
    const real t410 = t144*t409;
    const real t411 = t388;
    const real t413 = -t404;
    const real t416 = L1*t383;
    const real t417 = -t416;
    const real t418 = t112*t363;
    const real t419 = t116*t287;
    const real t420 = 4*t364;
    const real t421 = L1*t399;
    const real t422 = t421;
    const real t423 = t363*t99;
    const real t424 = t416;
    const real t425 = -t421;
    const real t428 = t116*t330;
    const real t431 = -t383;
    const real t432 = t399;
    const real t433 = t383;
    const real t434 = -t399;
    const real t436 = t112*t354;
    const real t443 = A1*y01;
    const real t444 = t5*y01;
    const real t445 = -t5;
    const real t446 = -t9;
    const real t447 = Ad1*Cd1*t2;
    const real t448 = -t29 - t42;
    const real t449 = -t58;
    const real t450 = -t66;
    const real t451 = -t101;
    const real t452 = -t35;
    const real t453 = -t126;
    const real t454 = -t138;
    const real t455 = -t142;
    const real t456 = -t155*t23;
    const real t457 = -t152;
    const real t458 = -t124*t23;
    const real t459 = -t165;
    const real t460 = -t167;
    const real t461 = -t163;
    const real t462 = -t114;
    const real t463 = -t8;
    const real t464 = -t201;
    const real t465 = -t206;
    const real t466 = -t227;
    const real t467 = -t229;
    const real t468 = -t204;
    const real t469 = -t116*t155;
    const real t470 = -t218;
    const real t471 = -t228;
    const real t472 = -t232;
    const real t473 = -t237;
    const real t474 = -t200;
    const real t475 = -t205;
    const real t476 = -t245;
    const real t477 = -t203;
    const real t478 = -t112*t124;
    const real t479 = -t217;
    const real t480 = -t155;
    const real t481 = -t124;
    const real t482 = t253*y02;
    const real t483 = A2*y02;
    const real t484 = -A2;
    const real t485 = -t258;
    const real t486 = Ad2*Cd2*t2;
    const real t487 = -t269 - t42;
    const real t488 = -t281;
    const real t489 = -t287;
    const real t490 = -t315;
    const real t491 = -t273;
    const real t492 = -t332;
    const real t493 = -t342;
    const real t494 = -t346;
    const real t495 = -t23*t354;
    const real t496 = -t352;
    const real t497 = -t23*t330;
    const real t498 = -t363;
    const real t499 = -t365;
    const real t500 = -t361;
    const real t501 = -t298;
    const real t502 = -t325;
    const real t503 = -t394;
    const real t504 = -t398;
    const real t505 = -t418;
    const real t506 = -t420;
    const real t507 = -t410;
    const real t508 = -t396;
    const real t509 = -t116*t354;
    const real t510 = -t423;
    const real t511 = -t419;
    const real t512 = -t428;
    const real t513 = -t393;
    const real t514 = -t397;
    const real t515 = -t436;
    const real t516 = -t409;
    const real t517 = -t395;
    const real t518 = -t112*t330;
    const real t519 = -t354;
    const real t520 = -t330;
    const real t521 = -t0;
    const real t522 = phi1*t3;
    const real t523 = beta*t5;
    const real t524 = t7*t8;
    const real t525 = -L5;
    const real t526 = -t14;
    const real t527 = -t164;
    const real t528 = -t181;
    const real t529 = -t34;
    const real t530 = -t100;
    const real t531 = 3*t95;
    const real t532 = t17 + t7;
    const real t533 = L4*t7 + t66;
    const real t534 = A1*beta;
    const real t535 = t34*t8;
    const real t536 = t124*t99;
    const real t537 = -t163 - t73;
    const real t538 = -t8*t90;
    const real t539 = t155*t250;
    const real t540 = t75 - 1;
    const real t541 = t82*t85;
    const real t542 = -L3 + t46 + t73 + t77 + t86 + t88;
    const real t543 = -t81;
    const real t544 = -t85;
    const real t545 = -t77;
    const real t546 = phi2*t3;
    const real t547 = -beta*t253;
    const real t548 = -t256*t257;
    const real t549 = -L9;
    const real t550 = -t362;
    const real t551 = -t378;
    const real t552 = -t272;
    const real t553 = -t314;
    const real t554 = 3*t313;
    const real t555 = t256 + t40;
    const real t556 = L8*t256 + t287;
    const real t557 = -t257*t272;
    const real t558 = -A2*beta;
    const real t559 = t330*t99;
    const real t560 = -t294 - t361;
    const real t561 = t257*t308;
    const real t562 = t250*t354;
    const real t563 = t296 - 1;
    const real t564 = t305*t82;
    const real t565 = -L7 + t277 + t294 + t299 + t306 + t88;
    const real t566 = -t263;
    const real t567 = -t305;
    const real t568 = -t299;
    const real t569 = 1/q3;
    const real t570 = 1/q6;
    for (i = 0; i < 46; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t4;
    h->c[1] = t9;
    h->c[2] = t14;
    h->c[3] = t15;
    h->c[4] = t17;
    h->c[5] = t18;
    h->c[6] = t22;
    h->c[7] = t23;
    h->c[8] = t29;
    h->c[9] = t31;
    h->c[10] = t34;
    h->c[11] = t35;
    h->c[12] = t39;
    h->c[13] = t40;
    h->c[14] = t41;
    h->c[15] = t43;
    h->c[16] = t46;
    h->c[17] = t48;
    h->c[18] = t49;
    h->c[19] = t50;
    h->c[20] = t51;
    h->c[21] = t55;
    h->c[22] = t56;
    h->c[23] = t59;
    h->c[24] = t65;
    h->c[25] = t66;
    h->c[26] = t67;
    h->c[27] = t70;
    h->c[28] = t74;
    h->c[29] = t76;
    h->c[30] = t77;
    h->c[31] = t78;
    h->c[32] = t79;
    h->c[33] = t80;
    h->c[34] = t81;
    h->c[35] = t82;
    h->c[36] = t85;
    h->c[37] = t90;
    h->c[38] = t92;
    h->c[39] = t94;
    h->c[40] = t100;
    h->c[41] = t101;
    h->c[42] = t109;
    h->c[43] = t113;
    h->c[44] = t114;
    h->c[45] = t117;
    h->c[46] = t119;
    h->c[47] = t121;
    h->c[48] = t122;
    h->c[49] = t123;
    h->c[50] = t124;
    h->c[51] = t126;
    h->c[52] = t128;
    h->c[53] = t130;
    h->c[54] = t131;
    h->c[55] = t132;
    h->c[56] = t137;
    h->c[57] = t138;
    h->c[58] = t142;
    h->c[59] = t146;
    h->c[60] = t148;
    h->c[61] = t152;
    h->c[62] = t154;
    h->c[63] = t155;
    h->c[64] = t159;
    h->c[65] = t163;
    h->c[66] = t164;
    h->c[67] = t165;
    h->c[68] = t167;
    h->c[69] = t177;
    h->c[70] = t181;
    h->c[71] = t191;
    h->c[72] = t196;
    h->c[73] = t198;
    h->c[74] = t200;
    h->c[75] = t201;
    h->c[76] = t203;
    h->c[77] = t204;
    h->c[78] = t205;
    h->c[79] = t206;
    h->c[80] = t209;
    h->c[81] = t213;
    h->c[82] = t215;
    h->c[83] = t217;
    h->c[84] = t218;
    h->c[85] = t220;
    h->c[86] = t222;
    h->c[87] = t226;
    h->c[88] = t227;
    h->c[89] = t228;
    h->c[90] = t229;
    h->c[91] = t231;
    h->c[92] = t232;
    h->c[93] = t233;
    h->c[94] = t234;
    h->c[95] = t237;
    h->c[96] = t240;
    h->c[97] = t241;
    h->c[98] = t242;
    h->c[99] = t243;
    h->c[100] = t245;
    h->c[101] = t253;
    h->c[102] = t257;
    h->c[103] = t258;
    h->c[104] = t263;
    h->c[105] = t264;
    h->c[106] = t265;
    h->c[107] = t269;
    h->c[108] = t272;
    h->c[109] = t273;
    h->c[110] = t277;
    h->c[111] = t286;
    h->c[112] = t287;
    h->c[113] = t288;
    h->c[114] = t291;
    h->c[115] = t295;
    h->c[116] = t297;
    h->c[117] = t298;
    h->c[118] = t299;
    h->c[119] = t300;
    h->c[120] = t301;
    h->c[121] = t302;
    h->c[122] = t305;
    h->c[123] = t308;
    h->c[124] = t310;
    h->c[125] = t312;
    h->c[126] = t314;
    h->c[127] = t315;
    h->c[128] = t322;
    h->c[129] = t325;
    h->c[130] = t329;
    h->c[131] = t330;
    h->c[132] = t332;
    h->c[133] = t334;
    h->c[134] = t336;
    h->c[135] = t337;
    h->c[136] = t338;
    h->c[137] = t341;
    h->c[138] = t342;
    h->c[139] = t346;
    h->c[140] = t348;
    h->c[141] = t349;
    h->c[142] = t352;
    h->c[143] = t354;
    h->c[144] = t357;
    h->c[145] = t361;
    h->c[146] = t362;
    h->c[147] = t363;
    h->c[148] = t365;
    h->c[149] = t378;
    h->c[150] = t385;
    h->c[151] = t389;
    h->c[152] = t391;
    h->c[153] = t393;
    h->c[154] = t394;
    h->c[155] = t395;
    h->c[156] = t396;
    h->c[157] = t397;
    h->c[158] = t398;
    h->c[159] = t401;
    h->c[160] = t405;
    h->c[161] = t407;
    h->c[162] = t409;
    h->c[163] = t410;
    h->c[164] = t411;
    h->c[165] = t413;
    h->c[166] = t417;
    h->c[167] = t418;
    h->c[168] = t419;
    h->c[169] = t420;
    h->c[170] = t422;
    h->c[171] = t423;
    h->c[172] = t424;
    h->c[173] = t425;
    h->c[174] = t428;
    h->c[175] = t431;
    h->c[176] = t432;
    h->c[177] = t433;
    h->c[178] = t434;
    h->c[179] = t436;
    h->c[180] = t443;
    h->c[181] = t444;
    h->c[182] = t445;
    h->c[183] = t446;
    h->c[184] = t447;
    h->c[185] = t448;
    h->c[186] = t449;
    h->c[187] = t450;
    h->c[188] = t451;
    h->c[189] = t452;
    h->c[190] = t453;
    h->c[191] = t454;
    h->c[192] = t455;
    h->c[193] = t456;
    h->c[194] = t457;
    h->c[195] = t458;
    h->c[196] = t459;
    h->c[197] = t460;
    h->c[198] = t461;
    h->c[199] = t462;
    h->c[200] = t463;
    h->c[201] = t464;
    h->c[202] = t465;
    h->c[203] = t466;
    h->c[204] = t467;
    h->c[205] = t468;
    h->c[206] = t469;
    h->c[207] = t470;
    h->c[208] = t471;
    h->c[209] = t472;
    h->c[210] = t473;
    h->c[211] = t474;
    h->c[212] = t475;
    h->c[213] = t476;
    h->c[214] = t477;
    h->c[215] = t478;
    h->c[216] = t479;
    h->c[217] = t480;
    h->c[218] = t481;
    h->c[219] = t482;
    h->c[220] = t483;
    h->c[221] = t484;
    h->c[222] = t485;
    h->c[223] = t486;
    h->c[224] = t487;
    h->c[225] = t488;
    h->c[226] = t489;
    h->c[227] = t490;
    h->c[228] = t491;
    h->c[229] = t492;
    h->c[230] = t493;
    h->c[231] = t494;
    h->c[232] = t495;
    h->c[233] = t496;
    h->c[234] = t497;
    h->c[235] = t498;
    h->c[236] = t499;
    h->c[237] = t500;
    h->c[238] = t501;
    h->c[239] = t502;
    h->c[240] = t503;
    h->c[241] = t504;
    h->c[242] = t505;
    h->c[243] = t506;
    h->c[244] = t507;
    h->c[245] = t508;
    h->c[246] = t509;
    h->c[247] = t510;
    h->c[248] = t511;
    h->c[249] = t512;
    h->c[250] = t513;
    h->c[251] = t514;
    h->c[252] = t515;
    h->c[253] = t516;
    h->c[254] = t517;
    h->c[255] = t518;
    h->c[256] = t519;
    h->c[257] = t520;
    h->c[258] = t521;
    h->c[259] = t522;
    h->c[260] = t523;
    h->c[261] = t524;
    h->c[262] = t525;
    h->c[263] = t526;
    h->c[264] = t527;
    h->c[265] = t528;
    h->c[266] = t529;
    h->c[267] = t530;
    h->c[268] = t531;
    h->c[269] = t532;
    h->c[270] = t533;
    h->c[271] = t534;
    h->c[272] = t535;
    h->c[273] = t536;
    h->c[274] = t537;
    h->c[275] = t538;
    h->c[276] = t539;
    h->c[277] = t540;
    h->c[278] = t541;
    h->c[279] = t542;
    h->c[280] = t543;
    h->c[281] = t544;
    h->c[282] = t545;
    h->c[283] = t546;
    h->c[284] = t547;
    h->c[285] = t548;
    h->c[286] = t549;
    h->c[287] = t550;
    h->c[288] = t551;
    h->c[289] = t552;
    h->c[290] = t553;
    h->c[291] = t554;
    h->c[292] = t555;
    h->c[293] = t556;
    h->c[294] = t557;
    h->c[295] = t558;
    h->c[296] = t559;
    h->c[297] = t560;
    h->c[298] = t561;
    h->c[299] = t562;
    h->c[300] = t563;
    h->c[301] = t564;
    h->c[302] = t565;
    h->c[303] = t566;
    h->c[304] = t567;
    h->c[305] = t568;
    h->c[306] = t569;
    h->c[307] = t570;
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
    const real A1 = h->p[7]; /* [m^2] */
    const real phi1 = h->p[9]; /* [1] */
    const real phi2 = h->p[10]; /* [1] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    const real L1 = h->p[28]; /* [1/s] */
    const real L3 = h->p[30]; /* [1/s] */
    const real L7 = h->p[34]; /* [1/s] */
    const real t4 = h->c[0];
    const real t9 = h->c[1];
    const real t14 = h->c[2];
    const real t15 = h->c[3];
    const real t17 = h->c[4];
    const real t18 = h->c[5];
    const real t22 = h->c[6];
    const real t23 = h->c[7];
    const real t29 = h->c[8];
    const real t31 = h->c[9];
    const real t34 = h->c[10];
    const real t35 = h->c[11];
    const real t39 = h->c[12];
    const real t40 = h->c[13];
    const real t41 = h->c[14];
    const real t43 = h->c[15];
    const real t46 = h->c[16];
    const real t48 = h->c[17];
    const real t49 = h->c[18];
    const real t50 = h->c[19];
    const real t51 = h->c[20];
    const real t55 = h->c[21];
    const real t56 = h->c[22];
    const real t59 = h->c[23];
    const real t65 = h->c[24];
    const real t66 = h->c[25];
    const real t67 = h->c[26];
    const real t70 = h->c[27];
    const real t74 = h->c[28];
    const real t76 = h->c[29];
    const real t77 = h->c[30];
    const real t78 = h->c[31];
    const real t79 = h->c[32];
    const real t80 = h->c[33];
    const real t81 = h->c[34];
    const real t82 = h->c[35];
    const real t85 = h->c[36];
    const real t90 = h->c[37];
    const real t92 = h->c[38];
    const real t94 = h->c[39];
    const real t100 = h->c[40];
    const real t101 = h->c[41];
    const real t109 = h->c[42];
    const real t113 = h->c[43];
    const real t114 = h->c[44];
    const real t117 = h->c[45];
    const real t119 = h->c[46];
    const real t121 = h->c[47];
    const real t122 = h->c[48];
    const real t123 = h->c[49];
    const real t124 = h->c[50];
    const real t126 = h->c[51];
    const real t128 = h->c[52];
    const real t130 = h->c[53];
    const real t131 = h->c[54];
    const real t132 = h->c[55];
    const real t137 = h->c[56];
    const real t138 = h->c[57];
    const real t142 = h->c[58];
    const real t146 = h->c[59];
    const real t148 = h->c[60];
    const real t152 = h->c[61];
    const real t154 = h->c[62];
    const real t155 = h->c[63];
    const real t159 = h->c[64];
    const real t163 = h->c[65];
    const real t164 = h->c[66];
    const real t165 = h->c[67];
    const real t167 = h->c[68];
    const real t177 = h->c[69];
    const real t181 = h->c[70];
    const real t191 = h->c[71];
    const real t196 = h->c[72];
    const real t198 = h->c[73];
    const real t200 = h->c[74];
    const real t201 = h->c[75];
    const real t203 = h->c[76];
    const real t204 = h->c[77];
    const real t205 = h->c[78];
    const real t206 = h->c[79];
    const real t209 = h->c[80];
    const real t213 = h->c[81];
    const real t215 = h->c[82];
    const real t217 = h->c[83];
    const real t218 = h->c[84];
    const real t220 = h->c[85];
    const real t222 = h->c[86];
    const real t226 = h->c[87];
    const real t227 = h->c[88];
    const real t228 = h->c[89];
    const real t229 = h->c[90];
    const real t231 = h->c[91];
    const real t232 = h->c[92];
    const real t233 = h->c[93];
    const real t234 = h->c[94];
    const real t237 = h->c[95];
    const real t240 = h->c[96];
    const real t241 = h->c[97];
    const real t242 = h->c[98];
    const real t243 = h->c[99];
    const real t245 = h->c[100];
    const real t253 = h->c[101];
    const real t257 = h->c[102];
    const real t258 = h->c[103];
    const real t263 = h->c[104];
    const real t264 = h->c[105];
    const real t265 = h->c[106];
    const real t269 = h->c[107];
    const real t272 = h->c[108];
    const real t273 = h->c[109];
    const real t277 = h->c[110];
    const real t286 = h->c[111];
    const real t287 = h->c[112];
    const real t288 = h->c[113];
    const real t291 = h->c[114];
    const real t295 = h->c[115];
    const real t297 = h->c[116];
    const real t298 = h->c[117];
    const real t299 = h->c[118];
    const real t300 = h->c[119];
    const real t301 = h->c[120];
    const real t302 = h->c[121];
    const real t305 = h->c[122];
    const real t308 = h->c[123];
    const real t310 = h->c[124];
    const real t312 = h->c[125];
    const real t314 = h->c[126];
    const real t315 = h->c[127];
    const real t322 = h->c[128];
    const real t325 = h->c[129];
    const real t329 = h->c[130];
    const real t330 = h->c[131];
    const real t332 = h->c[132];
    const real t334 = h->c[133];
    const real t336 = h->c[134];
    const real t337 = h->c[135];
    const real t338 = h->c[136];
    const real t341 = h->c[137];
    const real t342 = h->c[138];
    const real t346 = h->c[139];
    const real t348 = h->c[140];
    const real t349 = h->c[141];
    const real t352 = h->c[142];
    const real t354 = h->c[143];
    const real t357 = h->c[144];
    const real t361 = h->c[145];
    const real t362 = h->c[146];
    const real t363 = h->c[147];
    const real t365 = h->c[148];
    const real t378 = h->c[149];
    const real t385 = h->c[150];
    const real t389 = h->c[151];
    const real t391 = h->c[152];
    const real t393 = h->c[153];
    const real t394 = h->c[154];
    const real t395 = h->c[155];
    const real t396 = h->c[156];
    const real t397 = h->c[157];
    const real t398 = h->c[158];
    const real t401 = h->c[159];
    const real t405 = h->c[160];
    const real t407 = h->c[161];
    const real t409 = h->c[162];
    const real t410 = h->c[163];
    const real t411 = h->c[164];
    const real t413 = h->c[165];
    const real t417 = h->c[166];
    const real t418 = h->c[167];
    const real t419 = h->c[168];
    const real t420 = h->c[169];
    const real t422 = h->c[170];
    const real t423 = h->c[171];
    const real t424 = h->c[172];
    const real t425 = h->c[173];
    const real t428 = h->c[174];
    const real t431 = h->c[175];
    const real t432 = h->c[176];
    const real t433 = h->c[177];
    const real t434 = h->c[178];
    const real t436 = h->c[179];
    const real t443 = h->c[180];
    const real t444 = h->c[181];
    const real t445 = h->c[182];
    const real t446 = h->c[183];
    const real t447 = h->c[184];
    const real t448 = h->c[185];
    const real t449 = h->c[186];
    const real t450 = h->c[187];
    const real t451 = h->c[188];
    const real t452 = h->c[189];
    const real t453 = h->c[190];
    const real t454 = h->c[191];
    const real t455 = h->c[192];
    const real t456 = h->c[193];
    const real t457 = h->c[194];
    const real t458 = h->c[195];
    const real t459 = h->c[196];
    const real t460 = h->c[197];
    const real t461 = h->c[198];
    const real t462 = h->c[199];
    const real t463 = h->c[200];
    const real t464 = h->c[201];
    const real t465 = h->c[202];
    const real t466 = h->c[203];
    const real t467 = h->c[204];
    const real t468 = h->c[205];
    const real t469 = h->c[206];
    const real t470 = h->c[207];
    const real t471 = h->c[208];
    const real t472 = h->c[209];
    const real t473 = h->c[210];
    const real t474 = h->c[211];
    const real t475 = h->c[212];
    const real t476 = h->c[213];
    const real t477 = h->c[214];
    const real t478 = h->c[215];
    const real t479 = h->c[216];
    const real t480 = h->c[217];
    const real t481 = h->c[218];
    const real t482 = h->c[219];
    const real t483 = h->c[220];
    const real t484 = h->c[221];
    const real t485 = h->c[222];
    const real t486 = h->c[223];
    const real t487 = h->c[224];
    const real t488 = h->c[225];
    const real t489 = h->c[226];
    const real t490 = h->c[227];
    const real t491 = h->c[228];
    const real t492 = h->c[229];
    const real t493 = h->c[230];
    const real t494 = h->c[231];
    const real t495 = h->c[232];
    const real t496 = h->c[233];
    const real t497 = h->c[234];
    const real t498 = h->c[235];
    const real t499 = h->c[236];
    const real t500 = h->c[237];
    const real t501 = h->c[238];
    const real t502 = h->c[239];
    const real t503 = h->c[240];
    const real t504 = h->c[241];
    const real t505 = h->c[242];
    const real t506 = h->c[243];
    const real t507 = h->c[244];
    const real t508 = h->c[245];
    const real t509 = h->c[246];
    const real t510 = h->c[247];
    const real t511 = h->c[248];
    const real t512 = h->c[249];
    const real t513 = h->c[250];
    const real t514 = h->c[251];
    const real t515 = h->c[252];
    const real t516 = h->c[253];
    const real t517 = h->c[254];
    const real t518 = h->c[255];
    const real t519 = h->c[256];
    const real t520 = h->c[257];
    const real t521 = h->c[258];
    const real t522 = h->c[259];
    const real t523 = h->c[260];
    const real t524 = h->c[261];
    const real t525 = h->c[262];
    const real t526 = h->c[263];
    const real t527 = h->c[264];
    const real t528 = h->c[265];
    const real t529 = h->c[266];
    const real t530 = h->c[267];
    const real t531 = h->c[268];
    const real t532 = h->c[269];
    const real t533 = h->c[270];
    const real t534 = h->c[271];
    const real t535 = h->c[272];
    const real t536 = h->c[273];
    const real t537 = h->c[274];
    const real t538 = h->c[275];
    const real t539 = h->c[276];
    const real t540 = h->c[277];
    const real t541 = h->c[278];
    const real t542 = h->c[279];
    const real t543 = h->c[280];
    const real t544 = h->c[281];
    const real t545 = h->c[282];
    const real t546 = h->c[283];
    const real t547 = h->c[284];
    const real t548 = h->c[285];
    const real t549 = h->c[286];
    const real t550 = h->c[287];
    const real t551 = h->c[288];
    const real t552 = h->c[289];
    const real t553 = h->c[290];
    const real t554 = h->c[291];
    const real t555 = h->c[292];
    const real t556 = h->c[293];
    const real t557 = h->c[294];
    const real t558 = h->c[295];
    const real t559 = h->c[296];
    const real t560 = h->c[297];
    const real t561 = h->c[298];
    const real t562 = h->c[299];
    const real t563 = h->c[300];
    const real t564 = h->c[301];
    const real t565 = h->c[302];
    const real t566 = h->c[303];
    const real t567 = h->c[304];
    const real t568 = h->c[305];
    const real t569 = h->c[306];
    const real t570 = h->c[307];
    /* the checks of nhm_paper_ctrl but those of p (done by nhm_paper_ctrl_hoist), in its order */
    const real nhm_in = (((((x + v) + y1) + ((v1 + y2) + v2)) + (((p3 + p4) + p1) + (p2 + r_d0))) + ((((r_d1 + r_d2)
        + r_d3) + ((r_d4 + r_d5) + Dhat1)) + (((Dhat2 + Dhat3) + Dhat4) + (Dhat5 + Dhat6))));
    if (NHM_UNLIKELY(!((int)(nhm_in - nhm_in == 0)
        & (int)(0 < nhm_min2(nhm_min2(y1 - (-y01), y01 - y1), nhm_min2(y2 - (-y02), y02 - y2)))
        & (int)(0 <= nhm_min2(nhm_min2(nhm_min2(p3, ps - p3), nhm_min2(p4, ps - p4)), nhm_min2(nhm_min2(p1, ps -
        p1), nhm_min2(p2, ps - p2))))))) {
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

    /* common subexpressions */
    const real t1 = 1/(A1*y1 + t443);
    const real t6 = 1/(t444 + t445*y1);
    const real t10 = p1*t9;
    const real t11 = p3*t446;
    const real t12 = t447*nhm_ssqrt(p1 - p3);
    const real t19 = r_d0 - x;
    const real t20 = -t19;
    const real t21 = L1*t20 - r_d1 + v;
    const nhm_tanh_sech2_pair t24 = nhm_tanh_sech2(t21*t23);
    const real t25 = t24.s;
    const real t26 = Dhat1*t25;
    const real t27 = t23*t26;
    const real t28 = t22 + t27;
    const real t32 = t26*t31 + t29;
    const real t33 = t15*t32;
    const real t36 = t24.t;
    const real t37 = (t36*t36);
    const real t38 = t35*t37;
    const real t44 = t26*t43 + t448;
    const real t45 = t15*t44;
    const real t47 = Dhat1*t36;
    const real t52 = L1*r_d1 + r_d2 + t18*x + t19 + t48*v + t49*v + t50*v + t51*x;
    const real t53 = t21*t46 - t47 + t52;
    const real t54 = t15*t53 + y1;
    const real t60 = t26*t59;
    const real t61 = t449 + t60;
    const real t62 = t39*x + t41*x + t55*v + t56*v;
    const real t63 = t18*y1 + t62;
    const real t64 = L3*t54 + r_d1*t33 + r_d2*t15*t28 + r_d3*t15 + t15*t61*t63 + t18*t21 + t21*t38 + t45*v + v1;
    const real t68 = t28*t67;
    const real t71 = t23*t64;
    const real t72 = Dhat2*nhm_sech2(t71);
    const nhm_tanh_sech2_pair t83 = nhm_tanh_sech2(t82*v1);
    const real t84 = t83.t;
    const real t89 = t59*t72;
    const real t91 = NHM_TANH(t71);
    const real t93 = t15*t28 + t450;
    const real t96 = t25*t36;
    const real t97 = t21*t96;
    const real t102 = t25*t47;
    const real t103 = t101*t102;
    const real t104 = r_d2*t25;
    const real t105 = t104*t47;
    const real t106 = t102*t451;
    const real t107 = t25*t63;
    const real t108 = t107*t47;
    const real t110 = t32*t67;
    const real t111 = t109*t28 + t110 + t38;
    const real t115 = t114 + t27;
    const real t118 = r_d1*t102;
    const real t120 = t102*v;
    const real t125 = t44*t67;
    const real t133 = t105*t130 + t108*t132 + t118*t128 + t120*t131 + t37*t452 + t39 + t453*t97;
    const real t134 = t109*t61 + t124*t61 + t125 + t133;
    const real t135 = t25*t59;
    const real t136 = r_d3*t25;
    const real t139 = t138*t25;
    const real t140 = t25*t454;
    const real t141 = r_d1*t140 + t104*t137 + t107*t70 + t109*t36 + t139*v;
    const real t143 = t104*t36;
    const real t147 = r_d1*t96;
    const real t149 = t96*v;
    const real t150 = t107*t36;
    const real t151 = t128*t150 + t131*t143 + t142*t25 + t146*t147 + t148*t149;
    const real t153 = t128*t149 + t130*t150 + t131*t147 + t132*t143 + t139 + t152*t25;
    const real t156 = t128*t143 + t131*t150 + t146*t149 + t147*t148 + t25*t455 + t25*t456;
    const real t157 = t128*t147 + t130*t143 + t131*t149 + t132*t150 + t140 + t25*t457 + t25*t458;
    const real t158 = t21*t36;
    const real t160 = r_d1*t139 + t104*t70 + t107*t137 + t140*v + t159*t36;
    const real t161 = t160*t36;
    const real t162 = t161*t34;
    const real t168 = t102*t146;
    const real t169 = t102*t148;
    const real t170 = r_d1*t168 + t105*t131 + t108*t128 + t163 + t165*t37 + t167*t97 + t169*v;
    const real t171 = t109*t32 + t170;
    const real t172 = t105*t132 + t108*t130 + t118*t131 + t120*t128 + t126*t97 + t17;
    const real t173 = r_d1*t169 + t105*t128 + t108*t131 + t168*v + t37*t459 + t460*t97;
    const real t174 = t173 + t461;
    const real t175 = t109*t44 + t155*t61;
    const real t176 = p1 + t463*(-Dhat2*t91 + p3*t81 + r_d1*t171 + r_d2*(t111 + t172) + r_d3*(t66 + t68) + r_d4*t67 + t134*t63 + t162*t21 + t53*t67 + t64*t92 + t74*v1 + t76*y1 + t77*v1 + t78*v + t80*x + t84*t85 + v*(t174 + t175) + v1*(t462 + t60) - y1);
    const real t178 = NHM_TANH(t176*t177);
    const real t179 = t102*v1;
    const real t180 = t136*t47;
    const real t182 = t21*t25;
    const real t183 = t160*t182;
    const real t184 = t158*t34;
    const real t185 = t159*t32 + t174;
    const real t192 = (t25*t25);
    const real t193 = Dhat1*t192;
    const real t194 = r_d1*t193;
    const real t197 = r_d2*t193;
    const real t199 = t193*v;
    const real t202 = t192*t21;
    const real t210 = t26*t37;
    const real t211 = r_d1*t210;
    const real t214 = r_d2*t210;
    const real t216 = t210*v;
    const real t219 = t182*t37;
    const real t221 = t193*t63;
    const real t223 = t210*t63;
    const real t224 = t102*t204 + t191*t194 + t196*t197 + t198*t199 + t202*t464 + t209*t211 + t213*t214 + t215*t216 + t218*t219 + t220*t221 + t222*t223 + t465*t96;
    const real t235 = t102*t228 + t168 + t194*t196 + t197*t226 + t199*t220 + t202*t466 + t211*t213 + t214*t231 + t216*t222 + t219*t232 + t221*t233 + t223*t234 + t467*t96;
    const real t236 = t102*t468 + t102*t469 + t191*t199 + t194*t198 + t196*t221 + t197*t220 + t201*t202 + t206*t96 + t209*t216 + t211*t215 + t213*t223 + t214*t222 + t219*t470;
    const real t238 = t102*t471 + t169 + t194*t220 + t196*t199 + t197*t233 + t202*t227 + t211*t222 + t213*t216 + t214*t234 + t219*t472 + t221*t226 + t223*t231 + t229*t96;
    const real t239 = t102*t473 + t238;
    const real t244 = t102*t203 + t103 + t194*t226 + t197*t240 + t199*t233 + t202*t474 + t211*t231 + t214*t241 + t216*t234 + t217*t219 + t221*t242 + t223*t243 + t475*t96;
    const real t246 = t102*t476 + t238;
    const real t247 = t102*t477 + t102*t478 + t106 + t194*t233 + t197*t242 + t199*t226 + t200*t202 + t205*t96 + t211*t234 + t214*t243 + t216*t231 + t219*t479 + t221*t240 + t223*t241;
    const real t248 = t133 + t159*t28 + t33;
    const real t249 = t159*t44 + t170 + t480*t61;
    const real t251 = t102*t237 + t102*t245 + t235;
    const real t252 = t159*t61 + t172 + t38 + t45 + t481*t61;
    const real t254 = 1/(t253*y2 + t482);
    const real t255 = 1/(t483 + t484*y2);
    const real t259 = p2*t258;
    const real t260 = p4*t485;
    const real t261 = t486*nhm_ssqrt(p2 - p4);
    const real t266 = Dhat4*t25;
    const real t267 = t23*t266;
    const real t268 = t265 + t267;
    const real t270 = t266*t31 + t269;
    const real t271 = t264*t270;
    const real t274 = t273*t37;
    const real t275 = t266*t43 + t487;
    const real t276 = t264*t275;
    const real t278 = Dhat4*t36;
    const real t279 = t21*t277 - t278 + t52;
    const real t280 = t264*t279 + y2;
    const real t282 = Dhat4*t135;
    const real t283 = t282 + t488;
    const real t284 = t51*y2 + t62;
    const real t285 = L7*t280 + r_d1*t271 + r_d2*t264*t268 + r_d3*t264 + t21*t274 + t21*t51 + t264*t283*t284 + t276*v + v2;
    const real t289 = t268*t288;
    const real t292 = t23*t285;
    const real t293 = Dhat5*nhm_sech2(t292);
    const nhm_tanh_sech2_pair t303 = nhm_tanh_sech2(t82*v2);
    const real t304 = t303.t;
    const real t307 = t293*t59;
    const real t309 = NHM_TANH(t292);
    const real t311 = t264*t268 + t489;
    const real t316 = t25*t278;
    const real t317 = t315*t316;
    const real t318 = t104*t278;
    const real t319 = t316*t490;
    const real t320 = t25*t284;
    const real t321 = t278*t320;
    const real t323 = t270*t288;
    const real t324 = t268*t322 + t274 + t323;
    const real t326 = t267 + t325;
    const real t327 = r_d1*t316;
    const real t328 = t316*v;
    const real t331 = t275*t288;
    const real t339 = t318*t336 + t321*t338 + t327*t334 + t328*t337 + t37*t491 + t41 + t492*t97;
    const real t340 = t283*t322 + t283*t330 + t331 + t339;
    const real t343 = t25*t342;
    const real t344 = t25*t493;
    const real t345 = r_d1*t344 + t104*t341 + t291*t320 + t322*t36 + t343*v;
    const real t350 = t284*t96;
    const real t351 = t143*t337 + t147*t348 + t149*t349 + t25*t346 + t334*t350;
    const real t353 = t143*t338 + t147*t337 + t149*t334 + t25*t352 + t336*t350 + t343;
    const real t355 = t143*t334 + t147*t349 + t149*t348 + t25*t494 + t25*t495 + t337*t350;
    const real t356 = t143*t336 + t147*t334 + t149*t337 + t25*t496 + t25*t497 + t338*t350 + t344;
    const real t358 = r_d1*t343 + t104*t291 + t320*t341 + t344*v + t357*t36;
    const real t359 = t358*t36;
    const real t360 = t272*t359;
    const real t366 = t316*t348;
    const real t367 = t316*t349;
    const real t368 = r_d1*t366 + t318*t337 + t321*t334 + t361 + t363*t37 + t365*t97 + t367*v;
    const real t369 = t270*t322 + t368;
    const real t370 = t318*t338 + t321*t336 + t327*t337 + t328*t334 + t332*t97 + t40;
    const real t371 = r_d1*t367 + t318*t334 + t321*t337 + t366*v + t37*t498 + t499*t97;
    const real t372 = t371 + t500;
    const real t373 = t275*t322 + t283*t354;
    const real t374 = p2 + t257*(-Dhat5*t309 + p4*t501 + r_d1*t369 + r_d2*(t324 + t370) + r_d3*(t287 + t289) + r_d4*t288 + t21*t360 + t279*t288 + t284*t340 + t285*t310 + t295*v2 + t297*y2 + t299*v2 + t300*v + t302*x + t304*t305 + v*(t372 + t373) + v2*(t282 + t502) - y2);
    const real t375 = NHM_TANH(t177*t374);
    const real t376 = t316*v2;
    const real t377 = t136*t278;
    const real t379 = t182*t358;
    const real t380 = t158*t272;
    const real t381 = t270*t357 + t372;
    const real t386 = Dhat4*t192;
    const real t387 = r_d1*t386;
    const real t390 = r_d2*t386;
    const real t392 = t386*v;
    const real t402 = t266*t37;
    const real t403 = r_d1*t402;
    const real t406 = Dhat4*t104*t37;
    const real t408 = t402*v;
    const real t412 = t284*t386;
    const real t414 = t284*t402;
    const real t415 = t202*t503 + t219*t410 + t316*t396 + t385*t387 + t389*t390 + t391*t392 + t401*t403 + t405*t406 + t407*t408 + t411*t412 + t413*t414 + t504*t96;
    const real t426 = t202*t505 + t219*t423 + t316*t419 + t366 + t387*t389 + t390*t417 + t392*t411 + t403*t405 + t406*t422 + t408*t413 + t412*t424 + t414*t425 + t506*t96;
    const real t427 = t202*t394 + t219*t507 + t316*t508 + t316*t509 + t385*t392 + t387*t391 + t389*t412 + t390*t411 + t398*t96 + t401*t408 + t403*t407 + t405*t414 + t406*t413;
    const real t429 = t202*t418 + t219*t510 + t316*t511 + t367 + t387*t411 + t389*t392 + t390*t424 + t403*t413 + t405*t408 + t406*t425 + t412*t417 + t414*t422 + t420*t96;
    const real t430 = t316*t512 + t429;
    const real t435 = t202*t513 + t219*t409 + t316*t395 + t317 + t387*t417 + t390*t431 + t392*t424 + t403*t422 + t406*t432 + t408*t425 + t412*t433 + t414*t434 + t514*t96;
    const real t437 = t316*t515 + t429;
    const real t438 = t202*t393 + t219*t516 + t316*t517 + t316*t518 + t319 + t387*t424 + t390*t433 + t392*t417 + t397*t96 + t403*t425 + t406*t434 + t408*t422 + t412*t431 + t414*t432;
    const real t439 = t268*t357 + t271 + t339;
    const real t440 = t275*t357 + t283*t519 + t368;
    const real t441 = t316*t428 + t316*t436 + t426;
    const real t442 = t274 + t276 + t283*t357 + t283*t520 + t370;

    /* u: spool positions */
    const real u1 = (-Dhat3*t178 + phi1*(t10*t6 + t11*t6 + t12*t6 + t523*t6*v1) + r_d1*t65*(r_d1*t224 + r_d2*t235 + t110 + t117*t179 + t131*t180 + t151*t184 + t161*t527 + t183*t528 + t185*t89 + t185*t92 + t236*v + t239*t63) + r_d2*t65*(r_d1*t235 + r_d2*t244 + t113*t179 + t121*t183 + t132*t180 + t153*t184 + t161*t529 + t171 + t246*v + t247*t63 + t248*t89 + t248*t92 + t68) + r_d3*t65*(r_d1*t103 + t100*t105 + t106*v + t108*t530 + t111 + t531*t97 + t532 + t89*t93 + t92*t93) + r_d4*t65*(t533 + t68 + t70*t72) + r_d5*t524 + t1*t10 + t1*t11 + t1*t12 + t1*t534*v1 + t158*t535*(r_d1*t151 + r_d2*t153 + t135*v1 + t136*t70 + t141*t89 + t141*t92 + t15*t36 + t156*v + t157*t63) + t176*t525 + t526*t64 + t538*t64*(t91*t91) + t63*t65*(r_d1*t239 + r_d2*t247 + t122*t179 + t123*t134 + t130*t180 + t157*t184 + t162 + t173 + t175 + t183*t94 + t251*v + t252*t89 + t252*t92 + t537 + t61*t67 + t63*(t102*t536 + t244)) + t65*v*(r_d1*t236 + r_d2*t246 + t119*t179 + t125 + t128*t180 + t134*t154 + t156*t184 + t161*t164 + t181*t183 + t249*t89 + t249*t92 + t251*t63 + t79 + v*(t102*t539 + t224)) + t65*v1*(t105*t113 + t108*t122 + t115*t89 + t115*t92 + t117*t118 + t119*t120 + t121*t97 + t134*t18 + t540) + t65*(t541*t83.s + t542 + t60 + t89)*(p1*t14 + p3*t543 + t544*t84 + t545*v1 + t74*v + t76*x + t78*v1 + t80*y1))/(NHM_SQRT(p3)*t522*t6 + t1*t4*NHM_SQRT(-p1 + t521));
    const real u2 = (-Dhat6*t375 + phi2*(t254*t259 + t254*t260 + t254*t261 + t254*t547*v2) + r_d1*t286*(r_d1*t415 + r_d2*t426 + t117*t376 + t284*t430 + t307*t381 + t310*t381 + t323 + t337*t377 + t351*t380 + t359*t550 + t379*t551 + t427*v) + r_d2*t286*(r_d1*t426 + r_d2*t435 + t113*t376 + t284*t438 + t289 + t307*t439 + t310*t439 + t329*t379 + t338*t377 + t353*t380 + t359*t552 + t369 + t437*v) + r_d3*t286*(r_d1*t317 + t307*t311 + t310*t311 + t314*t318 + t319*v + t321*t553 + t324 + t554*t97 + t555) + r_d4*t286*(t289 + t291*t293 + t556) + r_d5*t548 + t158*t557*(r_d1*t351 + r_d2*t353 + t135*v2 + t136*t291 + t264*t36 + t284*t356 + t307*t345 + t310*t345 + t355*v) + t255*t259 + t255*t260 + t255*t261 + t255*t558*v2 + t263*t285 + t284*t286*(r_d1*t430 + r_d2*t438 + t122*t376 + t123*t340 + t283*t288 + t284*(t316*t559 + t435) + t307*t442 + t310*t442 + t312*t379 + t336*t377 + t356*t380 + t360 + t371 + t373 + t441*v + t560) + t285*(t309*t309)*t561 + t286*v*(r_d1*t427 + r_d2*t437 + t119*t376 + t154*t340 + t284*t441 + t301 + t307*t440 + t310*t440 + t331 + t334*t377 + t355*t380 + t359*t362 + t378*t379 + v*(t316*t562 + t415)) + t286*v2*(t113*t318 + t117*t327 + t119*t328 + t122*t321 + t307*t326 + t310*t326 + t329*t97 + t340*t51 + t563) + t286*(t282 + t307 + t564*t303.s + t565)*(p2*t566 + p4*t298 + t295*v + t297*x + t300*v2 + t302*y2 + t304*t567 + t568*v2) + t374*t549)/(NHM_SQRT(p4)*t254*t546 + t255*t4*NHM_SQRT(-p2 + t521));

    /* dhat_dot: adaptation laws dDhat/dt */
    const real dDhat1 = t184;
    const real dDhat2 = t64*t90*t91;
    const real dDhat3 = t176*t178*t569;
    const real dDhat4 = t380;
    const real dDhat5 = t285*t308*t309;
    const real dDhat6 = t374*t375*t570;

    /* e: tracking and virtual-control errors */
    const real e1 = t20;
    const real e2 = t21;
    const real e3 = t54;
    const real e4 = t64;
    const real e9 = t176;
    const real e5 = t280;
    const real e6 = t285;
    const real e10 = t374;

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
