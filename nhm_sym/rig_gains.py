"""The gain rule of the rig designs: each loop's bandwidth from the rig's own limits.

A loop closed through a sampled controller, a servo valve and the oil column cannot be
faster than the slowest of three limits, each of which the rule turns into a rate:

- **delay**: sample-and-hold (half a sample), ``delay`` samples of latency and the valve's
  lag act, below their own bandwidths, as one dead time
  ``T_d = (delay + 1/2)/f_s + 2 zeta_v/omega_v`` (the phase of a second-order lag is
  ``-2 zeta_v omega/omega_v`` at low frequency). A loop of bandwidth ``L`` loses
  ``L T_d`` rad of phase to it; the rule spends at most :data:`PHASE_BUDGET` on it.
- **the oil column**: the rig designs invert the flow of the valve as if the chambers
  were rigid (quasi-static pressures); that holds for loops well below the hydraulic
  natural frequency ``omega_h``: ``L <= omega_h /`` :data:`HYDRAULIC_SEPARATION`.
- **the mass behind the dampers** (complete system only): the mass follows the pistons
  with the time constant ``m/(d1 + d2)``, also treated as instantaneous:
  ``L <= ((d1 + d2)/m) /`` :data:`MASS_SEPARATION`.

Each adaptive estimate is an integrator on its loop's error, so loop and estimate form
the pair ``s^2 + L s + g``; the rule sets ``g = L^2/4``: both modes at ``L/2``, damping 1,
so no estimate mode is faster or less damped than the loop it sits in.

The rig designs' leakage estimates (``Chat``) take their own gain ``g_C = w(L) g``. A leakage
deviation the constant ``Qhat`` cannot hold (it changes with the direction of travel) is a
flow bias ``b`` that the loop alone rejects to an error of about ``b/L``; the estimate is
needed only where that error is too large, i.e. where ``1/L`` is large, and where the loop
rejects it alone the estimate only adds an integral action on the move's own transient
(it learns from the step's error, which is not leakage). So ``w`` is a smoothstep in the
rejection error's scale ``1/L``: ``w = 1`` for ``L <=`` :data:`LEAKAGE_FULL_BELOW`, ``w = 0``
for ``L >=`` :data:`LEAKAGE_OFF_ABOVE`, and between them, with
``s = (1/L - 1/L_off)/(1/L_full - 1/L_off)``, ``w = s^2 (3 - 2 s)`` (continuous with its
slope at both ends, so a point moving through the range sees no jump in any gain). The
estimate's regressor vanishes at the hold, where the pair above is placed, so ``g_C`` moves
nothing of the linearisation there.

What the loop cannot do, the reference does (:func:`reference_lead`): the rig's lags are
known, so the law evaluates the reference where each signal actually is. The measurement
it reads is ``delay`` samples old: the error is taken against the reference that old,
``r(t - T_m)``, ``T_m = delay/f_s``. The spool it commands arrives through the hold (half a
sample, ``h = 1/(2 f_s)``) and the valve's second-order lag: the velocity it asks is led by
their inverse, ``(1 + 2 zeta_v s/omega_v + s^2/omega_v^2)(1 + h s + h^2 s^2/2)`` to second
order, ``r1 -> r1 + T_v r2 + T_v2 r3``. Neither changes the loop: the feedback still sees
the whole dead time, which is why the bandwidth above still counts the valve.

At the range's limits (valve 10-150 Hz of damping 0.5-0.9, 250 Hz-5 kHz, 1-5 samples): the
dead time is longest at a 10 Hz valve of damping 0.9, 250 Hz and 5 samples (51 ms, ``L`` =
3.9 1/s: the loop rejects disturbances only, the tracking is the lead's; ``g_C = g``); at a
150 Hz valve and 5 kHz the oil column binds (``omega_h/20``), and for the complete system the mass
(50 1/s) wherever the dead time is below 4 ms; an instantaneous valve or a continuous
controller drops its terms from the dead time and from the lead (``T_v = T_v2 = T_m = 0``
in the ideal loop). ``g_C`` is ``g`` at every valve of 30 Hz or slower at up to 1 kHz and zero
at every servo valve of 60 Hz or faster from 1 kHz with one sample (the rig preset, 80 Hz at
1 kHz: ``L`` = 46.7 1/s; its robust grid's slowest loop, 60 Hz at 1 kHz: 38.4 1/s) and in the
ideal loop (the oil column's ``L`` = 107 1/s, the mass's 50 1/s).

The reduced design's pressure guard (``nhm_sym.designs.ours.pressure_guard``) takes its creep
threshold from the rule too (:func:`guard_speed`): the guard must open the rod side before
both chambers have emptied. Its creep is read on the velocity the law asks, which the lead
already shifts by the valve's and the hold's lag; what that shift leaves out (the delay, and
the slower chambers' response through a slower valve) still grows with the dead time, so the
slower the rig the earlier in the tail it must act: ``v_guard =`` :data:`GUARD_SPEED`
``max(1, (T_d/T_d,preset)^(1/3))``, the rig preset's threshold and, on a slower rig, faster
by the cube root of the dead times' ratio (13.4 mm/s at a 10 Hz valve of damping 0.9 at
1 kHz, 15.9 mm/s at 250 Hz and 5 samples).

Pure numbers of the parameters and the rig; the designs take their defaults from it at
the ``rig`` preset, and the simulator applies it to the scenario a user runs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from .errors import ParameterError
from .params import Parameters

__all__ = [
    "GUARD_SPEED",
    "HYDRAULIC_SEPARATION",
    "LEAKAGE_FULL_BELOW",
    "LEAKAGE_OFF_ABOVE",
    "MASS_SEPARATION",
    "PHASE_BUDGET",
    "RigLimits",
    "guard_speed",
    "hydraulic_frequency",
    "leakage_weight",
    "loop_bandwidth",
    "reference_lead",
    "rig_gains",
    "rule_gains",
]

PHASE_BUDGET = 0.2
"""rad (11 deg): the phase the rig's dead time may take from a loop at its bandwidth. The
rest of a first-order loop's 90 deg is margin for what the rule does not model (the valve's
second-order roll-off, the oil column, the noise filter of a rig's sensors)."""

