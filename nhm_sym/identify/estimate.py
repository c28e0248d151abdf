"""Grey-box estimation of a rig's unknowns from its log: multiple shooting, IPOPT, Gauss-Newton.

The log's samples are cut into segments of :data:`SEGMENT_SAMPLES`; the state at the start
of each segment is a decision variable, and the model (:mod:`nhm_sym.identify.model`) runs
from it through the segment under the logged commands. The objective is half the sum of
squares of the readings' residuals, each divided by its sensor's standard deviation, plus a
weak prior (the rig file's uncertainty widened :data:`PRIOR_WIDEN` times) that only keeps an
unknown the log says nothing about where the rig file had it; the constraints join each
segment's end to the next one's start. CasADi's ``nlpsol`` with IPOPT solves it, given the
Gauss-Newton Hessian ``J^T J`` of the residuals (the least-squares structure: no second
derivatives of the model, and a Hessian that is positive semidefinite by construction). The
gradient, the constraints' Jacobian and that Hessian all come from one evaluation of the
segments' sensitivities per iterate (:mod:`nhm_sym.identify.oracle`), which the statistics
at the optimum read too.

Multiple shooting is chosen over single shooting because the pistons integrate flow: a
parameter error makes a free run drift without bound over a 10 s log, while a segment only
drifts over its own length, so the fit starts near the data and stays there.

The start (:mod:`nhm_sym.identify.starts`): each segment's read states from the readings,
its unread ones (bristles, spools) carried along the log by the model, the unknowns at the
rig file's values. From there IPOPT solves twice (:func:`estimate` says why): with the positions'
weights relaxed on the log's first stretch, a few iterations at a loose tolerance, then the
fit itself on the whole log from there. Each segment's sensitivities are evaluated once per
iterate and no more: the start check's evaluation is the first iterate's.

The statistics at the optimum (:mod:`nhm_sym.identify.statistics`) read the sensitivities
of the fit's last iterate.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import casadi as ca
import numpy as np

from ..errors import IdentifyError
from .log import Log
from .model import RigModel
from .oracle import NlpDerivatives, Sensitivities, segment_sensitivities
from .starts import (
    START_INSIDE,
    START_PUSH,
    carried_starts,
    finite_starts,
    initial_states,
    state_bounds,
)
from .statistics import Estimate, chained_information, summarise

__all__ = [
    "CONVERGED",
    "MAX_ITERATIONS",
    "PRIOR_WIDEN",
    "SEGMENT_SAMPLES",
    "Estimate",
    "IdentifyError",
    "estimate",
    "relaxed_weight",
    "segment_functions",
]

SEGMENT_SAMPLES = 20
"""Samples per shooting segment: short enough that a segment's drift under a parameter
error stays near the noise, long enough that the NLP stays small (10 000 samples: 500
segments)."""

PRIOR_WIDEN = 10.0
"""The prior is the rig file's uncertainty widened this many times: 1/100 of its
information, so it moves a well-determined estimate by far less than its standard error."""

MAX_ITERATIONS = 100
"""IPOPT iterations of the fit before it gives up with an error (it takes a few tens at
most)."""

RELAXED_FRACTION = 0.125
"""The relaxed first solve fits this fraction of the log's segments (its first stretch):
the unknowns it hands on only need to be in the fit's basin, and a stretch of the designed
experiment holds enough of it for that at this fraction of the cost per iteration (from an
eighth of the example rigs' designed logs the fit took as many iterations as from a
quarter, and converged to the same estimates)."""

RELAXED_ITERATIONS = 6
"""IPOPT iterations of the relaxed first solve at most: it only has to bring the fit into
the basin where IPOPT takes full steps, not to converge; its last iterate is the fit's start
whether it converged or not."""

RELAXED_TOL = 1e-3
"""IPOPT's tolerance of the relaxed first solve: loose for the same reason (the fit, at its
own tolerance, decides the estimate)."""

FIT_TOL = 1e-8
"""IPOPT's tolerance of the fit (its scaled optimality error)."""

SETTLED_SE = 0.01
"""The fit also stops (IPOPT's acceptable level) once an iteration changes the objective by
less than a step of this many standard errors would: a Gauss-Newton step of ``d`` standard
errors lowers the objective by about ``d^2 / 2``, so the estimates have settled far inside
their uncertainty and the iterations that would drive the optimality error down to
:data:`FIT_TOL` move them by less still."""

