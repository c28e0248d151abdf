"""Stepping a ``solve_ivp`` solver (LSODA, Radau, BDF) by hand, with terminal events.

This is ``solve_ivp``'s own loop, written out so that a run keeps its samples when a
step raises and stops on a non-finite state or on a step that collapses.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import scipy.integrate
import scipy.optimize

from ..events import Event
from ..result import Run, SolverStats
from ..scenario import Scenario, progress_bar
from ..stall import StallWatch
from .assembly import Evaluator, Loop
from .stickslip import StickSlip, bisect_right

__all__ = [
    "MAX_BAD_EVALUATIONS",
    "REJECT_RATE",
    "SOLVERS",
    "STALL_STEP",
    "Rhs",
    "integrate_scipy",
]

REJECT_RATE = 1e100
"""Stands in for a NaN or infinite right-hand side at a solver's trial point (a pressure
stepped below zero takes sqrt of a negative number): LSODA accepts a step whose error
estimate is NaN, while this finite, enormous rate makes every solver reject the step and
shorten it. Small enough that a step times it cannot overflow."""

STALL_STEP = 1e-12
"""s. An accepted step this short after a non-finite right-hand side means the solver is
shrinking its step towards a rate it cannot integrate (an estimate's rate of -inf while
the states stay finite): the run stops there instead of creeping on forever. The
fastest mode of the plant is ~1e-4 s; no healthy step comes near this."""

MAX_BAD_EVALUATIONS = 500
"""Non-finite right-hand sides in a row, with no step accepted, before a run is given up:
a solver rejecting its way towards a rate it cannot integrate (Radau can loop inside one
step) stops with the cause instead of hanging. A healthy rejection sequence needs tens."""


SOLVERS: dict[str, type[scipy.integrate.OdeSolver]] = {
    "LSODA": scipy.integrate.LSODA,
    "Radau": scipy.integrate.Radau,
    "BDF": scipy.integrate.BDF,
}


class Rhs:
    """The right-hand side as the scipy solvers call it, counting and guarding.

    A non-finite rate at a trial point (past a bound) is replaced by
    :data:`REJECT_RATE` so that the step is rejected; the first occurrence is kept
    for the stop message. A non-finite Jacobian entry (``d sqrt(p)/dp`` at ``p = 0``)
    becomes 0: an inexact Jacobian only slows Newton down.
    """

    def __init__(self, loop: Loop, fixed: list[np.ndarray]) -> None:
        self.f = Evaluator(loop.rhs, fixed)
        self.jf = Evaluator(loop.jac, fixed)
        self.names = loop.names
        self.bad: tuple[float, list[str]] | None = None
        self.bad_in_a_row = 0

    def __call__(self, t: float, y: np.ndarray) -> np.ndarray:
        out = self.f(t, y)
        finite = np.isfinite(out)
        if not np.all(finite):
            self.bad_in_a_row += 1
            if self.bad_in_a_row > MAX_BAD_EVALUATIONS:
                raise ArithmeticError(
                    f"{MAX_BAD_EVALUATIONS} non-finite right-hand sides in a row near t = {t:.4f} s"
                )
            if self.bad is None:
                self.bad = (
                    t,
                    [f"d{n}" for n, ok in zip(self.names, finite, strict=True) if not ok],
                )
            out[~finite] = REJECT_RATE
        return out

    def jac(self, t: float, y: np.ndarray) -> np.ndarray:
        n = len(y)
        J = self.jf(t, y).reshape((n, n), order="F")
        J[~np.isfinite(J)] = 0.0
        return J


def _locate(ev: Event, sol: Any, t_old: float, t_new: float) -> float:
    """Where ``ev.g`` crosses zero on the step's dense output (brentq, as ``solve_ivp``)."""
    ga, gb = ev.g(sol(t_old)), ev.g(sol(t_new))
    if not (ga > 0 and gb <= 0 and math.isfinite(gb)):
        return t_new  # the interpolant disagrees with the step's end points: take the end
    return float(scipy.optimize.brentq(lambda tt: ev.g(sol(tt)), t_old, t_new, xtol=1e-14))


