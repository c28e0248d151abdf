"""The text ``nhm-sym analyze`` prints: the slowest poles, each loop's margins, the limits."""

from __future__ import annotations

import dataclasses
import math
import pathlib
from collections.abc import Mapping

from ..analysis.limits import Limit, delay_limit, rate_limit, valve_limit
from ..analysis.linear import (
    FIXED_POINT_TOL,
    Linear,
    Pole,
    hold_point,
    linearise,
    margins,
    poles,
    radius_tolerance,
    residual,
)
from ..analysis.loopmap import Sampling, build, sampling_of
from ..errors import ParameterError
from ..manifest import designs
from ..params import Parameters
from ..rig import Rig
from ..sim.gain_rules import ruled_gains
from ..sim.scenario import MAX_VALVE_BANDWIDTH, RIG_VALVE_BANDWIDTH, SCENARIOS, Scenario

__all__ = [
    "DEFAULT_RATE",
    "MAX_ANALYSIS_DELAY",
    "MAX_ANALYSIS_RATE",
    "FIXED_POINT_TOL",
    "ON_CIRCLE",
    "analysis_gains",
    "analyze_hold",
    "analyze_report",
    "check_sampling",
    "resolve_sampling",
    "sampled_scenario",
]

DEFAULT_RATE = 1000.0
"""Hz, the sample rate analysed when neither a scenario nor a rate is given (the rig's)."""


MAX_ANALYSIS_RATE = 1e6
"""Hz: the fastest sampling analysed. A pole of the loop's slowest modes (a few hertz)
moves ``|z|`` by ``2 pi f T`` a sample: far above this rate it comes within the rounding
of the circle (:func:`~nhm_sym.analysis.jacobian.radius_tolerance`) and the verdict cannot
tell a decaying mode from a marginal one."""

MAX_ANALYSIS_DELAY = 100
"""Samples: the longest delay analysed. The one-step map carries every delayed sample's
readings as states, so its dense Jacobian grows with the square of the delay and its
eigenvalues with the cube; a fieldbus delays a few samples."""


def check_sampling(sampling: Sampling) -> None:
    """A sampling the analysis can judge, or a ParameterError naming the setting, its value
    and its flag: a rate up to :data:`MAX_ANALYSIS_RATE`, a delay up to
    :data:`MAX_ANALYSIS_DELAY`, a valve up to the simulator's
    :data:`~nhm_sym.sim.scenario.MAX_VALVE_BANDWIDTH`."""
    if sampling.rate > MAX_ANALYSIS_RATE:
        raise ParameterError(f"analyze: rate = {sampling.rate:g} Hz (--rate) is above "
                             f"{MAX_ANALYSIS_RATE:g} Hz (MAX_ANALYSIS_RATE): its poles are "
                             "within rounding of z = 1")  # fmt: skip
    if sampling.delay > MAX_ANALYSIS_DELAY:
        raise ParameterError(f"analyze: delay = {sampling.delay} samples (--delay) is more than "
                             f"{MAX_ANALYSIS_DELAY} (MAX_ANALYSIS_DELAY)")  # fmt: skip
    fv = sampling.valve_bandwidth
    if fv is not None and fv > MAX_VALVE_BANDWIDTH:
        raise ParameterError(f"analyze: valve bandwidth = {fv:g} Hz (--valve-bandwidth) is "
                             f"above {MAX_VALVE_BANDWIDTH:g} Hz (MAX_VALVE_BANDWIDTH)")  # fmt: skip


def sampled_scenario(sampling: Sampling) -> Scenario:
    """The sampled :class:`Scenario` a :class:`Sampling` is (the inverse of
    :func:`~nhm_sym.analysis.loopmap.sampling_of` for what the gain rule reads: rate, delay,
    valve), a few samples long (the analysis runs none)."""
    valve = sampling.valve_bandwidth is not None
    t_end = (sampling.delay + 4) / sampling.rate
    return Scenario(
        t_end=t_end, output_step=t_end, control_rate=sampling.rate,
        delay_samples=sampling.delay, velocity_sensors=sampling.velocity_sensors,
        valve=valve, valve_bandwidth=sampling.valve_bandwidth,
        valve_damping=sampling.valve_damping if valve else None,
    )  # fmt: skip


