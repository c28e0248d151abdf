/* GENERATED FILE, DO NOT EDIT: change the template or the derivation, then `make generate`.
 *
 *   generator  nhm-sym 0.1.0
 *   template   templates/c/controller.h.jinja
 *   source     design ours_reduced, law nhm_reduced_ctrl
 *   sympy      1.14.0
 *   casadi     3.8.2
 *   jinja2     3.1.6
 *   templates  sha256:5ed4b3638b7f70ce
 *   emitter    nhm_sym/emit/c sha256:0db4c9231702ec99
 *   command    make generate (python -m nhm_sym.cli generate --out generated)
 */
#ifndef NHM_OURS_REDUCED_CONTROLLER_H
#define NHM_OURS_REDUCED_CONTROLLER_H

#include <stddef.h>

#include "nhm_reduced_ctrl.h"

#ifdef __cplusplus
extern "C" {
#endif

/* nhm_ours_reduced_controller: the stateful controller of design ours_reduced, around the law
 * nhm_reduced_ctrl() (its header documents the element layouts named below).
 *
 * Use: allocate one nhm_ours_reduced_controller_t (on the stack or statically: no heap), call
 * nhm_ours_reduced_controller_init() once, then nhm_ours_reduced_controller_step() once per sample, every dt
 * seconds. Every function is reentrant: all state lives in the caller's struct.
 *
 * Arguments, all SI:
 *   p[NHM_REDUCED_CTRL_P_SIZE] the law's parameter vector, layout NHM_REDUCED_CTRL_P_*,
 *                            defaults NHM_REDUCED_CTRL_P_DEFAULT; copied by init
 *   dt                       s, the sample period, finite and > 0
 *   rate                     rad/s, a of the reference filter (a/(s+a))^4, finite and > 0
 *   y[NHM_OURS_REDUCED_CONTROLLER_Y_SIZE] the measurements: for now the law's full state
 *                            vector x, layout NHM_REDUCED_CTRL_X_* (units there: m,
 *                            m/s, Pa; no observer yet, so every state is measured)
 *   y0                       as y: the measurement init and reset start at rest at
 *   setpoint                 m, the target of x[0] (y1), held over the sample
 *   u[NHM_OURS_REDUCED_CONTROLLER_U_SIZE] m, out: the spool commands, layout NHM_REDUCED_CTRL_U_*
 *
 * Reference: the setpoint, held over each sample, drives (a/(s+a))^4; its state is
 * r, r', ..., r^(3) (units m, m/s, ..., m/s^3), advanced by the filter's exact
 * transition over dt (the closed form of expm of its Jordan block, computed by init), so
 * at every sample it equals the analytic response of the continuous filter to the held
 * setpoint, to rounding. A step uses the reference at the current sample, then advances
 * it: a setpoint first given at sample k moves r from sample k + 1 on.
 *
 * Adaptation: dhat(k+1) = clamp(dhat(k) + dt * dhat_dot(k), lower, upper), the law's
 * rate integrated over the sample and the projection applied after the update, so an
 * estimate never leaves its bounds:
 *   Fhat1    [N] in [-Fmax1, Fmax1]
 *   Dhat1    [Pa/s] in [-Dmax1, Dmax1]
 * Anti-windup, conditional integration: on a sample where a spool command is at the
 * stroke limit (|u_i| >= xv_max), the law no longer responds to the estimates, so
 * integrating them would only wind them up: all estimates are held for that sample.
 *
 * Faults: a step whose y is not finite or outside the law's domain, or whose setpoint is
 * not finite, returns the law's status (NHM_ERR_NONFINITE_INPUT, NHM_ERR_DOMAIN), leaves
 * the struct untouched to the bit (estimates, reference and last command as they were:
 * the reference does not advance) and writes the safe command u = 0, spools centred:
 * both ports closed, each cylinder held by its oil columns apart from the bypass and the
 * leakage, rather than driven by a command computed from a bad sample. The next valid
 * sample continues from the untouched state. NHM_ERR_NONFINITE_OUTPUT (an overflow in
 * the law or the update) is handled the same way. */

#define NHM_OURS_REDUCED_CONTROLLER_Y_SIZE 4
#define NHM_OURS_REDUCED_CONTROLLER_U_SIZE 1
#define NHM_OURS_REDUCED_CONTROLLER_REF_SIZE 4
#define NHM_OURS_REDUCED_CONTROLLER_DHAT_SIZE 2
#define NHM_OURS_REDUCED_CONTROLLER_P_SIZE 31
#define NHM_OURS_REDUCED_CONTROLLER_OUTPUT 0 /* y[0] (y1) tracks the setpoint */

/* The controller's state; the caller owns it. Every member is real or, h, a struct of
 * reals (no padding), in this order; read them freely, write them only through the functions below. */
typedef struct {
    real phi[16];       /* the reference filter's transition over dt, row-major 4x4 */
    real lower[2];      /* lower bound of each estimate, layout NHM_REDUCED_CTRL_DHAT_* */
    real upper[2];      /* upper bound of each estimate */
    real dt;            /* s, the sample period */
    real rate;          /* rad/s, a of the reference filter */
    real u_max;         /* m, the stroke limit of the anti-windup rule (+inf: none) */
    real ref[4];        /* r, r', ..., r^(3) at the current sample (m, m/s, ...) */
    real dhat[2];       /* the adaptive estimates, layout NHM_REDUCED_CTRL_DHAT_* */
    real u[1];          /* m, the last command a successful step wrote (0 after init) */
    nhm_reduced_ctrl_hoisted h; /* the validated p (h.p, layout NHM_REDUCED_CTRL_P_*) and the law's
                             * parameter-only subexpressions, from nhm_reduced_ctrl_hoist() */
} nhm_ours_reduced_controller_t;

/* Validate p, dt and rate once, compute the law's parameter-only subexpressions
 * (nhm_reduced_ctrl_hoist), the filter's transition and the estimate bounds,
 * and start at rest: reference r = y0[0] with zero derivatives, estimates 0, command 0.
 * Returns NHM_OK, or writes nothing and returns NHM_ERR_PARAM if dt or rate is not
 * finite and > 0, or the status nhm_reduced_ctrl() gives for (y0, that reference, zero estimates,
 * p): NHM_ERR_NONFINITE_INPUT, NHM_ERR_PARAM (p breaks a rule of the law's header),
 * NHM_ERR_DOMAIN or NHM_ERR_NONFINITE_OUTPUT. */
int nhm_ours_reduced_controller_init(
    nhm_ours_reduced_controller_t *ctl, const real p[31], real dt, real rate, const real y0[4]);

/* Back to rest at y0, keeping p, dt and rate: as init, without revalidating them.
 * On a nonzero status (y0 bad, as for init) the struct is untouched. */
int nhm_ours_reduced_controller_reset(nhm_ours_reduced_controller_t *ctl, const real y0[4]);

/* One sample: the law at (y, the current reference, the estimates), then the estimates'
 * and the reference's update. Returns NHM_OK and writes u, or a nonzero status with the
 * safe command u = 0 and the struct untouched (see Faults above). */
int nhm_ours_reduced_controller_step(
    nhm_ours_reduced_controller_t *ctl, const real y[4], real setpoint, real u[1]);

/* sizeof(nhm_ours_reduced_controller_t), for callers that allocate it through an FFI. */
size_t nhm_ours_reduced_controller_size(void);

#ifdef __cplusplus
}
#endif

#endif /* NHM_OURS_REDUCED_CONTROLLER_H */