HYDRAULIC_SEPARATION = 20.0
"""A loop at most a twentieth of the hydraulic natural frequency: there the oil column's
compliance moves the flow-to-velocity gain by about ``(L/omega_h)^2`` = 0.25 %. At a tenth,
the reduced design's ideal loop (where this limit binds) came near its 2 % overshoot target
(docs/rig-designs.md)."""

MASS_SEPARATION = 4.0
"""A loop at most a quarter of the mass's damper pole ``(d1 + d2)/m``: the phase the
neglected lag takes, ``atan(1/4)`` = 14 deg at the loop's bandwidth, is the delay budget's
size again."""


LEAKAGE_OFF_ABOVE = 36.0
"""1/s: at and above this loop gain the leakage estimates' gain is zero. Below the robust
grid's slowest loop (60 Hz valve, 1 kHz, one sample: 38.4 1/s), whose every point met every
step target with the flow bias alone: there ``b/L`` is within the targets and the estimate
would only learn from the step's transient (docs/valve_range.md)."""

LEAKAGE_FULL_BELOW = 24.0
"""1/s: at and below this loop gain the leakage estimates take the full ``g``. Above the
30 Hz valve's loop at 1 kHz (22.4 1/s), where the flow bias alone left 4x the sines' RMS
target on the high-leakage corner (``b/L`` with ``L`` half the grid's)."""


def leakage_weight(L: float) -> float:
    """``w(L)`` in [0, 1], the leakage estimates' share of ``g`` (see the module): a
    smoothstep in ``1/L`` from 1 at :data:`LEAKAGE_FULL_BELOW` to 0 at
    :data:`LEAKAGE_OFF_ABOVE`."""
    if L <= LEAKAGE_FULL_BELOW:
        return 1.0
    if L >= LEAKAGE_OFF_ABOVE:
        return 0.0
    s = (1 / L - 1 / LEAKAGE_OFF_ABOVE) / (1 / LEAKAGE_FULL_BELOW - 1 / LEAKAGE_OFF_ABOVE)
    return s * s * (3 - 2 * s)