def analysis_gains(design: str, sampling: Sampling,
                   rig: Rig | None = None) -> Mapping[str, float] | None:  # fmt: skip
    """The design constants ``analyze`` linearises with: what every run of ``design`` at
    this sampling takes, the gain rule applied by :func:`nhm_sym.sim.gain_rules.ruled_gains`
    as :func:`nhm_sym.sim.prepare` applies it (None: the emitted defaults, a design without
    a rule); ``rig``: at its parameters, over its preload (:func:`nhm_sym.sim.on_rig`'s)."""
    params = Parameters() if rig is None else rig.params
    preload = {} if rig is None else rig.preload_gains(design)
    return ruled_gains(designs()[design], sampled_scenario(sampling), params, preload or None)


def analyze_hold(design: str, sampling: Sampling, position: float = 0.0,
                 rig: Rig | None = None) -> Linear:  # fmt: skip
    """The sampled loop of ``design`` linearised at its hold at ``position`` (m), settled onto
    the loop's fixed point there, with :func:`analysis_gains`; ``rig``: on that rig file's
    rig, its parameters for the plant and the law."""
    gains = analysis_gains(design, sampling, rig)
    nominal = None if rig is None else rig.params
    loop = build(design, sampling, nominal=nominal, gains=gains)
    return linearise(loop, hold_point(loop, position, nominal=nominal, gains=gains))


ON_CIRCLE = 5e-7
"""A pole whose ``|z|`` is within this of 1 prints as 1.000000 in the table (6 digits): it
is marked and its distance to the circle given, since the digits shown cannot say."""


def _pole_lines(lin: Linear, count: int) -> list[str]:
    """The ``count`` slowest-decaying poles (a conjugate pair or a repeated pole once), said
    to be a subset when they are; each within :data:`ON_CIRCLE` of the circle marked."""
    distinct: list[Pole] = []
    seen: set[tuple[float, float]] = set()
    for p in poles(lin):
        key = (round(p.z.real, 12), round(abs(p.z.imag), 12))
        if key not in seen:
            seen.add(key)
            distinct.append(p)
    shown = distinct[:count]
    subset = (
        f"the {len(shown)} slowest-decaying of {len(distinct)} distinct"
        if len(shown) < len(distinct)
        else f"all {len(distinct)} distinct"
    )
    lines = [
        f"poles (continuous equivalent ln(z)/T): {subset} of the {len(lin.loop.names)} "
        "eigenvalues (a conjugate pair or a repeated pole listed once):",
        "  |z|        z                      f (Hz)    damping",
    ]
    near = False
    for p in shown:
        z = f"{p.z.real:+.6f}{'+-' if p.z.imag else '  '}{abs(p.z.imag):.6f}j"
        f = "inf" if math.isinf(p.frequency) else f"{p.frequency:9.2f}"
        note = ""
        if abs(p.magnitude - 1.0) <= ON_CIRCLE:
            near = True
            note = f"   |z| - 1 = {p.magnitude - 1.0:+.1e}"
        lines.append(f"  {p.magnitude:.6f}   {z:<22} {f:>9}   {p.damping:+.3f}{note}")
    if near:
        lines.append(
            "  a pole at |z| = 1.000000 is on the unit circle to the digits shown: a mode "
            "that neither grows nor decays visibly (a LuGre bristle at rest, a position the "
            "hold does not pin); the verdict counts |z| <= 1 + "
            f"{radius_tolerance(lin):.1e} (the Jacobian's and the eigenvalues' rounding) as not "
            "unstable"
        )
    return lines