def integrate_scipy(
    loop: Loop, fixed: list[np.ndarray], x0: np.ndarray, grid: np.ndarray,
    events: list[Event], atol: np.ndarray, scenario: Scenario,
    velocities: Sequence[int] = (),
) -> Run:  # fmt: skip
    """Step a ``solve_ivp`` solver (LSODA, Radau, BDF) by hand, sampling its dense output.

    This is ``solve_ivp``'s own loop with terminal events, written out so that a run
    keeps its samples when a step raises (an overflow in an LU factorization) and
    stops on a non-finite state, which ``solve_ivp`` can do neither of. ``velocities``
    (indices of velocity states) are checked for Coulomb friction, whose stick-slip is
    integrated as a sliding mode (:mod:`.stickslip`): the solver restarts at each switch.
    A run that stops keeping pace with wall time is stopped (:mod:`.stall`).
    """
    start = time.perf_counter()
    s = _Stepper(loop, fixed, grid, events, scenario, velocities, x0)
    bar = progress_bar(scenario.t_end, scenario.progress)
    try:
        while s.reason is None and s.last[0] < scenario.t_end:
            s.segment(atol, bar)
    finally:
        bar.close()
    if s.reason is not None and s.stop is None:  # a failure: keep the last accepted state
        s.stop = s.last[0]
        if s.last[0] > s.ts[-1]:
            s.ts.append(s.last[0])
            s.Xs.append(s.last[1])
    stats = SolverStats(s.calls[0], s.calls[1], s.calls[2], time.perf_counter() - start,
                        switches=s.switches)  # fmt: skip
    return Run(np.array(s.ts), np.array(s.Xs), s.reason, s.stop, stats, s.failed)


def _along(guard: Callable[[float, np.ndarray], float], sol: Any) -> Callable[[float], float]:
    """A guard along a step's dense output, as a function of time."""
    return lambda tt: guard(tt, sol(tt))


