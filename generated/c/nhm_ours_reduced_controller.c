/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/controller.c.jinja
 *   source     design ours_reduced, law nhm_reduced_ctrl
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
/* nhm_ours_reduced_controller: the stateful controller of design ours_reduced; see the header. */

#include "nhm_ours_reduced_controller.h"

/* The reference filter's transition over dt. The filter (a/(s+a))^N, N = 4, in the
 * coordinates (r - setpoint, r', ..., r^(N-1)) is the companion matrix A of (s + a)^N,
 * whose only eigenvalue -a has a single Jordan block: M = A + a I is nilpotent (M^N = 0),
 * so expm(A dt) = exp(-a dt) sum_{k<N} (M dt)^k / k!, exactly, in N - 1 products. */
static void nhm_ours_reduced_controller_transition(real rate, real dt, real phi[16])
{
    real m[16], term[16], next[16];
    real power = NHM_R(1.0);
    int i, j, k, l;
    for (i = 0; i < 16; ++i) {
        m[i] = NHM_R(0.0);
        term[i] = (i % 5 == 0) ? NHM_R(1.0) : NHM_R(0.0);
        phi[i] = term[i];
    }
    for (i = 0; i < 4; ++i) {
        m[i * 4 + i] = rate;
        if (i + 1 < 4) {
            m[i * 4 + i + 1] = NHM_R(1.0);
        }
    }
    /* last row of A: -C(N, k) a^(N-k), k = N-1 down to 0, so power = a^(N-k) builds up */
    power *= rate;
    m[15] -= NHM_R(4.0) * power;
    power *= rate;
    m[14] -= NHM_R(6.0) * power;
    power *= rate;
    m[13] -= NHM_R(4.0) * power;
    power *= rate;
    m[12] -= NHM_R(1.0) * power;
    for (k = 1; k < 4; ++k) {
        for (i = 0; i < 4; ++i) {
            for (j = 0; j < 4; ++j) {
                real s = NHM_R(0.0);
                for (l = 0; l < 4; ++l) {
                    s += term[i * 4 + l] * m[l * 4 + j];
                }
                next[i * 4 + j] = s * dt / (real)k;
            }
        }
        for (i = 0; i < 16; ++i) {
            term[i] = next[i];
            phi[i] += term[i];
        }
    }
    power = NHM_EXP(-rate * dt);
    for (i = 0; i < 16; ++i) {
        phi[i] *= power;
    }
}

/* The start: reference at rest at y0's output, estimates 0, command 0; checked by the
 * law at that point (p was checked by its hoist), ctl untouched unless the law accepts it. */
static int nhm_ours_reduced_controller_start(nhm_ours_reduced_controller_t *ctl, const real y0[4])
{
    real ref[4], dhat[2], u[1], rate[2], e[3];
    int i, status;
    for (i = 0; i < 4; ++i) {
        ref[i] = NHM_R(0.0);
    }
    ref[0] = y0[0];
    for (i = 0; i < 2; ++i) {
        dhat[i] = NHM_R(0.0);
    }
    status = nhm_reduced_ctrl_eval(&ctl->h, y0, ref, dhat, u, rate, e);
    if (status != NHM_OK) {
        return status;
    }
    for (i = 0; i < 4; ++i) {
        ctl->ref[i] = ref[i];
    }
    for (i = 0; i < 2; ++i) {
        ctl->dhat[i] = dhat[i];
    }
    for (i = 0; i < 1; ++i) {
        ctl->u[i] = NHM_R(0.0);
    }
    return NHM_OK;
}

