"""The rig sweeps' results (issue 12, item 5): the points, their CSVs, the worst cases and
the tables.

A point of the robust grid is a :class:`RigGridPoint`, one of a rig file's sweep a
:class:`RigFilePoint`, each with its step metrics and whether they meet the rig's step
targets; the worst end of each metric is :data:`WORST`. :mod:`~.rig_sweep` runs the grids
and re-exports every public name here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from pathlib import Path

from ..errors import ParameterError
from ..params import Parameters
from .csv_table import cell, read_rows, write_rows
from .rig_step_targets import RigPointMetrics, step_checks

__all__ = [
    "AXES",
    "COLUMNS",
    "METRIC_NAMES",
    "RigFilePoint",
    "RigGridPoint",
    "WORST",
    "grid_point",
    "pass_fractions",
    "read_rig_csv",
    "rig_file_markdown",
    "rig_sweep_markdown",
    "worst_cases",
    "write_rig_csv",
    "write_rig_file_csv",
]

AXES: tuple[str, ...] = ("friction", "leakage", "valve_bandwidth", "control_rate")
"""The grid's inputs, in the order of :func:`~.rig_sweep.rig_grid`'s tuples and the CSV's
columns."""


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


def grid_point(
    design: str, at: Sequence[float], m: RigPointMetrics, stop: str, met: bool
) -> RigGridPoint:
    """``design``'s point at ``at`` (the :data:`AXES` in order), its metrics, stop reason
    and whether it met the step targets."""
    friction, leakage, valve_bandwidth, control_rate = at
    return RigGridPoint(design, friction, leakage, valve_bandwidth, control_rate, m, stop, met)


METRIC_NAMES: tuple[str, ...] = tuple(f.name for f in fields(RigPointMetrics))
COLUMNS: tuple[str, ...] = ("design", *AXES, *METRIC_NAMES, "stop_reason", "meets_targets")
"""The CSV's columns, SI units (relative deviations, Hz, m, Pa)."""


def _metric_cells(m: RigPointMetrics) -> list[object]:
    """The metrics' CSV cells, floats as ``repr`` (read back exactly)."""
    return [cell(getattr(m, n)) for n in METRIC_NAMES]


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
        out.append(grid_point(row["design"], [float(row[a]) for a in AXES], m,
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
