"""The valve range's points (issue 26): what a corner is, its references and plant cases.

A :class:`Corner` is one point of the range (valve, damping, rate, delay), one reference of
:data:`REFERENCES` and one plant case: a named case of :data:`CASES` (Coulomb friction and
leakage off nominal) or a :class:`PlantCase` of its own (friction, leakage, bulk modulus and
moving masses off nominal). :func:`corners` makes the corner table's grid; what a run at a
corner does is :mod:`nhm_sym.experiments.valve_range`'s.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..signals import ReferenceSignal, SineSignal, StepSignal

__all__ = [
    "CASES",
    "CORNER_DELAYS",
    "CORNER_RATES",
    "CORNER_REFERENCES",
    "CORNER_VALVES",
    "Corner",
    "MAX_HOLD",
    "PlantCase",
    "REFERENCES",
    "check_axes",
    "corners",
    "law_parameters",
    "rig_preload",
]

CORNER_VALVES: tuple[float, ...] = (10.0, 30.0, 150.0)
"""Hz: the range's two ends and a proportional valve between (the issue's measured 20 Hz
and the grid's lowest 60 Hz lie between them)."""
CORNER_RATES: tuple[float, ...] = (250.0, 1000.0, 5000.0)
"""Hz: a PLC's task, the rig preset's, the grid's fastest."""
CORNER_DELAYS: tuple[int, ...] = (1, 5)
"""samples: the rig preset's and the range's most."""

REFERENCES: dict[str, ReferenceSignal] = {
    "step 10 mm": StepSignal(amplitude=0.01, rate=20.0),
    "sine 5 mm 2 Hz": SineSignal(amplitude=0.005, frequency=2.0),
    "step 1 mm": StepSignal(amplitude=0.001, rate=20.0),
    "step 30 mm": StepSignal(amplitude=0.03, rate=20.0),
}
"""The references: the rig targets' step, the issue's fastest sine, and the ends of the
issue's step range (1-30 mm), all through today's reference filter (20 rad/s)."""
CORNER_REFERENCES: tuple[str, ...] = ("step 10 mm", "sine 5 mm 2 Hz")
"""The references of the corner table (the step range's ends are spot checks)."""

CASES: dict[str, tuple[float, float]] = {
    "target": (0.2, 0.1),
    "low friction": (-0.2, 0.5),
    "nominal": (0.0, 0.0),
    "high friction": (0.2, -0.5),
}
"""Plant cases (Coulomb friction, leakage off nominal): the rig targets' case; the robust
grid's corner with the least friction and the most leakage, where the reduced design's
chamber sagged lowest; the nominal plant (the law's own model); and the grid's opposite
corner, the most friction and the least leakage (the leakage bias of the other sign)."""


@dataclass(frozen=True)
class PlantCase:
    """The plant off nominal, relative deviations: Coulomb friction ``C_i``, leakage
    ``c_i``, bulk modulus ``beta`` and the moving masses (``m``, ``m1``, ``m2`` together:
    the reduced plant moves ``m1`` alone), 0.1 is +10 %; the controller keeps the nominal
    values."""

    friction: float = 0.0
    leakage: float = 0.0
    beta: float = 0.0
    mass: float = 0.0

    def __post_init__(self) -> None:
        for name in ("friction", "leakage", "beta", "mass"):
            v = getattr(self, name)
            # a relative deviation of a positive physical quantity: above -100 %
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > -1.0):
                raise ParameterError(f"plant case: {name} = {v!r} must be a finite number > -1")

    def actual(self, params: Parameters | None = None) -> Parameters:
        """The plant's parameters: ``params`` (default Table II) with these deviations."""
        p = (params or Parameters()).perturbed(self.friction, self.leakage)
        scale = 1 + self.mass
        return p.replace(beta=p.beta * (1 + self.beta), m=p.m * scale, m1=p.m1 * scale,
                         m2=p.m2 * scale)  # fmt: skip