class _Stepper:
    """The state of one run across solver restarts: samples, the last state, the outcome."""

    def __init__(
        self, loop: Loop, fixed: list[np.ndarray], grid: np.ndarray, events: list[Event],
        scenario: Scenario, velocities: Sequence[int], x0: np.ndarray,
    ) -> None:  # fmt: skip
        self.loop, self.fixed, self.grid, self.events = loop, fixed, grid, events
        self.scenario = scenario
        self.stick = StickSlip(loop.rhs, fixed[0], fixed[1], fixed[2], velocities,
                               loop.names, 0.0, x0)  # fmt: skip
        self.ts: list[float] = [0.0]
        self.Xs: list[np.ndarray] = [x0.copy()]
        self.last = (0.0, self.stick.start(0.0, x0))
        self.k = 1  # next output sample
        self.reason: str | None = None
        self.stop: float | None = None
        self.failed = False
        self.calls = [0, 0, 0]
        self.switches = 0
        self.watch = StallWatch(scenario.t_end)

    def _fail(self, reason: str, at: float | None = None) -> None:
        self.reason, self.stop, self.failed = reason, at, True

    def segment(self, atol: np.ndarray, bar: Any) -> None:
        """Integrate from the last state until the end, a stop, or a stick-slip switch."""
        sc = self.scenario
        t0, y0 = self.last
        rhs = Rhs(self.loop, [self.fixed[0], self.fixed[1], self.stick.mask()])
        solver = SOLVERS[sc.method](rhs, t0, y0, sc.t_end, rtol=sc.rtol, atol=atol,
                                    jac=rhs.jac if sc.jacobian else None)  # fmt: skip
        guards = self.stick.guards()
        g = [ev.g(y0) for ev in self.events]
        try:
            while self.reason is None and solver.status == "running":
                switched = self._step(solver, rhs, guards, g)
                bar.update(self.last[0] - bar.n)
                if switched:
                    return
        finally:
            self.calls[0] += rhs.f.calls + self.stick.probe.calls
            self.stick.probe.calls = 0
            self.calls[1] += rhs.jf.calls
            self.calls[2] += int(getattr(solver, "nlu", 0))

    def _step(self, solver: Any, rhs: Rhs, guards: list[tuple[int, Any]], g: list[float]) -> bool:
        """One accepted step: samples, stop events, switches; True if the mode switched."""
        method = self.scenario.method
        # overflow past a bound is handled by the checks below, not worth a warning; the
        # solver's own warnings (LSODA's "repeated convergence failures") join the reason
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                    message = solver.step()
            except (ValueError, ArithmeticError, np.linalg.LinAlgError) as err:
                message, failed = str(err), True
            else:
                failed = solver.status == "failed"
        if failed:
            said = "; ".join(dict.fromkeys(str(w.message).strip() for w in caught))
            why = f"{message} ({said})" if said else str(message)
            self._fail(_failure(method, self.last[0], why, rhs))
            return False
        t_old, t_new, y = float(solver.t_old), float(solver.t), solver.y
        if not np.all(np.isfinite(y)):
            self._fail(f"{self.events[-1].describe(y)} at t = {t_new:.4f} s", t_new)
            if self.last[0] > self.ts[-1]:  # the data end at the last finite state
                self.ts.append(self.last[0])
                self.Xs.append(self.last[1])
            return False
        rhs.bad_in_a_row = 0
        if rhs.bad is not None and t_new - t_old < STALL_STEP:
            self._fail(_failure(method, t_new, "the step collapsed below 1e-12 s", rhs), t_new)
            return False
        sol = solver.dense_output()
        g_new = [ev.g(y) for ev in self.events]
        hits = [(_locate(ev, sol, t_old, t_new), i) for i, ev in enumerate(self.events)
                if g[i] > 0 and not g_new[i] > 0]  # fmt: skip
        flips = self._flips(guards, sol, t_old, t_new)
        t_cut = min([h[0] for h in hits + flips], default=t_new)
        self._sample(sol, t_cut)
        g[:] = g_new
        if hits and min(hits)[0] <= t_cut:
            te, i = min(hits)
            ye = sol(te)
            if te > self.ts[-1]:
                self.ts.append(te)
                self.Xs.append(ye)
            self.reason, self.stop = f"{self.events[i].describe(ye)} at t = {te:.4f} s", te
            self.failed = self.events[i].failure
            return False
        if flips:
            te, i = min(flips)
            self.last = (te, self.stick.switch(te, sol(te), i))
            self.switches += 1
        else:
            self.last = (t_new, y.copy())
        stalled = self.watch.check(self.last[0])
        if stalled is not None:
            modes = self.stick.describe()
            self._fail(f"{stalled}" + (f"; {modes}, {self.switches} switches" if modes else ""))
        return bool(flips)

    def _flips(
        self, guards: list[tuple[int, Any]], sol: Any, t_old: float, t_new: float
    ) -> list[tuple[float, int]]:
        """Each guard's first crossing in the step, as ``(time, index)``.

        A guard is looked at on every output sample inside the step and at its end, not
        at its end only: a stuck piston's states barely move, the solver's steps grow
        long, and a force that exceeds the friction and falls back within one step would
        be missed. A switch shorter than a sample interval can still be missed.
        """
        inside = self.grid[(self.grid > t_old) & (self.grid < t_new)]
        times = [*inside.tolist(), t_new]
        out = []
        for i, gf in guards:
            a = t_old
            for b in times:
                if not gf(b, sol(b)) > 0:
                    out.append((bisect_right(_along(gf, sol), a, b), i))
                    break
                a = b
        return out

    def _sample(self, sol: Any, t_cut: float) -> None:
        j = self.k
        while j < len(self.grid) and self.grid[j] <= t_cut:
            j += 1
        if j > self.k:
            self.ts.extend(float(v) for v in self.grid[self.k : j])
            self.Xs.extend(np.atleast_2d(sol(self.grid[self.k : j]).T))
            self.k = j


def _failure(method: str, t: float, message: str, rhs: Rhs) -> str:
    """Why a solver stopped: non-finite rates if it met any, else its own message."""
    if rhs.bad is not None:
        tb, names = rhs.bad
        return (
            f"non-finite value in {', '.join(names)} (the right-hand side, first at a trial "
            f"point t = {tb:.4f} s); {method} stopped at t = {t:.4f} s: {message}"
        )
    return f"{method} failed at t = {t:.4f} s: {message}"
