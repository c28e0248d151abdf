"""CasADi's CVODES over the closed loop, in chunks of output samples, events between them."""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from ..events import Event, crossing
from ..result import Run, SolverStats
from ..scenario import Scenario, progress_bar
from ..stall import StallWatch
from .assembly import Loop

__all__ = [
    "CVODES_BISECTIONS",
    "CVODES_CHUNK",
    "CVODES_MAX_STEPS",
    "CVODES_PROBE_STEPS",
    "Cvodes",
    "integrate_cvodes",
]

CVODES_CHUNK = 50
"""Output samples per CVODES call; events are checked between calls on the samples."""

CVODES_MAX_STEPS = 20000
"""CVODES steps per call (one chunk of 50 ms): the paper's case needs at most a few hundred
(about 800 RHS evaluations in its longest run); the cap only bounds a call that is stuck."""

CVODES_PROBE_STEPS = 200
"""Steps allowed per bisection probe: a probe past a bound fails fast instead of creeping."""

CVODES_BISECTIONS = 30
"""Halvings of an interval CVODES failed in: 1 ms / 2^30 = 1 ps, as close to the failure
point as it gets, so an event just before a bound is found."""


class Cvodes:
    """CVODES on the state scaled by ``atol``, in a time scaled to the interval.

    CasADi's CVODES takes one scalar ``abstol``: integrating ``X / atol`` with
    ``abstol = 1`` gives each state its own absolute tolerance. Time is
    ``t = t0 + h tau``, ``tau in [0, 1]``, with ``t0`` and ``h`` parameters, so two
    integrators serve every interval: one over a chunk of ``CVODES_CHUNK`` samples
    and one over a single interval.
    """

    def __init__(self, loop: Loop, fixed: list[np.ndarray], scale: np.ndarray, rtol: float) -> None:
        nX = len(scale)
        xs, tau = ca.MX.sym("xs", nX), ca.MX.sym("tau")
        t0, h = ca.MX.sym("t0"), ca.MX.sym("h")
        par = ca.MX.sym("par", sum(a.size for a in fixed))
        split, k = [], 0
        for a in fixed:
            split.append(par[k : k + a.size])
            k += a.size
        ode = h * loop.rhs(t0 + h * tau, xs * scale, *split) / scale
        dae = {"x": xs, "t": tau, "p": ca.vertcat(t0, h, par), "ode": ode}
        # Warnings off: a NaN at a trial point past a bound is a recoverable failure
        # (CVODES shortens the step); how a run ends is reported in stop_reason.
        opts = {"abstol": 1.0, "reltol": rtol, "max_num_steps": CVODES_MAX_STEPS,
                "show_eval_warnings": False, "disable_internal_warnings": True}  # fmt: skip
        chunk = [(i + 1) / CVODES_CHUNK for i in range(CVODES_CHUNK)]
        self._chunk = ca.integrator("nhm_cvodes_chunk", "cvodes", dae, 0.0, chunk, opts)
        self._one = ca.integrator("nhm_cvodes_one", "cvodes", dae, 0.0, [1.0], opts)
        probe = {**opts, "max_num_steps": CVODES_PROBE_STEPS}
        self._probe = ca.integrator("nhm_cvodes_probe", "cvodes", dae, 0.0, [1.0], probe)
        self._p = np.concatenate(fixed)
        self._scale = scale
        self.counts = np.zeros(3, dtype=int)  # RHS, Jacobian, linear-solver setups

    def _call(self, F: ca.Function, x: np.ndarray, t0: float, h: float) -> np.ndarray:
        try:
            res = F(x0=x / self._scale, p=np.concatenate([[t0, h], self._p]))
        finally:
            st = F.stats()
            self.counts += [int(st.get("nfevals", 0)), int(st.get("n_call_jacF", 0)),
                            int(st.get("nlinsetups", 0))]  # fmt: skip
        xf: np.ndarray = np.array(res["xf"]).T * self._scale
        return xf

    def run(
        self, x: np.ndarray, times: np.ndarray
    ) -> tuple[list[tuple[float, np.ndarray]], str | None]:
        """``(t, x)`` at ``times[1:]`` from ``x`` at ``times[0]``; on failure, up to it.

        After a failure the failed interval is bisected ``CVODES_BISECTIONS`` times, so
        the samples come as close to where CVODES stopped as it can integrate (an event
        just before a bound is then found between them).
        """
        t0, n = float(times[0]), len(times) - 1
        uniform = np.allclose(np.diff(times), (times[-1] - t0) / n, rtol=1e-9, atol=0.0)
        if n == CVODES_CHUNK and uniform:
            try:
                block = self._call(self._chunk, x, t0, float(times[-1] - t0))
                return [(float(t), xb) for t, xb in zip(times[1:], block, strict=True)], None
            except RuntimeError:
                pass  # redo sample by sample, below
        out: list[tuple[float, np.ndarray]] = []
        for a, b in zip(times[:-1], times[1:], strict=True):
            try:
                x = self._call(self._one, x, float(a), float(b - a))[0]
            except RuntimeError as err:
                out += self._approach(x, float(a), float(b))
                return out, str(err).strip().splitlines()[-1]
            out.append((float(b), x))
        return out, None

    def _approach(self, x: np.ndarray, lo: float, hi: float) -> list[tuple[float, np.ndarray]]:
        out = []
        for _ in range(CVODES_BISECTIONS):
            mid = 0.5 * (lo + hi)
            try:
                x = self._call(self._probe, x, lo, mid - lo)[0]
            except RuntimeError:
                hi = mid
                continue
            out.append((mid, x))
            lo = mid
        return out


def integrate_cvodes(
    loop: Loop, fixed: list[np.ndarray], x0: np.ndarray, grid: np.ndarray,
    events: list[Event], atol: np.ndarray, scenario: Scenario,
) -> Run:  # fmt: skip
    """CVODES, ``CVODES_CHUNK`` output samples per call; events checked on the samples.

    Event times are located by linear interpolation between the two samples that
    bracket the crossing (to within ``output_step``; ``solve_ivp`` does better).
    """
    start = time.perf_counter()
    cv = Cvodes(loop, fixed, atol, scenario.rtol)
    bar = progress_bar(scenario.t_end, scenario.progress)
    ts, Xs = [0.0], [x0.copy()]
    reason: str | None = None
    stop: float | None = None
    failed = False
    watch = StallWatch(scenario.t_end)
    i = 0
    try:
        while i < len(grid) - 1 and reason is None:
            n = min(CVODES_CHUNK, len(grid) - 1 - i)
            samples, failure = cv.run(Xs[-1], grid[i : i + n + 1])
            for tb, xb in samples:
                hit = crossing(events, ts[-1], Xs[-1], tb, xb)
                if hit is not None:
                    te, xe, what, failed = hit
                    ts.append(te)
                    Xs.append(xe)
                    stop, reason = te, f"{what} at t = {te:.4f} s"
                    break
                ts.append(tb)
                Xs.append(xb)
            if reason is None and failure is not None:
                stop = ts[-1]
                reason = f"cvodes failed after t = {stop:.6f} s: {failure}"
                failed = True
            if reason is None:
                stalled = watch.check(ts[-1])
                if stalled is not None:
                    stop, reason, failed = ts[-1], stalled, True
            bar.update(ts[-1] - bar.n)
            i += n
    finally:
        bar.close()
    wall = time.perf_counter() - start
    c = cv.counts
    stats = SolverStats(int(c[0]), int(c[1]), int(c[2]), wall)
    return Run(np.array(ts), np.array(Xs), reason, stop, stats, failed)
