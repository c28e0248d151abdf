"""The valve range's linear targets (issue 26): each loop's gain and phase margin at the hold.

:func:`corner_margins` linearises the sampled loop at the hold (:mod:`nhm_sym.analysis`) at
one point of the range (valve, damping, rate, delay), with the gains the rule gives at that
point, as a run takes them; :class:`LinearCorner` holds what it reads there and
:func:`margins_met` the verdict: stable up to rounding, gain margin >= :data:`GAIN_MARGIN`
and phase margin >= :data:`PHASE_MARGIN` on every loop. :mod:`nhm_sym.experiments.valve_range`
runs the nonlinear corners; :mod:`nhm_sym.experiments.valve_box` takes the verdict to the
plant off nominal.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import sim
from ..analysis.linear import (
    hold_point,
    linearise,
    margins,
    radius_tolerance,
    spectral_radius,
    within_unit_circle,
)
from ..analysis.loopmap import Sampling, build
from ..params import Parameters
from ..rig_gains import RigLimits
from ..sim.gain_rules import limited_gains

__all__ = ["GAIN_MARGIN", "PHASE_MARGIN", "LinearCorner", "corner_margins", "margins_met"]

GAIN_MARGIN = 2.0
"""issue 26: every loop's gain margin at the hold, at every point of the range."""
PHASE_MARGIN = 30.0
"""deg, issue 26: every loop's phase margin at the hold, at every point of the range."""


def margins_met(radius: float, radius_tol: float, gain_margin: float, phase_margin: float) -> bool:
    """A linearised point's verdict: stable up to rounding (``radius_tol``:
    :func:`~nhm_sym.analysis.jacobian.radius_tolerance`) with :data:`GAIN_MARGIN` and
    :data:`PHASE_MARGIN` (deg) on every loop."""
    return (within_unit_circle(radius, radius_tol) and gain_margin >= GAIN_MARGIN
            and phase_margin >= PHASE_MARGIN)  # fmt: skip


@dataclass(frozen=True)
class LinearCorner:
    """The sampled loop at the hold of one point of the range: spectral radius, the least
    gain margin and phase margin (deg) over the loops, the rule's loop gain there (1/s),
    and how far above 1 rounding may carry the radius of a pole on the unit circle
    (:func:`~nhm_sym.analysis.jacobian.radius_tolerance`)."""

    design: str
    valve: float
    damping: float
    rate: float
    delay: int
    radius: float
    gain_margin: float
    phase_margin: float
    loop_gain: float
    radius_tol: float

    @property
    def met(self) -> bool:
        """Stable (no pole outside the circle by more than rounding) with both margins."""
        return margins_met(self.radius, self.radius_tol, self.gain_margin, self.phase_margin)


def corner_margins(design: str, valve: float, damping: float, rate: float, delay: int,
                   params: Parameters | None = None) -> LinearCorner:  # fmt: skip
    """:class:`LinearCorner` of ``design`` at a point of the range, the rule's gains applied
    (velocities by backward difference, as on the rig; the law does not read them)."""
    params = params or Parameters()
    info = sim.designs()[design]
    gains = limited_gains(info, RigLimits(rate, delay, valve, damping), params, None) or {}
    sampling = Sampling(rate, delay, valve, damping, velocity_sensors=False)
    lin = linearise(loop := build(design, sampling, gains=gains), hold_point(loop))
    ms = margins(lin)
    gain_key = next(k for k, v in info.gain_rule.items() if v == "L")
    return LinearCorner(design, valve, damping, rate, delay, spectral_radius(lin),
                        min(m.gain for m in ms), min(m.phase for m in ms),
                        float(gains[gain_key]), radius_tolerance(lin))  # fmt: skip
