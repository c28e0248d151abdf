"""The sampled loop linearised at an operating point: its poles and each loop's margins.

A point is the map's state and the reference there (:class:`~.jacobian.Point`): the hold
point (:func:`hold_point`, the plant's hold equilibrium, the valves at the held spool, the
sensor history full of the same reading, then settled onto the loop's fixed point by
:func:`settle`, Newton's method on the one-step drift, :func:`newton_rest`) or a time of a
run (:func:`run_point`). This module makes the points. The linear model
(:class:`~.jacobian.Linear`) is the Jacobian of the one-step map, ``A`` of the closed loop
and ``B`` of the commands; breaking the loop at spool command ``i`` gives the loop transfer
``L_i`` with the other loops closed, as a discrete ``control.StateSpace``. The model and
what is read off it are in :mod:`.jacobian`, the stability verdict and the margins of a loop
given as matrices in :mod:`.stability`; both are re-exported here, the analysis' one
entry.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .. import equilibrium
from ..errors import DomainError, SimulationError
from ..manifest import designs, function_info, param_vector, plants
from ..params import Parameters
from ..sim.result import SimulationResult
from .jacobian import (
    Linear,
    Point,
    Pole,
    check_point,
    linearise,
    loop_transfer,
    margins,
    poles,
    radius_tolerance,
    residual,
    spectral_radius,
)
from .loopmap import SampledLoop
from .stability import (
    MARGIN_F_LOW,
    MARGIN_POINTS,
    RADIUS_ROUNDING,
    Margins,
    broken_loop,
    loop_margins,
    margin_grid,
    matrix_radius_tolerance,
    within_unit_circle,
)

__all__ = [
    "FIXED_POINT_TOL",
    "MARGIN_F_LOW",
    "MARGIN_POINTS",
    "RADIUS_ROUNDING",
    "broken_loop",
    "check_point",
    "loop_margins",
    "margin_grid",
    "residual",
    "spectral_radius",
    "Linear",
    "Margins",
    "Point",
    "Pole",
    "Rest",
    "hold_point",
    "linearise",
    "loop_transfer",
    "margins",
    "newton_rest",
    "poles",
    "matrix_radius_tolerance",
    "radius_tolerance",
    "run_point",
    "settle",
    "within_unit_circle",
]

FIXED_POINT_TOL = 1e-6
"""Largest scaled one-sample drift at which a point counts as a fixed point of the loop
(Newton's settled point is far below; a law that does not hold the plant there moves it by
percents of a state's scale per sample)."""

SETTLE_TOL = 1e-11
"""Scaled one-sample drift at which :func:`settle` stops: near the rounding of the map's
integration (CVODES at :data:`~.loopmap.INTEGRATOR_TOL` on scaled states)."""

SETTLE_STEPS = 8
"""Newton steps :func:`settle` takes at most: from the hold it converges quadratically, in
two or three, where the loop has a fixed point near it."""

SETTLE_RCOND = 1e-9
"""Singular values of the scaled ``A - I`` below this fraction of the largest are not
inverted by a Newton step (least squares): directions the map leaves at rest (a bristle at
rest, a position the hold does not pin) are not moved along."""


def hold_point(
    loop: SampledLoop,
    position: float = 0.0,
    actual: Parameters | None = None,
    nominal: Parameters | None = None,
    gains: Mapping[str, float] | None = None,
) -> Point:
    """The hold point: the plant at its hold equilibrium (the design's preload carried: the
    emitted one unless ``gains`` sets it), estimates zero, valves at the hold spool, the
    sensor history at the hold reading; then :func:`settle`'d onto the loop's fixed point
    there (the estimates at what the law holds the plant with)."""
    nominal = nominal or Parameters()
    actual = actual or nominal
    d = designs()[loop.design]
    pname = plants()[loop.plant]
    preload = 0.0
    if d.preload is not None:
        cinfo = function_info(d.controller)
        pc = param_vector(cinfo, nominal, gains)
        preload = float(pc[cinfo.params.elements.index(d.preload)])
    h = equilibrium.hold_equilibrium(pname, actual, position, preload=preload)
    x = list(h.x)
    if loop.sampling.valve_bandwidth is not None:
        for u in h.u:
            x += [u, 0.0]
    r = np.zeros(loop.n_reference)
    r[0] = position
    start = Point(
        _with_history(loop, np.array(x), np.zeros(loop.n_estimates)),
        r,
        f"hold at {position * 1e3:g} mm",
    )
    return settle(loop, start)


@dataclass(frozen=True)
class Rest:
    """What :func:`newton_rest` reached: the last accepted ``point``, its largest scaled
    one-sample ``drift``, the Newton ``steps`` taken, and ``failure``: why it stopped before
    the tolerance (the plant's sensitivities could not be integrated there, or, with
    ``left_domain``, a step left the plant's domain), None if it did not stop for a
    failure."""

    point: Point
    drift: float
    steps: int
    failure: str | None = None
    left_domain: bool = False


def newton_rest(
    loop: SampledLoop,
    start: Point,
    fixed: Sequence[int] = (),
    tol: float = SETTLE_TOL,
    max_steps: int = SETTLE_STEPS,
    rcond: float | None = SETTLE_RCOND,
    descent: bool = True,
) -> Rest:
    """The fixed point of ``loop``'s one-step map next to ``start`` (same reference), by
    Newton's method on the scaled one-step drift ``(step(s) - s) / scale``, the states
    ``fixed`` (indices) held at ``start``'s values: each step the least-squares one on the
    scaled states (``rcond``: singular values of the scaled ``A - I`` below this fraction of
    the largest are not inverted, None: numpy's machine-precision cut; the loops have
    structurally marginal modes, a bristle at rest, where ``A - I`` is singular). At most
    ``max_steps`` steps, stopping at a drift ``<= tol``; with ``descent``, a step that does
    not lower the drift is not taken and Newton stops there. Newton also stops, with the
    reason in :attr:`Rest.failure`, where the plant's sensitivities cannot be integrated
    (the friction's ``|v|`` at a rate within rounding of zero) or a step leaves the plant's
    domain; the callers say what that means (:func:`settle`, the valve box's
    ``fixed_point``)."""
    if not (isinstance(max_steps, int) and max_steps >= 0):
        raise DomainError(f"newton rest: max_steps = {max_steps!r} must be an integer >= 0")
    s = np.array(start.s, dtype=float)
    free = np.setdiff1d(np.arange(len(s)), np.asarray(fixed, dtype=int))
    eye = np.eye(len(s))
    f = residual(loop, start)  # the drift at s, carried from step to step
    drift = float(np.max(np.abs(f)))
    steps = 0
    while drift > tol and steps < max_steps:
        current = Point(s, start.r, start.label)
        try:
            A = linearise(loop, current).A
        except SimulationError as err:  # the sensitivities fail here
            return Rest(current, drift, steps, str(err))
        scaled = (A - eye) / loop.scale[:, None] * loop.scale[None, :]
        candidate = s.copy()
        candidate[free] += np.linalg.lstsq(scaled[:, free], -f, rcond=rcond)[0] * loop.scale[free]
        try:
            f_new = residual(loop, Point(candidate, start.r, start.label))
        except (DomainError, SimulationError) as err:  # Newton left the plant's domain
            return Rest(current, drift, steps, f"a Newton step left the plant's domain: {err}",
                        left_domain=True)  # fmt: skip
        new = float(np.max(np.abs(f_new)))
        if descent and not new < drift:
            break
        s, f, drift, steps = candidate, f_new, new, steps + 1
    return Rest(Point(s, start.r, start.label), drift, steps)


def settle(loop: SampledLoop, point: Point) -> Point:
    """The loop's fixed point next to ``point`` (same reference): :func:`newton_rest` with
    least-squares steps (:data:`SETTLE_RCOND`), descending, at most :data:`SETTLE_STEPS`
    steps, stopping at :data:`SETTLE_TOL`. ``point`` itself if it is one already, if Newton
    does not reach :data:`FIXED_POINT_TOL`, or if a step leaves the plant's domain (a loop
    with no equilibrium near it: the caller's residual says so). Where the plant's
    sensitivities cannot be integrated (the friction's ``|v|`` at a rate within rounding of
    zero) Newton stops at the last point it reached.

    Why: a law with integral action holds the plant with its estimates where the model it
    inverts leaves a bias (the rig designs' regularised valve roots, the flow ``Qhat``
    takes up), so the hold with zero estimates drifts; its poles would be the map's local
    linearisation, not an equilibrium's.
    """
    rest = newton_rest(loop, point)
    if rest.steps == 0 or rest.left_domain or rest.drift > FIXED_POINT_TOL:
        return point
    return rest.point


def run_point(loop: SampledLoop, run: SimulationResult, t: float) -> Point:
    """The state of ``run`` (of the same plant and design) at time ``t`` (s), interpolated:
    the valves, if ``loop`` has them, from the run's spool states (a run of the valve
    plant), else at the run's spool at rest; the sensor history from the run at
    ``t - T, t - 2T, ...``."""
    if not run.t[0] + loop.sampling.history * loop.sampling.period <= t <= run.t[-1]:
        raise DomainError(
            f"t = {t!r} s is outside the run's history window "
            f"[{run.t[0] + loop.sampling.history * loop.sampling.period}, {run.t[-1]}]"
        )

    def at(group: str, name: str, time: float) -> float:
        j = run.names[group].index(name)
        return float(np.interp(time, run.t, getattr(run, group)[:, j]))

    n_x = loop.n_plant
    names = loop.names
    x = [at("states", n, t) for n in names[:n_x]]
    valves = loop.names[n_x : len(loop.names) - loop.n_estimates - len(loop.sensed)
                        * loop.sampling.history]  # fmt: skip
    if valves and all(n in run.names["states"] for n in valves):
        x += [at("states", n, t) for n in valves]
    elif valves:
        for u in run.names["inputs"]:
            x += [at("inputs", u, t), 0.0]
    n_a = len(x)
    dhat = [at("estimates", n, t) for n in names[n_a : n_a + loop.n_estimates]]
    hist = [
        at("states", n, t - (j + 1) * loop.sampling.period)
        for j in range(loop.sampling.history)
        for n in loop.sensed
    ]
    r = np.array([at("reference", n, t) for n in run.names["reference"][: loop.n_reference]])
    return Point(np.array(x + dhat + hist), r, f"run at {t:g} s")


def _with_history(loop: SampledLoop, x: np.ndarray, dhat: np.ndarray) -> np.ndarray:
    reading = [x[loop.names.index(n)] for n in loop.sensed]
    return np.concatenate([x, dhat, np.array(reading * loop.sampling.history)])
