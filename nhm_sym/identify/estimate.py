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

The start: each segment's read states from the readings, its unread ones (bristles, spools)
carried along the log by the model (:func:`carried_starts`), the unknowns at the rig file's
values. From there IPOPT solves twice (:func:`estimate` says why): with the positions'
weights relaxed on the log's first stretch, a few iterations at a loose tolerance, then the
fit itself on the whole log from there. Each segment's sensitivities are evaluated once per
iterate and no more: the start check's evaluation is the first iterate's.

The statistics are those of the linearised problem at the optimum: the Fisher information
of the unknowns (with the initial state as nuisance) from the segments' sensitivities
chained along the log, scaled by the residuals' a posteriori variance factor when the fit
is worse than the noise; standard errors and correlations from its inverse.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import casadi as ca
import numpy as np

from ..errors import NhmError
from ..rig import quantities
from .log import Log
from .model import RigModel
from .oracle import NlpDerivatives, Sensitivities, segment_sensitivities

__all__ = [
    "CARRIED_ROLES",
    "CORRELATION_LIMIT",
    "IDENTIFIED_FRACTION",
    "MAX_ITERATIONS",
    "PRIOR_WIDEN",
    "SEGMENT_SAMPLES",
    "WHITENESS_LAGS",
    "Estimate",
    "IdentifyError",
    "estimate",
    "information",
    "carried_starts",
    "chained_information",
    "finite_starts",
    "initial_states",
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

RELAXED_FRACTION = 0.25
"""The relaxed first solve fits this fraction of the log's segments (its first stretch):
the unknowns it hands on only need to be in the fit's basin, and a stretch of the designed
experiment holds enough of it for that at this fraction of the cost per iteration."""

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

IDENTIFIED_FRACTION = 0.5
"""An unknown is identified if its standard error is at most this fraction of what the rig
file knew of it (its uncertainty's standard deviation, or the model's scale without one):
a log that does not halve the uncertainty has not identified it."""

CORRELATION_LIMIT = 0.95
"""Two unknowns whose estimates correlate above this are not identified apart."""

START_INSIDE = 1e-3
"""A segment's first guess is kept this fraction of its bound's span inside it (a reading at
0 Pa or at the supply, from noise, would start the flow's square root at its kink)."""

BLIND_RATIO = 1e-10
"""A direction of the unknowns whose information is below this fraction of the largest is
one the log holds no information along (double precision leaves about 1e-16 of noise)."""

BLIND_COMPONENT = 1e-6
"""An unknown with a component above this along such a direction is not determined."""

WHITENESS_LAGS = 20
"""Lags of the residuals' autocorrelation the whiteness test looks at."""

WHITENESS_Z = 1.96
"""A lag's autocorrelation is significant beyond ``WHITENESS_Z / sqrt(N)`` (95 %)."""


class IdentifyError(NhmError):
    """Identification could not give an estimate (no convergence, a degenerate log)."""


@dataclass(frozen=True)
class Estimate:
    """What a log says of the unknowns.

    ``theta``, ``std_error``: SI, by ``unknown`` (a standard error of ``inf``: the log holds
    no information on it); ``correlation``: of the estimates; ``identified``: per unknown;
    ``why``: for each unidentified one, the reason in words. ``nrmse``: per channel, the RMS
    of the residual over the RMS of the reading's variation; ``whiteness``: per channel,
    the largest autocorrelation of the residual over lags 1..:data:`WHITENESS_LAGS`, and
    ``whiteness_bound`` the 95 % bound of a white sequence. ``t``, ``readings``,
    ``predicted``: the aligned data and the model's readings (for the figure).
    """

    unknown: tuple[str, ...]
    units: tuple[str, ...]
    theta: np.ndarray
    std_error: np.ndarray
    prior_sigma: np.ndarray
    correlation: np.ndarray
    identified: tuple[bool, ...]
    why: dict[str, str]
    channels: tuple[str, ...]
    nrmse: dict[str, float]
    whiteness: dict[str, float]
    whiteness_bound: float
    variance_factor: float
    t: np.ndarray = field(repr=False)
    readings: np.ndarray = field(repr=False)
    predicted: np.ndarray = field(repr=False)
    iterations: int = 0
    seconds: float = 0.0
    samples: int = 0
    timings: dict[str, float] = field(default_factory=dict)
    """CPU seconds by stage: ``setup`` (the NLP built, the starts), IPOPT's ``nlp_*``
    evaluations (``nlp_jac_g``, ``nlp_hess_l``, ...) and its own ``ipopt`` (the rest of its
    ``t_proc_total``: the linear algebra), and ``statistics`` (information matrix, summary)."""

    def table(self) -> list[dict[str, object]]:
        """One row per unknown: key, unit, estimate, standard error, identified, why."""
        return [
            {"key": k, "unit": u, "estimate": float(v), "std_error": float(s),
             "identified": ok, "why": self.why.get(k, "")}
            for k, u, v, s, ok in zip(self.unknown, self.units, self.theta, self.std_error,
                                      self.identified, strict=True)
        ]  # fmt: skip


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


def initial_states(model: RigModel, t: np.ndarray, U: np.ndarray, Y: np.ndarray,
                    samples: int, n_seg: int) -> np.ndarray:  # fmt: skip
    """A start for every segment's state from the readings: positions and pressures as read
    (offsets the rig file knows removed), velocities by a smoothed difference, the spools at
    their command, bristles and spool rates zero. Scaled."""
    nx = len(model.states)
    X = np.zeros((nx, n_seg))
    idx = np.arange(n_seg) * samples
    dt = t[1] - t[0]
    offsets = model.rig.offsets
    width = 5  # samples each side of the smoothed difference: 1 um noise over 10 ms
    for i, (name, role) in enumerate(zip(model.states, model.roles, strict=True)):
        if name in model.measured:
            y = Y[:, model.measured.index(name)] - offsets.get(name, 0.0)
            X[i] = y[idx]
        elif role == "velocity":
            pos = {"v": "x", "v1": "y1", "v2": "y2"}.get(name)
            if pos in model.measured:
                y = Y[:, model.measured.index(pos)]
                hi = np.minimum(idx + width, len(y) - 1)
                lo = np.maximum(idx - width, 0)
                X[i] = (y[hi] - y[lo]) / ((hi - lo) * dt)
        elif role == "spool":
            k = int(name.removeprefix("xv")) - 1
            X[i] = U[idx, k]
    scaled: np.ndarray = X / model.x_scale[:, None]
    return scaled


CARRIED_ROLES: tuple[str, ...] = ("bristle", "spool", "spool_rate")
"""The states no sensor reads and no difference of readings estimates: a segment starts them
where the model run from the segment before ends (:func:`carried_starts`)."""


def carried_starts(seg: ca.Function, model: RigModel, X0: np.ndarray, U: np.ndarray,
                   Y: np.ndarray, lo: np.ndarray, hi: np.ndarray, q: np.ndarray | None = None,
                   since: int = 1) -> np.ndarray:  # fmt: skip
    """Starts whose unread states (:data:`CARRIED_ROLES`) are the model's own, carried along.

    Read off the sensors, a start knows positions, pressures and (by differences) velocities,
    but not the bristles (their deflection carries the whole friction force: zero is off by
    the Coulomb level) nor the spools (a slow valve lags its command by several samples).
    Both forget their start within a segment or two (the spool its lag's time constant, the
    bristle the piston's friction transient), so one pass along the log, each segment's unread
    states taken from the run of the one before (the read ones kept from the readings), puts
    them near the truth, and the first iterate near the data. A run that leaves the domain
    (a NaN) carries nothing: the start keeps its guess. The model runs at the unknowns ``q``
    (scaled; the rig file's values if None), and segments before ``since`` keep their starts.
    """
    carried = [i for i, r in enumerate(model.roles) if r in CARRIED_ROLES]
    X = X0.copy()
    samples = U.shape[0] // X.shape[1]
    q = np.zeros(len(model.unknown)) if q is None else np.asarray(q, dtype=float)
    for k in range(max(since, 1), X.shape[1]):
        a, b = (k - 1) * samples, k * samples
        end = np.asarray(seg(X[:, k - 1], U[a:b].T, Y[a:b].T, q)[1]).ravel()
        if np.all(np.isfinite(end)):
            X[carried, k] = np.clip(end[carried], lo[carried], hi[carried])
    return X


START_PUSH = 0.5 * START_INSIDE
"""IPOPT's ``bound_push`` and ``bound_frac``: the start is moved off a bound by at most this
fraction of the bound's span (or of its size beyond one), less than :data:`START_INSIDE`,
so IPOPT leaves the estimator's starts where they are."""


START_PASSES = 50
"""Passes of :func:`finite_starts` (each mends the first segment of every run of bad ones)
before the starts are an error: one model evaluation a pass, bounded."""


def finite_starts(F: ca.Function, X0: np.ndarray, U: ca.DM, Y: ca.DM, nq: int,
                   lo: np.ndarray, hi: np.ndarray, t0: np.ndarray, source: str,
                   seen: Callable[[np.ndarray, list[np.ndarray]], None] | None = None,
                   q: np.ndarray | None = None, segment: ca.Function | None = None,
                   ) -> np.ndarray:  # fmt: skip
    """Segment starts the model runs from without leaving its domain, and differentiably.

    A start read off the sensors has no spool rates and noisy low pressures; run from it,
    a segment can take a chamber below zero within its samples (the flow's square root is
    then NaN, and IPOPT stops before its first iteration). Quantized pressure sensors can
    also read a cylinder's two chambers alike, and the bypass orifice's signed square root
    has no derivative at a difference of exactly zero. Such a segment starts instead where
    the previous one ends (the model run from its own start): the state the continuity
    constraints ask for anyway. ``F`` maps ``(X, U, Y, q)`` to outputs whose columns are
    segment by segment (residuals and end states, and with
    :class:`~nhm_sym.identify.oracle.Sensitivities`' function their Jacobians too); a
    segment is bad if any of its entries is not finite. Bounded passes, then an error
    naming the time. The model runs at the unknowns ``q`` (scaled; the rig file's values if
    None). ``seen``, if given, is handed the starts returned and ``F``'s outputs there, so a
    caller can keep that evaluation instead of repeating it. ``segment``, if given, is ``F``
    unmapped (one segment): a pass after the first then runs only the segments it mended
    (the others' starts, hence their outputs, are unchanged).
    """
    X = X0.copy()
    q = np.zeros(nq) if q is None else np.asarray(q, dtype=float)
    n_seg = X.shape[1]
    outs: list[np.ndarray] = []
    mended: list[int] = []
    for _ in range(START_PASSES):
        if segment is None or not outs:
            outs = [np.asarray(v) for v in F(X, U, Y, q)]
        else:
            _rerun(segment, outs, X, np.asarray(U), np.asarray(Y), q, mended)
        Xend = outs[1]
        ok = np.ones(n_seg, dtype=bool)
        for o in outs:
            ok &= np.isfinite(o).reshape(o.shape[0], n_seg, -1).all(axis=(0, 2))
        bad = np.flatnonzero(~ok)
        if bad.size == 0:
            if seen is not None:
                seen(X, outs)
            return X
        # a run of bad segments is mended from its first one on, one a pass
        fixable = [k for k in bad if k > 0 and k - 1 not in bad]
        moved = False
        mended = []
        for k in fixable:
            start = np.clip(Xend[:, k - 1], lo, hi)
            if not np.array_equal(start, X[:, k]):
                moved = True
                mended.append(int(k))
            X[:, k] = start
        if not moved:
            raise IdentifyError(f"{source}: the model run from the readings at t = "
                                f"{t0[bad[0]]:.3f} s leaves its domain (a chamber below "
                                "zero) or has no derivative there, and from the segment "
                                "before too: no start for the estimator; no estimate")  # fmt: skip
    raise IdentifyError(f"{source}: no segment starts the model runs from after "
                        f"{START_PASSES} passes; no estimate")  # fmt: skip


def _rerun(segment: ca.Function, outs: list[np.ndarray], X: np.ndarray, U: np.ndarray,
           Y: np.ndarray, q: np.ndarray, which: list[int]) -> None:  # fmt: skip
    """Overwrite, in the mapped outputs ``outs``, the columns of the segments ``which``
    with ``segment`` run from their starts in ``X``."""
    n_seg, samples = X.shape[1], U.shape[1] // X.shape[1]
    cols = np.concatenate([np.arange(k * samples, (k + 1) * samples) for k in which])
    new = segment.map(len(which))(X[:, which], U[:, cols], Y[:, cols], q)
    for o, v in zip(outs, new, strict=True):
        width = o.shape[1] // n_seg
        at = np.concatenate([np.arange(k * width, (k + 1) * width) for k in which])
        o[:, at] = np.asarray(v)


def _state_bounds(model: RigModel) -> tuple[np.ndarray, np.ndarray]:
    """Scaled bounds of every segment's starting state: pressures in ``[0, ps]``, pistons
    inside their stroke, spools inside theirs (IPOPT keeps its iterates strictly inside, so no
    trial state takes the square root of a negative pressure difference)."""
    p = model.rig.params
    lo = np.full(len(model.states), -np.inf)
    hi = np.full(len(model.states), np.inf)
    for i, (name, role) in enumerate(zip(model.states, model.roles, strict=True)):
        if role == "pressure":
            lo[i], hi[i] = 0.0, p.ps
        elif role == "piston":
            stroke = p.y01 if name == "y1" else p.y02
            lo[i], hi[i] = -stroke, stroke
        elif role == "spool":
            lo[i], hi[i] = -p.xv_max, p.xv_max
    return lo / model.x_scale, hi / model.x_scale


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

    IPOPT's push of the start off its bounds is kept below :data:`START_INSIDE`: a start the
    estimator chose inside them is then IPOPT's first iterate as it is, and the segments'
    sensitivities already evaluated there (the start check's, the relaxed solve's last) are
    read from :class:`~nhm_sym.identify.oracle.Sensitivities`' cache, not evaluated again."""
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
    """Fit ``model``'s unknowns to ``log`` (the module docstring); an :class:`Estimate`.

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
    lo_x, hi_x = _state_bounds(model)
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
    est = _summarise(model, info, factor, qopt, t, Y, predicted, residual,
                     first.iterations + fit.iterations, time.perf_counter() - started)  # fmt: skip
    timings["statistics"] = time.process_time() - cpu_stats
    return replace(est, timings=timings)


def information(model: RigModel, seg: ca.Function, X: np.ndarray, U: np.ndarray,
                Y: np.ndarray, q: np.ndarray, samples: int) -> np.ndarray:  # fmt: skip
    """Fisher information of ``(x0, q)`` (scaled) from the log: the segments' sensitivities
    chained from the first state (``X`` continuous), ``sum S^T S`` over the scaled residuals."""
    nx, nq = len(model.states), len(model.unknown)
    n_seg = X.shape[1]
    xin = seg.mx_in()
    R, x_end = seg(*xin)
    z = ca.vertcat(xin[0], xin[3])
    jac = ca.Function("rig_segment_jac", xin, [ca.jacobian(ca.vec(R), z), ca.jacobian(x_end, z)])
    JR, JX = jac.map(n_seg)(X, ca.DM(U.T), ca.DM(Y.T), q)
    JR, JX = np.asarray(JR), np.asarray(JX)
    nz = nx + nq
    JR = JR.reshape(JR.shape[0], n_seg, nz).transpose(1, 0, 2)
    JX = JX.reshape(nx, n_seg, nz).transpose(1, 0, 2)
    return chained_information(JR, JX, nx, nq)


def chained_information(JR: np.ndarray, JX: np.ndarray, nx: int, nq: int) -> np.ndarray:
    """Fisher information of ``(x0, q)`` from each segment's Jacobians ``JR[j]``, ``JX[j]``
    (of its scaled residuals and end state, against its start and ``q``) chained from the
    first state along continuous segments."""
    info = np.zeros((nx + nq, nx + nq))
    phi = np.zeros((nx, nx + nq))
    phi[:, :nx] = np.eye(nx)
    lift = np.zeros((nq, nx + nq))
    lift[:, nx:] = np.eye(nq)
    for a, b in zip(JR, JX, strict=True):
        S = a[:, :nx] @ phi + a[:, nx:] @ lift
        info += S.T @ S
        phi = b[:, :nx] @ phi + b[:, nx:] @ lift
    return info


def parameter_covariance(info: np.ndarray, nx: int) -> tuple[np.ndarray, np.ndarray]:
    """Covariance of the unknowns (scaled) with the initial state as nuisance, and the
    directions the log holds no information along (columns; empty if none).

    The inverse of the Schur complement ``I_qq - I_qx I_xx^+ I_xq`` on the directions with
    information; an unknown with a part along a direction without any is ``inf``.
    """
    Ixx, Ixq, Iqq = info[:nx, :nx], info[:nx, nx:], info[nx:, nx:]
    schur = Iqq - Ixq.T @ np.linalg.pinv(Ixx, rcond=1e-12, hermitian=True) @ Ixq
    schur = 0.5 * (schur + schur.T)
    vals, vecs = np.linalg.eigh(schur)
    floor = BLIND_RATIO * max(float(vals.max()), 1e-300)
    seen = vals > floor
    cov = (vecs[:, seen] / vals[seen]) @ vecs[:, seen].T
    blind = vecs[:, ~seen]
    along = np.abs(blind).max(axis=1) > BLIND_COMPONENT if blind.size else np.zeros(len(vals), bool)
    cov[along, :] = np.inf
    cov[:, along] = np.inf
    return cov, blind


def _summarise(model: RigModel, info: np.ndarray, factor: float, q: np.ndarray, t: np.ndarray,
               Y: np.ndarray, predicted: np.ndarray, residual: np.ndarray, iterations: int,
               seconds: float) -> Estimate:  # fmt: skip
    nx = len(model.states)
    cov, blind = parameter_covariance(info, nx)
    cov = cov * factor
    se_q = np.sqrt(np.where(np.isfinite(np.diag(cov)), np.diag(cov), np.inf))
    se = se_q * model.theta_scale
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(se_q, se_q)
    corr = np.where(np.isfinite(corr), corr, np.nan)
    np.fill_diagonal(corr, 1.0)
    why: dict[str, str] = {}
    keys = model.unknown
    for i, k in enumerate(keys):
        if not math.isfinite(se[i]):
            along = [
                keys[j]
                for j in range(len(keys))
                if j != i
                and blind.size
                and np.any(
                    (np.abs(blind[i]) > BLIND_COMPONENT) & (np.abs(blind[j]) > BLIND_COMPONENT)
                )
            ]
            why[k] = (f"the log determines only a combination of it with {', '.join(along)}"
                      if along else "the log holds no information on it")  # fmt: skip
        elif se_q[i] > IDENTIFIED_FRACTION:
            why[k] = (f"its standard error {se[i]:.3g} is more than {IDENTIFIED_FRACTION:g} of "
                      f"its prior uncertainty {model.theta_scale[i]:.3g}")  # fmt: skip
        partners = [
            keys[j]
            for j in range(len(keys))
            if j != i and np.isfinite(corr[i, j]) and abs(corr[i, j]) > CORRELATION_LIMIT
        ]
        if partners:
            text = (f"its estimate correlates above {CORRELATION_LIMIT:g} with "
                    f"{', '.join(partners)}: only a combination is determined")  # fmt: skip
            why[k] = f"{why[k]}; {text}" if k in why else text
    nrmse, white = {}, {}
    n = residual.shape[0]
    for c, name in enumerate(model.measured):
        spread = float(np.std(Y[:, c]))
        nrmse[name] = (
            float(np.sqrt(np.mean(residual[:, c] ** 2)) / spread) if spread > 0 else (math.inf)
        )
        white[name] = _max_autocorrelation(residual[:, c])
    units = tuple(_unit(model, k) for k in keys)
    return Estimate(
        unknown=keys, units=units, theta=model.theta(q), std_error=se,
        prior_sigma=model.theta_scale.copy(), correlation=corr,
        identified=tuple(k not in why for k in keys), why=why, channels=model.measured,
        nrmse=nrmse, whiteness=white, whiteness_bound=WHITENESS_Z / math.sqrt(n),
        variance_factor=factor, t=t, readings=Y, predicted=predicted, iterations=iterations,
        seconds=seconds, samples=n,
    )  # fmt: skip


def _max_autocorrelation(e: np.ndarray) -> float:
    e = e - e.mean()
    d = float(e @ e)
    if d == 0:
        return 0.0
    return max(abs(float(e[:-k] @ e[k:]) / d) for k in range(1, WHITENESS_LAGS + 1))


def _unit(model: RigModel, key: str) -> str:
    return quantities()[key].unit
