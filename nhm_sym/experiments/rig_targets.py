"""The rig targets (issue 12, item 5), each a named constant, and their measurement.

A design is measured on its first plant (LuGre) with the targets' plant deviations
(Coulomb friction +20 %, leakage +10 %: :data:`~.runs.TARGET_CASE`), the 10 mm step
through the reference filter, the command limited to the valve's stroke (+-1 mm):

- under the rig scenario (default the ``rig`` preset), one run of ``t_end + hold``
  (3 s + 30 s). The step targets are read off its first ``t_end`` (:func:`head`: the
  sampled loop draws its noise sample by sample, so the first 3 s of the long run are
  the 3 s run), the estimate targets off the hold after it;
- under ``ideal``, the 3 s run of the ideal targets (issue 5's final error, overshoot).

:func:`evaluate` turns those runs into :class:`RigTargets`, every target with its measured
value and whether it is met; :func:`measure_rig_targets` makes the runs; ``nhm-sym
targets`` prints :func:`targets_report`. The step targets' constants, the metrics they
read and the targets one run is judged by are :mod:`~.rig_step_targets`'s (re-exported here).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .. import sim
from ..errors import ParameterError
from ..params import Parameters
from ..rig import Rig
from ..sim.result import GROUPS
from ..sim.scenario import SCENARIOS, Scenario
from .metrics import step_metrics
from .rig_step_targets import (
    FINAL_WINDOW,
    RIG_FINAL_ERROR,
    RIG_JITTER,
    RIG_PEAK_ERROR,
    RigPointMetrics,
    Target,
    final_error_mean,
    ideal_targets,
    point_metrics,
    run_targets,
    step_checks,
    step_targets,
)
from .runs import STEP, T_END, TARGET_CASE, output_of
from .targets import HOLD, estimate_bounds

__all__ = [
    "DRIFT_WINDOW",
    "FINAL_WINDOW",
    "GRID_DESIGNS",
    "TARGET_DESIGNS",
    "RIG_DRIFT_FRACTION",
    "RIG_FINAL_ERROR",
    "RIG_JITTER",
    "RIG_PEAK_ERROR",
    "RigPointMetrics",
    "RigTargets",
    "Target",
    "estimate_excursion",
    "evaluate",
    "final_error_mean",
    "head",
    "measure_rig_targets",
    "point_metrics",
    "ideal_targets",
    "rig_run",
    "run_targets",
    "step_checks",
    "step_targets",
    "targets_markdown",
    "targets_report",
]

DRIFT_WINDOW = 10.0
"""s: the estimates' drift is their change over the last 10 s of the hold."""
RIG_DRIFT_FRACTION = 0.02
"""Bounded estimates (issue 12 says "bounded over a 30 s hold"; made measurable here):
every estimate inside its projection bound over the whole hold, and over the hold's last
:data:`DRIFT_WINDOW` moved by at most 2 % of that bound. The projection alone keeps an
estimate inside its bound in continuous time; the drift says whether it has come to
rest, not merely not yet reached the bound (at 2 % per 10 s an estimate would need 500 s
to cross its range: slower than any loop and than the forgetting of our designs)."""

TARGET_DESIGNS: tuple[str, ...] = ("ours_rig_reduced", "ours_rig", "ours_reduced", "ours")
"""The designs measured against the rig targets by default: our rig designs, and our
ideal-loop designs for comparison."""

GRID_DESIGNS: tuple[str, ...] = ("ours_rig_reduced", "ours_rig")
"""The designs the robust rig grid runs by default: the rig designs."""


@dataclass(frozen=True)
class RigTargets:
    """Every rig and ideal target of one design, measured."""

    design: str
    scenario: str
    targets: tuple[Target, ...]

    @property
    def met(self) -> bool:
        """Whether every target is met."""
        return all(t.met for t in self.targets)


def head(result: sim.SimulationResult, t_end: float) -> sim.SimulationResult:
    """``result`` up to ``t_end`` (s): its samples at ``t <= t_end``; completed if it ran past."""
    n = int(np.searchsorted(result.t, t_end * (1 + 1e-12), side="right"))
    ran_past = result.completed or (result.stop_time is not None and result.stop_time > t_end)
    cut = {g: getattr(result, g)[:n] for g in ("t", *GROUPS)}
    return replace(
        result, **cut, stop_reason=None if ran_past else result.stop_reason,
        stop_time=None if ran_past else result.stop_time,
    )  # fmt: skip


def estimate_excursion(
    result: sim.SimulationResult, bounds: Sequence[float], since: float
) -> float:
    """Largest ``|dhat| / bound`` over the samples at ``t >= since`` (s); ``inf`` if the
    run stopped before ``since`` (nothing was held)."""
    keep = result.t >= since
    if not np.any(keep):
        return math.inf
    if not result.estimates.shape[1]:
        return 0.0
    return float(np.max(np.abs(result.estimates[keep]) / np.asarray(bounds)))


def _drift(result: sim.SimulationResult, bounds: Sequence[float], window: float) -> float:
    """Largest ``|dhat(end) - dhat(end - window)| / bound``; ``inf`` for a stopped run."""
    if not result.completed:
        return math.inf
    i0 = int(np.searchsorted(result.t, result.t[-1] - window * (1 + 1e-9)))
    d = np.abs(result.estimates[-1] - result.estimates[i0]) / np.asarray(bounds)
    return float(np.max(d)) if d.size else 0.0


