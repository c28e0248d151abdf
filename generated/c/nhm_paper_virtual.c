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
/* nhm_paper_virtual: Virtual controls and their analytic derivatives.
 * Expression code: sympy cse (canonical order) and sympy's C99 printer;
 * 61592 operations (sympy count_ops) before cse, 1782 after, 1416 of them
 * per call of nhm_paper_virtual_eval (the rest, of parameters only, in nhm_paper_virtual_hoist). */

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

    /* of parameters only (nhm_paper_virtual_hoist computes these once) */
    const real t0 = -L1;
    const real t1 = t0;
    const real t5 = m/k1;
    const real t6 = t5;
    const real t7 = -L2;
    const real t9 = 1/eps_vel;
    const real t13 = 1/m;
    const real t14 = d1*t13;
    const real t15 = d2*t13;
    const real t16 = k1*t13;
    const real t17 = t16;
    const real t18 = k2*t13;
    const real t19 = t18;
    const real t23 = L1 + L2;
    const real t29 = L1*L2 + 1;
    const real t30 = L1*t9;
    const real t31 = t30;
    const real t34 = 1/q1;
    const real t35 = t34*t5;
    const real t38 = -t16;
    const real t39 = -t18;
    const real t40 = t38 + t39;
    const real t41 = -t30;
    const real t44 = -t14;
    const real t45 = -t15;
    const real t46 = t38;
    const real t47 = t39;
    const real t50 = t44 + t45;
    const real t51 = t23 + t50;
    const real t52 = -t9;
    const real t57 = -L3;
    const real t58 = -t5;
    const real t60 = L3*t5;
    const real t61 = L3 + t51;
    const real t62 = -t60;
    const real t63 = t5*t9;
    const real t64 = t63;
    const real t66 = t30*t5;
    const real t69 = -t63;
    const real t74 = t60;
    const real t75 = L1*t16;
    const real t76 = L1*t34;
    const real t77 = t5*t76;
    const real t78 = t30*t35;
    const real t79 = 2*t78;
    const real t82 = (L1*L1);
    const real t83 = 1/(eps_vel*eps_vel);
    const real t84 = 2*t83;
    const real t85 = t5*t84;
    const real t86 = t82*t85;
    const real t87 = t86;
    const real t90 = L1*t84;
    const real t91 = t5*t90;
    const real t92 = t91;
    const real t94 = -t86;
    const real t96 = -t91;
    const real t102 = t34*t9;
    const real t103 = t102*t5;
    const real t104 = 2*t103;
    const real t106 = t85;
    const real t108 = -t85;
    const real t112 = -t16 - t18;
    const real t113 = t112*t5;
    const real t115 = t14 + t15;
    const real t116 = -t115;
    const real t117 = t116*t5;
    const real t121 = m1/A1;
    const real t122 = t121;
    const real t123 = 1/m1;
    const real t124 = A1*phi1;
    const real t125 = t123*t124;
    const real t126 = d1*t123;
    const real t127 = -t126;
    const real t128 = D1*t123;
    const real t129 = t126;
    const real t130 = k1*t123;
    const real t131 = -t130;
    const real t132 = t131;
    const real t133 = t130;
    const real t134 = -L4;
    const real t135 = t134;
    const real t139 = C01*t123;
    const real t140 = 1/eps_v;
    const real t146 = -ps;
    const real t148 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t149 = Cd*t148*w;
    const real t150 = t149;
    const real t153 = beta*c01;
    const real t159 = A1*t123;
    const real t160 = 1/eps_p;
    const real t161 = -t90;
    const real t165 = t30*t34;
    const real t168 = t30*t60;
    const real t177 = (L1*L1*L1);
    const real t178 = 1/(eps_vel*eps_vel*eps_vel);
    const real t179 = t178*t5;
    const real t180 = 2*t179;
    const real t181 = t177*t180;
    const real t182 = -t181;
    const real t186 = t180*t82;
    const real t187 = -t186;
    const real t189 = t181;
    const real t191 = t35*t84;
    const real t192 = t191*t82;
    const real t194 = t60*t84;
    const real t195 = t194*t82;
    const real t196 = 4*t103;
    const real t197 = t196*t82;
    const real t198 = 4*t179;
    const real t199 = t177*t198;
    const real t200 = t199;
    const real t203 = t198*t82;
    const real t204 = t203;
    const real t206 = -t199;
    const real t208 = 4*t83;
    const real t209 = t208*t35;
    const real t210 = t209*t82;
    const real t212 = t186;
    const real t214 = -t203;
    const real t217 = L1*t180;
    const real t218 = -t217;
    const real t219 = t77*t84;
    const real t220 = t60*t90;
    const real t221 = 4*t78;
    const real t222 = L1*t198;
    const real t223 = t222;
    const real t224 = t208*t77;
    const real t225 = t217;
    const real t226 = -t222;
    const real t231 = t117*t90;
    const real t234 = -t180;
    const real t235 = t208*t5;
    const real t236 = L1*t235;
    const real t238 = t198;
    const real t239 = t180;
    const real t240 = -t198;
    const real t242 = t113*t84;
    const real t247 = t60*t9;
    const real t249 = -t102;
    const real t250 = -t84;
    const real t252 = t90;
    const real t255 = L1*t208;
    const real t258 = t84;
    const real t259 = t0 + t115;
    const real t265 = -t149;
    const real t266 = m/k2;
    const real t267 = t266;
    const real t268 = -L6;
    const real t272 = L1 + L6;
    const real t277 = L1*L6 + 1;
    const real t280 = 1/q4;
    const real t281 = t266*t280;
    const real t286 = t272 + t50;
    const real t291 = -L7;
    const real t292 = -t266;
    const real t294 = L7*t266;
    const real t295 = L7 + t286;
    const real t296 = -t294;
    const real t297 = t266*t9;
    const real t298 = t297;
    const real t299 = t266*t30;
    const real t302 = -t297;
    const real t307 = t294;
    const real t308 = L1*t18;
    const real t309 = L1*t280;
    const real t310 = t266*t309;
    const real t311 = t281*t30;
    const real t312 = 2*t311;
    const real t313 = t266*t84;
    const real t314 = t313*t82;
    const real t315 = t314;
    const real t318 = t266*t90;
    const real t319 = t318;
    const real t321 = -t314;
    const real t323 = -t318;
    const real t329 = t280*t9;
    const real t330 = t266*t329;
    const real t331 = 2*t330;
    const real t333 = t313;
    const real t335 = -t313;
    const real t339 = t112*t266;
    const real t341 = t116*t266;
    const real t345 = m2/A2;
    const real t346 = -t345;
    const real t347 = 1/m2;
    const real t348 = A2*phi2;
    const real t349 = t347*t348;
    const real t350 = d2*t347;
    const real t351 = -t350;
    const real t352 = D2*t347;
    const real t353 = t350;
    const real t354 = k2*t347;
    const real t355 = -t354;
    const real t356 = t355;
    const real t357 = t354;
    const real t358 = -L8;
    const real t359 = t358;
    const real t363 = C02*t347;
    const real t372 = beta*c02;
    const real t378 = A2*t347;
    const real t381 = t280*t30;
    const real t383 = t294*t30;
    const real t388 = t178*t266;
    const real t389 = 2*t388;
    const real t390 = t177*t389;
    const real t391 = -t390;
    const real t394 = t389*t82;
    const real t395 = -t394;
    const real t397 = t390;
    const real t399 = t281*t84;
    const real t400 = t399*t82;
    const real t401 = t294*t84;
    const real t402 = t401*t82;
    const real t403 = 4*t330;
    const real t404 = t403*t82;
    const real t405 = 4*t388;
    const real t406 = t177*t405;
    const real t407 = t406;
    const real t410 = t405*t82;
    const real t411 = t410;
    const real t413 = -t406;
    const real t415 = t208*t281;
    const real t416 = t415*t82;
    const real t417 = t394;
    const real t419 = -t410;
    const real t422 = L1*t389;
    const real t423 = -t422;
    const real t424 = t310*t84;
    const real t425 = t294*t90;
    const real t426 = 4*t311;
    const real t427 = L1*t405;
    const real t428 = t427;
    const real t429 = t208*t310;
    const real t430 = t422;
    const real t431 = -t427;
    const real t436 = t341*t90;
    const real t439 = -t389;
    const real t440 = t208*t266;
    const real t441 = L1*t440;
    const real t443 = t405;
    const real t444 = t389;
    const real t445 = -t405;
    const real t447 = t339*t84;
    const real t452 = t294*t9;
    const real t454 = -t329;
    const real t464 = -t35;
    const real t465 = -t29 - t40;
    const real t466 = -t51;
    const real t467 = -t66;
    const real t468 = -t77;
    const real t469 = -t79;
    const real t470 = -t75;
    const real t471 = -t104;
    const real t472 = -t61;
    const real t473 = A1*y01;
    const real t474 = t124*y01;
    const real t475 = -t124;
    const real t476 = -t153;
    const real t477 = Ad1*Cd1*t148;
    const real t478 = beta*t124;
    const real t479 = -t121;
    const real t480 = -t192;
    const real t481 = -t197;
    const real t482 = -t219;
    const real t483 = -t221;
    const real t484 = -t210;
    const real t485 = -t195;
    const real t486 = -t113*t90;
    const real t487 = -t224;
    const real t488 = -t220;
    const real t489 = -t231;
    const real t490 = -t191;
    const real t491 = -t196;
    const real t492 = -t242;
    const real t493 = -t236;
    const real t494 = -t209;
    const real t495 = -t194;
    const real t496 = -t117*t84;
    const real t497 = -t60;
    const real t498 = -t168;
    const real t499 = -t113*t9;
    const real t500 = -t113;
    const real t501 = -t117;
    const real t502 = -t247;
    const real t503 = -t117*t9;
    const real t504 = t121*t5;
    const real t505 = -t165;
    const real t506 = -t76;
    const real t507 = -t34;
    const real t508 = 3*t103;
    const real t509 = -t235;
    const real t510 = t16 + t5;
    const real t511 = L4*t5 + t60;
    const real t512 = t117*t208;
    const real t513 = -t126 - t75;
    const real t514 = t113*t255;
    const real t515 = t130 - 1;
    const real t516 = t139*t140;
    const real t517 = t126 + t128 + t134 + t259 + t57 + t7;
    const real t518 = -t125;
    const real t519 = -t139;
    const real t520 = -t128;
    const real t521 = -t121/q2;
    const real t522 = t121*t34;
    const real t523 = -t281;
    const real t524 = -t277 - t40;
    const real t525 = -t286;
    const real t526 = -t299;
    const real t527 = -t310;
    const real t528 = -t312;
    const real t529 = -t308;
    const real t530 = -t331;
    const real t531 = -t295;
    const real t532 = -t349;
    const real t533 = t348*y02;
    const real t534 = A2*y02;
    const real t535 = -A2;
    const real t536 = -t372;
    const real t537 = Ad2*Cd2*t148;
    const real t538 = -beta*t348;
    const real t539 = -t400;
    const real t540 = -t404;
    const real t541 = -t424;
    const real t542 = -t426;
    const real t543 = -t416;
    const real t544 = -t402;
    const real t545 = -t339*t90;
    const real t546 = -t429;
    const real t547 = -t425;
    const real t548 = -t436;
    const real t549 = -t399;
    const real t550 = -t403;
    const real t551 = -t447;
    const real t552 = -t441;
    const real t553 = -t415;
    const real t554 = -t401;
    const real t555 = -t341*t84;
    const real t556 = -t294;
    const real t557 = -t383;
    const real t558 = -t339*t9;
    const real t559 = -t339;
    const real t560 = -t341;
    const real t561 = -t452;
    const real t562 = -t341*t9;
    const real t563 = -t266*t345;
    const real t564 = -t309;
    const real t565 = -t381;
    const real t566 = -t280;
    const real t567 = -t440;
    const real t568 = 3*t330;
    const real t569 = t18 + t266;
    const real t570 = L8*t266 + t294;
    const real t571 = -t280*t345;
    const real t572 = t208*t341;
    const real t573 = -t308 - t350;
    const real t574 = t255*t339;
    const real t575 = t354 - 1;
    const real t576 = t140*t363;
    const real t577 = t259 + t268 + t291 + t350 + t352 + t358;
    const real t578 = -t378;
    const real t579 = -t363;
    const real t580 = -t352;
    const real t581 = t345/q5;
    const real t582 = phi1*t149;
    const real t583 = -t146;
    const real t584 = -t159;
    const real t585 = -L5;
    const real t586 = A1*beta;
    const real t587 = phi2*t149;
    const real t588 = -L9;
    const real t589 = -A2*beta;

    /* common subexpressions */
    const real t2 = r_d0 - x;
    const real t3 = -t2;
    const real t4 = L1*r_d1 + r_d2 + t1*v;
    const real t8 = L1*t3 - r_d1 + v;
    const nhm_tanh_sech2_pair t10 = nhm_tanh_sech2(t8*t9);
    const real t11 = t10.t;
    const real t12 = Dhat1*t11;
    const real t20 = t14*v + t15*v + t17*x + t19*x + t2 + t4;
    const real t21 = -t12 + t20 + t7*t8;
    const real t22 = t21*t6;
    const real t24 = t10.s;
    const real t25 = Dhat1*t24;
    const real t26 = t25*t9;
    const real t27 = t23 + t26;
    const real t28 = t27*t6;
    const real t32 = t25*t31 + t29;
    const real t33 = t32*t6;
    const real t36 = (t11*t11);
    const real t37 = t36*t464;
    const real t42 = t25*t41 + t465;
    const real t43 = t42*t6;
    const real t48 = t44*v + t45*v + t46*x + t47*x;
    const real t49 = t17*y1 + t48;
    const real t53 = t25*t52;
    const real t54 = t466 + t53;
    const real t55 = t54*t6;
    const real t56 = r_d1*t33 + r_d2*t28 + r_d3*t6 + t37*t8 + t43*v + t49*t55;
    const real t59 = t21*t58 + y1;
    const real t65 = r_d2*t24;
    const real t67 = t24*t66;
    const real t68 = t24*t467;
    const real t70 = t24*t49;
    const real t71 = r_d1*t67 + t11*t62 + t64*t65 + t68*v + t69*t70;
    const real t72 = t11*t71;
    const real t73 = t34*t72;
    const real t80 = t11*t24;
    const real t81 = t8*t80;
    const real t88 = t12*t24;
    const real t89 = t87*t88;
    const real t93 = t12*t65;
    const real t95 = t88*t94;
    const real t97 = t12*t70;
    const real t98 = r_d1*t89 + t36*t77 + t75 + t79*t81 + t92*t93 + t95*v + t96*t97;
    const real t99 = t32*t74 + t98;
    const real t100 = t35*t36;
    const real t101 = t100 + t27*t74 + t33;
    const real t105 = r_d1*t88;
    const real t107 = t88*v;
    const real t109 = t104*t81 + t105*t92 + t106*t93 + t107*t96 + t108*t97 + t16;
    const real t110 = r_d1*t95 + t36*t468 + t469*t81 + t89*v + t92*t97 + t93*t96;
    const real t111 = t110 + t470;
    const real t114 = t113*t54 + t42*t74;
    const real t118 = t105*t96 + t106*t97 + t107*t92 + t108*t93 + t37 + t38 + t471*t81;
    const real t119 = t117*t54 + t118 + t43 + t54*t74;
    const real t120 = r_d1*t99 + r_d2*(t101 + t109) + r_d3*(t28 + t60) + r_d4*t6 + t119*t49 + t73*t8 + v*(t111 + t114) + v1*(t472 + t53);
    const real t136 = t32*t58;
    const real t137 = t42*t58;
    const real t138 = L3*t59 + r_d1*t136 + r_d2*t27*t58 + r_d3*t58 + t100*t8 + t137*v + t17*t8 + t49*t54*t58 + v1;
    const nhm_tanh_sech2_pair t141 = nhm_tanh_sech2(t140*v1);
    const real t142 = t141.t;
    const real t143 = t138*t9;
    const real t144 = NHM_TANH(t143);
    const real t145 = -Dhat2*t144 + p3*t125 + t120 + t127*v + t128*v1 + t129*v1 + t132*x + t133*y1 + t135*t138 + t139*t142 + t22 - y1;
    const real t147 = 1/(A1*y1 + t473);
    const real t151 = 1/(t474 + t475*y1);
    const real t152 = NHM_SQRT(p3)*t151;
    const real t154 = p1*t153;
    const real t155 = p3*t476;
    const real t156 = t477*nhm_ssqrt(p1 - p3);
    const real t157 = t151*t154 + t151*t155 + t151*t156 + t151*t478*v1;
    const real t158 = p1 + t145*t479;
    const real t162 = t88*v1;
    const real t163 = r_d3*t24;
    const real t164 = t12*t163;
    const real t166 = t24*t8;
    const real t167 = t166*t71;
    const real t169 = t11*t65;
    const real t170 = r_d1*t80;
    const real t171 = t80*v;
    const real t172 = t11*t70;
    const real t173 = t168*t24 + t169*t92 + t170*t87 + t171*t94 + t172*t96;
    const real t174 = t11*t8;
    const real t175 = t174*t34;
    const real t176 = t111 + t32*t62;
    const real t183 = (t24*t24);
    const real t184 = Dhat1*t183;
    const real t185 = r_d1*t184;
    const real t188 = r_d2*t184;
    const real t190 = t184*v;
    const real t193 = t183*t8;
    const real t201 = t25*t36;
    const real t202 = r_d1*t201;
    const real t205 = r_d2*t201;
    const real t207 = t201*v;
    const real t211 = t166*t36;
    const real t213 = t184*t49;
    const real t215 = t201*t49;
    const real t216 = t182*t185 + t187*t188 + t189*t190 + t193*t480 + t195*t88 + t200*t202 + t204*t205 + t206*t207 + t210*t211 + t212*t213 + t214*t215 + t481*t80;
    const real t227 = t185*t187 + t188*t218 + t190*t212 + t193*t482 + t202*t204 + t205*t223 + t207*t214 + t211*t224 + t213*t225 + t215*t226 + t220*t88 + t483*t80 + t89;
    const real t228 = t182*t190 + t185*t189 + t187*t213 + t188*t212 + t192*t193 + t197*t80 + t200*t207 + t202*t206 + t204*t215 + t205*t214 + t211*t484 + t485*t88 + t486*t88;
    const real t229 = Dhat2*nhm_sech2(t143);
    const real t230 = t229*t52;
    const real t232 = t185*t212 + t187*t190 + t188*t225 + t193*t219 + t202*t214 + t204*t207 + t205*t226 + t211*t487 + t213*t218 + t215*t223 + t221*t80 + t488*t88 + t95;
    const real t233 = t232 + t489*t88;
    const real t237 = t236*t88;
    const real t241 = t185*t218 + t188*t234 + t190*t225 + t193*t490 + t194*t88 + t202*t223 + t205*t238 + t207*t226 + t209*t211 + t213*t239 + t215*t240 + t237 + t491*t80;
    const real t243 = t232 + t492*t88;
    const real t244 = t493*t88;
    const real t245 = t185*t225 + t188*t239 + t190*t218 + t191*t193 + t196*t80 + t202*t226 + t205*t240 + t207*t223 + t211*t494 + t213*t234 + t215*t238 + t244 + t495*t88 + t496*t88;
    const real t246 = t118 + t136 + t27*t62;
    const real t248 = t106*t169 + t108*t172 + t170*t92 + t171*t96 + t24*t247 + t67;
    const real t251 = t27*t58 + t497;
    const real t253 = t169*t96 + t170*t94 + t171*t87 + t172*t92 + t24*t498 + t24*t499;
    const real t254 = t42*t62 + t500*t54 + t98;
    const real t256 = t227 + t231*t88 + t242*t88;
    const real t257 = t26 + t61;
    const real t260 = t100 + t109 + t137 + t501*t54 + t54*t62;
    const real t261 = t106*t172 + t108*t169 + t170*t96 + t171*t92 + t24*t502 + t24*t503 + t68;
    const real t262 = t24*t52;
    const real t263 = r_d1*t68 + t11*t74 + t64*t70 + t65*t69 + t67*v;
    const real t264 = r_d1*t122*(r_d1*t216 + r_d2*t227 + t135*t176 + t161*t162 + t164*t92 + t167*t505 + t173*t175 + t176*t230 + t228*v + t233*t49 + t33 + t506*t72) + r_d2*t122*(r_d1*t227 + r_d2*t241 + t106*t164 + t135*t246 + t162*t250 + t167*t249 + t175*t248 + t230*t246 + t243*v + t245*t49 + t28 + t507*t72 + t99) + r_d3*t122*(r_d1*t237 + t101 + t135*t251 + t230*t251 + t235*t93 + t244*v + t508*t81 + t509*t97 + t510) + r_d4*t122*(t229*t64 + t28 + t511) + r_d5*t504 + t122*t49*(r_d1*t233 + r_d2*t245 + t102*t167 + t108*t164 + t110 + t114 + t116*t119 + t135*t260 + t162*t258 + t175*t261 + t230*t260 + t256*v + t49*(t241 + t512*t88) + t513 + t55 + t73) + t122*v*(r_d1*t228 + r_d2*t243 + t112*t119 + t131 + t135*t254 + t162*t252 + t164*t96 + t165*t167 + t175*t253 + t230*t254 + t256*t49 + t43 + t72*t76 + v*(t216 + t514*t88)) + t122*v1*(t105*t161 + t107*t252 + t119*t17 + t135*t257 + t230*t257 + t249*t81 + t250*t93 + t258*t97 + t515) + t122*(t230 + t516*t141.s + t517 + t53)*(p1*t159 + p3*t518 + t127*v1 + t129*v + t132*y1 + t133*x + t142*t519 + t520*v1) + t138*(t144*t144)*t521 + t174*t522*(r_d1*t173 + r_d2*t248 + t11*t58 + t135*t263 + t163*t64 + t230*t263 + t253*v + t261*t49 + t262*v1);
    const real t269 = Dhat4*t11;
    const real t270 = t20 + t268*t8 - t269;
    const real t271 = t267*t270;
    const real t273 = Dhat4*t24;
    const real t274 = t273*t9;
    const real t275 = t272 + t274;
    const real t276 = t267*t275;
    const real t278 = t273*t31 + t277;
    const real t279 = t267*t278;
    const real t282 = t36*t523;
    const real t283 = t273*t41 + t524;
    const real t284 = t267*t283;
    const real t285 = t19*y2 + t48;
    const real t287 = Dhat4*t262;
    const real t288 = t287 + t525;
    const real t289 = t267*t288;
    const real t290 = r_d1*t279 + r_d2*t276 + r_d3*t267 + t282*t8 + t284*v + t285*t289;
    const real t293 = t270*t292 + y2;
    const real t300 = t24*t299;
    const real t301 = t24*t526;
    const real t303 = t24*t285;
    const real t304 = r_d1*t300 + t11*t296 + t298*t65 + t301*v + t302*t303;
    const real t305 = t11*t304;
    const real t306 = t280*t305;
    const real t316 = t24*t269;
    const real t317 = t315*t316;
    const real t320 = t269*t65;
    const real t322 = t316*t321;
    const real t324 = t269*t303;
    const real t325 = r_d1*t317 + t308 + t310*t36 + t312*t81 + t319*t320 + t322*v + t323*t324;
    const real t326 = t278*t307 + t325;
    const real t327 = t281*t36;
    const real t328 = t275*t307 + t279 + t327;
    const real t332 = r_d1*t316;
    const real t334 = t316*v;
    const real t336 = t18 + t319*t332 + t320*t333 + t323*t334 + t324*t335 + t331*t81;
    const real t337 = r_d1*t322 + t317*v + t319*t324 + t320*t323 + t36*t527 + t528*t81;
    const real t338 = t337 + t529;
    const real t340 = t283*t307 + t288*t339;
    const real t342 = t282 + t319*t334 + t320*t335 + t323*t332 + t324*t333 + t39 + t530*t81;
    const real t343 = t284 + t288*t307 + t288*t341 + t342;
    const real t344 = r_d1*t326 + r_d2*(t328 + t336) + r_d3*(t276 + t294) + r_d4*t267 + t285*t343 + t306*t8 + v*(t338 + t340) + v2*(t287 + t531);
    const real t360 = t278*t292;
    const real t361 = t283*t292;
    const real t362 = L7*t293 + r_d1*t360 + r_d2*t275*t292 + r_d3*t292 + t19*t8 + t285*t288*t292 + t327*t8 + t361*v + v2;
    const nhm_tanh_sech2_pair t364 = nhm_tanh_sech2(t140*v2);
    const real t365 = t364.t;
    const real t366 = t362*t9;
    const real t367 = NHM_TANH(t366);
    const real t368 = -Dhat5*t367 + p4*t532 + t271 + t344 + t351*v + t352*v2 + t353*v2 + t356*x + t357*y2 + t359*t362 + t363*t365 - y2;
    const real t369 = 1/(t348*y2 + t533);
    const real t370 = NHM_SQRT(p4)*t369;
    const real t371 = 1/(t534 + t535*y2);
    const real t373 = p2*t372;
    const real t374 = p4*t536;
    const real t375 = t537*nhm_ssqrt(p2 - p4);
    const real t376 = t369*t373 + t369*t374 + t369*t375 + t369*t538*v2;
    const real t377 = p2 + t345*t368;
    const real t379 = t316*v2;
    const real t380 = t163*t269;
    const real t382 = t166*t304;
    const real t384 = t285*t80;
    const real t385 = t169*t319 + t170*t315 + t171*t321 + t24*t383 + t323*t384;
    const real t386 = t174*t280;
    const real t387 = t278*t296 + t338;
    const real t392 = Dhat4*t183;
    const real t393 = r_d1*t392;
    const real t396 = r_d2*t392;
    const real t398 = t392*v;
    const real t408 = t273*t36;
    const real t409 = r_d1*t408;
    const real t412 = Dhat4*t36*t65;
    const real t414 = t408*v;
    const real t418 = t285*t392;
    const real t420 = t285*t408;
    const real t421 = t193*t539 + t211*t416 + t316*t402 + t391*t393 + t395*t396 + t397*t398 + t407*t409 + t411*t412 + t413*t414 + t417*t418 + t419*t420 + t540*t80;
    const real t432 = t193*t541 + t211*t429 + t316*t425 + t317 + t393*t395 + t396*t423 + t398*t417 + t409*t411 + t412*t428 + t414*t419 + t418*t430 + t420*t431 + t542*t80;
    const real t433 = t193*t400 + t211*t543 + t316*t544 + t316*t545 + t391*t398 + t393*t397 + t395*t418 + t396*t417 + t404*t80 + t407*t414 + t409*t413 + t411*t420 + t412*t419;
    const real t434 = Dhat5*nhm_sech2(t366);
    const real t435 = t434*t52;
    const real t437 = t193*t424 + t211*t546 + t316*t547 + t322 + t393*t417 + t395*t398 + t396*t430 + t409*t419 + t411*t414 + t412*t431 + t418*t423 + t420*t428 + t426*t80;
    const real t438 = t316*t548 + t437;
    const real t442 = t316*t441;
    const real t446 = t193*t549 + t211*t415 + t316*t401 + t393*t423 + t396*t439 + t398*t430 + t409*t428 + t412*t443 + t414*t431 + t418*t444 + t420*t445 + t442 + t550*t80;
    const real t448 = t316*t551 + t437;
    const real t449 = t316*t552;
    const real t450 = t193*t399 + t211*t553 + t316*t554 + t316*t555 + t393*t430 + t396*t444 + t398*t423 + t403*t80 + t409*t431 + t412*t445 + t414*t428 + t418*t439 + t420*t443 + t449;
    const real t451 = t275*t296 + t342 + t360;
    const real t453 = t169*t333 + t170*t319 + t171*t323 + t24*t452 + t300 + t335*t384;
    const real t455 = t275*t292 + t556;
    const real t456 = t169*t323 + t170*t321 + t171*t315 + t24*t557 + t24*t558 + t319*t384;
    const real t457 = t283*t296 + t288*t559 + t325;
    const real t458 = t316*t436 + t316*t447 + t432;
    const real t459 = t274 + t295;
    const real t460 = t288*t296 + t288*t560 + t327 + t336 + t361;
    const real t461 = t169*t335 + t170*t323 + t171*t319 + t24*t561 + t24*t562 + t301 + t333*t384;
    const real t462 = r_d1*t301 + t11*t307 + t298*t303 + t300*v + t302*t65;
    const real t463 = r_d1*t346*(r_d1*t421 + r_d2*t432 + t161*t379 + t279 + t285*t438 + t305*t564 + t319*t380 + t359*t387 + t382*t565 + t385*t386 + t387*t435 + t433*v) + r_d2*t346*(r_d1*t432 + r_d2*t446 + t250*t379 + t276 + t285*t450 + t305*t566 + t326 + t333*t380 + t359*t451 + t382*t454 + t386*t453 + t435*t451 + t448*v) + r_d3*t346*(r_d1*t442 + t320*t440 + t324*t567 + t328 + t359*t455 + t435*t455 + t449*v + t568*t81 + t569) + r_d4*t346*(t276 + t298*t434 + t570) + r_d5*t563 + t174*t571*(r_d1*t385 + r_d2*t453 + t11*t292 + t163*t298 + t262*v2 + t285*t461 + t359*t462 + t435*t462 + t456*v) + t285*t346*(r_d1*t438 + r_d2*t450 + t116*t343 + t258*t379 + t285*(t316*t572 + t446) + t289 + t306 + t329*t382 + t335*t380 + t337 + t340 + t359*t460 + t386*t461 + t435*t460 + t458*v + t573) + t346*v*(r_d1*t433 + r_d2*t448 + t112*t343 + t252*t379 + t284 + t285*t458 + t305*t309 + t323*t380 + t355 + t359*t457 + t381*t382 + t386*t456 + t435*t457 + v*(t316*t574 + t421)) + t346*v2*(t161*t332 + t19*t343 + t250*t320 + t252*t334 + t258*t324 + t359*t459 + t435*t459 + t454*t81 + t575) + t346*(t287 + t435 + t576*t364.s + t577)*(p2*t578 + p4*t349 + t351*v2 + t353*v + t356*y2 + t357*x + t365*t579 + t580*v2) + t362*(t367*t367)*t581;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = r_d1 + t1*t3;
    const real z2d_dot = t4;
    const real z3d = t22;
    const real z3d_dot = t56;
    const real z4d = t46*t8 + t56 + t57*t59;
    const real z4d_dot = t120;
    const real z9d = t122*t145;
    const real z9d_dot = phi1*(t152*t265*(-Dhat3*NHM_TANH(t158*t160) + phi1*t157 + t138*t584 + t147*t154 + t147*t155 + t147*t156 + t147*t586*v1 + t158*t585 + t264)/(t147*t150*NHM_SQRT(-p1 + t583) + t152*t582) + t157) + t264;
    const real z5d = t271;
    const real z5d_dot = t290;
    const real z6d = t290 + t291*t293 + t47*t8;
    const real z6d_dot = t344;
    const real z10d = t346*t368;
    const real z10d_dot = phi2*(t265*t370*(-Dhat6*NHM_TANH(t160*t377) + phi2*t376 + t362*t378 + t371*t373 + t371*t374 + t371*t375 + t371*t589*v2 + t377*t588 + t463)/(t150*t371*NHM_SQRT(-p2 + t583) + t370*t587) + t376) + t463;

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
    const real t0 = -L1;
    const real t1 = t0;
    const real t5 = m/k1;
    const real t6 = t5;
    const real t7 = -L2;
    const real t9 = 1/eps_vel;
    const real t13 = 1/m;
    const real t14 = d1*t13;
    const real t15 = d2*t13;
    const real t16 = k1*t13;
    const real t17 = t16;
    const real t18 = k2*t13;
    const real t19 = t18;
    const real t23 = L1 + L2;
    const real t29 = L1*L2 + 1;
    const real t30 = L1*t9;
    const real t31 = t30;
    const real t34 = 1/q1;
    const real t35 = t34*t5;
    const real t38 = -t16;
    const real t39 = -t18;
    const real t40 = t38 + t39;
    const real t41 = -t30;
    const real t44 = -t14;
    const real t45 = -t15;
    const real t46 = t38;
    const real t47 = t39;
    const real t50 = t44 + t45;
    const real t51 = t23 + t50;
    const real t52 = -t9;
    const real t57 = -L3;
    const real t58 = -t5;
    const real t60 = L3*t5;
    const real t61 = L3 + t51;
    const real t62 = -t60;
    const real t63 = t5*t9;
    const real t64 = t63;
    const real t66 = t30*t5;
    const real t69 = -t63;
    const real t74 = t60;
    const real t75 = L1*t16;
    const real t76 = L1*t34;
    const real t77 = t5*t76;
    const real t78 = t30*t35;
    const real t79 = 2*t78;
    const real t82 = (L1*L1);
    const real t83 = 1/(eps_vel*eps_vel);
    const real t84 = 2*t83;
    const real t85 = t5*t84;
    const real t86 = t82*t85;
    const real t87 = t86;
    const real t90 = L1*t84;
    const real t91 = t5*t90;
    const real t92 = t91;
    const real t94 = -t86;
    const real t96 = -t91;
    const real t102 = t34*t9;
    const real t103 = t102*t5;
    const real t104 = 2*t103;
    const real t106 = t85;
    const real t108 = -t85;
    const real t112 = -t16 - t18;
    const real t113 = t112*t5;
    const real t115 = t14 + t15;
    const real t116 = -t115;
    const real t117 = t116*t5;
    const real t121 = m1/A1;
    const real t122 = t121;
    const real t123 = 1/m1;
    const real t124 = A1*phi1;
    const real t125 = t123*t124;
    const real t126 = d1*t123;
    const real t127 = -t126;
    const real t128 = D1*t123;
    const real t129 = t126;
    const real t130 = k1*t123;
    const real t131 = -t130;
    const real t132 = t131;
    const real t133 = t130;
    const real t134 = -L4;
    const real t135 = t134;
    const real t139 = C01*t123;
    const real t140 = 1/eps_v;
    const real t146 = -ps;
    const real t148 = NHM_R(1.4142135623730951)*beta*NHM_SQRT(1/rho);
    const real t149 = Cd*t148*w;
    const real t150 = t149;
    const real t153 = beta*c01;
    const real t159 = A1*t123;
    const real t160 = 1/eps_p;
    const real t161 = -t90;
    const real t165 = t30*t34;
    const real t168 = t30*t60;
    const real t177 = (L1*L1*L1);
    const real t178 = 1/(eps_vel*eps_vel*eps_vel);
    const real t179 = t178*t5;
    const real t180 = 2*t179;
    const real t181 = t177*t180;
    const real t182 = -t181;
    const real t186 = t180*t82;
    const real t187 = -t186;
    const real t189 = t181;
    const real t191 = t35*t84;
    const real t192 = t191*t82;
    const real t194 = t60*t84;
    const real t195 = t194*t82;
    const real t196 = 4*t103;
    const real t197 = t196*t82;
    const real t198 = 4*t179;
    const real t199 = t177*t198;
    const real t200 = t199;
    const real t203 = t198*t82;
    const real t204 = t203;
    const real t206 = -t199;
    const real t208 = 4*t83;
    const real t209 = t208*t35;
    const real t210 = t209*t82;
    const real t212 = t186;
    const real t214 = -t203;
    const real t217 = L1*t180;
    const real t218 = -t217;
    const real t219 = t77*t84;
    const real t220 = t60*t90;
    const real t221 = 4*t78;
    const real t222 = L1*t198;
    const real t223 = t222;
    const real t224 = t208*t77;
    const real t225 = t217;
    const real t226 = -t222;
    const real t231 = t117*t90;
    const real t234 = -t180;
    const real t235 = t208*t5;
    const real t236 = L1*t235;
    const real t238 = t198;
    const real t239 = t180;
    const real t240 = -t198;
    const real t242 = t113*t84;
    const real t247 = t60*t9;
    const real t249 = -t102;
    const real t250 = -t84;
    const real t252 = t90;
    const real t255 = L1*t208;
    const real t258 = t84;
    const real t259 = t0 + t115;
    const real t265 = -t149;
    const real t266 = m/k2;
    const real t267 = t266;
    const real t268 = -L6;
    const real t272 = L1 + L6;
    const real t277 = L1*L6 + 1;
    const real t280 = 1/q4;
    const real t281 = t266*t280;
    const real t286 = t272 + t50;
    const real t291 = -L7;
    const real t292 = -t266;
    const real t294 = L7*t266;
    const real t295 = L7 + t286;
    const real t296 = -t294;
    const real t297 = t266*t9;
    const real t298 = t297;
    const real t299 = t266*t30;
    const real t302 = -t297;
    const real t307 = t294;
    const real t308 = L1*t18;
    const real t309 = L1*t280;
    const real t310 = t266*t309;
    const real t311 = t281*t30;
    const real t312 = 2*t311;
    const real t313 = t266*t84;
    const real t314 = t313*t82;
    const real t315 = t314;
    const real t318 = t266*t90;
    const real t319 = t318;
    const real t321 = -t314;
    const real t323 = -t318;
    const real t329 = t280*t9;
    const real t330 = t266*t329;
    const real t331 = 2*t330;
    const real t333 = t313;
    const real t335 = -t313;
    const real t339 = t112*t266;
    const real t341 = t116*t266;
    const real t345 = m2/A2;
    const real t346 = -t345;
    const real t347 = 1/m2;
    const real t348 = A2*phi2;
    const real t349 = t347*t348;
    const real t350 = d2*t347;
    const real t351 = -t350;
    const real t352 = D2*t347;
    const real t353 = t350;
    const real t354 = k2*t347;
    const real t355 = -t354;
    const real t356 = t355;
    const real t357 = t354;
    const real t358 = -L8;
    const real t359 = t358;
    const real t363 = C02*t347;
    const real t372 = beta*c02;
    const real t378 = A2*t347;
    const real t381 = t280*t30;
    const real t383 = t294*t30;
    const real t388 = t178*t266;
    const real t389 = 2*t388;
    const real t390 = t177*t389;
    const real t391 = -t390;
    const real t394 = t389*t82;
    const real t395 = -t394;
    const real t397 = t390;
    const real t399 = t281*t84;
    const real t400 = t399*t82;
    const real t401 = t294*t84;
    const real t402 = t401*t82;
    const real t403 = 4*t330;
    const real t404 = t403*t82;
    const real t405 = 4*t388;
    const real t406 = t177*t405;
    const real t407 = t406;
    const real t410 = t405*t82;
    const real t411 = t410;
    const real t413 = -t406;
    const real t415 = t208*t281;
    const real t416 = t415*t82;
    const real t417 = t394;
    const real t419 = -t410;
    const real t422 = L1*t389;
    const real t423 = -t422;
    const real t424 = t310*t84;
    const real t425 = t294*t90;
    const real t426 = 4*t311;
    const real t427 = L1*t405;
    const real t428 = t427;
    const real t429 = t208*t310;
    const real t430 = t422;
    const real t431 = -t427;
    const real t436 = t341*t90;
    const real t439 = -t389;
    const real t440 = t208*t266;
    const real t441 = L1*t440;
    const real t443 = t405;
    const real t444 = t389;
    const real t445 = -t405;
    const real t447 = t339*t84;
    const real t452 = t294*t9;
    const real t454 = -t329;
    const real t464 = -t35;
    const real t465 = -t29 - t40;
    const real t466 = -t51;
    const real t467 = -t66;
    const real t468 = -t77;
    const real t469 = -t79;
    const real t470 = -t75;
    const real t471 = -t104;
    const real t472 = -t61;
    const real t473 = A1*y01;
    const real t474 = t124*y01;
    const real t475 = -t124;
    const real t476 = -t153;
    const real t477 = Ad1*Cd1*t148;
    const real t478 = beta*t124;
    const real t479 = -t121;
    const real t480 = -t192;
    const real t481 = -t197;
    const real t482 = -t219;
    const real t483 = -t221;
    const real t484 = -t210;
    const real t485 = -t195;
    const real t486 = -t113*t90;
    const real t487 = -t224;
    const real t488 = -t220;
    const real t489 = -t231;
    const real t490 = -t191;
    const real t491 = -t196;
    const real t492 = -t242;
    const real t493 = -t236;
    const real t494 = -t209;
    const real t495 = -t194;
    const real t496 = -t117*t84;
    const real t497 = -t60;
    const real t498 = -t168;
    const real t499 = -t113*t9;
    const real t500 = -t113;
    const real t501 = -t117;
    const real t502 = -t247;
    const real t503 = -t117*t9;
    const real t504 = t121*t5;
    const real t505 = -t165;
    const real t506 = -t76;
    const real t507 = -t34;
    const real t508 = 3*t103;
    const real t509 = -t235;
    const real t510 = t16 + t5;
    const real t511 = L4*t5 + t60;
    const real t512 = t117*t208;
    const real t513 = -t126 - t75;
    const real t514 = t113*t255;
    const real t515 = t130 - 1;
    const real t516 = t139*t140;
    const real t517 = t126 + t128 + t134 + t259 + t57 + t7;
    const real t518 = -t125;
    const real t519 = -t139;
    const real t520 = -t128;
    const real t521 = -t121/q2;
    const real t522 = t121*t34;
    const real t523 = -t281;
    const real t524 = -t277 - t40;
    const real t525 = -t286;
    const real t526 = -t299;
    const real t527 = -t310;
    const real t528 = -t312;
    const real t529 = -t308;
    const real t530 = -t331;
    const real t531 = -t295;
    const real t532 = -t349;
    const real t533 = t348*y02;
    const real t534 = A2*y02;
    const real t535 = -A2;
    const real t536 = -t372;
    const real t537 = Ad2*Cd2*t148;
    const real t538 = -beta*t348;
    const real t539 = -t400;
    const real t540 = -t404;
    const real t541 = -t424;
    const real t542 = -t426;
    const real t543 = -t416;
    const real t544 = -t402;
    const real t545 = -t339*t90;
    const real t546 = -t429;
    const real t547 = -t425;
    const real t548 = -t436;
    const real t549 = -t399;
    const real t550 = -t403;
    const real t551 = -t447;
    const real t552 = -t441;
    const real t553 = -t415;
    const real t554 = -t401;
    const real t555 = -t341*t84;
    const real t556 = -t294;
    const real t557 = -t383;
    const real t558 = -t339*t9;
    const real t559 = -t339;
    const real t560 = -t341;
    const real t561 = -t452;
    const real t562 = -t341*t9;
    const real t563 = -t266*t345;
    const real t564 = -t309;
    const real t565 = -t381;
    const real t566 = -t280;
    const real t567 = -t440;
    const real t568 = 3*t330;
    const real t569 = t18 + t266;
    const real t570 = L8*t266 + t294;
    const real t571 = -t280*t345;
    const real t572 = t208*t341;
    const real t573 = -t308 - t350;
    const real t574 = t255*t339;
    const real t575 = t354 - 1;
    const real t576 = t140*t363;
    const real t577 = t259 + t268 + t291 + t350 + t352 + t358;
    const real t578 = -t378;
    const real t579 = -t363;
    const real t580 = -t352;
    const real t581 = t345/q5;
    const real t582 = phi1*t149;
    const real t583 = -t146;
    const real t584 = -t159;
    const real t585 = -L5;
    const real t586 = A1*beta;
    const real t587 = phi2*t149;
    const real t588 = -L9;
    const real t589 = -A2*beta;
    for (i = 0; i < 46; ++i) {
        h->p[i] = p[i];
    }
    h->c[0] = t1;
    h->c[1] = t6;
    h->c[2] = t7;
    h->c[3] = t9;
    h->c[4] = t14;
    h->c[5] = t15;
    h->c[6] = t16;
    h->c[7] = t17;
    h->c[8] = t18;
    h->c[9] = t19;
    h->c[10] = t23;
    h->c[11] = t29;
    h->c[12] = t31;
    h->c[13] = t34;
    h->c[14] = t35;
    h->c[15] = t38;
    h->c[16] = t39;
    h->c[17] = t41;
    h->c[18] = t44;
    h->c[19] = t45;
    h->c[20] = t46;
    h->c[21] = t47;
    h->c[22] = t52;
    h->c[23] = t57;
    h->c[24] = t58;
    h->c[25] = t60;
    h->c[26] = t61;
    h->c[27] = t62;
    h->c[28] = t64;
    h->c[29] = t66;
    h->c[30] = t69;
    h->c[31] = t74;
    h->c[32] = t75;
    h->c[33] = t76;
    h->c[34] = t77;
    h->c[35] = t79;
    h->c[36] = t87;
    h->c[37] = t92;
    h->c[38] = t94;
    h->c[39] = t96;
    h->c[40] = t102;
    h->c[41] = t104;
    h->c[42] = t106;
    h->c[43] = t108;
    h->c[44] = t112;
    h->c[45] = t113;
    h->c[46] = t116;
    h->c[47] = t117;
    h->c[48] = t122;
    h->c[49] = t125;
    h->c[50] = t127;
    h->c[51] = t128;
    h->c[52] = t129;
    h->c[53] = t131;
    h->c[54] = t132;
    h->c[55] = t133;
    h->c[56] = t135;
    h->c[57] = t139;
    h->c[58] = t140;
    h->c[59] = t150;
    h->c[60] = t153;
    h->c[61] = t159;
    h->c[62] = t160;
    h->c[63] = t161;
    h->c[64] = t165;
    h->c[65] = t168;
    h->c[66] = t182;
    h->c[67] = t187;
    h->c[68] = t189;
    h->c[69] = t191;
    h->c[70] = t192;
    h->c[71] = t194;
    h->c[72] = t195;
    h->c[73] = t196;
    h->c[74] = t197;
    h->c[75] = t200;
    h->c[76] = t204;
    h->c[77] = t206;
    h->c[78] = t209;
    h->c[79] = t210;
    h->c[80] = t212;
    h->c[81] = t214;
    h->c[82] = t218;
    h->c[83] = t219;
    h->c[84] = t220;
    h->c[85] = t221;
    h->c[86] = t223;
    h->c[87] = t224;
    h->c[88] = t225;
    h->c[89] = t226;
    h->c[90] = t231;
    h->c[91] = t234;
    h->c[92] = t235;
    h->c[93] = t236;
    h->c[94] = t238;
    h->c[95] = t239;
    h->c[96] = t240;
    h->c[97] = t242;
    h->c[98] = t247;
    h->c[99] = t249;
    h->c[100] = t250;
    h->c[101] = t252;
    h->c[102] = t258;
    h->c[103] = t265;
    h->c[104] = t267;
    h->c[105] = t268;
    h->c[106] = t272;
    h->c[107] = t277;
    h->c[108] = t280;
    h->c[109] = t281;
    h->c[110] = t291;
    h->c[111] = t292;
    h->c[112] = t294;
    h->c[113] = t295;
    h->c[114] = t296;
    h->c[115] = t298;
    h->c[116] = t299;
    h->c[117] = t302;
    h->c[118] = t307;
    h->c[119] = t308;
    h->c[120] = t309;
    h->c[121] = t310;
    h->c[122] = t312;
    h->c[123] = t315;
    h->c[124] = t319;
    h->c[125] = t321;
    h->c[126] = t323;
    h->c[127] = t329;
    h->c[128] = t331;
    h->c[129] = t333;
    h->c[130] = t335;
    h->c[131] = t339;
    h->c[132] = t341;
    h->c[133] = t345;
    h->c[134] = t346;
    h->c[135] = t348;
    h->c[136] = t349;
    h->c[137] = t351;
    h->c[138] = t352;
    h->c[139] = t353;
    h->c[140] = t355;
    h->c[141] = t356;
    h->c[142] = t357;
    h->c[143] = t359;
    h->c[144] = t363;
    h->c[145] = t372;
    h->c[146] = t378;
    h->c[147] = t381;
    h->c[148] = t383;
    h->c[149] = t391;
    h->c[150] = t395;
    h->c[151] = t397;
    h->c[152] = t399;
    h->c[153] = t400;
    h->c[154] = t401;
    h->c[155] = t402;
    h->c[156] = t403;
    h->c[157] = t404;
    h->c[158] = t407;
    h->c[159] = t411;
    h->c[160] = t413;
    h->c[161] = t415;
    h->c[162] = t416;
    h->c[163] = t417;
    h->c[164] = t419;
    h->c[165] = t423;
    h->c[166] = t424;
    h->c[167] = t425;
    h->c[168] = t426;
    h->c[169] = t428;
    h->c[170] = t429;
    h->c[171] = t430;
    h->c[172] = t431;
    h->c[173] = t436;
    h->c[174] = t439;
    h->c[175] = t440;
    h->c[176] = t441;
    h->c[177] = t443;
    h->c[178] = t444;
    h->c[179] = t445;
    h->c[180] = t447;
    h->c[181] = t452;
    h->c[182] = t454;
    h->c[183] = t464;
    h->c[184] = t465;
    h->c[185] = t466;
    h->c[186] = t467;
    h->c[187] = t468;
    h->c[188] = t469;
    h->c[189] = t470;
    h->c[190] = t471;
    h->c[191] = t472;
    h->c[192] = t473;
    h->c[193] = t474;
    h->c[194] = t475;
    h->c[195] = t476;
    h->c[196] = t477;
    h->c[197] = t478;
    h->c[198] = t479;
    h->c[199] = t480;
    h->c[200] = t481;
    h->c[201] = t482;
    h->c[202] = t483;
    h->c[203] = t484;
    h->c[204] = t485;
    h->c[205] = t486;
    h->c[206] = t487;
    h->c[207] = t488;
    h->c[208] = t489;
    h->c[209] = t490;
    h->c[210] = t491;
    h->c[211] = t492;
    h->c[212] = t493;
    h->c[213] = t494;
    h->c[214] = t495;
    h->c[215] = t496;
    h->c[216] = t497;
    h->c[217] = t498;
    h->c[218] = t499;
    h->c[219] = t500;
    h->c[220] = t501;
    h->c[221] = t502;
    h->c[222] = t503;
    h->c[223] = t504;
    h->c[224] = t505;
    h->c[225] = t506;
    h->c[226] = t507;
    h->c[227] = t508;
    h->c[228] = t509;
    h->c[229] = t510;
    h->c[230] = t511;
    h->c[231] = t512;
    h->c[232] = t513;
    h->c[233] = t514;
    h->c[234] = t515;
    h->c[235] = t516;
    h->c[236] = t517;
    h->c[237] = t518;
    h->c[238] = t519;
    h->c[239] = t520;
    h->c[240] = t521;
    h->c[241] = t522;
    h->c[242] = t523;
    h->c[243] = t524;
    h->c[244] = t525;
    h->c[245] = t526;
    h->c[246] = t527;
    h->c[247] = t528;
    h->c[248] = t529;
    h->c[249] = t530;
    h->c[250] = t531;
    h->c[251] = t532;
    h->c[252] = t533;
    h->c[253] = t534;
    h->c[254] = t535;
    h->c[255] = t536;
    h->c[256] = t537;
    h->c[257] = t538;
    h->c[258] = t539;
    h->c[259] = t540;
    h->c[260] = t541;
    h->c[261] = t542;
    h->c[262] = t543;
    h->c[263] = t544;
    h->c[264] = t545;
    h->c[265] = t546;
    h->c[266] = t547;
    h->c[267] = t548;
    h->c[268] = t549;
    h->c[269] = t550;
    h->c[270] = t551;
    h->c[271] = t552;
    h->c[272] = t553;
    h->c[273] = t554;
    h->c[274] = t555;
    h->c[275] = t556;
    h->c[276] = t557;
    h->c[277] = t558;
    h->c[278] = t559;
    h->c[279] = t560;
    h->c[280] = t561;
    h->c[281] = t562;
    h->c[282] = t563;
    h->c[283] = t564;
    h->c[284] = t565;
    h->c[285] = t566;
    h->c[286] = t567;
    h->c[287] = t568;
    h->c[288] = t569;
    h->c[289] = t570;
    h->c[290] = t571;
    h->c[291] = t572;
    h->c[292] = t573;
    h->c[293] = t574;
    h->c[294] = t575;
    h->c[295] = t576;
    h->c[296] = t577;
    h->c[297] = t578;
    h->c[298] = t579;
    h->c[299] = t580;
    h->c[300] = t581;
    h->c[301] = t582;
    h->c[302] = t583;
    h->c[303] = t584;
    h->c[304] = t585;
    h->c[305] = t586;
    h->c[306] = t587;
    h->c[307] = t588;
    h->c[308] = t589;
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
    const real A1 = h->p[7]; /* [m^2] */
    const real phi1 = h->p[9]; /* [1] */
    const real phi2 = h->p[10]; /* [1] */
    const real y01 = h->p[11]; /* [m] */
    const real y02 = h->p[12]; /* [m] */
    const real ps = h->p[21]; /* [Pa] */
    const real L1 = h->p[28]; /* [1/s] */
    const real L3 = h->p[30]; /* [1/s] */
    const real L7 = h->p[34]; /* [1/s] */
    const real t1 = h->c[0];
    const real t6 = h->c[1];
    const real t7 = h->c[2];
    const real t9 = h->c[3];
    const real t14 = h->c[4];
    const real t15 = h->c[5];
    const real t16 = h->c[6];
    const real t17 = h->c[7];
    const real t18 = h->c[8];
    const real t19 = h->c[9];
    const real t23 = h->c[10];
    const real t29 = h->c[11];
    const real t31 = h->c[12];
    const real t34 = h->c[13];
    const real t35 = h->c[14];
    const real t38 = h->c[15];
    const real t39 = h->c[16];
    const real t41 = h->c[17];
    const real t44 = h->c[18];
    const real t45 = h->c[19];
    const real t46 = h->c[20];
    const real t47 = h->c[21];
    const real t52 = h->c[22];
    const real t57 = h->c[23];
    const real t58 = h->c[24];
    const real t60 = h->c[25];
    const real t61 = h->c[26];
    const real t62 = h->c[27];
    const real t64 = h->c[28];
    const real t66 = h->c[29];
    const real t69 = h->c[30];
    const real t74 = h->c[31];
    const real t75 = h->c[32];
    const real t76 = h->c[33];
    const real t77 = h->c[34];
    const real t79 = h->c[35];
    const real t87 = h->c[36];
    const real t92 = h->c[37];
    const real t94 = h->c[38];
    const real t96 = h->c[39];
    const real t102 = h->c[40];
    const real t104 = h->c[41];
    const real t106 = h->c[42];
    const real t108 = h->c[43];
    const real t112 = h->c[44];
    const real t113 = h->c[45];
    const real t116 = h->c[46];
    const real t117 = h->c[47];
    const real t122 = h->c[48];
    const real t125 = h->c[49];
    const real t127 = h->c[50];
    const real t128 = h->c[51];
    const real t129 = h->c[52];
    const real t131 = h->c[53];
    const real t132 = h->c[54];
    const real t133 = h->c[55];
    const real t135 = h->c[56];
    const real t139 = h->c[57];
    const real t140 = h->c[58];
    const real t150 = h->c[59];
    const real t153 = h->c[60];
    const real t159 = h->c[61];
    const real t160 = h->c[62];
    const real t161 = h->c[63];
    const real t165 = h->c[64];
    const real t168 = h->c[65];
    const real t182 = h->c[66];
    const real t187 = h->c[67];
    const real t189 = h->c[68];
    const real t191 = h->c[69];
    const real t192 = h->c[70];
    const real t194 = h->c[71];
    const real t195 = h->c[72];
    const real t196 = h->c[73];
    const real t197 = h->c[74];
    const real t200 = h->c[75];
    const real t204 = h->c[76];
    const real t206 = h->c[77];
    const real t209 = h->c[78];
    const real t210 = h->c[79];
    const real t212 = h->c[80];
    const real t214 = h->c[81];
    const real t218 = h->c[82];
    const real t219 = h->c[83];
    const real t220 = h->c[84];
    const real t221 = h->c[85];
    const real t223 = h->c[86];
    const real t224 = h->c[87];
    const real t225 = h->c[88];
    const real t226 = h->c[89];
    const real t231 = h->c[90];
    const real t234 = h->c[91];
    const real t235 = h->c[92];
    const real t236 = h->c[93];
    const real t238 = h->c[94];
    const real t239 = h->c[95];
    const real t240 = h->c[96];
    const real t242 = h->c[97];
    const real t247 = h->c[98];
    const real t249 = h->c[99];
    const real t250 = h->c[100];
    const real t252 = h->c[101];
    const real t258 = h->c[102];
    const real t265 = h->c[103];
    const real t267 = h->c[104];
    const real t268 = h->c[105];
    const real t272 = h->c[106];
    const real t277 = h->c[107];
    const real t280 = h->c[108];
    const real t281 = h->c[109];
    const real t291 = h->c[110];
    const real t292 = h->c[111];
    const real t294 = h->c[112];
    const real t295 = h->c[113];
    const real t296 = h->c[114];
    const real t298 = h->c[115];
    const real t299 = h->c[116];
    const real t302 = h->c[117];
    const real t307 = h->c[118];
    const real t308 = h->c[119];
    const real t309 = h->c[120];
    const real t310 = h->c[121];
    const real t312 = h->c[122];
    const real t315 = h->c[123];
    const real t319 = h->c[124];
    const real t321 = h->c[125];
    const real t323 = h->c[126];
    const real t329 = h->c[127];
    const real t331 = h->c[128];
    const real t333 = h->c[129];
    const real t335 = h->c[130];
    const real t339 = h->c[131];
    const real t341 = h->c[132];
    const real t345 = h->c[133];
    const real t346 = h->c[134];
    const real t348 = h->c[135];
    const real t349 = h->c[136];
    const real t351 = h->c[137];
    const real t352 = h->c[138];
    const real t353 = h->c[139];
    const real t355 = h->c[140];
    const real t356 = h->c[141];
    const real t357 = h->c[142];
    const real t359 = h->c[143];
    const real t363 = h->c[144];
    const real t372 = h->c[145];
    const real t378 = h->c[146];
    const real t381 = h->c[147];
    const real t383 = h->c[148];
    const real t391 = h->c[149];
    const real t395 = h->c[150];
    const real t397 = h->c[151];
    const real t399 = h->c[152];
    const real t400 = h->c[153];
    const real t401 = h->c[154];
    const real t402 = h->c[155];
    const real t403 = h->c[156];
    const real t404 = h->c[157];
    const real t407 = h->c[158];
    const real t411 = h->c[159];
    const real t413 = h->c[160];
    const real t415 = h->c[161];
    const real t416 = h->c[162];
    const real t417 = h->c[163];
    const real t419 = h->c[164];
    const real t423 = h->c[165];
    const real t424 = h->c[166];
    const real t425 = h->c[167];
    const real t426 = h->c[168];
    const real t428 = h->c[169];
    const real t429 = h->c[170];
    const real t430 = h->c[171];
    const real t431 = h->c[172];
    const real t436 = h->c[173];
    const real t439 = h->c[174];
    const real t440 = h->c[175];
    const real t441 = h->c[176];
    const real t443 = h->c[177];
    const real t444 = h->c[178];
    const real t445 = h->c[179];
    const real t447 = h->c[180];
    const real t452 = h->c[181];
    const real t454 = h->c[182];
    const real t464 = h->c[183];
    const real t465 = h->c[184];
    const real t466 = h->c[185];
    const real t467 = h->c[186];
    const real t468 = h->c[187];
    const real t469 = h->c[188];
    const real t470 = h->c[189];
    const real t471 = h->c[190];
    const real t472 = h->c[191];
    const real t473 = h->c[192];
    const real t474 = h->c[193];
    const real t475 = h->c[194];
    const real t476 = h->c[195];
    const real t477 = h->c[196];
    const real t478 = h->c[197];
    const real t479 = h->c[198];
    const real t480 = h->c[199];
    const real t481 = h->c[200];
    const real t482 = h->c[201];
    const real t483 = h->c[202];
    const real t484 = h->c[203];
    const real t485 = h->c[204];
    const real t486 = h->c[205];
    const real t487 = h->c[206];
    const real t488 = h->c[207];
    const real t489 = h->c[208];
    const real t490 = h->c[209];
    const real t491 = h->c[210];
    const real t492 = h->c[211];
    const real t493 = h->c[212];
    const real t494 = h->c[213];
    const real t495 = h->c[214];
    const real t496 = h->c[215];
    const real t497 = h->c[216];
    const real t498 = h->c[217];
    const real t499 = h->c[218];
    const real t500 = h->c[219];
    const real t501 = h->c[220];
    const real t502 = h->c[221];
    const real t503 = h->c[222];
    const real t504 = h->c[223];
    const real t505 = h->c[224];
    const real t506 = h->c[225];
    const real t507 = h->c[226];
    const real t508 = h->c[227];
    const real t509 = h->c[228];
    const real t510 = h->c[229];
    const real t511 = h->c[230];
    const real t512 = h->c[231];
    const real t513 = h->c[232];
    const real t514 = h->c[233];
    const real t515 = h->c[234];
    const real t516 = h->c[235];
    const real t517 = h->c[236];
    const real t518 = h->c[237];
    const real t519 = h->c[238];
    const real t520 = h->c[239];
    const real t521 = h->c[240];
    const real t522 = h->c[241];
    const real t523 = h->c[242];
    const real t524 = h->c[243];
    const real t525 = h->c[244];
    const real t526 = h->c[245];
    const real t527 = h->c[246];
    const real t528 = h->c[247];
    const real t529 = h->c[248];
    const real t530 = h->c[249];
    const real t531 = h->c[250];
    const real t532 = h->c[251];
    const real t533 = h->c[252];
    const real t534 = h->c[253];
    const real t535 = h->c[254];
    const real t536 = h->c[255];
    const real t537 = h->c[256];
    const real t538 = h->c[257];
    const real t539 = h->c[258];
    const real t540 = h->c[259];
    const real t541 = h->c[260];
    const real t542 = h->c[261];
    const real t543 = h->c[262];
    const real t544 = h->c[263];
    const real t545 = h->c[264];
    const real t546 = h->c[265];
    const real t547 = h->c[266];
    const real t548 = h->c[267];
    const real t549 = h->c[268];
    const real t550 = h->c[269];
    const real t551 = h->c[270];
    const real t552 = h->c[271];
    const real t553 = h->c[272];
    const real t554 = h->c[273];
    const real t555 = h->c[274];
    const real t556 = h->c[275];
    const real t557 = h->c[276];
    const real t558 = h->c[277];
    const real t559 = h->c[278];
    const real t560 = h->c[279];
    const real t561 = h->c[280];
    const real t562 = h->c[281];
    const real t563 = h->c[282];
    const real t564 = h->c[283];
    const real t565 = h->c[284];
    const real t566 = h->c[285];
    const real t567 = h->c[286];
    const real t568 = h->c[287];
    const real t569 = h->c[288];
    const real t570 = h->c[289];
    const real t571 = h->c[290];
    const real t572 = h->c[291];
    const real t573 = h->c[292];
    const real t574 = h->c[293];
    const real t575 = h->c[294];
    const real t576 = h->c[295];
    const real t577 = h->c[296];
    const real t578 = h->c[297];
    const real t579 = h->c[298];
    const real t580 = h->c[299];
    const real t581 = h->c[300];
    const real t582 = h->c[301];
    const real t583 = h->c[302];
    const real t584 = h->c[303];
    const real t585 = h->c[304];
    const real t586 = h->c[305];
    const real t587 = h->c[306];
    const real t588 = h->c[307];
    const real t589 = h->c[308];
    /* the checks of nhm_paper_virtual but those of p (done by nhm_paper_virtual_hoist), in its order */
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
    const real t2 = r_d0 - x;
    const real t3 = -t2;
    const real t4 = L1*r_d1 + r_d2 + t1*v;
    const real t8 = L1*t3 - r_d1 + v;
    const nhm_tanh_sech2_pair t10 = nhm_tanh_sech2(t8*t9);
    const real t11 = t10.t;
    const real t12 = Dhat1*t11;
    const real t20 = t14*v + t15*v + t17*x + t19*x + t2 + t4;
    const real t21 = -t12 + t20 + t7*t8;
    const real t22 = t21*t6;
    const real t24 = t10.s;
    const real t25 = Dhat1*t24;
    const real t26 = t25*t9;
    const real t27 = t23 + t26;
    const real t28 = t27*t6;
    const real t32 = t25*t31 + t29;
    const real t33 = t32*t6;
    const real t36 = (t11*t11);
    const real t37 = t36*t464;
    const real t42 = t25*t41 + t465;
    const real t43 = t42*t6;
    const real t48 = t44*v + t45*v + t46*x + t47*x;
    const real t49 = t17*y1 + t48;
    const real t53 = t25*t52;
    const real t54 = t466 + t53;
    const real t55 = t54*t6;
    const real t56 = r_d1*t33 + r_d2*t28 + r_d3*t6 + t37*t8 + t43*v + t49*t55;
    const real t59 = t21*t58 + y1;
    const real t65 = r_d2*t24;
    const real t67 = t24*t66;
    const real t68 = t24*t467;
    const real t70 = t24*t49;
    const real t71 = r_d1*t67 + t11*t62 + t64*t65 + t68*v + t69*t70;
    const real t72 = t11*t71;
    const real t73 = t34*t72;
    const real t80 = t11*t24;
    const real t81 = t8*t80;
    const real t88 = t12*t24;
    const real t89 = t87*t88;
    const real t93 = t12*t65;
    const real t95 = t88*t94;
    const real t97 = t12*t70;
    const real t98 = r_d1*t89 + t36*t77 + t75 + t79*t81 + t92*t93 + t95*v + t96*t97;
    const real t99 = t32*t74 + t98;
    const real t100 = t35*t36;
    const real t101 = t100 + t27*t74 + t33;
    const real t105 = r_d1*t88;
    const real t107 = t88*v;
    const real t109 = t104*t81 + t105*t92 + t106*t93 + t107*t96 + t108*t97 + t16;
    const real t110 = r_d1*t95 + t36*t468 + t469*t81 + t89*v + t92*t97 + t93*t96;
    const real t111 = t110 + t470;
    const real t114 = t113*t54 + t42*t74;
    const real t118 = t105*t96 + t106*t97 + t107*t92 + t108*t93 + t37 + t38 + t471*t81;
    const real t119 = t117*t54 + t118 + t43 + t54*t74;
    const real t120 = r_d1*t99 + r_d2*(t101 + t109) + r_d3*(t28 + t60) + r_d4*t6 + t119*t49 + t73*t8 + v*(t111 + t114) + v1*(t472 + t53);
    const real t136 = t32*t58;
    const real t137 = t42*t58;
    const real t138 = L3*t59 + r_d1*t136 + r_d2*t27*t58 + r_d3*t58 + t100*t8 + t137*v + t17*t8 + t49*t54*t58 + v1;
    const nhm_tanh_sech2_pair t141 = nhm_tanh_sech2(t140*v1);
    const real t142 = t141.t;
    const real t143 = t138*t9;
    const real t144 = NHM_TANH(t143);
    const real t145 = -Dhat2*t144 + p3*t125 + t120 + t127*v + t128*v1 + t129*v1 + t132*x + t133*y1 + t135*t138 + t139*t142 + t22 - y1;
    const real t147 = 1/(A1*y1 + t473);
    const real t151 = 1/(t474 + t475*y1);
    const real t152 = NHM_SQRT(p3)*t151;
    const real t154 = p1*t153;
    const real t155 = p3*t476;
    const real t156 = t477*nhm_ssqrt(p1 - p3);
    const real t157 = t151*t154 + t151*t155 + t151*t156 + t151*t478*v1;
    const real t158 = p1 + t145*t479;
    const real t162 = t88*v1;
    const real t163 = r_d3*t24;
    const real t164 = t12*t163;
    const real t166 = t24*t8;
    const real t167 = t166*t71;
    const real t169 = t11*t65;
    const real t170 = r_d1*t80;
    const real t171 = t80*v;
    const real t172 = t11*t70;
    const real t173 = t168*t24 + t169*t92 + t170*t87 + t171*t94 + t172*t96;
    const real t174 = t11*t8;
    const real t175 = t174*t34;
    const real t176 = t111 + t32*t62;
    const real t183 = (t24*t24);
    const real t184 = Dhat1*t183;
    const real t185 = r_d1*t184;
    const real t188 = r_d2*t184;
    const real t190 = t184*v;
    const real t193 = t183*t8;
    const real t201 = t25*t36;
    const real t202 = r_d1*t201;
    const real t205 = r_d2*t201;
    const real t207 = t201*v;
    const real t211 = t166*t36;
    const real t213 = t184*t49;
    const real t215 = t201*t49;
    const real t216 = t182*t185 + t187*t188 + t189*t190 + t193*t480 + t195*t88 + t200*t202 + t204*t205 + t206*t207 + t210*t211 + t212*t213 + t214*t215 + t481*t80;
    const real t227 = t185*t187 + t188*t218 + t190*t212 + t193*t482 + t202*t204 + t205*t223 + t207*t214 + t211*t224 + t213*t225 + t215*t226 + t220*t88 + t483*t80 + t89;
    const real t228 = t182*t190 + t185*t189 + t187*t213 + t188*t212 + t192*t193 + t197*t80 + t200*t207 + t202*t206 + t204*t215 + t205*t214 + t211*t484 + t485*t88 + t486*t88;
    const real t229 = Dhat2*nhm_sech2(t143);
    const real t230 = t229*t52;
    const real t232 = t185*t212 + t187*t190 + t188*t225 + t193*t219 + t202*t214 + t204*t207 + t205*t226 + t211*t487 + t213*t218 + t215*t223 + t221*t80 + t488*t88 + t95;
    const real t233 = t232 + t489*t88;
    const real t237 = t236*t88;
    const real t241 = t185*t218 + t188*t234 + t190*t225 + t193*t490 + t194*t88 + t202*t223 + t205*t238 + t207*t226 + t209*t211 + t213*t239 + t215*t240 + t237 + t491*t80;
    const real t243 = t232 + t492*t88;
    const real t244 = t493*t88;
    const real t245 = t185*t225 + t188*t239 + t190*t218 + t191*t193 + t196*t80 + t202*t226 + t205*t240 + t207*t223 + t211*t494 + t213*t234 + t215*t238 + t244 + t495*t88 + t496*t88;
    const real t246 = t118 + t136 + t27*t62;
    const real t248 = t106*t169 + t108*t172 + t170*t92 + t171*t96 + t24*t247 + t67;
    const real t251 = t27*t58 + t497;
    const real t253 = t169*t96 + t170*t94 + t171*t87 + t172*t92 + t24*t498 + t24*t499;
    const real t254 = t42*t62 + t500*t54 + t98;
    const real t256 = t227 + t231*t88 + t242*t88;
    const real t257 = t26 + t61;
    const real t260 = t100 + t109 + t137 + t501*t54 + t54*t62;
    const real t261 = t106*t172 + t108*t169 + t170*t96 + t171*t92 + t24*t502 + t24*t503 + t68;
    const real t262 = t24*t52;
    const real t263 = r_d1*t68 + t11*t74 + t64*t70 + t65*t69 + t67*v;
    const real t264 = r_d1*t122*(r_d1*t216 + r_d2*t227 + t135*t176 + t161*t162 + t164*t92 + t167*t505 + t173*t175 + t176*t230 + t228*v + t233*t49 + t33 + t506*t72) + r_d2*t122*(r_d1*t227 + r_d2*t241 + t106*t164 + t135*t246 + t162*t250 + t167*t249 + t175*t248 + t230*t246 + t243*v + t245*t49 + t28 + t507*t72 + t99) + r_d3*t122*(r_d1*t237 + t101 + t135*t251 + t230*t251 + t235*t93 + t244*v + t508*t81 + t509*t97 + t510) + r_d4*t122*(t229*t64 + t28 + t511) + r_d5*t504 + t122*t49*(r_d1*t233 + r_d2*t245 + t102*t167 + t108*t164 + t110 + t114 + t116*t119 + t135*t260 + t162*t258 + t175*t261 + t230*t260 + t256*v + t49*(t241 + t512*t88) + t513 + t55 + t73) + t122*v*(r_d1*t228 + r_d2*t243 + t112*t119 + t131 + t135*t254 + t162*t252 + t164*t96 + t165*t167 + t175*t253 + t230*t254 + t256*t49 + t43 + t72*t76 + v*(t216 + t514*t88)) + t122*v1*(t105*t161 + t107*t252 + t119*t17 + t135*t257 + t230*t257 + t249*t81 + t250*t93 + t258*t97 + t515) + t122*(t230 + t516*t141.s + t517 + t53)*(p1*t159 + p3*t518 + t127*v1 + t129*v + t132*y1 + t133*x + t142*t519 + t520*v1) + t138*(t144*t144)*t521 + t174*t522*(r_d1*t173 + r_d2*t248 + t11*t58 + t135*t263 + t163*t64 + t230*t263 + t253*v + t261*t49 + t262*v1);
    const real t269 = Dhat4*t11;
    const real t270 = t20 + t268*t8 - t269;
    const real t271 = t267*t270;
    const real t273 = Dhat4*t24;
    const real t274 = t273*t9;
    const real t275 = t272 + t274;
    const real t276 = t267*t275;
    const real t278 = t273*t31 + t277;
    const real t279 = t267*t278;
    const real t282 = t36*t523;
    const real t283 = t273*t41 + t524;
    const real t284 = t267*t283;
    const real t285 = t19*y2 + t48;
    const real t287 = Dhat4*t262;
    const real t288 = t287 + t525;
    const real t289 = t267*t288;
    const real t290 = r_d1*t279 + r_d2*t276 + r_d3*t267 + t282*t8 + t284*v + t285*t289;
    const real t293 = t270*t292 + y2;
    const real t300 = t24*t299;
    const real t301 = t24*t526;
    const real t303 = t24*t285;
    const real t304 = r_d1*t300 + t11*t296 + t298*t65 + t301*v + t302*t303;
    const real t305 = t11*t304;
    const real t306 = t280*t305;
    const real t316 = t24*t269;
    const real t317 = t315*t316;
    const real t320 = t269*t65;
    const real t322 = t316*t321;
    const real t324 = t269*t303;
    const real t325 = r_d1*t317 + t308 + t310*t36 + t312*t81 + t319*t320 + t322*v + t323*t324;
    const real t326 = t278*t307 + t325;
    const real t327 = t281*t36;
    const real t328 = t275*t307 + t279 + t327;
    const real t332 = r_d1*t316;
    const real t334 = t316*v;
    const real t336 = t18 + t319*t332 + t320*t333 + t323*t334 + t324*t335 + t331*t81;
    const real t337 = r_d1*t322 + t317*v + t319*t324 + t320*t323 + t36*t527 + t528*t81;
    const real t338 = t337 + t529;
    const real t340 = t283*t307 + t288*t339;
    const real t342 = t282 + t319*t334 + t320*t335 + t323*t332 + t324*t333 + t39 + t530*t81;
    const real t343 = t284 + t288*t307 + t288*t341 + t342;
    const real t344 = r_d1*t326 + r_d2*(t328 + t336) + r_d3*(t276 + t294) + r_d4*t267 + t285*t343 + t306*t8 + v*(t338 + t340) + v2*(t287 + t531);
    const real t360 = t278*t292;
    const real t361 = t283*t292;
    const real t362 = L7*t293 + r_d1*t360 + r_d2*t275*t292 + r_d3*t292 + t19*t8 + t285*t288*t292 + t327*t8 + t361*v + v2;
    const nhm_tanh_sech2_pair t364 = nhm_tanh_sech2(t140*v2);
    const real t365 = t364.t;
    const real t366 = t362*t9;
    const real t367 = NHM_TANH(t366);
    const real t368 = -Dhat5*t367 + p4*t532 + t271 + t344 + t351*v + t352*v2 + t353*v2 + t356*x + t357*y2 + t359*t362 + t363*t365 - y2;
    const real t369 = 1/(t348*y2 + t533);
    const real t370 = NHM_SQRT(p4)*t369;
    const real t371 = 1/(t534 + t535*y2);
    const real t373 = p2*t372;
    const real t374 = p4*t536;
    const real t375 = t537*nhm_ssqrt(p2 - p4);
    const real t376 = t369*t373 + t369*t374 + t369*t375 + t369*t538*v2;
    const real t377 = p2 + t345*t368;
    const real t379 = t316*v2;
    const real t380 = t163*t269;
    const real t382 = t166*t304;
    const real t384 = t285*t80;
    const real t385 = t169*t319 + t170*t315 + t171*t321 + t24*t383 + t323*t384;
    const real t386 = t174*t280;
    const real t387 = t278*t296 + t338;
    const real t392 = Dhat4*t183;
    const real t393 = r_d1*t392;
    const real t396 = r_d2*t392;
    const real t398 = t392*v;
    const real t408 = t273*t36;
    const real t409 = r_d1*t408;
    const real t412 = Dhat4*t36*t65;
    const real t414 = t408*v;
    const real t418 = t285*t392;
    const real t420 = t285*t408;
    const real t421 = t193*t539 + t211*t416 + t316*t402 + t391*t393 + t395*t396 + t397*t398 + t407*t409 + t411*t412 + t413*t414 + t417*t418 + t419*t420 + t540*t80;
    const real t432 = t193*t541 + t211*t429 + t316*t425 + t317 + t393*t395 + t396*t423 + t398*t417 + t409*t411 + t412*t428 + t414*t419 + t418*t430 + t420*t431 + t542*t80;
    const real t433 = t193*t400 + t211*t543 + t316*t544 + t316*t545 + t391*t398 + t393*t397 + t395*t418 + t396*t417 + t404*t80 + t407*t414 + t409*t413 + t411*t420 + t412*t419;
    const real t434 = Dhat5*nhm_sech2(t366);
    const real t435 = t434*t52;
    const real t437 = t193*t424 + t211*t546 + t316*t547 + t322 + t393*t417 + t395*t398 + t396*t430 + t409*t419 + t411*t414 + t412*t431 + t418*t423 + t420*t428 + t426*t80;
    const real t438 = t316*t548 + t437;
    const real t442 = t316*t441;
    const real t446 = t193*t549 + t211*t415 + t316*t401 + t393*t423 + t396*t439 + t398*t430 + t409*t428 + t412*t443 + t414*t431 + t418*t444 + t420*t445 + t442 + t550*t80;
    const real t448 = t316*t551 + t437;
    const real t449 = t316*t552;
    const real t450 = t193*t399 + t211*t553 + t316*t554 + t316*t555 + t393*t430 + t396*t444 + t398*t423 + t403*t80 + t409*t431 + t412*t445 + t414*t428 + t418*t439 + t420*t443 + t449;
    const real t451 = t275*t296 + t342 + t360;
    const real t453 = t169*t333 + t170*t319 + t171*t323 + t24*t452 + t300 + t335*t384;
    const real t455 = t275*t292 + t556;
    const real t456 = t169*t323 + t170*t321 + t171*t315 + t24*t557 + t24*t558 + t319*t384;
    const real t457 = t283*t296 + t288*t559 + t325;
    const real t458 = t316*t436 + t316*t447 + t432;
    const real t459 = t274 + t295;
    const real t460 = t288*t296 + t288*t560 + t327 + t336 + t361;
    const real t461 = t169*t335 + t170*t323 + t171*t319 + t24*t561 + t24*t562 + t301 + t333*t384;
    const real t462 = r_d1*t301 + t11*t307 + t298*t303 + t300*v + t302*t65;
    const real t463 = r_d1*t346*(r_d1*t421 + r_d2*t432 + t161*t379 + t279 + t285*t438 + t305*t564 + t319*t380 + t359*t387 + t382*t565 + t385*t386 + t387*t435 + t433*v) + r_d2*t346*(r_d1*t432 + r_d2*t446 + t250*t379 + t276 + t285*t450 + t305*t566 + t326 + t333*t380 + t359*t451 + t382*t454 + t386*t453 + t435*t451 + t448*v) + r_d3*t346*(r_d1*t442 + t320*t440 + t324*t567 + t328 + t359*t455 + t435*t455 + t449*v + t568*t81 + t569) + r_d4*t346*(t276 + t298*t434 + t570) + r_d5*t563 + t174*t571*(r_d1*t385 + r_d2*t453 + t11*t292 + t163*t298 + t262*v2 + t285*t461 + t359*t462 + t435*t462 + t456*v) + t285*t346*(r_d1*t438 + r_d2*t450 + t116*t343 + t258*t379 + t285*(t316*t572 + t446) + t289 + t306 + t329*t382 + t335*t380 + t337 + t340 + t359*t460 + t386*t461 + t435*t460 + t458*v + t573) + t346*v*(r_d1*t433 + r_d2*t448 + t112*t343 + t252*t379 + t284 + t285*t458 + t305*t309 + t323*t380 + t355 + t359*t457 + t381*t382 + t386*t456 + t435*t457 + v*(t316*t574 + t421)) + t346*v2*(t161*t332 + t19*t343 + t250*t320 + t252*t334 + t258*t324 + t359*t459 + t435*t459 + t454*t81 + t575) + t346*(t287 + t435 + t576*t364.s + t577)*(p2*t578 + p4*t349 + t351*v2 + t353*v + t356*y2 + t357*x + t365*t579 + t580*v2) + t362*(t367*t367)*t581;

    /* xd: virtual controls x_k^d and their total time derivatives along the closed loop */
    const real z2d = r_d1 + t1*t3;
    const real z2d_dot = t4;
    const real z3d = t22;
    const real z3d_dot = t56;
    const real z4d = t46*t8 + t56 + t57*t59;
    const real z4d_dot = t120;
    const real z9d = t122*t145;
    const real z9d_dot = phi1*(t152*t265*(-Dhat3*NHM_TANH(t158*t160) + phi1*t157 + t138*t584 + t147*t154 + t147*t155 + t147*t156 + t147*t586*v1 + t158*t585 + t264)/(t147*t150*NHM_SQRT(-p1 + t583) + t152*t582) + t157) + t264;
    const real z5d = t271;
    const real z5d_dot = t290;
    const real z6d = t290 + t291*t293 + t47*t8;
    const real z6d_dot = t344;
    const real z10d = t346*t368;
    const real z10d_dot = phi2*(t265*t370*(-Dhat6*NHM_TANH(t160*t377) + phi2*t376 + t362*t378 + t371*t373 + t371*t374 + t371*t375 + t371*t589*v2 + t377*t588 + t463)/(t150*t371*NHM_SQRT(-p2 + t583) + t370*t587) + t376) + t463;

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
