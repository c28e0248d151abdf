"""The rig's step targets (issue 12, item 5), each a named constant, and the targets one
step run is judged by.

:class:`RigPointMetrics` holds what the step targets read off a sampled run
(:func:`point_metrics`), :func:`step_checks` compares it with them, and
:func:`step_targets`, :func:`ideal_targets` and :func:`run_targets` make the
:class:`Target` rows; the estimates' hold, the targets of a design and their report are
:mod:`~.rig_targets`'s, which re-exports every name here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import sim
from ..params import Parameters
from ..signals import StepSignal
from .metrics import StepMetrics, rig_metrics, step_metrics
from .runs import STEP
from .targets import PRESSURE_CLEARANCE, TARGET_FINAL_ERROR, TARGET_OVERSHOOT

__all__ = [
    "FINAL_WINDOW",
    "RIG_FINAL_ERROR",
    "RIG_JITTER",
    "RIG_PEAK_ERROR",
    "RigPointMetrics",
    "Target",
    "final_error_mean",
    "ideal_targets",
    "point_metrics",
    "run_targets",
    "step_checks",
    "step_targets",
]

RIG_FINAL_ERROR = 10e-6
"""m, issue 12: the final error, the mean of ``|y - r|`` over the last :data:`FINAL_WINDOW`."""
FINAL_WINDOW = 0.5
"""s, issue 12: the final error is averaged over the last half second (noise averages out)."""
RIG_PEAK_ERROR = 0.3e-3
"""m, issue 12: the largest ``|y - r|`` over the step run."""
RIG_JITTER = 10e-6
"""m, issue 12, no limit cycle: the spool's RMS sample-to-sample change and its standard
deviation over the last second (:func:`~.oscillation.spool_jitter`) each at most this."""


@dataclass(frozen=True)
class Target:
    """One target: its key, what, where (scenario), required, measured (SI) as shown,
    whether met. ``value`` is the number compared (for the pressures the lowest, for the
    estimates the drift)."""

    key: str
    name: str
    scenario: str
    required: str
    value: float
    shown: str
    met: bool


@dataclass(frozen=True)
class RigPointMetrics:
    """The step metrics of a rig run that the targets read (SI units).

    ``final_error``: mean ``|y - r|`` over the last :data:`FINAL_WINDOW`; ``peak_error``:
    max ``|y - r|``; ``jitter_step``/``jitter_std``: the spool's over the last second;
    ``min_pressure``/``peak_pressure``: over every chamber and the run; ``overshoot``:
    relative to the step. A run that stopped early has ``inf`` errors and NaN jitter.
    """

    final_error: float
    peak_error: float
    jitter_step: float
    jitter_std: float
    min_pressure: float
    peak_pressure: float
    overshoot: float
    completed: bool


def final_error_mean(result: sim.SimulationResult, output: str, window: float) -> float:
    """Mean ``|y - r|`` over the last ``window`` s; ``inf`` for a run that stopped early."""
    if not result.completed:
        return math.inf
    keep = result.t >= result.t[-1] - window * (1 + 1e-9)
    return float(np.mean(np.abs(result[output][keep] - result["r_d0"][keep])))


def point_metrics(
    result: sim.SimulationResult,
    output: str,
    params: Parameters | None = None,
    step: StepSignal = STEP,
) -> RigPointMetrics:
    """The metrics the step targets read, of one run (the 3 s step; ``step``: its
    reference, default the targets' 10 mm step)."""
    rm = rig_metrics(result, output, step, params)
    s = rm.step
    return RigPointMetrics(
        final_error=final_error_mean(result, output, FINAL_WINDOW),
        peak_error=s.peak_error if s.completed else math.inf,
        jitter_step=rm.jitter_step,
        jitter_std=rm.jitter_std,
        min_pressure=s.min_pressure,
        peak_pressure=s.peak_pressure,
        overshoot=s.overshoot,
        completed=s.completed,
    )


def step_checks(m: RigPointMetrics, ps: float) -> dict[str, bool]:
    """Each step target of the rig for one run (``ps``: the supply pressure, Pa).

    A NaN (no last second to read) fails its comparison, as it should.
    """
    return {
        "final_error": m.completed and m.final_error <= RIG_FINAL_ERROR,
        "peak_error": m.completed and m.peak_error <= RIG_PEAK_ERROR,
        "jitter_step": m.completed and m.jitter_step <= RIG_JITTER,
        "jitter_std": m.completed and m.jitter_std <= RIG_JITTER,
        "pressures": m.completed
        and PRESSURE_CLEARANCE < m.min_pressure
        and m.peak_pressure < ps - PRESSURE_CLEARANCE,
    }


def _um(v: float) -> str:
    return f"{v * 1e6:.3g} um" if math.isfinite(v) else "- (run stopped)"


def _mm(v: float) -> str:
    return f"{v * 1e3:.3g} mm" if math.isfinite(v) else "- (run stopped)"


def step_targets(m: RigPointMetrics, scenario: str, ps: float) -> tuple[Target, ...]:
    """The rig's step targets of one sampled run's metrics (``scenario``: its label;
    ``ps``: the supply pressure, Pa): final and peak error, spool jitter, pressures."""
    ok = step_checks(m, ps)
    lo, hi = PRESSURE_CLEARANCE / 1e5, (ps - PRESSURE_CLEARANCE) / 1e5
    return (
        Target("final_error", "final error, mean over the last 0.5 s", scenario, "<= 10 um",
               m.final_error, _um(m.final_error), ok["final_error"]),
        Target("peak_error", "peak tracking error", scenario, "<= 0.3 mm", m.peak_error,
               _mm(m.peak_error), ok["peak_error"]),
        Target("jitter_step", "spool jitter, RMS step (last 1 s)", scenario, "<= 10 um",
               m.jitter_step, _um(m.jitter_step), ok["jitter_step"]),
        Target("jitter_std", "spool jitter, std (last 1 s)", scenario, "<= 10 um",
               m.jitter_std, _um(m.jitter_std), ok["jitter_std"]),
        Target("pressures", "pressures", scenario, f"inside ({lo:g}, {hi:g}) bar", m.min_pressure,
               f"{m.min_pressure / 1e5:.3f} .. {m.peak_pressure / 1e5:.2f} bar", ok["pressures"]),
    )  # fmt: skip


def ideal_targets(ideal: StepMetrics) -> tuple[Target, ...]:
    """The ideal loop's targets of one continuous run's step metrics: issue 5's final
    error (at ``t_end``) and overshoot."""
    return (
        Target("ideal_final_error", "final error", "ideal", "<= 10 um", ideal.final_error,
               _um(ideal.final_error), ideal.final_error <= TARGET_FINAL_ERROR),
        Target("ideal_overshoot", "overshoot", "ideal", "<= 2 %", ideal.overshoot,
               f"{ideal.overshoot * 100:.3g} %",
               ideal.completed and ideal.overshoot <= TARGET_OVERSHOOT),
    )  # fmt: skip


def run_targets(
    result: sim.SimulationResult,
    output: str,
    step: StepSignal = STEP,
    params: Parameters | None = None,
    scenario: str = "rig",
) -> tuple[Target, ...]:
    """The targets one step run can be judged by, measured: a sampled run (one with a
    ``control_rate`` in its ``meta``) by the rig's step targets (:func:`step_targets`,
    ``scenario`` its label), a continuous one by the ideal loop's (:func:`ideal_targets`).
    The estimates' hold needs a run of its own (:func:`~.rig_targets.measure_rig_targets`)."""
    params = params or Parameters()
    if result.meta.get("control_rate") is not None:
        return step_targets(point_metrics(result, output, params, step), scenario, params.ps)
    return ideal_targets(step_metrics(result, output, step))
