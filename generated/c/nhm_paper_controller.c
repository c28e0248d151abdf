/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/controller.c.jinja
 *   source     design paper, law nhm_paper_ctrl
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_paper_controller: the stateful controller of design paper; see the header. */

#include "nhm_paper_controller.h"

/* The reference filter's transition over dt. The filter (a/(s+a))^N, N = 6, in the
 * coordinates (r - setpoint, r', ..., r^(N-1)) is the companion matrix A of (s + a)^N,
 * whose only eigenvalue -a has a single Jordan block: M = A + a I is nilpotent (M^N = 0),
 * so expm(A dt) = exp(-a dt) sum_{k<N} (M dt)^k / k!, exactly, in N - 1 products. */
static void nhm_paper_controller_transition(real rate, real dt, real phi[36])
{
    real m[36], term[36], next[36];
    real power = NHM_R(1.0);
    int i, j, k, l;
    for (i = 0; i < 36; ++i) {
        m[i] = NHM_R(0.0);
        term[i] = (i % 7 == 0) ? NHM_R(1.0) : NHM_R(0.0);
        phi[i] = term[i];
    }
    for (i = 0; i < 6; ++i) {
        m[i * 6 + i] = rate;
        if (i + 1 < 6) {
            m[i * 6 + i + 1] = NHM_R(1.0);
        }
    }
    /* last row of A: -C(N, k) a^(N-k), k = N-1 down to 0, so power = a^(N-k) builds up */
    power *= rate;
    m[35] -= NHM_R(6.0) * power;
    power *= rate;
    m[34] -= NHM_R(15.0) * power;
    power *= rate;
    m[33] -= NHM_R(20.0) * power;
    power *= rate;
    m[32] -= NHM_R(15.0) * power;
    power *= rate;
    m[31] -= NHM_R(6.0) * power;
    power *= rate;
    m[30] -= NHM_R(1.0) * power;
    for (k = 1; k < 6; ++k) {
        for (i = 0; i < 6; ++i) {
            for (j = 0; j < 6; ++j) {
                real s = NHM_R(0.0);
                for (l = 0; l < 6; ++l) {
                    s += term[i * 6 + l] * m[l * 6 + j];
                }
                next[i * 6 + j] = s * dt / (real)k;
            }
        }
        for (i = 0; i < 36; ++i) {
            term[i] = next[i];
            phi[i] += term[i];
        }
    }
    power = NHM_EXP(-rate * dt);
    for (i = 0; i < 36; ++i) {
        phi[i] *= power;
    }
}

/* The start: reference at rest at y0's output, estimates 0, command 0; checked by the
 * law at that point (p was checked by its hoist), ctl untouched unless the law accepts it. */
static int nhm_paper_controller_start(nhm_paper_controller_t *ctl, const real y0[10])
{
    real ref[6], dhat[6], u[2], rate[6], e[8];
    int i, status;
    for (i = 0; i < 6; ++i) {
        ref[i] = NHM_R(0.0);
    }
    ref[0] = y0[0];
    for (i = 0; i < 6; ++i) {
        dhat[i] = NHM_R(0.0);
    }
    status = nhm_paper_ctrl_eval(&ctl->h, y0, ref, dhat, u, rate, e);
    if (status != NHM_OK) {
        return status;
    }
    for (i = 0; i < 6; ++i) {
        ctl->ref[i] = ref[i];
    }
    for (i = 0; i < 6; ++i) {
        ctl->dhat[i] = dhat[i];
    }
    for (i = 0; i < 2; ++i) {
        ctl->u[i] = NHM_R(0.0);
    }
    return NHM_OK;
}