SETTLED_CONSTRAINT = 1e-6
"""The continuity constraints' largest violation (scaled states) the acceptable stop allows:
a millionth of a state's scale, far below the sensors' noise."""

POSITION_RELAX = 30.0
"""The first solve weighs the position readings as if their noise were this many times the
sensors': from the rig file's values their residuals are hundreds of their noise, and so
relaxed they weigh about as the pressures' do, and the problem is nearly linear there."""


def segment_functions(model: RigModel, samples: int) -> ca.Function:
    """``(x0, U, Y, q) -> (R, x_end)`` over one segment of ``samples``: the scaled residuals
    ``(reading_model - Y) / sigma`` per channel and sample, and the state after the segment."""
    nx, nu, ny = len(model.states), len(model.inputs), len(model.measured)
    nq = len(model.unknown)
    x0 = ca.MX.sym("x0", nx)
    U = ca.MX.sym("U", nu, samples)
    Y = ca.MX.sym("Y", ny, samples)
    q = ca.MX.sym("q", nq)
    acc = model.step.mapaccum("rig_steps", samples)
    Xn = acc(x0, U, q)
    X = ca.horzcat(x0, Xn[:, :-1])
    out = model.output.map(samples)(X, q)
    R = (out - Y) / ca.DM(np.tile(model.sigma[:, None], (1, samples)))
    return ca.Function("rig_segment", [x0, U, Y, q], [R, Xn[:, -1]],
                       ["x0", "U", "Y", "q"], ["R", "x_end"])  # fmt: skip


def _aligned(model: RigModel, log: Log, samples: int) -> tuple[np.ndarray, np.ndarray,
                                                               np.ndarray, int]:  # fmt: skip
    """Commands and readings paired as the rig applied them: row ``j + delay``'s readings are
    the state at sample ``j``, which row ``j``'s command drives; cut to whole segments."""
    d = model.rig.delay_samples
    order = [log.channels.index(m) for m in model.measured]
    U = log.commands[: log.t.size - d]
    Y = log.readings[d:, order]
    t = log.t[: log.t.size - d]
    n_seg = U.shape[0] // samples
    if n_seg < 2:
        raise IdentifyError(f"{log.source}: {U.shape[0]} samples after the delay: identify "
                            f"needs at least {2 * samples} (2 segments of {samples})")  # fmt: skip
    n = n_seg * samples
    return t[:n], U[:n], Y[:n], n_seg


@dataclass
class _Fit:
    """One IPOPT solve of the multiple-shooting problem: its optimum and its statistics."""

    X: np.ndarray
    q: np.ndarray
    status: str
    iterations: int
    timings: dict[str, float]


