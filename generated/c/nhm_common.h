/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/nhm_common.h.jinja
 *   source     shared by every generated function
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_COMMON_H
#define NHM_COMMON_H

/* Definitions shared by every generated function: the real type, the math macros
 * the expression code calls, the status codes, and small pure helpers.
 * Nothing here holds state: every function is reentrant. */

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* real: double by default; compile every file with -DNHM_REAL_FLOAT for float.
 * The choice must be the same in every translation unit that shares these headers.
 * NHM_R(x) makes a literal of type real, so a float build does no double arithmetic. */
#ifdef NHM_REAL_FLOAT
typedef float real;
#define NHM_R(x) x##f
#define NHM_SQRT sqrtf
#define NHM_EXP expf
#define NHM_LOG logf
#define NHM_TANH tanhf
#define NHM_COSH coshf
#define NHM_SIN sinf
#define NHM_COS cosf
#define NHM_FABS fabsf
#define NHM_POW powf
#define NHM_COPYSIGN copysignf
#define NHM_SECH2_CUT 43.0f
#define NHM_TANH_ONE 9.0f
#else
typedef double real;
#define NHM_R(x) x
#define NHM_SQRT sqrt
#define NHM_EXP exp
#define NHM_LOG log
#define NHM_TANH tanh
#define NHM_COSH cosh
#define NHM_SIN sin
#define NHM_COS cos
#define NHM_FABS fabs
#define NHM_POW pow
#define NHM_COPYSIGN copysign
#define NHM_SECH2_CUT 354.0
#define NHM_TANH_ONE 19.0
#endif

/* Status codes returned by every generated function. On any nonzero code the
 * function has written none of its outputs. */
#define NHM_OK                    0 /* success: every output written */
#define NHM_ERR_NONFINITE_INPUT   1 /* an input or parameter element is NaN or +-Inf */
#define NHM_ERR_DOMAIN            2 /* a state is outside the physical domain: a piston at or past an end stop (|y_i| >= y0i) or a pressure outside [0, ps] */
#define NHM_ERR_NONFINITE_OUTPUT  3 /* an output came out NaN or +-Inf although the inputs were finite, in the domain and the parameters physical: an overflow, e.g. a velocity of 1e300 m/s */
#define NHM_ERR_PARAM             4 /* a parameter is non-physical (a mass, area, length, supply pressure, gain, weight or smoothing width <= 0, a negative damping, friction or leakage coefficient, an area ratio outside (0, 1]); checked before anything is computed */

/* The checks' fast path is taken on almost every call; the slow path only decides which
 * status to return. */
#if defined(__GNUC__) || defined(__clang__)
#define NHM_UNLIKELY(c) __builtin_expect(!!(c), 0)
#else
#define NHM_UNLIKELY(c) (c)
#endif

/* sign(a): -1, 0 or 1, as sympy's sign. */
static inline real nhm_sign(real a)
{
    return (real)((a > 0) - (a < 0));
}

/* max(a, b) and min(a, b) that propagate NaN. C's fmax and fmin return the other
 * argument: a 0/0 inside a saturated law came out as a plausible full spool opening.
 * With these the NaN reaches the output check (NHM_ERR_NONFINITE_OUTPUT). A NaN b fails
 * the comparison, so b is returned: only a needs a test, which the compiler drops for a
 * literal (the printer puts numbers first), leaving one maxsd/minsd. */
static inline real nhm_fmax(real a, real b)
{
    return isnan(a) ? a : (a > b ? a : b);
}

static inline real nhm_fmin(real a, real b)
{
    return isnan(a) ? a : (a < b ? a : b);
}

/* sech(a)^2 = 1 - tanh(a)^2 = 4 e / (1 + e)^2 with e = exp(-2|a|), exactly: a few
 * rounding errors at any a, where 1 - tanh(a)^2 cancels to 0 past |a| ~ 19 (float ~ 9)
 * and 1/cosh(a)^2 overflows cosh past |a| ~ 710 (glibc's slow errno path) and needs two
 * calls. Past NHM_SECH2_CUT (exp(-2 cut) just above the smallest normal real) the true
 * value is below it and 0 is returned without calling exp into its underflow path; NaN
 * stays NaN (the comparisons are false for it). */
static inline real nhm_sech2(real a)
{
    const real m = NHM_FABS(a);
    const real e = NHM_EXP(-2 * (m > NHM_SECH2_CUT ? NHM_SECH2_CUT : m));
    const real s = 4 * e / ((1 + e) * (1 + e));
    return m > NHM_SECH2_CUT ? 0 : s;
}

/* tanh(a) and sech(a)^2 of the same a, for the price of one libm call: the law needs
 * both of each smoothed sign (its value and its derivative), and libm's tanh makes the
 * exp of nhm_sech2 a second call. From e = exp(-2|a|): tanh = sign(a) (1 - e)/(1 + e) and
 * sech^2 = 4 e / (1 + e)^2. Below NHM_TANH_SECH2_SMALL, 1 - e would cancel (e > 1/3), so
 * there tanh comes from libm and sech^2 = 1 - tanh^2, which cannot cancel (tanh^2 < 1/4).
 * Past NHM_TANH_ONE (e below half an ulp of 1) 1 - e and 1 + e round to 1, so the same
 * formulas give tanh = sign(a) and sech^2 = 4 e exactly: that branch skips the two
 * divisions, and (as nhm_sech2) the exp past NHM_SECH2_CUT. NaN fails every comparison,
 * takes the general branch and stays NaN in both. */
#define NHM_TANH_SECH2_SMALL NHM_R(0.55)

typedef struct {
    real t; /* tanh(a) */
    real s; /* sech(a)^2 = 1 - tanh(a)^2 */
} nhm_tanh_sech2_pair;

static inline nhm_tanh_sech2_pair nhm_tanh_sech2(real a)
{
    nhm_tanh_sech2_pair r;
    const real m = NHM_FABS(a);
    if (m < NHM_TANH_SECH2_SMALL) {
        r.t = NHM_TANH(a);
        r.s = 1 - r.t * r.t;
    } else if (m > NHM_TANH_ONE) {
        r.t = NHM_COPYSIGN(1, a);
        r.s = m > NHM_SECH2_CUT ? 0 : 4 * NHM_EXP(-2 * m);
    } else {
        const real e = NHM_EXP(-2 * m);
        const real q = 1 + e;
        r.t = NHM_COPYSIGN((1 - e) / q, a);
        r.s = 4 * e / (q * q);
    }
    return r;
}

/* min(a, b) and max(a, b) as one minsd/maxsd, for the checks' fast path only: they drop a
 * NaN (return b), which is harmless there because the same path tests every input for NaN
 * and Inf. */
static inline real nhm_min2(real a, real b)
{
    return a < b ? a : b;
}

static inline real nhm_max2(real a, real b)
{
    return a > b ? a : b;
}

/* Signed square root sign(d)*sqrt(|d|): orifice flow in either direction. */
static inline real nhm_ssqrt(real d)
{
    return d < 0 ? -NHM_SQRT(-d) : NHM_SQRT(d);
}

/* 1 if all n entries of v are finite, else 0. */
static inline int nhm_all_finite(const real *v, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

#ifdef __cplusplus
}
#endif

#endif /* NHM_COMMON_H */
