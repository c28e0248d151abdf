"""The robust grid on the rig (issue 12, item 5): ``nhm-sym sweep --scenario rig``.

Each design runs on its first plant (LuGre) over a grid of the plant's Coulomb friction
(+-20 %) and leakage (+-50 %) off the controller's nominal values, the servo valve's
bandwidth (60-150 Hz) and the controller's sample rate (1-5 kHz), every other setting the
base scenario's (default the ``rig`` preset: one sample of delay, valve damping 0.7,
the rig's sensors, no velocity sensors), the 10 mm filtered step, the command limited
to the stroke. Every point is measured by the rig targets' step metrics
(:func:`~.rig_step_targets.point_metrics`) and checked against their targets
(:func:`~.rig_step_targets.step_checks`); the estimates' 30 s hold is not run per point (it
would make every point eleven times as long): ``nhm-sym targets`` measures it at the
targets' case. The grid runs on the campaign engine (runner ``rig_grid``).

The report: per design, the worst case of each metric with the point it happened at,
and the fraction of points meeting each target and all of them; CSV and markdown.

On a rig file (``nhm-sym sweep --rig FILE``, :func:`rig_file_sweep`) the sample rate, the
delay and the valve are the file's, so they are not axes. What the file does not know is
its ``[uncertainty]``, and that is what is swept, over the intervals a campaign on the file
draws from (:func:`~.distributions.rig_distributions`): a grid of friction (``C1``,
``C2`` together, each the same fraction along its interval) by leakage (``c1``, ``c2``
alike), :data:`RIG_DEFAULT_POINTS` points per axis, and every other uncertain physical
parameter one at a time at each end of its interval, the rest at the file's values
(:func:`rig_file_points`). A point sets the plant's parameters; the law keeps the file's
(Assumption 1), the targets are judged at the run's supply.

What a point is, the CSVs, the worst cases and the tables are :mod:`~.rig_sweep_table`'s
(re-exported here).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import fields
from typing import Any

import numpy as np

from .. import sim
from ..errors import ParameterError, SimulationError
from ..params import Parameters
from ..rig import Rig
from ..sim.compiled.sampled import compile_sampled
from ..sim.scenario import SCENARIOS, Scenario
from .campaign import MAX_RUNS, CampaignSpec, Point, rig_file_scenario, run_points
from .distributions import rig_distributions
from .rig_sweep_table import (
    AXES,
    WORST,
    RigFilePoint,
    RigGridPoint,
    grid_point,
    pass_fractions,
    read_rig_csv,
    rig_file_markdown,
    rig_sweep_markdown,
    worst_cases,
    write_rig_csv,
    write_rig_file_csv,
)
from .rig_targets import GRID_DESIGNS, RigPointMetrics, step_checks
from .runs import T_END
from .sweep import FRICTION_SPAN, LEAKAGE_SPAN

__all__ = [
    "AXES",
    "CONTROL_RATES",
    "RIG_DEFAULT_POINTS",
    "RIG_FILE_GRID",
    "RigFilePoint",
    "RigGridPoint",
    "VALVE_BANDWIDTHS",
    "WORST",
    "pass_fractions",
    "read_rig_csv",
    "rig_file_markdown",
    "rig_file_points",
    "rig_file_sweep",
    "rig_grid",
    "rig_sweep",
    "rig_sweep_markdown",
    "worst_cases",
    "write_rig_csv",
    "write_rig_file_csv",
]

VALVE_BANDWIDTHS = (60.0, 150.0)
"""Hz, issue 12: the valve bandwidths of the grid, from a slow proportional valve to a
servo valve (the rig's 80 Hz inside)."""
CONTROL_RATES = (1000.0, 5000.0)
"""Hz, issue 12: the controller's sample rates of the grid (the rig's 1 kHz the slowest)."""
RIG_DEFAULT_POINTS = 3
"""Points per axis of the CLI's rig grid: 3^4 = 81 runs per design, each axis' ends and
middle; a 5 kHz run costs five times a 1 kHz one, so 5 points (625 runs) is an hours-long
grid on a few cores (``--points 5`` runs it)."""


def _check_points(points: int, axes: int) -> None:
    """``points`` per axis of a grid of ``axes`` axes: an integer >= 2, and at most
    :data:`~.campaign.MAX_RUNS` runs a design."""
    if isinstance(points, bool) or not isinstance(points, int) or points < 2:
        raise ParameterError(f"rig sweep: points = {points!r} must be an integer >= 2")
    if points**axes > MAX_RUNS:
        raise ParameterError(f"rig sweep: points = {points!r} makes {points**axes:.3g} "
                             f"runs a design, more than {MAX_RUNS:.0e} "
                             "(experiments.campaign.MAX_RUNS)")  # fmt: skip


def _check_designs(designs: Sequence[str]) -> None:
    for d in designs:
        if d not in sim.designs():
            raise ParameterError(f"rig sweep: unknown design {d!r}; known: {list(sim.designs())}")


def _run_grid(pts: Sequence[Point], spec: CampaignSpec, workers: int | None,
              scheduler: str | None) -> list[dict[str, Any]]:  # fmt: skip
    """The grid's rows on the campaign engine, one point a task; a run that raised is an
    error here (a stopped run is a row: ``completed`` false)."""
    rows = run_points(pts, spec, workers=workers, scheduler=scheduler, chunk=1, progress=False)
    bad = [r for r in rows if r["error"]]
    if bad:
        raise SimulationError(f"rig sweep: run {bad[0]['run']} failed: {bad[0]['error']}")
    return rows


def _metrics_of(row: Mapping[str, Any]) -> RigPointMetrics:
    return RigPointMetrics(**{f.name: row[f.name] for f in fields(RigPointMetrics)})


def rig_grid(points: int = RIG_DEFAULT_POINTS) -> list[tuple[float, float, float, float]]:
    """``(friction, leakage, valve_bandwidth, control_rate)`` over the four intervals,
    ``points`` evenly spaced values each, ends included."""
    _check_points(points, len(AXES))
    fr = np.linspace(-FRICTION_SPAN, FRICTION_SPAN, points)
    lk = np.linspace(-LEAKAGE_SPAN, LEAKAGE_SPAN, points)
    fv = np.linspace(*VALVE_BANDWIDTHS, points)
    rate = np.linspace(*CONTROL_RATES, points)
    return [(float(a), float(b), float(c), float(d))
            for a in fr for b in lk for c in fv for d in rate]  # fmt: skip


def rig_sweep(
    designs: Sequence[str] = GRID_DESIGNS,
    points: int = RIG_DEFAULT_POINTS,
    scenario: Scenario = SCENARIOS["rig"],
    t_end: float = T_END,
    workers: int | None = None,
    scheduler: str | None = None,
) -> list[RigGridPoint]:
    """Every design over :func:`rig_grid` under ``scenario``, on the campaign engine.

    A run that raises is an error here (a stopped run is a row: ``completed`` false).
    """
    _check_designs(designs)
    if not isinstance(scenario, Scenario) or not scenario.sampled:
        raise ParameterError(
            f"rig sweep: needs a sampled Scenario (control_rate), got {scenario!r}"
        )
    todo = [(d, g) for d in designs for g in rig_grid(points)]
    pts = [Point(i, d, tuple(zip(AXES, g, strict=True))) for i, (d, g) in enumerate(todo)]
    rows = _run_grid(pts, CampaignSpec("rig_grid", t_end, scenario), workers, scheduler)
    ps = Parameters().ps
    out = []
    for r in rows:
        m = _metrics_of(r)
        out.append(grid_point(r["design"], [float(r[a]) for a in AXES], m, str(r["stop_reason"]),
                              all(step_checks(m, ps).values())))  # fmt: skip
    return out


RIG_FILE_GRID: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("friction", ("C1", "C2")),
    ("leakage", ("c1", "c2")),
)
"""The two axes of a rig file's grid and the parameters each moves together; an axis the
file is certain of (no ``[uncertainty]`` of its parameters) is its value alone."""