def check_axes(what: str, valve: object, damping: object, rate: object, delay: object) -> None:
    """A ParameterError naming ``what`` (``"corner"``, ``"box point"``), the element and its
    value unless ``valve`` (Hz), ``damping`` and ``rate`` (Hz) are finite numbers > 0 and
    ``delay`` (samples) an integer >= 0."""
    for name, v in (("valve", valve), ("damping", damping), ("rate", rate)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ParameterError(f"{what}: {name} = {v!r} must be a finite number > 0")
    if isinstance(delay, bool) or not isinstance(delay, int) or delay < 0:
        raise ParameterError(f"{what}: delay = {delay!r} must be an integer >= 0")


MAX_HOLD = 60.0
"""s: the longest hold before a step. The range's slowest loop (the 10 Hz valve at 250 Hz
with five samples) settles its estimates in a few times ``2/L``, seconds; a minute is
many times that, and it bounds what one run can cost."""


@dataclass(frozen=True)
class Corner:
    """One point of the range: valve (Hz, damping), sample rate (Hz), delay (samples), a
    reference of :data:`REFERENCES` and a plant case of :data:`CASES`; or, with ``plant``
    given, that plant and ``case`` its label (not a name of :data:`CASES`)."""

    valve: float
    rate: float
    delay: int
    reference: str
    case: str = "target"
    damping: float = 0.7
    plant: PlantCase | None = None
    hold: float = 0.0
    """s at the set point before a step starts (the run as much longer): the loop and its
    estimates settled on the plant first, where every run otherwise starts at rest with
    the estimates at zero. Steps only; 0 for a sine."""

    def __post_init__(self) -> None:
        check_axes("corner", self.valve, self.damping, self.rate, self.delay)
        if self.reference not in REFERENCES:
            raise ParameterError(
                f"corner: reference = {self.reference!r}; known: {list(REFERENCES)}"
            )
        h = self.hold
        if isinstance(h, bool) or not (isinstance(h, (int, float)) and 0 <= h <= MAX_HOLD):
            raise ParameterError(f"corner: hold = {h!r} must be a number of s in [0, {MAX_HOLD:g}]")
        if h > 0 and not self.is_step:
            raise ParameterError(
                f"corner: hold = {h!r} s on {self.reference!r}: only a step can be held "
                "before it starts"
            )
        if self.plant is None and self.case not in CASES:
            raise ParameterError(f"corner: case = {self.case!r}; known: {list(CASES)}")
        if self.plant is not None:
            if not isinstance(self.plant, PlantCase):
                raise ParameterError(f"corner: plant = {self.plant!r} must be a PlantCase")
            if self.case in CASES or not self.case:
                raise ParameterError(
                    f"corner: case = {self.case!r} with a plant of its own must be a label "
                    f"of it, not empty or one of {list(CASES)}"
                )

    @property
    def plant_case(self) -> PlantCase:
        """The plant's deviations: ``plant``, or the named case's friction and leakage."""
        return self.plant if self.plant is not None else PlantCase(*CASES[self.case])

    @property
    def is_step(self) -> bool:
        """Whether the reference is a step (else a sine)."""
        return isinstance(REFERENCES[self.reference], StepSignal)

    @property
    def signal(self) -> ReferenceSignal:
        """The reference as the run takes it: :data:`REFERENCES`' own, a step delayed by
        :attr:`hold`."""
        ref = REFERENCES[self.reference]
        if self.hold > 0:
            assert isinstance(ref, StepSignal)
            return replace(ref, delay=ref.delay + self.hold)
        return ref

    @property
    def reference_label(self) -> str:
        """The reference in words: its name, and the hold before it if there is one."""
        return self.reference + (f" after a {self.hold:g} s hold" if self.hold > 0 else "")


def corners(
    valves: Sequence[float] = CORNER_VALVES,
    rates: Sequence[float] = CORNER_RATES,
    delays: Sequence[int] = CORNER_DELAYS,
    references: Sequence[str] = CORNER_REFERENCES,
    cases: Sequence[str] = ("target",),
    damping: float = 0.7,
) -> list[Corner]:
    """Every combination, valve slowest first."""
    return [
        Corner(v, r, d, ref, c, damping)
        for v, r, d, ref, c in itertools.product(valves, rates, delays, references, cases)
    ]


def law_parameters(rig: Rig | None, params: Parameters | None) -> Parameters:
    """The law's nominal parameters at a point of the range: ``rig``'s (a rig file's
    :class:`~nhm_sym.rig.Rig`), else ``params``, else Table II; a ParameterError if both
    are given (a rig's parameters are the law's and the plant's)."""
    if rig is None:
        return params or Parameters()
    if not isinstance(rig, Rig):
        raise ParameterError(f"valve range: rig = {rig!r} must be a Rig (nhm_sym.load_rig)")
    if params is not None:
        raise ParameterError("valve range: give rig or params, not both: the rig's parameters "
                             "are the law's and the plant's")  # fmt: skip
    return rig.params


def rig_preload(rig: Rig | None, design: str) -> dict[str, float] | None:
    """The design constants a run on ``rig`` takes besides the gain rule's: the design's
    internal preload at the rig's parameters (:meth:`~nhm_sym.rig.Rig.preload_gains`), or
    None (no rig, or a design without a preload)."""
    return None if rig is None else rig.preload_gains(design) or None