int nhm_ours_reduced_controller_init(
    nhm_ours_reduced_controller_t *ctl, const real p[31], real dt, real rate, const real y0[4])
{
    nhm_ours_reduced_controller_t next;
    int i, status;
    /* dt - dt == 0 is false for NaN and +-Inf */
    if (!(dt - dt == 0) || !(dt > 0) || !(rate - rate == 0) || !(rate > 0)) {
        return NHM_ERR_PARAM;
    }
    /* the law's own order of checks: non-finite inputs (y0, p) first, then p's rules */
    if (!nhm_all_finite(y0, 4)) {
        return NHM_ERR_NONFINITE_INPUT;
    }
    status = nhm_reduced_ctrl_hoist(&next.h, p);
    if (status != NHM_OK) {
        return status;
    }
    nhm_ours_reduced_controller_transition(rate, dt, next.phi);
    next.lower[0] = -p[NHM_REDUCED_CTRL_P_Fmax1]; /* Fhat1 */
    next.upper[0] = p[NHM_REDUCED_CTRL_P_Fmax1];
    next.lower[1] = -p[NHM_REDUCED_CTRL_P_Dmax1]; /* Dhat1 */
    next.upper[1] = p[NHM_REDUCED_CTRL_P_Dmax1];
    next.dt = dt;
    next.rate = rate;
    next.u_max = p[NHM_REDUCED_CTRL_P_xv_max];
    status = nhm_ours_reduced_controller_start(&next, y0);
    if (status != NHM_OK) {
        return status;
    }
    for (i = 0; i < 16; ++i) {
        if (!(next.phi[i] - next.phi[i] == 0)) {
            return NHM_ERR_NONFINITE_OUTPUT; /* rate * dt so large that a term overflowed */
        }
    }
    *ctl = next;
    return NHM_OK;
}

int nhm_ours_reduced_controller_reset(nhm_ours_reduced_controller_t *ctl, const real y0[4])
{
    return nhm_ours_reduced_controller_start(ctl, y0);
}

static void nhm_ours_reduced_controller_safe(real u[1])
{
    int i;
    for (i = 0; i < 1; ++i) {
        u[i] = NHM_R(0.0);
    }
}

int nhm_ours_reduced_controller_step(
    nhm_ours_reduced_controller_t *ctl, const real y[4], real setpoint, real u[1])
{
    real cmd[1], rate[2], e[3], dhat[2], dev[4], ref[4];
    real check = NHM_R(0.0);
    int i, j, status, saturated = 0;
    if (!(setpoint - setpoint == 0)) {
        nhm_ours_reduced_controller_safe(u);
        return NHM_ERR_NONFINITE_INPUT;
    }
    status = nhm_reduced_ctrl_eval(&ctl->h, y, ctl->ref, ctl->dhat, cmd, rate, e);
    if (status != NHM_OK) {
        nhm_ours_reduced_controller_safe(u);
        return status;
    }
    for (i = 0; i < 1; ++i) {
        saturated |= NHM_FABS(cmd[i]) >= ctl->u_max;
    }
    for (i = 0; i < 2; ++i) {
        real d = saturated ? ctl->dhat[i] : ctl->dhat[i] + ctl->dt * rate[i];
        d = d < ctl->lower[i] ? ctl->lower[i] : d;
        dhat[i] = d > ctl->upper[i] ? ctl->upper[i] : d;
        check += dhat[i];
    }
    for (j = 0; j < 4; ++j) {
        dev[j] = ctl->ref[j];
    }
    dev[0] -= setpoint;
    for (i = 0; i < 4; ++i) {
        real s = NHM_R(0.0);
        for (j = 0; j < 4; ++j) {
            s += ctl->phi[i * 4 + j] * dev[j];
        }
        ref[i] = s;
    }
    ref[0] += setpoint;
    for (i = 0; i < 4; ++i) {
        check += ref[i];
    }
    /* one finiteness test for all: a sum is finite unless a term is NaN or +-Inf, or it
     * overflows (a false alarm that only refuses an update already near overflow) */
    if (!(check - check == 0)) {
        nhm_ours_reduced_controller_safe(u);
        return NHM_ERR_NONFINITE_OUTPUT;
    }
    for (i = 0; i < 2; ++i) {
        ctl->dhat[i] = dhat[i];
    }
    for (i = 0; i < 4; ++i) {
        ctl->ref[i] = ref[i];
    }
    for (i = 0; i < 1; ++i) {
        ctl->u[i] = cmd[i];
        u[i] = cmd[i];
    }
    return NHM_OK;
}

size_t nhm_ours_reduced_controller_size(void)
{
    return sizeof(nhm_ours_reduced_controller_t);
}