@dataclass(frozen=True)
class RigLimits:
    """What limits a loop: sample rate (Hz; None for a continuous controller), delay (samples),
    servo valve bandwidth (Hz; None for an instantaneous spool) and damping."""

    sample_rate: float | None = 1000.0
    delay: int = 1
    valve_bandwidth: float | None = 80.0
    valve_damping: float = 0.7

    def __post_init__(self) -> None:
        for name in ("sample_rate", "valve_bandwidth"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ParameterError(f"{name} = {v!r} must be a finite number > 0 or None")
        if isinstance(self.delay, bool) or not isinstance(self.delay, int) or self.delay < 0:
            raise ParameterError(f"delay = {self.delay!r} must be an integer >= 0")
        z = self.valve_damping
        if not (isinstance(z, (int, float)) and math.isfinite(z) and z > 0):
            raise ParameterError(f"valve_damping = {z!r} must be a finite number > 0")
        if self.delay and self.sample_rate is None:
            raise ParameterError("a delay in samples needs a sample_rate")

    def dead_time(self) -> float:
        """s: ``(delay + 1/2)/f_s + 2 zeta_v/omega_v``, the loop's equivalent dead time."""
        t = 0.0 if self.sample_rate is None else (self.delay + 0.5) / self.sample_rate
        if self.valve_bandwidth is not None:
            t += 2 * self.valve_damping / (2 * math.pi * self.valve_bandwidth)
        return t


def hydraulic_frequency(params: Parameters, cylinder: int = 1, y: float = 0.0) -> float:
    """Natural frequency of a piston on its two oil columns, rad/s.

    ``omega_h = sqrt(beta A^2 (1/V_pis + phi^2/V_rod) / m_i)`` with ``V_pis = A (y0 + y)``
    and ``V_rod = phi A (y0 - y)`` (eq. 6); the spring ``k_i`` adds ~1e-5 of it. At
    Table II and mid-stroke: 2143 rad/s (341 Hz).
    """
    A = params.value(f"A{cylinder}")
    phi = params.value(f"phi{cylinder}")
    y0 = params.value(f"y0{cylinder}")
    m = params.value(f"m{cylinder}")
    s = 1.0 if cylinder == 1 else -1.0
    v_pis = A * (y0 + s * y)
    v_rod = phi * A * (y0 - s * y)
    k_h = params.beta * A**2 * (1 / v_pis + phi**2 / v_rod)
    return math.sqrt(k_h / m)


def loop_bandwidth(limits: RigLimits, params: Parameters, mass: bool) -> float:
    """1/s: the fastest loop the three limits allow (``mass``: the complete system's)."""
    rates = [min(hydraulic_frequency(params, i) for i in (1, 2)) / HYDRAULIC_SEPARATION]
    t = limits.dead_time()
    if t > 0:
        rates.append(PHASE_BUDGET / t)
    if mass:
        damper = (params.value("d1") + params.value("d2")) / params.value("m")
        rates.append(damper / MASS_SEPARATION)
    return min(rates)


GUARD_SPEED = 7e-3
"""m/s: the pressure guard's creep threshold at the rig preset (80 Hz, 1 kHz, one sample):
the tail of a 10 mm step's last half millimetre; a faster one stops the piston earlier and
costs the preset's peak error, a slower one lets the chambers sink below 1 bar at a 30 Hz
valve (docs/valve_range.md, the pressure guard)."""


def guard_speed(limits: RigLimits) -> float:
    """m/s: the pressure guard's creep threshold on ``limits`` (see the module):
    :data:`GUARD_SPEED` times ``max(1, (T_d/T_d,preset)^(1/3))``, the dead times
    :meth:`RigLimits.dead_time` of ``limits`` and of the rig preset (``RigLimits()``). The
    power was chosen on the valve range (docs/valve_range.md, the pressure guard): a
    smaller one lets the chambers of some slow valves' runs sink below 1 bar, a larger one
    stops the 10 Hz valves' steps early enough to cost their settling."""
    ratio = limits.dead_time() / RigLimits().dead_time()
    return GUARD_SPEED * max(1.0, ratio ** (1 / 3))


def reference_lead(limits: RigLimits) -> dict[str, float]:
    """What the law shifts the reference by (see the module): ``Tm`` (s), the measurement's
    age; ``Tv`` (s) and ``Tv2`` (s^2), the lead of the commanded velocity through the hold
    and the valve, the first two coefficients of the inverse of their lags."""
    hold = 0.0 if limits.sample_rate is None else 0.5 / limits.sample_rate
    age = 0.0 if limits.sample_rate is None else limits.delay / limits.sample_rate
    a1 = a2 = 0.0
    if limits.valve_bandwidth is not None:
        w = 2 * math.pi * limits.valve_bandwidth
        a1, a2 = 2 * limits.valve_damping / w, 1 / w**2
    # (1 + a1 s + a2 s^2)(1 + hold s + hold^2 s^2 / 2), to second order in s
    return {"Tm": age, "Tv": a1 + hold, "Tv2": a2 + a1 * hold + hold**2 / 2}


def rig_gains(limits: RigLimits, params: Parameters | None = None,
              mass: bool = False) -> dict[str, float]:  # fmt: skip
    """The loop gain ``L`` (1/s), the adaptation gain ``g = L^2/4`` (1/s^2), the leakage
    estimates' gain ``gC = w(L) g`` (1/s^2, :func:`leakage_weight`), the reference's lead
    (:func:`reference_lead`: ``Tm``, ``Tv``, ``Tv2``) and the pressure guard's creep
    threshold ``v_guard`` (m/s, :func:`guard_speed`) of a rig design."""
    L = loop_bandwidth(limits, params or Parameters(), mass)
    g = L**2 / 4
    return ({"L": L, "g": g, "gC": leakage_weight(L) * g} | reference_lead(limits)
            | {"v_guard": guard_speed(limits)})  # fmt: skip


def rule_gains(gain_rule: Mapping[str, str], limits: RigLimits,
               params: Parameters | None = None) -> dict[str, float]:  # fmt: skip
    """A design's gains from the rule: ``gain_rule`` maps each gain to the rule's output it
    takes (``"L"``, ``"g"``, ``"gC"``, the lead's ``"Tm"``, ``"Tv"``, ``"Tv2"``, the guard's
    ``"v_guard"``), and
    ``"mass": "yes"`` applies the complete system's limit."""
    rule = rig_gains(limits, params, mass=gain_rule.get("mass") == "yes")
    return {k: rule[v] for k, v in gain_rule.items() if k != "mass"}
