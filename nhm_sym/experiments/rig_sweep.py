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
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from .. import sim
from ..errors import ParameterError, SimulationError
from ..params import Parameters
from ..rig import Rig
from ..sim.compiled.sampled import compile_sampled
from ..sim.scenario import SCENARIOS, Scenario
from .campaign import MAX_RUNS, CampaignSpec, Point, rig_file_scenario, run_points
from .csv_table import cell, read_rows, write_rows
from .distributions import rig_distributions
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

AXES: tuple[str, ...] = ("friction", "leakage", "valve_bandwidth", "control_rate")
"""The grid's inputs, in the order of :func:`rig_grid`'s tuples and the CSV's columns."""


@dataclass(frozen=True)
class RigGridPoint:
    """One grid point: the design, the point (relative deviations; Hz) and what it did."""

    design: str
    friction: float
    leakage: float
    valve_bandwidth: float
    control_rate: float
    metrics: RigPointMetrics
    stop_reason: str
    meets_targets: bool


def _point(
    design: str, at: Sequence[float], m: RigPointMetrics, stop: str, met: bool
) -> RigGridPoint:
    friction, leakage, valve_bandwidth, control_rate = at
    return RigGridPoint(design, friction, leakage, valve_bandwidth, control_rate, m, stop, met)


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


def _metric_cells(m: RigPointMetrics) -> list[object]:
    """The metrics' CSV cells, floats as ``repr`` (read back exactly)."""
    return [cell(getattr(m, n)) for n in METRIC_NAMES]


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
        out.append(_point(r["design"], [float(r[a]) for a in AXES], m, str(r["stop_reason"]),
                          all(step_checks(m, ps).values())))  # fmt: skip
    return out


METRIC_NAMES: tuple[str, ...] = tuple(f.name for f in fields(RigPointMetrics))
COLUMNS: tuple[str, ...] = ("design", *AXES, *METRIC_NAMES, "stop_reason", "meets_targets")
"""The CSV's columns, SI units (relative deviations, Hz, m, Pa)."""


def write_rig_csv(results: Sequence[RigGridPoint], path: Path) -> Path:
    """The grid's table, one row per point (floats as ``repr``, read back exactly)."""
    rows = ([r.design, *(getattr(r, a) for a in AXES), *_metric_cells(r.metrics), r.stop_reason,
             r.meets_targets] for r in results)  # fmt: skip
    return write_rows(path, COLUMNS, rows)


def read_rig_csv(path: Path) -> list[RigGridPoint]:
    """A table written by :func:`write_rig_csv`."""
    out = []
    for _, row in read_rows(path):
        m = RigPointMetrics(**{n: (row[n] == "True") if n == "completed" else float(row[n])
                               for n in METRIC_NAMES})  # type: ignore[arg-type]  # fmt: skip
        out.append(_point(row["design"], [float(row[a]) for a in AXES], m,
                          row["stop_reason"], row["meets_targets"] == "True"))  # fmt: skip
    return out


WORST: tuple[tuple[str, str], ...] = (
    ("final_error", "max"), ("peak_error", "max"), ("jitter_step", "max"),
    ("jitter_std", "max"), ("min_pressure", "min"), ("peak_pressure", "max"),
    ("overshoot", "max"),
)  # fmt: skip
"""Each metric and which end of it is worst. A point whose run stopped early counts as
the worst of every metric it has no value for (``inf`` errors; NaN jitter)."""


def _key(value: float, worst: str) -> float:
    if math.isnan(value):
        return math.inf
    return value if worst == "max" else -value


def worst_cases(results: Sequence[RigGridPoint], design: str) -> dict[str, RigGridPoint]:
    """Metric -> the point of ``design`` where it was worst (:data:`WORST`)."""
    pts = [r for r in results if r.design == design]
    if not pts:
        raise ParameterError(f"rig sweep: no results for design {design!r}")
    out = {}
    for metric, end in WORST:

        def key(r: RigGridPoint, metric: str = metric, end: str = end) -> float:
            return _key(getattr(r.metrics, metric), end)

        out[metric] = max(pts, key=key)
    return out


def pass_fractions(results: Sequence[RigGridPoint], design: str) -> dict[str, float]:
    """Target -> the fraction of ``design``'s points meeting it, and ``all`` of them."""
    pts = [r for r in results if r.design == design]
    if not pts:
        raise ParameterError(f"rig sweep: no results for design {design!r}")
    ps = Parameters().ps
    checks = [step_checks(r.metrics, ps) for r in pts]
    out = {k: sum(c[k] for c in checks) / len(pts) for k in checks[0]}
    out["all"] = sum(r.meets_targets for r in pts) / len(pts)
    return out