def _gains_line(design: str, gains: Mapping[str, float] | None) -> str:
    """Which design constants the analysis used (those the rule or the rig set; the rest
    are the emitted defaults)."""
    if not gains:
        return "gains: the emitted defaults (the design has no gain rule)"
    rule = designs()[design].gain_rule
    ruled = ", ".join(f"{k} = {v:.6g}" for k, v in gains.items() if k in rule)
    rest = ", ".join(f"{k} = {v:.6g}" for k, v in gains.items() if k not in rule)
    parts = [f"the gain rule at this sampling (nhm_sym.sim.gain_rules, as every run's): {ruled}"
             if ruled else "", f"the rig's preload {rest}" if rest else ""]  # fmt: skip
    return "gains: " + "; ".join(p for p in parts if p) + "; the rest the emitted defaults"


def _settled_lines(lin: Linear, res: float) -> list[str]:
    """What the linearisation point is: the loop's fixed point (and the estimates it holds
    the plant with, if any are not zero), or a point that is not one."""
    if res > FIXED_POINT_TOL:
        return [
            "  NOT a fixed point of the loop: from the hold with zero estimates Newton found no "
            "equilibrium near it (the law does not hold this state): the poles are the map's "
            "local linearisation, not an equilibrium's"
        ]
    loop = lin.loop
    n_x = len(loop.names) - loop.n_estimates - len(loop.sensed) * loop.sampling.history
    at = slice(n_x, n_x + loop.n_estimates)
    held = [(n, float(v), u) for n, v, u in zip(loop.names[at], lin.point.s[at], loop.units[at],
                                               strict=True) if v != 0.0]  # fmt: skip
    if not held:
        return []
    shown = ", ".join(f"{n} = {v:.4g} {u}".rstrip() for n, v, u in held)
    return [f"  the loop's fixed point: the law holds the plant there with {shown} (its "
            "integral action on the bias of the model it inverts)"]  # fmt: skip


def _gain_margin(gain: float) -> str:
    """A gain margin as the factor the loop gain may grow by, and in dB (the Bode plot's)."""
    if not math.isfinite(gain) or gain <= 0:
        return f"{gain:g}"
    return f"{gain:.3g} ({20 * math.log10(gain):+.1f} dB)"


def _limit_line(lim: Limit) -> str:
    value = "none in range" if lim.value is None else f"{lim.value:g} {lim.unit}"
    return f"  {lim.note}: {value} (bracket {lim.bracket})"


def resolve_sampling(
    scenario: str | None = None,
    rate: float | None = None,
    delay: int | None = None,
    valve_bandwidth: float | None = None,
    valve_damping: float | None = None,
    velocity_sensors: bool | None = None,
) -> Sampling:
    """The sampling the report analyses: the preset ``scenario`` through
    :func:`~.loopmap.sampling_of` (None: :data:`DEFAULT_RATE`, no delay, no valve,
    velocities measured), each setting given here replacing the scenario's (a continuous
    preset, ``ideal``, needs the ``rate``)."""
    if scenario is None:
        base = Sampling(DEFAULT_RATE)
    elif scenario not in SCENARIOS:
        raise ParameterError(f"analyze: unknown scenario {scenario!r}; known: {list(SCENARIOS)}")
    else:
        preset = SCENARIOS[scenario]
        if rate is not None and not preset.sampled:  # a continuous preset, sampled at rate
            preset = dataclasses.replace(preset, control_rate=rate)
        base = sampling_of(preset)
    return dataclasses.replace(
        base,
        rate=base.rate if rate is None else rate,
        delay=base.delay if delay is None else delay,
        valve_bandwidth=base.valve_bandwidth if valve_bandwidth is None else valve_bandwidth,
        valve_damping=base.valve_damping if valve_damping is None else valve_damping,
        velocity_sensors=base.velocity_sensors if velocity_sensors is None else velocity_sensors,
    )


