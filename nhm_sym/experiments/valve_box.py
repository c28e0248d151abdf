"""The valve range as a box (issue 26): the linear check off nominal and points inside it.

The range's corners (:mod:`nhm_sym.experiments.valve_range`) are its ends; the issue asks
the box between them too: a slow valve, a low rate and delay combined with a plant off nominal. A
:class:`BoxPoint` is the sampling (valve Hz and damping, rate Hz, delay samples) and a
:class:`~.valve_range_corners.PlantCase` (friction, leakage, bulk modulus, moving masses off
nominal, the controller nominal). :func:`box_margins` reads every loop's gain and phase
margin there off the sampled loop linearised (:mod:`nhm_sym.analysis`) with the gain
rule's gains at that point, as a run takes them.

Off nominal the hold is no fixed point of the closed loop: the plant's hold equilibrium
needs another spool than the law gives with its estimates at zero, and the estimates
integrate the difference. The loop is linearised where it comes to rest instead, the fixed
point of its one-step map (:func:`fixed_point`, Newton's method from the hold point; at the
nominal plant that is the hold point to within the hold solver's tolerance).

The box's axes are :data:`VALVES`, :data:`DAMPINGS`, :data:`RATES`, :data:`DELAYS` and
:data:`PLANT_SPANS`; :func:`plant_vertices` are the plant box's corners, and
:func:`interior_points` draws seeded points inside the whole box (the physical domain:
every axis inside its range, the rate a whole number of hertz that puts a whole number of
samples in a period of the 2 Hz sine, so a nonlinear run there is measured as a corner's).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .. import sim
from ..analysis.linear import (
    Linear,
    Point,
    hold_point,
    linearise,
    margins,
    newton_rest,
    radius_tolerance,
    spectral_radius,
)
from ..analysis.loopmap import SampledLoop, Sampling, build
from ..errors import ParameterError, SimulationError
from ..manifest import function_info
from ..params import Parameters
from ..rig import Rig
from ..rig_gains import RigLimits
from ..sim.gain_rules import limited_gains
from .sweep import FRICTION_SPAN, LEAKAGE_SPAN
from .valve_range_corners import (
    REFERENCES,
    Corner,
    PlantCase,
    check_axes,
    law_parameters,
    rig_preload,
)
from .valve_range_margins import margins_met

__all__ = [
    "BETA_SPAN",
    "BRISTLE_STEP",
    "BoxMargins",
    "BoxPoint",
    "DAMPINGS",
    "DELAYS",
    "FIXED_POINT_ITERATIONS",
    "FIXED_POINT_TOL",
    "MASS_SPAN",
    "PLANT_SPANS",
    "RATES",
    "RATE_ROLES",
    "SINE_PERIOD_RATE_STEP",
    "VALVES",
    "box_margins",
    "fixed_point",
    "interior_corners",
    "interior_points",
    "plant_vertices",
]

VALVES = (10.0, 150.0)
"""Hz, issue 26: the valve range, a proportional valve to a servo valve."""
DAMPINGS = (0.5, 0.9)
"""Issue 26: the valve's damping range."""
RATES = (250.0, 5000.0)
"""Hz, issue 26: a PLC's task to the grid's fastest rate."""
DELAYS = (1, 5)
"""Samples, issue 26: one sample of delay to several of a fieldbus."""
BETA_SPAN = 0.2
"""Bulk modulus +-20 %: the campaigns' interval (entrained air, temperature;
:data:`~.distributions.DISTRIBUTIONS`)."""
MASS_SPAN = 0.1
"""Moving masses +-10 %: the campaigns' interval of the driven mass (payload)."""
PLANT_SPANS: dict[str, float] = {
    "friction": FRICTION_SPAN,
    "leakage": LEAKAGE_SPAN,
    "beta": BETA_SPAN,
    "mass": MASS_SPAN,
}
"""Relative half-widths of the plant box: the robust rig grid's friction and leakage
(``nhm-sym sweep --scenario rig``), the campaigns' bulk modulus and mass."""
SINE_PERIOD_RATE_STEP = 2
"""Hz: a drawn rate is a multiple of this, so the 2 Hz sine's period is a whole number of
samples (the sine's period-to-period measures need it)."""

FIXED_POINT_TOL = 1e-10
"""The fixed point's residual, ``(step(s) - s) / scale`` (each state in its scale's units):
Newton's iterates reach it in a few steps; far below any state's sensor resolution."""
FIXED_POINT_ITERATIONS = 30
"""Newton steps before :func:`fixed_point` gives up (a handful suffice inside the box)."""