def evaluate(
    design: str,
    scenario: str,
    long_run: sim.SimulationResult,
    ideal_run: sim.SimulationResult,
    t_end: float = T_END,
    params: Parameters | None = None,
) -> RigTargets:
    """The targets of ``design`` from its rig run of ``t_end`` + the hold and its ideal run.

    ``scenario``: the label of the rig run's scenario. The estimates' bounds are the
    design's projection bounds at the emitted defaults.
    """
    params = params or Parameters()
    out, ps = output_of(design), params.ps
    m = point_metrics(head(long_run, t_end), out, params)
    bounds = estimate_bounds(design)
    hold = float(long_run.meta.get("t_end", long_run.t[-1])) - t_end
    excursion = estimate_excursion(long_run, bounds, t_end)
    drift = _drift(long_run, bounds, DRIFT_WINDOW)
    held = long_run.completed and excursion <= 1.0 and drift <= RIG_DRIFT_FRACTION
    ideal = step_metrics(ideal_run, out, STEP)
    est = f"up to {excursion:.3g} of the bound, drift {drift:.3g} of it" + (
        "" if long_run.completed else f" (stopped: {long_run.stop_reason})"
    )
    rows = (
        *step_targets(m, scenario, ps),
        Target("estimates", f"estimates over a {hold:g} s hold", scenario,
               f"inside the bound, drift <= {RIG_DRIFT_FRACTION:.0%} of it in the last "
               f"{DRIFT_WINDOW:g} s", drift, est, held),
        *ideal_targets(ideal),
    )  # fmt: skip
    return RigTargets(design, scenario, rows)


def rig_run(
    design: str,
    scenario: Scenario,
    t_end: float,
    friction: float = TARGET_CASE["friction"],
    leakage: float = TARGET_CASE["leakage"],
    rig: Rig | None = None,
) -> sim.SimulationResult:
    """One run of ``design`` on its first plant under ``scenario`` for ``t_end`` s: the
    plant's Coulomb friction and leakage off nominal by ``friction``, ``leakage`` (default
    the targets' case), the 10 mm step, the command limited to the stroke, the design's
    default start; compiled (the Python loop's run, or the same update for ROS2).

    ``rig``: on that rig file's rig: a sampled ``scenario`` becomes its loop
    (``simulate(rig=...)``); a continuous one keeps the ideal loop with the rig's
    parameters and preload."""
    plant = sim.designs()[design].plants[0]
    xv_max = Parameters().xv_max if rig is None else rig.params.xv_max
    sc = replace(scenario, t_end=t_end, spool_limit=xv_max, progress=False)
    if rig is not None and not sc.sampled:
        return sim.simulate(plant, design, STEP, sc, friction=friction, leakage=leakage,
                            backend="compiled", params=rig.params,
                            gains=rig.preload_gains(design) or None)  # fmt: skip
    return sim.simulate(plant, design, STEP, sc, friction=friction, leakage=leakage,
                        backend="compiled", rig=rig)  # fmt: skip


def measure_rig_targets(
    design: str,
    scenario: Scenario | str = "rig",
    *,
    t_end: float = T_END,
    hold: float = HOLD,
    label: str | None = None,
    rig: Rig | None = None,
) -> RigTargets:
    """Run ``design`` under ``scenario`` (a preset name or a :class:`Scenario`) for
    ``t_end + hold`` s and under ``ideal`` for ``t_end`` s, and :func:`evaluate` them;
    ``rig``: both on that rig file's rig (:func:`rig_run`), judged at its supply.

    Raises
    ------
    ParameterError
        For an unknown design or preset, ``t_end`` shorter than the last-second windows,
        or a hold shorter than :data:`DRIFT_WINDOW`.
    """
    if design not in sim.designs():
        raise ParameterError(f"targets: unknown design {design!r}; known: {list(sim.designs())}")
    if isinstance(scenario, str):
        if scenario not in SCENARIOS:
            raise ParameterError(
                f"targets: unknown scenario {scenario!r}; known: {list(SCENARIOS)}"
            )
        label, scenario = label or scenario, SCENARIOS[scenario]
    if not (isinstance(t_end, (int, float)) and t_end >= 1.0):
        raise ParameterError(f"targets: t_end = {t_end!r} s must be >= 1 s (the jitter's window)")
    if not (isinstance(hold, (int, float)) and hold >= DRIFT_WINDOW):
        raise ParameterError(f"targets: hold = {hold!r} s must be >= {DRIFT_WINDOW:g} s")
    long_run = rig_run(design, scenario, t_end + hold, rig=rig)
    ideal_run = rig_run(design, SCENARIOS["ideal"], t_end, rig=rig)
    params = None if rig is None else rig.params
    return evaluate(design, label or "scenario", long_run, ideal_run, t_end, params)


def targets_markdown(results: Sequence[RigTargets]) -> str:
    """The targets of each design as one markdown table."""
    lines = [
        "| design | scenario | target | required | measured | met |",
        "|---|---|---|---|---|---|",
    ]
    for r in results:
        lines += [f"| {r.design} | {t.scenario} | {t.name} | {t.required} | {t.shown} | "
                  f"{'yes' if t.met else 'NO'} |" for t in r.targets]  # fmt: skip
    return "\n".join(lines) + "\n"


def targets_report(
    designs: Sequence[str] = TARGET_DESIGNS,
    scenario: Scenario | str = "rig",
    label: str | None = None,
    rig: Rig | None = None,
) -> str:
    """The CLI's ``targets``: every target of each design, measured, and a verdict line each
    (``rig``: on that rig file's rig, :func:`measure_rig_targets`)."""
    results = [measure_rig_targets(d, scenario, label=label, rig=rig) for d in designs]
    lines = [targets_markdown(results).rstrip("\n")]
    for r in results:
        missed = [t.name for t in r.targets if not t.met]
        verdict = (
            "meets every target" if not missed else f"misses {len(missed)}: " + "; ".join(missed)
        )
        lines.append(f"{r.design}: {verdict}")
    return "\n".join(lines)