def _solve(model: RigModel, derivs: NlpDerivatives, start: tuple[np.ndarray, np.ndarray],
           bounds: tuple[np.ndarray, np.ndarray], max_iterations: int,
           tolerance: float = FIT_TOL) -> _Fit:  # fmt: skip
    """IPOPT on the problem of the module docstring, the residuals of each channel weighed
    as ``derivs`` weighs them, from ``start`` (scaled ``X``, ``q``); the objective, the
    constraints and their derivatives all from ``derivs``.

    IPOPT's push of the start off its bounds is kept below
    :data:`~nhm_sym.identify.starts.START_INSIDE`: a start the estimator chose inside them is
    then IPOPT's first iterate as it is, and the segments' sensitivities already evaluated
    there (the start check's, the relaxed solve's last) are read from
    :class:`~nhm_sym.identify.oracle.Sensitivities`' cache, not evaluated again."""
    nx, nq = len(model.states), len(model.unknown)
    n_seg = derivs.n
    # a trial step into a negative pressure evaluates to NaN: IPOPT backtracks from it, and
    # CasADi's warning about it would be noise to the user
    # the objective at the optimum is about half the number of residuals (each at its noise):
    # the relative change that a step of SETTLED_SE standard errors makes there
    settled = SETTLED_SE**2 / max(float(derivs.residuals), 1.0)
    ipopt = {"print_level": 0, "sb": "yes", "max_iter": max_iterations, "tol": tolerance,
             "acceptable_tol": max(1e-5, tolerance), "acceptable_iter": 1,
             "acceptable_obj_change_tol": settled,
             "acceptable_constr_viol_tol": SETTLED_CONSTRAINT, "mu_strategy": "adaptive",
             "bound_push": START_PUSH, "bound_frac": START_PUSH}  # fmt: skip
    # the objective and constraints are callbacks without derivatives of their own: CasADi's
    # Lagrangian gradient (only for multipliers the estimator does not read) is not built
    opts: dict[str, Any] = {"print_time": False, "show_eval_warnings": False, "ipopt": ipopt,
                            "calc_lam_p": False, "no_nlp_grad": True,
                            **derivs.setup(nq)}  # fmt: skip
    nlp = derivs.problem()
    solver = ca.nlpsol("rig_identify", "ipopt", nlp, opts)
    lower_q = np.where(np.isfinite(model.theta_lower),
                       (model.theta_lower - model.theta0) / model.theta_scale, -np.inf)  # fmt: skip
    lo_x, hi_x = bounds
    lbw = np.concatenate([np.tile(lo_x, n_seg), lower_q])
    ubw = np.concatenate([np.tile(hi_x, n_seg), np.full(nq, np.inf)])
    cpu = time.process_time()
    sol = solver(x0=np.concatenate([start[0].T.ravel(), start[1]]), lbx=lbw, ubx=ubw,
                 lbg=0.0, ubg=0.0)  # fmt: skip
    spent = time.process_time() - cpu
    stats = solver.stats()
    timings = {k.removeprefix("t_proc_"): float(v) for k, v in stats.items()
               if k.startswith("t_proc_nlp_") and float(v) > 0}  # fmt: skip
    timings["ipopt"] = max(spent - sum(timings.values()), 0.0)
    wopt = np.asarray(sol["x"]).ravel()
    return _Fit(wopt[: nx * n_seg].reshape(n_seg, nx).T, wopt[nx * n_seg :],
                str(stats["return_status"]), int(stats["iter_count"]), timings)  # fmt: skip


CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
"""IPOPT's statuses of a solve that converged."""


def relaxed_weight(model: RigModel) -> np.ndarray:
    """Per channel, the first solve's weight: the positions' :data:`POSITION_RELAX` times
    less (their noise taken as that many times the sensors'), the pressures' as they are."""
    roles = [model.roles[model.states.index(m)] for m in model.measured]
    return np.array([1.0 if r == "pressure" else 1.0 / POSITION_RELAX for r in roles])