def _fmt_point(p: RigGridPoint) -> str:
    return (f"friction {p.friction:+.0%}, leakage {p.leakage:+.0%}, valve "
            f"{p.valve_bandwidth:g} Hz, {p.control_rate / 1e3:g} kHz")  # fmt: skip


def _fmt_value(metric: str, v: float) -> str:
    if math.isnan(v) or math.isinf(v):
        return "- (run stopped)"
    if metric.endswith("pressure"):
        return f"{v / 1e5:.3f} bar"
    if metric == "overshoot":
        return f"{v * 100:.3g} %"
    if metric == "peak_error":
        return f"{v * 1e3:.3g} mm"
    return f"{v * 1e6:.3g} um"


def rig_sweep_markdown(results: Sequence[RigGridPoint], designs: Sequence[str]) -> str:
    """Per design: the worst case of each metric and where, the pass fraction per target."""
    lines = ["| design | metric | worst | at |", "|---|---|---|---|"]
    for d in designs:
        for metric, p in worst_cases(results, d).items():
            value = _fmt_value(metric, getattr(p.metrics, metric))
            lines.append(f"| {d} | {metric} | {value} | {_fmt_point(p)} |")
    lines += ["", "| design | points | " + " | ".join(pass_fractions(results, designs[0])) + " |",
              "|---|---|" + "---|" * len(pass_fractions(results, designs[0]))]  # fmt: skip
    for d in designs:
        n = sum(r.design == d for r in results)
        cells = [f"{v:.0%}" for v in pass_fractions(results, d).values()]
        lines.append(f"| {d} | {n} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


RIG_FILE_GRID: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("friction", ("C1", "C2")),
    ("leakage", ("c1", "c2")),
)
"""The two axes of a rig file's grid and the parameters each moves together; an axis the
file is certain of (no ``[uncertainty]`` of its parameters) is its value alone."""


@dataclass(frozen=True)
class RigFilePoint:
    """One point of a rig file's sweep: the design, what the point is (``label``), the
    plant's parameters it sets over the file's (name, SI value) and what the run did."""

    design: str
    label: str
    inputs: tuple[tuple[str, float], ...]
    metrics: RigPointMetrics
    stop_reason: str
    meets_targets: bool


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


def write_rig_file_csv(results: Sequence[RigFilePoint], path: Path) -> Path:
    """A rig file's sweep, one row per point: the design, the point, every parameter any
    point sets (empty where the point keeps the file's), the metrics (SI)."""
    names = list(dict.fromkeys(k for r in results for k, _ in r.inputs))
    header = ["design", "point", *names, *METRIC_NAMES, "stop_reason", "meets_targets"]

    def cells(r: RigFilePoint) -> list[object]:
        x = dict(r.inputs)
        return [r.design, r.label, *(repr(x[n]) if n in x else "" for n in names),
                *_metric_cells(r.metrics), r.stop_reason, r.meets_targets]  # fmt: skip

    return write_rows(path, header, (cells(r) for r in results))


def _worst_point(pts: Sequence[RigFilePoint], metric: str, end: str) -> RigFilePoint:
    return max(pts, key=lambda r: _key(getattr(r.metrics, metric), end))


def rig_file_markdown(results: Sequence[RigFilePoint], designs: Sequence[str], ps: float) -> str:
    """Per design: the worst case of each metric and at which point, and the fraction of
    points meeting each step target (``ps``: the file's supply, Pa, unless a point sets it)."""
    lines = ["| design | metric | worst | at |", "|---|---|---|---|"]
    fractions: dict[str, dict[str, float]] = {}
    for d in designs:
        pts = [r for r in results if r.design == d]
        if not pts:
            raise ParameterError(f"rig sweep: no results for design {d!r}")
        for metric, end in WORST:
            p = _worst_point(pts, metric, end)
            value = _fmt_value(metric, getattr(p.metrics, metric))
            lines.append(f"| {d} | {metric} | {value} | {p.label} |")
        checks = [step_checks(r.metrics, dict(r.inputs).get("ps", ps)) for r in pts]
        fractions[d] = {k: sum(c[k] for c in checks) / len(pts) for k in checks[0]}
        fractions[d]["all"] = sum(r.meets_targets for r in pts) / len(pts)
    keys = list(next(iter(fractions.values())))
    lines += ["", "| design | points | " + " | ".join(keys) + " |",
              "|---|---|" + "---|" * len(keys)]  # fmt: skip
    for d in designs:
        n = sum(r.design == d for r in results)
        lines.append(f"| {d} | {n} | " + " | ".join(f"{v:.0%}" for v in fractions[d].values())
                     + " |")  # fmt: skip
    return "\n".join(lines) + "\n"
