"""The sampled loop linearised at an operating point: its poles and each loop's margins.

A point is the map's state and the reference there (:class:`Point`): the hold point
(:func:`hold_point`, the plant's hold equilibrium, the valves at the held spool, the
sensor history full of the same reading, then settled onto the loop's fixed point by
:func:`settle`) or a time of a run (:func:`run_point`). The
linear model (:class:`Linear`) is the Jacobian of the one-step map, ``A`` of the closed
loop and ``B`` of the commands; breaking the loop at spool command ``i`` gives the loop
transfer ``L_i`` with the other loops closed, as a discrete ``control.StateSpace``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import casadi as ca
import control
import numpy as np

from .. import checked, equilibrium
from ..errors import DomainError, SimulationError
from ..manifest import designs, function_info, param_vector, plants
from ..params import Parameters
from ..sim.arguments import vector
from ..sim.result import SimulationResult
from .loopmap import INTEGRATOR_TOL, SampledLoop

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

RADIUS_ROUNDING = 1.0
"""Multiple of ``(n eps + d) ||A||_2`` (``n`` states, the scaled ``A``, ``d`` the relative
accuracy of its entries) by which a computed pole's modulus may exceed 1 and still count as
not unstable (:func:`radius_tolerance`). The loops have structurally marginal modes (a
LuGre bristle at rest, a position the hold does not pin), exactly on the unit circle, which
the computation places at 1 within its errors, on either side. The computed poles are the
exact ones of ``A + E``: ``E`` holds the Jacobian's own error (CVODES' sensitivities at
:data:`~.loopmap.INTEGRATOR_TOL` on the scaled states, ``d``) and the QR algorithm's
backward error (a modest multiple of ``eps ||A||_2`` growing with ``n``; ``n`` is the usual
bound), and moves a pole of condition number ``c`` by at most ``c ||E||_2``. A mode on the
circle of modest ``c`` lands within the tolerance, while a pole that grows by ``1e-9`` a
sample lies beyond it unless ``||A||_2`` is in the hundreds."""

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

MARGIN_F_LOW = 0.1
"""Hz, the low end of the margin grid: below the reference filter and every loop's
bandwidth; lower, near-cancelled estimate modes at ``z ~ 1`` add phase crossings at
gains of 1e-7 that say nothing about the loop."""

MARGIN_POINTS = 6000
"""Grid points up to Nyquist: fine enough that interpolated crossovers move by less
than the last printed digit."""


@dataclass(frozen=True)
class Point:
    """An operating point of a sampled loop: its state ``s`` and the reference ``r``."""

    s: np.ndarray
    r: np.ndarray
    label: str


@dataclass(frozen=True)
class Linear:
    """``s+ = A s + B w`` with ``w`` added to the commands; ``K = d law / d s``; physical units."""

    loop: SampledLoop
    point: Point
    A: np.ndarray
    B: np.ndarray
    K: np.ndarray

    @property
    def stable(self) -> bool:
        """No pole outside the unit circle by more than rounding (:func:`radius_tolerance`)."""
        return within_unit_circle(spectral_radius(self), radius_tolerance(self))


@dataclass(frozen=True)
class Pole:
    """A discrete pole ``z`` and its continuous equivalent ``ln(z) / T``: ``frequency`` (Hz),
    ``damping`` (1); for ``z = 0`` (pure delay) the frequency is infinite, damping 1."""

    z: complex
    frequency: float
    damping: float

    @property
    def magnitude(self) -> float:
        return abs(self.z)


@dataclass(frozen=True)
class Margins:
    """One loop's margins (python-control's ``stability_margins`` of ``L_i``): gain margin
    (1, inf when the phase never crosses -180 deg), phase margin (deg), stability margin
    (least distance of ``L_i`` to -1) and their crossover frequencies (Hz)."""

    command: str
    gain: float
    phase: float
    stability: float
    f_phase_crossover: float
    f_gain_crossover: float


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


def residual(loop: SampledLoop, point: Point) -> np.ndarray:
    """``(step(s) - s) / scale``: zero where the point is a fixed point of the map."""
    s_next = _call(loop, point, loop.step, point.s, np.zeros(len(loop.commands)), point.r)[
        0
    ].ravel()
    out: np.ndarray = (s_next - point.s) / loop.scale
    return out


def linearise(loop: SampledLoop, point: Point) -> Linear:
    """The Jacobian of the one-step map at ``point`` (CasADi AD through CVODES' sensitivities)."""
    s, w, r = (ca.MX.sym(n, loop.step.size1_in(i)) for i, n in enumerate(("s", "w", "r")))
    out = loop.step(s, w, r)
    jac = ca.Function(
        "nhm_sampled_jac",
        [s, w, r],
        [ca.jacobian(out, s), ca.jacobian(out, w), ca.jacobian(loop.law(s, r), s)],
    )
    w0 = np.zeros(len(loop.commands))
    A, B, K = _call(loop, point, jac, point.s, w0, point.r)
    return Linear(loop, point, A, B, K)


def check_point(loop: SampledLoop, point: Point) -> None:
    """A DomainError or ShapeError naming the element if ``point`` is not a finite state
    of the loop with the plant inside its domain (what the emitted plant checks)."""
    vector("s", list(point.s), len(loop.names), loop.names)
    vector("r", list(point.r), loop.n_reference, tuple(f"r_d{i}" for i in range(loop.n_reference)))
    u = np.zeros(len(loop.commands))
    n = function_info(loop.plant_function).inputs[0].size  # the valve twin has the spools too
    checked.check_inputs(loop.plant_function, [point.s[:n], u, loop.plant_params])


def _call(loop: SampledLoop, point: Point, f: ca.Function, *args: np.ndarray) -> list[np.ndarray]:
    """``f(*args)`` as arrays; CVODES failing over the sample (a point outside the plant's
    domain, a run that left it) as a SimulationError naming the point."""
    check_point(loop, point)
    try:
        out = f(*args)
    except RuntimeError as err:
        raise SimulationError(
            f"{loop.design} at {point.label}: integrating the plant over one sample of "
            f"{loop.sampling.period:g} s failed ({str(err).splitlines()[-1]})"
        ) from None
    outs = out if isinstance(out, (list, tuple)) else [out]
    return [np.array(m) for m in outs]


def _scaled(lin: Linear) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``A, B, K`` on states over their scales and commands over the stroke: same poles and
    loop transfers, a balanced matrix for the eigenvalue and margin computations."""
    d = lin.loop.scale
    c = Parameters().xv_max
    return (lin.A * d[None, :] / d[:, None], lin.B * c / d[:, None], lin.K * d[None, :] / c)


def spectral_radius(lin: Linear) -> float:
    """The largest pole modulus, computed on the scaled ``A`` (as computed: a pole on the
    unit circle may come out a few hundred ulps either side of 1, :func:`radius_tolerance`)."""
    return float(np.max(np.abs(np.linalg.eigvals(_scaled(lin)[0]))))


def matrix_radius_tolerance(a: np.ndarray, accuracy: float = 0.0) -> float:
    """:data:`RADIUS_ROUNDING` ``* (n eps + accuracy) ||a||_2`` of a square matrix ``a`` whose
    entries carry a relative error ``accuracy`` (>= 0; 0: exact, only the eigenvalue
    solver's rounding): how far above 1 the computed modulus of a pole on the unit circle
    may come."""
    m = np.asarray(a, dtype=float)
    if m.ndim != 2 or m.shape[0] != m.shape[1] or m.shape[0] == 0:
        raise DomainError(f"radius tolerance: need a square matrix, got shape {m.shape}")
    if not (math.isfinite(accuracy) and accuracy >= 0):
        raise DomainError(f"radius tolerance: accuracy = {accuracy!r} must be >= 0")
    size = m.shape[0] * np.finfo(float).eps + accuracy
    return float(RADIUS_ROUNDING * size * np.linalg.norm(m, 2))


def within_unit_circle(radius: float, tol: float) -> bool:
    """Whether a computed spectral radius counts as stable: at most ``1`` plus its rounding
    ``tol`` (:func:`radius_tolerance`); the one place the criterion is written."""
    return radius <= 1.0 + tol


def radius_tolerance(lin: Linear) -> float:
    """:func:`matrix_radius_tolerance` of the scaled ``A`` whose poles :func:`spectral_radius`
    reads, its entries CVODES' sensitivities (:data:`~.loopmap.INTEGRATOR_TOL`): a loop is
    stable if its radius is at most ``1`` plus this."""
    return matrix_radius_tolerance(_scaled(lin)[0], INTEGRATOR_TOL)


def poles(lin: Linear) -> list[Pole]:
    """The closed loop's discrete poles, slowest (largest ``|z|``) first."""
    T = lin.loop.sampling.period
    out = []
    for z in np.linalg.eigvals(_scaled(lin)[0]):
        if abs(z) == 0.0:
            out.append(Pole(complex(z), math.inf, 1.0))
            continue
        lam = np.log(complex(z)) / T
        f = abs(lam) / (2 * math.pi)
        out.append(Pole(complex(z), f, -lam.real / abs(lam) if abs(lam) > 0 else 1.0))
    return sorted(out, key=lambda p: (-p.magnitude, p.frequency, p.z.imag))


def loop_transfer(lin: Linear, i: int) -> control.StateSpace:
    """``L_i``: broken at command ``i``, the other loops closed (see :func:`broken_loop`)."""
    A, B, K = _scaled(lin)
    return broken_loop(A, B, K, i, lin.loop.sampling.period)


def broken_loop(
    A: np.ndarray, B: np.ndarray, K: np.ndarray, i: int, dt: float
) -> control.StateSpace:
    """The loop transfer of ``s+ = A s + B w`` (``A`` closed through ``w = 0``, ``u = K s``)
    broken at input ``i``: negative-feedback sign, so closing ``w_i = -L_i w_i`` gives back
    ``A``; the other inputs stay closed."""
    bi, ki = B[:, [i]], K[[i], :]
    return control.StateSpace(A - bi @ ki, bi, -ki, np.zeros((1, 1)), dt)


def margin_grid(dt: float) -> np.ndarray:
    """rad/s: ``MARGIN_POINTS`` log-spaced from ``MARGIN_F_LOW`` to just below Nyquist."""
    f = np.logspace(math.log10(MARGIN_F_LOW), math.log10(0.4999 / dt), MARGIN_POINTS)
    return 2 * math.pi * f


def loop_margins(
    A: np.ndarray, B: np.ndarray, K: np.ndarray, dt: float, commands: tuple[str, ...]
) -> list[Margins]:
    """Each loop's margins: python-control's ``stability_margins`` of the frequency
    response of ``L_i`` on :func:`margin_grid` (its polynomial method loses the loops of
    a few tens of states to rounding)."""
    out = []
    w = margin_grid(dt)
    for i, name in enumerate(commands):
        frd = control.frd(broken_loop(A, B, K, i, dt), w)
        gm, pm, sm, wpc, wgc, _ = control.stability_margins(frd)
        two_pi = 2 * math.pi
        out.append(
            Margins(name, float(gm), float(pm), float(sm), float(wpc) / two_pi, float(wgc) / two_pi)
        )
    return out


def margins(lin: Linear) -> list[Margins]:
    """Each loop's margins at the linearisation, in command order."""
    A, B, K = _scaled(lin)
    return loop_margins(A, B, K, lin.loop.sampling.period, lin.loop.commands)
