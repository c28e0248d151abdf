"""The rig designs over the valve range (issue 26): slow valves, PLC rates, fieldbus delay.

The range is a box: valve bandwidth 10-150 Hz (damping 0.5-0.9), sample rate 250 Hz-5 kHz,
1-5 samples of delay. A *corner* here is one point of it (valve, damping, rate, delay), one
reference (a step through the reference filter, or a sine) and one plant case (Coulomb
friction and leakage off nominal); :func:`run_corner` runs a design there on the rig's
sensors (the ``rig`` preset's noise and resolution, no velocity sensor), the gain rule
applied to the corner as every run applies it, and :func:`corner_metrics` reads the
issue's targets off the run. On a rig file's :class:`~nhm_sym.rig.Rig` the run takes its
parameters (the cases move the plant off them), sensors, preload and supply instead:

- steps: peak ``|y - r|`` <= :data:`PEAK_ERROR`, 2 % settling within :data:`SETTLING`,
  final error (mean over the last :data:`~.rig_step_targets.FINAL_WINDOW`) <= 10 um;
- sines: RMS ``|y - r|`` over the last :data:`SINE_WINDOW` <= :data:`SINE_RMS_ERROR`;
- both: spool jitter <= 10 um, every chamber inside (1 bar, ps - 1 bar), no limit cycle.

A corner's plant is a named case of :data:`~.valve_range_corners.CASES` (Coulomb friction
and leakage off nominal) or, for a point inside the box, a
:class:`~.valve_range_corners.PlantCase` of its own (friction, leakage, bulk modulus and
moving masses off nominal); the controller keeps the nominal values (Table II's, or the rig
file's). Each run draws the sensors' noise from the scenario's ``seed``.

On a step the jitter and the limit cycle are the rig targets' own (:func:`~.metrics.rig_metrics`).
On a sine the spool and the error move with the reference by design, periodically; what the
targets read there is what does not repeat from one period to the next: the difference of
each signal and itself one period earlier, over the last second, divided by ``sqrt(2)``
(the difference of two independent draws of a noise has twice its variance). The spool's
jitter is that difference's RMS sample step and standard deviation; a limit cycle is one
in the error's difference (a cycle locked to the reference's period is its forced response,
which the RMS error target measures), the difference taken over the last
:data:`~.oscillation.LINE_WINDOW` for the cycle's line test.

The linear targets (gain margin >= :data:`~.valve_range_margins.GAIN_MARGIN`, phase
margin >= :data:`~.valve_range_margins.PHASE_MARGIN`) are read by
:func:`~.valve_range_margins.corner_margins` off the sampled loop linearised at the hold
(:mod:`nhm_sym.analysis`) with the gains the rule gives at that point, as a run takes them.

Only the public simulation API is used (:func:`nhm_sym.sim.simulate`, compiled).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..signals import SineSignal, StepSignal
from ..sim.scenario import SCENARIOS
from . import oscillation
from .metrics import LIMIT_CYCLE_THRESHOLD, SETTLING_BAND, rig_metrics
from .rig_step_targets import (
    FINAL_WINDOW,
    RIG_FINAL_ERROR,
    RIG_JITTER,
    RIG_PEAK_ERROR,
    final_error_mean,
)
from .runs import output_of
from .targets import PRESSURE_CLEARANCE
from .valve_range_corners import (
    CASES,
    CORNER_DELAYS,
    CORNER_RATES,
    CORNER_REFERENCES,
    CORNER_VALVES,
    REFERENCES,
    Corner,
    PlantCase,
    corners,
    law_parameters,
    rig_preload,
)
from .valve_range_margins import (
    GAIN_MARGIN,
    PHASE_MARGIN,
    LinearCorner,
    corner_margins,
    margins_met,
)

__all__ = [
    "CASES",
    "CORNER_DELAYS",
    "PlantCase",
    "CORNER_RATES",
    "CORNER_REFERENCES",
    "CORNER_VALVES",
    "Corner",
    "GAIN_MARGIN",
    "margins_met",
    "LinearCorner",
    "PHASE_MARGIN",
    "corner_margins",
    "CornerMetrics",
    "PEAK_ERROR",
    "REFERENCES",
    "SETTLING",
    "SINE_RMS_ERROR",
    "SINE_WINDOW",
    "T_END",
    "checks",
    "corner_metrics",
    "corners",
    "markdown",
    "measure",
    "measure_one",
    "run_corner",
]

PEAK_ERROR = RIG_PEAK_ERROR
"""m, issue 26 (as issue 12): the largest ``|y - r|`` of a step run."""
SETTLING = 0.6
"""s, issue 26: a step settles into its 2 % band within 0.6 s (reference filter as it is)."""
SINE_RMS_ERROR = 50e-6
"""m, issue 26: RMS ``|y - r|`` of a sine run over its last :data:`SINE_WINDOW`."""
SINE_WINDOW = 2.0
"""s, issue 26: the sine's error is read over its last 2 s (the start's transient left out)."""
T_END = 3.0
"""s, every corner's run: the step's targets run (issue 12), and the sine's 2 s window after
one second of start."""


@dataclass(frozen=True)
class CornerMetrics:
    """What one run at one corner did, SI units (m, s, Pa).

    ``peak_error``, ``settling``, ``final_error``: steps (NaN on a sine); ``rms_error``:
    sines (NaN on a step). ``settling`` is ``inf`` if the output never stayed in the band.
    ``supply``: the plant's supply pressure, which the pressure target is judged against
    (a rig file's own; Table II's by default).
    """

    design: str
    corner: Corner
    peak_error: float
    settling: float
    final_error: float
    rms_error: float
    jitter_step: float
    jitter_std: float
    min_pressure: float
    peak_pressure: float
    limit_cycle: bool
    completed: bool
    seed: int = 0
    supply: float = Parameters().ps


def run_corner(design: str, corner: Corner, params: Parameters | None = None, seed: int = 0,
               rig: Rig | None = None) -> sim.SimulationResult:  # fmt: skip
    """``design`` on its first plant at ``corner``: the rig preset's sensors at the corner's
    rate, delay and valve (their noise drawn from ``seed``), the command limited to the
    stroke, ``T_END`` s and the corner's :attr:`~.valve_range_corners.Corner.hold` (the step
    that much later), compiled.

    ``rig`` (a rig file's :class:`~nhm_sym.rig.Rig`, not with ``params``): its physical
    parameters are the law's nominal ones and the plant's before the corner's case moves
    them, its sensors are the run's and its preload the design's; the corner's valve,
    rate and delay stand in for the file's."""
    params = law_parameters(rig, params)
    if design not in sim.designs():
        raise ParameterError(
            f"valve range: unknown design {design!r}; known: {list(sim.designs())}"
        )
    reference = corner.signal
    hold = corner.hold
    base = SCENARIOS["rig"] if rig is None else rig.over(SCENARIOS["rig"])
    scenario = replace(
        base, t_end=T_END + hold, spool_limit=params.xv_max, progress=False,
        control_rate=corner.rate, delay_samples=corner.delay, valve_bandwidth=corner.valve,
        valve_damping=corner.damping, seed=seed,
    )  # fmt: skip
    # a given plant is given whole: the corner's valve is put into it (simulate puts the
    # scenario's valve into the law's parameters only)
    valve = replace(params, f_v=corner.valve, zeta_v=corner.damping)
    gains = rig_preload(rig, design)
    return sim.simulate(sim.designs()[design].plants[0], design, reference, scenario,
                        actual=corner.plant_case.actual(valve), params=params, gains=gains,
                        backend="compiled")  # fmt: skip


def _uniform_head(result: sim.SimulationResult) -> int:
    t = result.t
    dt = t[1] - t[0]
    bad = np.nonzero(np.abs(np.diff(t) - dt) > oscillation.UNIFORM_REL * dt)[0]
    return len(t) if len(bad) == 0 else int(bad[0]) + 1


def _sine_oscillation(
    result: sim.SimulationResult, output: str, frequency: float
) -> tuple[float, float, bool]:
    """Spool jitter (RMS step, std) and limit cycle of what does not repeat period to period."""
    n = _uniform_head(result)
    rate = 1.0 / float(result.t[1] - result.t[0])
    period = rate / frequency
    lag = round(period)
    if abs(period - lag) > 1e-6 * period:
        raise ParameterError(f"valve range: a sine of {frequency:g} Hz is not a whole number of "
                             f"samples at {rate:g} Hz")  # fmt: skip
    window = round(oscillation.WINDOW * rate)
    line = max(window, round(oscillation.LINE_WINDOW * rate))  # the limit cycle's line test
    if n < line + lag + 1:
        raise ParameterError(f"valve range: the run holds {n} samples; its sine needs "
                             f"{line + lag + 1}")  # fmt: skip
    t = result.t[:n]
    states = result.names["states"]
    spools: list[str] = [s for s in ("xv1", "xv2") if s in states]
    spools = spools or list(result.names["inputs"])

    def repeat(x: np.ndarray, span: int = window) -> np.ndarray:
        # the last span + one sample of x less x one period earlier, per sqrt(2)
        x = x[:n]
        return np.asarray((x[n - span - 1 :] - x[n - span - 1 - lag : n - lag]) / math.sqrt(2))

    worst_step, worst_std = 0.0, 0.0
    for s in spools:
        d = repeat(result[s])
        worst_step = max(worst_step, float(np.sqrt(np.mean(np.diff(d) ** 2))))
        worst_std = max(worst_std, float(np.std(d[1:])))
    err = repeat(result[output] - result["r_d0"], line)[1:]
    cycle = oscillation.limit_cycle(t[n - line :], err, LIMIT_CYCLE_THRESHOLD)
    return worst_step, worst_std, cycle.present


def corner_metrics(
    design: str,
    corner: Corner,
    result: sim.SimulationResult,
    params: Parameters | None = None,
    seed: int = 0,
) -> CornerMetrics:
    """The targets' figures of one run at ``corner`` (see the module's docstring); ``seed``:
    the run's noise seed, recorded."""
    params = params or Parameters()
    out = output_of(design)
    ref = corner.signal
    pressures = [n for n, u in zip(result.names["states"], result.units["states"], strict=True)
                 if u == "Pa"]  # fmt: skip
    p = np.vstack([result[n] for n in pressures])
    err = result[out] - result["r_d0"]
    nan = math.nan
    if not result.completed:
        return CornerMetrics(design, corner, math.inf, math.inf, math.inf, math.inf, nan, nan,
                             float(np.min(p)), float(np.max(p)), False, False, seed,
                             params.ps)  # fmt: skip
    if isinstance(ref, StepSignal):
        rm = rig_metrics(result, out, ref, params)
        # a held step's figures are its own: from where it starts, its settling counted
        # from there (during the hold the output sits at the step's start, outside its band)
        moving = result.t >= corner.hold
        t, y = result.t[moving], result[out][moving]
        target = ref.initial + ref.amplitude
        outside = np.nonzero(np.abs(y - target) > SETTLING_BAND * abs(ref.amplitude))[0]
        settling = (float(t[outside[-1] + 1]) - corner.hold if len(outside) else 0.0) if (
            not len(outside) or outside[-1] < len(t) - 1) else math.inf  # fmt: skip
        return CornerMetrics(
            design, corner, float(np.max(np.abs(err[moving]))), settling,
            final_error_mean(result, out, FINAL_WINDOW), nan, rm.jitter_step, rm.jitter_std,
            float(np.min(p)), float(np.max(p)), rm.limit_cycle, True, seed, params.ps,
        )  # fmt: skip
    assert isinstance(ref, SineSignal)
    keep = result.t >= result.t[-1] - SINE_WINDOW * (1 + 1e-9)
    rms = float(np.sqrt(np.mean(err[keep] ** 2)))
    jstep, jstd, cycle = _sine_oscillation(result, out, ref.frequency)
    return CornerMetrics(design, corner, nan, nan, nan, rms, jstep, jstd, float(np.min(p)),
                         float(np.max(p)), cycle, True, seed, params.ps)  # fmt: skip


def checks(m: CornerMetrics) -> dict[str, bool]:
    """Each target of the issue for one corner's run (only those its reference has); the
    pressures inside ``(1 bar, supply - 1 bar)`` of the run's own supply."""
    ps = m.supply
    out = {
        "jitter": m.completed and m.jitter_step <= RIG_JITTER and m.jitter_std <= RIG_JITTER,
        "pressures": m.completed and PRESSURE_CLEARANCE < m.min_pressure
        and m.peak_pressure < ps - PRESSURE_CLEARANCE,
        "no limit cycle": m.completed and not m.limit_cycle,
    }  # fmt: skip
    if m.corner.is_step:
        out |= {
            "peak error": m.peak_error <= PEAK_ERROR,
            "settling": m.settling <= SETTLING,
            "final error": m.final_error <= RIG_FINAL_ERROR,
        }
    else:
        out["rms error"] = m.rms_error <= SINE_RMS_ERROR
    return out


def measure_one(design: str, corner: Corner, seed: int = 0, params: Parameters | None = None,
                rig: Rig | None = None) -> CornerMetrics:  # fmt: skip
    """:func:`corner_metrics` of one run of ``design`` at ``corner``, noise from ``seed``,
    on ``rig`` if given (:func:`run_corner`)."""
    run = run_corner(design, corner, params, seed, rig)
    return corner_metrics(design, corner, run, law_parameters(rig, params), seed)


def measure(
    designs: Iterable[str],
    points: Iterable[Corner],
    params: Parameters | None = None,
    seeds: Sequence[int] = (0,),
) -> list[CornerMetrics]:
    """:func:`corner_metrics` of every design at every corner with every noise seed
    (designs outermost, seeds innermost)."""
    pts = list(points)
    return [measure_one(d, c, s, params) for d in designs for c in pts for s in seeds]


def _cell(m: CornerMetrics) -> str:
    def f(v: float, scale: float, unit: str) -> str:
        return f"{v * scale:.3g} {unit}" if math.isfinite(v) else "inf"

    ok = checks(m)
    bad = [k for k, v in ok.items() if not v]
    if m.corner.is_step:
        head = (f"peak {f(m.peak_error, 1e3, 'mm')}, settle {f(m.settling, 1, 's')}, "
                f"final {f(m.final_error, 1e6, 'um')}")  # fmt: skip
    else:
        head = f"rms {f(m.rms_error, 1e6, 'um')}"
    tail = (f"jitter {m.jitter_step * 1e6:.2g}/{m.jitter_std * 1e6:.2g} um, "
            f"p {m.min_pressure / 1e5:.2f}..{m.peak_pressure / 1e5:.1f} bar"
            + (", limit cycle" if m.limit_cycle else ""))  # fmt: skip
    verdict = "all met" if not bad else "MISSES " + ", ".join(bad)
    return f"{head}; {tail}; {verdict}"


def markdown(rows: Sequence[CornerMetrics]) -> str:
    """One line per design and corner: every target's figure and which are missed."""
    lines = ["| design | valve Hz (zeta) | rate Hz | delay | reference | case | figures |",
             "|---|---|---|---|---|---|---|"]  # fmt: skip
    for m in rows:
        c = m.corner
        lines.append(f"| {m.design} | {c.valve:g} ({c.damping:g}) | {c.rate:g} | {c.delay} | "
                     f"{c.reference_label} | {c.case} | {_cell(m)} |")  # fmt: skip
    return "\n".join(lines) + "\n"