@dataclass(frozen=True)
class BoxPoint:
    """One point of the box: valve (Hz), damping, rate (Hz), delay (samples), the plant."""

    valve: float
    damping: float
    rate: float
    delay: int
    plant: PlantCase = PlantCase()

    def __post_init__(self) -> None:
        check_axes("box point", self.valve, self.damping, self.rate, self.delay)
        if not isinstance(self.plant, PlantCase):
            raise ParameterError(f"box point: plant = {self.plant!r} must be a PlantCase")


@dataclass(frozen=True)
class BoxMargins:
    """The sampled loop at rest at one box point: spectral radius, the least gain margin and
    phase margin (deg) over the loops, the rule's loop gain (1/s), the estimates there, and
    how far above 1 rounding may carry the radius of a pole on the unit circle."""

    design: str
    point: BoxPoint
    radius: float
    gain_margin: float
    phase_margin: float
    loop_gain: float
    estimates: tuple[float, ...]
    radius_tol: float

    @property
    def met(self) -> bool:
        """Stable with both margins (a structurally marginal mode, a bristle at rest, sits on
        the unit circle within rounding, ``radius_tol``:
        :func:`~nhm_sym.analysis.jacobian.radius_tolerance`)."""
        return margins_met(self.radius, self.radius_tol, self.gain_margin, self.phase_margin)


def _roles(loop: SampledLoop, roles: tuple[str, ...]) -> np.ndarray:
    """Indices of the loop's plant states (the integrated plant's, spools included) of
    these roles."""
    port = function_info(loop.plant_function).inputs[0]
    return np.array([i for i, r in enumerate(port.roles) if r in roles], dtype=int)


RATE_ROLES = ("velocity", "spool_rate")
"""The rates a rest holds at zero."""
BRISTLE_STEP = 0.01
"""Relative: the other rest :func:`box_margins` takes when the plant's sensitivities fail at
the first (the bristles' deflection moved by 1 % and held, the rest solved again)."""


def fixed_point(loop: SampledLoop, start: Point, held: Sequence[int] = ()) -> Point:
    """The rest of ``loop`` nearest ``start``: the fixed point of its one-step map with every
    rate (pistons, mass, spools) at zero and the states ``held`` at ``start``'s values, by
    the analysis' Newton (:func:`~nhm_sym.analysis.linear.newton_rest`: least-squares steps
    at numpy's machine-precision cut, the loops have structurally marginal modes, a bristle
    at rest, where ``A - I`` is singular; every step taken, descending or not). The rates
    stay exactly zero: at 1e-13 m/s the friction's ``|v|`` flips sign within a sample and the
    plant's sensitivities fail to integrate. A SimulationError if the residual is not at most
    :data:`FIXED_POINT_TOL` after :data:`FIXED_POINT_ITERATIONS` steps, or Newton stopped
    (the sensitivities failed, a step left the plant's domain)."""
    s = np.array(start.s, dtype=float)
    rates = _roles(loop, RATE_ROLES)
    s[rates] = 0.0
    fixed = [int(i) for i in np.r_[rates, np.asarray(held, dtype=int)]]
    rest = newton_rest(loop, Point(s, start.r, start.label), fixed, tol=FIXED_POINT_TOL,
                       max_steps=FIXED_POINT_ITERATIONS, rcond=None, descent=False)  # fmt: skip
    if rest.failure is not None or rest.drift > FIXED_POINT_TOL:
        why = f": {rest.failure}" if rest.failure else ""
        raise SimulationError(
            f"{loop.design} at {start.label}: no rest within {FIXED_POINT_ITERATIONS} Newton "
            f"steps (residual {rest.drift:.3g}){why}"
        )
    return Point(rest.point.s, start.r, f"{start.label}, at rest")


def _linearised_rest(loop: SampledLoop, start: Point) -> tuple[Point, Linear]:
    """The rest nearest ``start`` and the loop linearised there. At rest the bristles hold
    whatever deflection they have (a family of rests); where CVODES' sensitivities fail at
    the first one found, the bristles are moved by :data:`BRISTLE_STEP` of it and held, and
    the rest solved again (a SimulationError if that fails too)."""
    rest = fixed_point(loop, start)
    try:
        return rest, linearise(loop, rest)
    except SimulationError:
        bristles = _roles(loop, ("bristle",))
        moved = rest.s.copy()
        moved[bristles] *= 1 + BRISTLE_STEP
        other = fixed_point(
            loop, Point(moved, rest.r, start.label), held=[int(i) for i in bristles]
        )
        return other, linearise(loop, other)