int nhm_paper_controller_init(
    nhm_paper_controller_t *ctl, const real p[46], real dt, real rate, const real y0[10])
{
    nhm_paper_controller_t next;
    int i, status;
    /* dt - dt == 0 is false for NaN and +-Inf */
    if (!(dt - dt == 0) || !(dt > 0) || !(rate - rate == 0) || !(rate > 0)) {
        return NHM_ERR_PARAM;
    }
    /* the law's own order of checks: non-finite inputs (y0, p) first, then p's rules */
    if (!nhm_all_finite(y0, 10)) {
        return NHM_ERR_NONFINITE_INPUT;
    }
    status = nhm_paper_ctrl_hoist(&next.h, p);
    if (status != NHM_OK) {
        return status;
    }
    nhm_paper_controller_transition(rate, dt, next.phi);
    next.lower[0] = NHM_R(0.0); /* Dhat1 */
    next.upper[0] = INFINITY;
    next.lower[1] = NHM_R(0.0); /* Dhat2 */
    next.upper[1] = INFINITY;
    next.lower[2] = NHM_R(0.0); /* Dhat3 */
    next.upper[2] = INFINITY;
    next.lower[3] = NHM_R(0.0); /* Dhat4 */
    next.upper[3] = INFINITY;
    next.lower[4] = NHM_R(0.0); /* Dhat5 */
    next.upper[4] = INFINITY;
    next.lower[5] = NHM_R(0.0); /* Dhat6 */
    next.upper[5] = INFINITY;
    next.dt = dt;
    next.rate = rate;
    next.u_max = INFINITY;
    status = nhm_paper_controller_start(&next, y0);
    if (status != NHM_OK) {
        return status;
    }
    for (i = 0; i < 36; ++i) {
        if (!(next.phi[i] - next.phi[i] == 0)) {
            return NHM_ERR_NONFINITE_OUTPUT; /* rate * dt so large that a term overflowed */
        }
    }
    *ctl = next;
    return NHM_OK;
}

int nhm_paper_controller_reset(nhm_paper_controller_t *ctl, const real y0[10])
{
    return nhm_paper_controller_start(ctl, y0);
}

static void nhm_paper_controller_safe(real u[2])
{
    int i;
    for (i = 0; i < 2; ++i) {
        u[i] = NHM_R(0.0);
    }
}

int nhm_paper_controller_step(
    nhm_paper_controller_t *ctl, const real y[10], real setpoint, real u[2])
{
    real cmd[2], rate[6], e[8], dhat[6], dev[6], ref[6];
    real check = NHM_R(0.0);
    int i, j, status, saturated = 0;
    if (!(setpoint - setpoint == 0)) {
        nhm_paper_controller_safe(u);
        return NHM_ERR_NONFINITE_INPUT;
    }
    status = nhm_paper_ctrl_eval(&ctl->h, y, ctl->ref, ctl->dhat, cmd, rate, e);
    if (status != NHM_OK) {
        nhm_paper_controller_safe(u);
        return status;
    }
    for (i = 0; i < 2; ++i) {
        saturated |= NHM_FABS(cmd[i]) >= ctl->u_max;
    }
    for (i = 0; i < 6; ++i) {
        real d = saturated ? ctl->dhat[i] : ctl->dhat[i] + ctl->dt * rate[i];
        d = d < ctl->lower[i] ? ctl->lower[i] : d;
        dhat[i] = d > ctl->upper[i] ? ctl->upper[i] : d;
        check += dhat[i];
    }
    for (j = 0; j < 6; ++j) {
        dev[j] = ctl->ref[j];
    }
    dev[0] -= setpoint;
    for (i = 0; i < 6; ++i) {
        real s = NHM_R(0.0);
        for (j = 0; j < 6; ++j) {
            s += ctl->phi[i * 6 + j] * dev[j];
        }
        ref[i] = s;
    }
    ref[0] += setpoint;
    for (i = 0; i < 6; ++i) {
        check += ref[i];
    }
    /* one finiteness test for all: a sum is finite unless a term is NaN or +-Inf, or it
     * overflows (a false alarm that only refuses an update already near overflow) */
    if (!(check - check == 0)) {
        nhm_paper_controller_safe(u);
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    for (i = 0; i < 6; ++i) {
        ctl->dhat[i] = dhat[i];
    }
    for (i = 0; i < 6; ++i) {
        ctl->ref[i] = ref[i];
    }
    for (i = 0; i < 2; ++i) {
        ctl->u[i] = cmd[i];
        u[i] = cmd[i];
    }
    return NHM_OK;
}

size_t nhm_paper_controller_size(void)
{
    return sizeof(nhm_paper_controller_t);
}