def analyze_report(
    design: str,
    rate: float | None = None,
    delay: int | None = None,
    valve_bandwidth: float | None = None,
    valve_damping: float | None = None,
    velocity_sensors: bool | None = None,
    position: float = 0.0,
    count: int = 8,
    limits: bool = False,
    bode: pathlib.Path | None = None,
    scenario: str | None = None,
    rig: Rig | None = None,
) -> str:
    """The poles (the ``count`` slowest-decaying, conjugates once), each loop's margins and,
    with ``limits``, the stability limits in rate, delay and valve bandwidth; ``bode``: a
    PNG of each loop's Bode plot written there. The sampling: :func:`resolve_sampling`, or
    ``rig``'s (a rig file's: its rate, delay, valve and velocity sensors, its parameters and
    the gain rule there; the sampling options are then refused, the file sets them)."""
    if rig is None:
        s = resolve_sampling(scenario, rate, delay, valve_bandwidth, valve_damping,
                             velocity_sensors)  # fmt: skip
    else:
        given = {"rate": rate, "delay": delay, "valve_bandwidth": valve_bandwidth,
                 "valve_damping": valve_damping, "velocity_sensors": velocity_sensors}  # fmt: skip
        clash = [k for k, v in given.items() if v is not None]
        if clash:
            raise ParameterError(f"analyze: {', '.join(clash)}: the rig file {rig.source} "
                                 "sets the sampling; change it there")  # fmt: skip
        s = sampling_of(rig.scenario(1.0), rig.params)
        scenario = f"rig file {rig.name}"
    check_sampling(s)
    rate, delay, valve_damping = s.rate, s.delay, s.valve_damping
    gains = analysis_gains(design, s, rig)
    lin = analyze_hold(design, s, position, rig)
    valve = (
        "none"
        if s.valve_bandwidth is None
        else f"{s.valve_bandwidth:g} Hz, damping {s.valve_damping:g} ({lin.loop.plant_function})"
    )
    res = float(abs(residual(lin.loop, lin.point)).max())
    where = "" if scenario is None else f" (scenario {scenario})"
    lines = [
        f"design {design} on {lin.loop.plant}{where}, {rate:g} Hz, delay {delay} sample(s), "
        f"valve {valve}, velocity "
        f"{'measured' if s.velocity_sensors else 'by backward difference'}",
        f"{lin.point.label}: {len(lin.loop.names)} states, fixed-point residual {res:.1e} "
        f"(scaled), {'STABLE' if lin.stable else 'UNSTABLE'}",
        *_settled_lines(lin, res),
        _gains_line(design, gains),
        *_pole_lines(lin, count),
        "loop margins (broken at each spool command, the others closed; gain margin: the "
        "factor the loop gain may grow by, and in dB):",
        "  command  gain margin        phase margin (deg)  stability margin  f_pc (Hz)  f_gc (Hz)",
    ]
    for m in margins(lin):
        lines.append(
            f"  {m.command:<8} {_gain_margin(m.gain):<17}  {m.phase:18.2f}  {m.stability:16.3g}"
            f"  {m.f_phase_crossover:9.2f}  {m.f_gain_crossover:9.2f}"
        )
    if limits:
        nominal = None if rig is None else rig.params
        lines.append("stability limits (the others as above, the gains kept; valve limit "
                     "with the valve on):")  # fmt: skip
        lines.append(_limit_line(rate_limit(design, s, gains=gains, nominal=nominal)))
        lines.append(_limit_line(delay_limit(design, s, gains=gains, nominal=nominal)))
        base = (
            s
            if s.valve_bandwidth is not None
            else dataclasses.replace(s, valve_bandwidth=RIG_VALVE_BANDWIDTH)
        )
        lines.append(_limit_line(valve_limit(design, base, gains=gains, nominal=nominal)))
    if bode is not None:
        from ..plots.analysis import write_bode

        lines.append(f"Bode plot: {write_bode(lin, bode)}")
    return "\n".join(lines)