def box_margins(design: str, point: BoxPoint, params: Parameters | None = None,
                rig: Rig | None = None) -> BoxMargins:  # fmt: skip
    """:class:`BoxMargins` of ``design`` at ``point``: the rule's gains at its sampling
    (velocities by backward difference, as on the rig), the plant ``point.plant`` off the
    law's nominal ``params``, linearised at the loop's fixed point near the hold. ``rig``
    (not with ``params``): its parameters are the law's nominal ones and its preload the
    design's (the point's sampling and valve stand in for the file's)."""
    params = law_parameters(rig, params)
    info = sim.designs()[design]
    if not info.gain_rule:
        raise ParameterError(
            f"box margins: design {design!r} has no gain rule (a rig design "
            "sets its gains from the rig's limits)"
        )
    limits = RigLimits(point.rate, point.delay, point.valve, point.damping)
    gains = limited_gains(info, limits, params, rig_preload(rig, design)) or {}
    sampling = Sampling(point.rate, point.delay, point.valve, point.damping, velocity_sensors=False)
    actual = point.plant.actual(params)
    loop = build(design, sampling, actual=actual, nominal=params, gains=gains)
    rest, lin = _linearised_rest(loop, hold_point(loop, actual=actual, nominal=params, gains=gains))
    ms = margins(lin)
    gain_key = next(k for k, v in info.gain_rule.items() if v == "L")
    n = len(loop.names) - loop.sampling.history * len(loop.sensed)
    estimates = tuple(float(v) for v in rest.s[n - loop.n_estimates : n])
    return BoxMargins(
        design,
        point,
        spectral_radius(lin),
        min(m.gain for m in ms),
        min(m.phase for m in ms),
        float(gains[gain_key]),
        estimates,
        radius_tolerance(lin),
    )


def plant_vertices() -> list[PlantCase]:
    """The plant box's 16 corners (every deviation at either end of :data:`PLANT_SPANS`)."""
    ends = [(-span, span) for span in PLANT_SPANS.values()]
    return [PlantCase(*v) for v in itertools.product(*ends)]


def _log_uniform(rng: np.random.Generator, lo: float, hi: float) -> float:
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def interior_points(n: int, seed: int = 0) -> list[BoxPoint]:
    """``n`` points drawn inside the box from ``seed``: valve and rate log-uniform over
    their ranges (they span a decade or more), the rate rounded to a multiple of
    :data:`SINE_PERIOD_RATE_STEP` inside its range, damping uniform, delay a uniform whole
    number, every plant deviation uniform over its span."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise ParameterError(f"box: points = {n!r} must be an integer >= 0")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ParameterError(f"box: seed = {seed!r} must be an integer >= 0")
    rng = np.random.default_rng(seed)
    out = []
    step = SINE_PERIOD_RATE_STEP
    for _ in range(n):
        valve = _log_uniform(rng, *VALVES)
        rate = step * round(_log_uniform(rng, *RATES) / step)
        rate = min(max(rate, math.ceil(RATES[0] / step) * step), math.floor(RATES[1] / step) * step)
        damping = float(rng.uniform(*DAMPINGS))
        delay = int(rng.integers(DELAYS[0], DELAYS[1] + 1))
        plant = PlantCase(*(float(rng.uniform(-s, s)) for s in PLANT_SPANS.values()))
        out.append(BoxPoint(valve, damping, float(rate), delay, plant))
    return out


def interior_corners(
    n: int, seed: int = 0, references: Sequence[str] = tuple(REFERENCES)
) -> list[Corner]:
    """``n`` nonlinear runs inside the box: :func:`interior_points` of ``seed``, each with
    a reference drawn from ``references`` (the same generator's next draws), labelled
    ``interior <seed>.<i>``."""
    if not references:
        raise ParameterError("box: interior runs need at least one reference")
    points = interior_points(n, seed)
    rng = np.random.default_rng([seed, 1])  # a stream of its own: the points stay the same
    picks = rng.integers(0, len(references), size=n)
    return [
        Corner(
            p.valve, p.rate, p.delay, references[int(k)], f"interior {seed}.{i}", p.damping, p.plant
        )
        for i, (p, k) in enumerate(zip(points, picks, strict=True))
    ]