def rig_file_points(
    rig: Rig, points: int = RIG_DEFAULT_POINTS
) -> list[tuple[str, dict[str, float]]]:
    """``(label, {parameter: value})`` of every point of ``rig``'s sweep (see the module):
    the friction-by-leakage grid, ``points`` evenly spaced fractions of each interval
    (ends included), then each other uncertain physical parameter at the low and the high
    end of its interval."""
    _check_points(points, len(RIG_FILE_GRID))
    intervals = {u.name: (u.low, u.high) for u in rig_distributions(rig) if u.kind == "uniform"}
    axes: list[list[dict[str, float]]] = []
    for _, names in RIG_FILE_GRID:
        moved = [n for n in names if n in intervals]
        fractions = np.linspace(0.0, 1.0, points) if moved else np.zeros(1)
        axes.append([{n: float(intervals[n][0] + f * (intervals[n][1] - intervals[n][0]))
                      for n in moved} for f in fractions])  # fmt: skip
    out: list[tuple[str, dict[str, float]]] = []
    for combination in itertools.product(*axes):
        x = {k: v for part in combination for k, v in part.items()}
        out.append((", ".join(f"{k} {v:.4g}" for k, v in x.items()) or "the file's values", x))
    gridded = {n for _, names in RIG_FILE_GRID for n in names}
    for name, (lo, hi) in intervals.items():
        if name not in gridded:
            out += [(f"{name} {lo:.4g} (low end)", {name: lo}),
                    (f"{name} {hi:.4g} (high end)", {name: hi})]  # fmt: skip
    return out


def rig_file_sweep(
    rig: Rig,
    designs: Sequence[str] = GRID_DESIGNS,
    points: int = RIG_DEFAULT_POINTS,
    t_end: float = T_END,
    workers: int | None = None,
    scheduler: str | None = None,
) -> list[RigFilePoint]:
    """Every design over :func:`rig_file_points` on ``rig``'s loop, on the campaign engine
    (runner ``rig_file_grid``); a run that raises is an error here."""
    if not isinstance(rig, Rig):
        raise ParameterError(f"rig sweep: rig must be a Rig (nhm_sym.load_rig), got {rig!r}")
    _check_designs(designs)
    grid = rig_file_points(rig, points)
    todo = [(d, label, x) for d in designs for label, x in grid]
    pts = [Point(i, d, tuple(x.items())) for i, (d, _, x) in enumerate(todo)]
    spec = CampaignSpec("rig_file_grid", t_end, rig=rig)
    for d in designs:  # compiled once here, loaded by the workers from the cache
        params, on, gains = sim.on_rig(rig, d, rig_file_scenario(spec), None, None)
        compile_sampled(sim.prepare(sim.designs()[d].plants[0], d, sim.PAPER_STEP, on,
                                    params=params, gains=gains))  # fmt: skip
    rows = _run_grid(pts, spec, workers, scheduler)
    out = []
    for r, (d, label, x) in zip(rows, todo, strict=True):
        m = _metrics_of(r)
        ps = x.get("ps", rig.params.ps)
        out.append(RigFilePoint(d, label, tuple(x.items()), m, str(r["stop_reason"]),
                                all(step_checks(m, ps).values())))  # fmt: skip
    return out
