"""Step-response and rig metrics, defined once for the sweep, the targets, the figures,
the rig table, the demo and the tests."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import sim
from ..params import Parameters
from ..signals import StepSignal
from . import oscillation
from .runs import STEP

__all__ = [
    "LIMIT_CYCLE_THRESHOLD",
    "SETTLING_BAND",
    "RigMetrics",
    "StepMetrics",
    "peak_tracking_error",
    "rig_metrics",
    "step_metrics",
]

LIMIT_CYCLE_THRESHOLD = 1e-6
"""m RMS of the tracked output over the last second: a limit cycle smaller than the rig's
1 um position resolution is below what its sensors could show."""

SETTLING_BAND = 0.02
"""The settling band, relative to the step: 2 %."""


@dataclass(frozen=True)
class StepMetrics:
    """What a step response did, in SI units; ``settling`` is ``inf`` if it never settled."""

    final_error: float
    settling: float
    overshoot: float
    peak_error: float
    peak_pressure: float
    min_pressure: float
    max_spool: float
    completed: bool


def peak_tracking_error(result: sim.SimulationResult, output: str) -> float:
    """m, the largest ``|y - r|`` of the tracked ``output`` over the run (any reference)."""
    return float(np.max(np.abs(result[output] - result["r_d0"])))


def step_metrics(result: sim.SimulationResult, output: str, step: StepSignal = STEP) -> StepMetrics:
    """Final error, 2 % settling time, overshoot, pressures and spool of a step response.

    The final error is ``|y(t_end) - (initial + amplitude)|``; the settling time is the
    first time after which ``y`` stays within 2 % of the step of the final value (``inf``
    if the run stopped early or ``y`` is outside the band at the end); the overshoot is
    the largest excursion beyond the final value, relative to the step.
    """
    t = result.t
    y = result[output]
    target = step.initial + step.amplitude
    dev = y - target
    band = SETTLING_BAND * abs(step.amplitude)
    outside = np.nonzero(np.abs(dev) > band)[0]
    completed = result.completed
    if not completed or (len(outside) and outside[-1] == len(t) - 1):
        settling = math.inf
    elif len(outside) == 0:
        settling = float(t[0])
    else:
        settling = float(t[outside[-1] + 1])
    sign = 1.0 if step.amplitude >= 0 else -1.0
    overshoot = max(0.0, float(np.max(sign * dev))) / abs(step.amplitude)
    pressures = [
        result[n] for n, u in zip(result.names["states"], result.units["states"], strict=True)
        if u == "Pa"
    ]  # fmt: skip
    p = np.vstack(pressures)
    return StepMetrics(
        final_error=float(abs(dev[-1])) if completed else math.inf,
        settling=settling,
        overshoot=overshoot,
        peak_error=peak_tracking_error(result, output),
        peak_pressure=float(np.max(p)),
        min_pressure=float(np.min(p)),
        max_spool=float(np.max(np.abs(result.inputs))),
        completed=completed,
    )


@dataclass(frozen=True)
class RigMetrics:
    """What a rig engineer reads off a run, SI units (m, s, Pa, Hz).

    ``step``: :class:`StepMetrics`. Over the last second (:mod:`.oscillation`):
    ``jitter_step``/``jitter_std``: the spool's RMS sample-to-sample change and standard
    deviation (the spool position of a valve plant, else the command), the worst spool;
    ``jitter_frequency``: its dominant frequency; ``ripple``: the largest standard
    deviation of a chamber pressure; ``limit_cycle``: a sustained oscillation of the
    tracked output above :data:`LIMIT_CYCLE_THRESHOLD`, ``cycle_frequency`` its line.
    ``saturation``: s the command spends at the stroke ``xv_max`` over the whole run. The
    oscillation fields are NaN/None/False for a run that stopped early (no last second
    of a running loop to read). ``command_jitter_step``/``command_jitter_std``: the same
    jitter of the controller's command itself (the worst command; the spool's above is
    the command's without a valve).
    """

    step: StepMetrics
    jitter_step: float
    jitter_std: float
    jitter_frequency: float | None
    ripple: float
    limit_cycle: bool
    cycle_frequency: float | None
    saturation: float
    command_jitter_step: float = math.nan
    command_jitter_std: float = math.nan


def _uniform(t: np.ndarray) -> int:
    """How many leading samples are uniformly spaced (a grid's appended ``t_end`` is not)."""
    if len(t) < 3:
        return len(t)
    dt = t[1] - t[0]
    bad = np.nonzero(np.abs(np.diff(t) - dt) > oscillation.UNIFORM_REL * dt)[0]
    return len(t) if len(bad) == 0 else int(bad[0]) + 1


def rig_metrics(
    result: sim.SimulationResult,
    output: str,
    step: StepSignal = STEP,
    params: Parameters | None = None,
) -> RigMetrics:
    """Every metric of :class:`RigMetrics` for one run: the one function every caller uses."""
    params = params or Parameters()
    sm = step_metrics(result, output, step)
    n = _uniform(result.t)
    t = result.t[:n]
    states = result.names["states"]
    spools: list[str] = [s for s in ("xv1", "xv2") if s in states]
    spools = spools or list(result.names["inputs"])
    commands = result.inputs[:n]
    saturation = max(
        (oscillation.time_in_saturation(t, commands[:, i], params.xv_max)
         for i in range(commands.shape[1])), default=0.0,
    ) if n >= 4 else 0.0  # fmt: skip
    if not result.completed or n < 4:
        return RigMetrics(sm, math.nan, math.nan, None, math.nan, False, None, saturation)
    jit = max((oscillation.spool_jitter(t, result[s][:n]) for s in spools), key=lambda j: j.std)
    cmd = max((oscillation.spool_jitter(t, commands[:, i]) for i in range(commands.shape[1])),
              key=lambda j: j.std)  # fmt: skip
    pressures = [nm for nm, u in zip(states, result.units["states"], strict=True) if u == "Pa"]
    ripple = max(oscillation.pressure_ripple(t, result[p][:n]).std for p in pressures)
    cycle = oscillation.limit_cycle(t, result[output][:n], LIMIT_CYCLE_THRESHOLD)
    return RigMetrics(sm, jit.rms_step, jit.std, jit.frequency, ripple, cycle.present,
                      cycle.frequency if cycle.present else None, saturation, cmd.rms_step,
                      cmd.std)  # fmt: skip