def estimate(model: RigModel, log: Log, samples: int = SEGMENT_SAMPLES,
             max_iterations: int = MAX_ITERATIONS) -> Estimate:  # fmt: skip
    """Fit ``model``'s unknowns to ``log`` (the module docstring); an
    :class:`~nhm_sym.identify.statistics.Estimate`.

    Two solves: first with the positions' weights relaxed (:func:`relaxed_weight`), from the
    rig file's values; then the fit itself from there. From the rig file's values the
    position residuals are hundreds of their sensors' noise (a friction level off by a
    third moves a piston by far more than a micrometre within a segment), and IPOPT's steps
    from there, ruled by the most nonlinear channels, stall; the relaxed problem is close to
    linear there and lands where the fit itself converges in few steps. The relaxed solve
    only has to land there, so it runs on the log's first stretch
    (:data:`RELAXED_FRACTION`) for at most :data:`RELAXED_ITERATIONS` at
    :data:`RELAXED_TOL`; the rest of the log's unread states are then carried on at its
    unknowns. The fit stops at :data:`FIT_TOL`, or once its estimates have settled
    (:data:`SETTLED_SE`).
    """
    started, cpu_started = time.perf_counter(), time.process_time()
    t, U, Y, n_seg = _aligned(model, log, samples)
    nx, nq = len(model.states), len(model.unknown)
    seg = segment_functions(model, samples).expand()
    F = seg.map(n_seg)
    Ud = ca.DM(U.T)
    Yd = ca.DM(Y.T)
    X0 = initial_states(model, t, U, Y, samples, n_seg)
    lo_x, hi_x = state_bounds(model)
    # strictly inside: a flow's square root has no derivative at a pressure difference of 0
    span = np.where(np.isfinite(hi_x - lo_x), hi_x - lo_x, 0.0)
    lo_in, hi_in = lo_x + START_INSIDE * span, hi_x - START_INSIDE * span
    X0 = np.clip(X0, lo_in[:, None], hi_in[:, None])
    X0 = carried_starts(seg, model, X0, U, Y, lo_in, hi_in)
    sens_fn = segment_sensitivities(seg)
    q0 = np.zeros(nq)

    def keeper(sens: Sensitivities, q: np.ndarray) -> Callable[[np.ndarray, list[np.ndarray]],
                                                                None]:  # fmt: skip
        def keep(X: np.ndarray, outs: list[np.ndarray]) -> None:  # the first iterate's
            sens.store(np.concatenate([X.T.ravel(), q]), outs)

        return keep

    # the relaxed solve on the log's first stretch (RELAXED_FRACTION), from the rig file's
    # values; the start check's sensitivities are its first iterate's
    n_sub = min(n_seg, max(2, math.ceil(RELAXED_FRACTION * n_seg)))
    m = n_sub * samples
    U_sub, Y_sub = ca.DM(U[:m].T), ca.DM(Y[:m].T)
    sens_sub = Sensitivities(sens_fn, n_sub, U_sub, Y_sub, nx, seg)
    X_sub = finite_starts(sens_sub.mapped, X0[:, :n_sub], U_sub, Y_sub, nq, lo_in, hi_in,
                          t[:m:samples], log.source, keeper(sens_sub, q0),
                          segment=sens_fn)  # fmt: skip
    timings = {"setup": time.process_time() - cpu_started}
    cpu = time.process_time()
    weight = relaxed_weight(model)
    first = _solve(model, NlpDerivatives(sens_sub, weight, samples, PRIOR_WIDEN),
                   (X_sub, q0), (lo_x, hi_x), min(max_iterations, RELAXED_ITERATIONS),
                   RELAXED_TOL)  # fmt: skip
    timings["relaxed_solve"] = time.process_time() - cpu
    cpu = time.process_time()
    # its last iterate starts the fit unless IPOPT failed there (a NaN, a restoration that
    # failed): the stretch's states as solved, the unknowns', and the rest of the log's
    # unread states carried on by the model at those unknowns
    usable = first.status in (*CONVERGED, "Maximum_Iterations_Exceeded")
    usable = usable and bool(np.all(np.isfinite(first.X)) and np.all(np.isfinite(first.q)))
    q_start = first.q if usable else q0
    X_start = X0.copy()
    if usable:
        X_start[:, :n_sub] = np.clip(first.X, lo_x[:, None], hi_x[:, None])
        X_start = carried_starts(seg, model, X_start, U, Y, lo_in, hi_in, q_start, n_sub)
    sens = Sensitivities(sens_fn, n_seg, Ud, Yd, nx, seg)
    X_start = finite_starts(sens.mapped, X_start, Ud, Yd, nq, lo_in, hi_in, t[::samples],
                            log.source, keeper(sens, q_start), q_start, sens_fn)  # fmt: skip
    start = (X_start, q_start)
    timings["fit_start"] = time.process_time() - cpu
    ones = np.ones(len(model.measured))
    fit = _solve(model, NlpDerivatives(sens, ones, samples, PRIOR_WIDEN), start, (lo_x, hi_x),
                 max_iterations)  # fmt: skip
    timings.update(fit.timings)
    if fit.status not in CONVERGED:
        raise IdentifyError(f"{log.source}: IPOPT did not converge ({fit.status}) after "
                            f"{fit.iterations} iterations; no estimate")  # fmt: skip
    cpu_stats = time.process_time()
    Xopt, qopt = fit.X, fit.q
    JR, JX = sens.at(np.concatenate([Xopt.T.ravel(), qopt]))[4:]
    Ropt = np.asarray(F(Xopt, Ud, Yd, qopt)[0])
    residual = Ropt.T * model.sigma  # SI, one row per sample
    predicted = Y + residual
    info = chained_information(JR, JX, nx, nq)
    dof = max(Ropt.size - nq - nx, 1)
    factor = max(1.0, float(np.sum(Ropt**2)) / dof)
    est = summarise(model, info, factor, qopt, t, Y, predicted, residual,
                    first.iterations + fit.iterations, time.perf_counter() - started)  # fmt: skip
    timings["statistics"] = time.process_time() - cpu_stats
    return replace(est, timings=timings)
