"""Robustness of our designs over the uncertainty intervals (``nhm-sym sweep``).

Our reduced and full designs run on the LuGre plants over a grid of the plant's Coulomb
friction (+-20 %) and leakage (+-50 %) off the controllers' nominal values, a 10 mm
filtered step for 3 s, in parallel over the available cores on the campaign engine
(:func:`~nhm_sym.experiments.campaign_engine.run_points`: the grid is a campaign with a
fixed design of experiments, on a Dask cluster); the table goes to CSV, the figures are
:mod:`nhm_sym.plots`'s, the targets :mod:`~nhm_sym.experiments.targets`'.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from .. import sim
from ..errors import ParameterError, SimulationError
from .campaign import MAX_RUNS, METRICS, CampaignSpec, Point, run_points
from .csv_table import cell, read_rows, write_rows
from .runs import OURS, T_END

__all__ = [
    "DEFAULT_POINTS",
    "FRICTION_SPAN",
    "LEAKAGE_SPAN",
    "SweepPoint",
    "Worst",
    "grid",
    "read_csv",
    "sweep",
    "worst",
    "write_csv",
]

FRICTION_SPAN = 0.2
"""Coulomb friction off nominal, relative: the +-20 % interval of Assumption 1 (params)."""
LEAKAGE_SPAN = 0.5
"""Leakage off nominal, relative: the +-50 % interval of Assumption 1 (params)."""
DEFAULT_POINTS = 5
"""Grid points per interval (issue 5 asks for at least 5)."""


@dataclass(frozen=True)
class SweepPoint:
    """One grid point: the plant's deviations and what the design did there."""

    design: str
    friction: float
    leakage: float
    final_error: float
    settling: float
    overshoot: float
    peak_error: float
    peak_pressure: float
    min_pressure: float
    max_spool: float
    completed: bool


def grid(points: int = DEFAULT_POINTS) -> list[tuple[float, float]]:
    """``(friction, leakage)`` over both intervals, ``points`` values each, ends included."""
    if isinstance(points, bool) or not isinstance(points, int) or points < 2:
        raise ParameterError(f"sweep: points = {points!r} must be an integer >= 2")
    if points**2 > MAX_RUNS:
        raise ParameterError(f"sweep: points = {points!r} makes {points**2:.3g} runs a "
                             f"design, more than {MAX_RUNS:.0e} "
                             "(experiments.campaign.MAX_RUNS)")  # fmt: skip
    fr = np.linspace(-FRICTION_SPAN, FRICTION_SPAN, points)
    lk = np.linspace(-LEAKAGE_SPAN, LEAKAGE_SPAN, points)
    return [(float(f), float(c)) for f in fr for c in lk]


def sweep(
    designs: Sequence[str] = tuple(OURS),
    points: int = DEFAULT_POINTS,
    workers: int | None = None,
    t_end: float = T_END,
    scheduler: str | None = None,
) -> list[SweepPoint]:
    """Every design over the grid, on ``workers`` Dask processes (default: the cores).

    A run that fails (raises) is an error here, as it was before the engine: the grid's
    table has no column for a cause.
    """
    for d in designs:
        if d not in sim.designs():
            raise ParameterError(f"sweep: unknown design {d!r}; known: {list(sim.designs())}")
    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, int) or workers < 1
    ):
        raise ParameterError(f"sweep: workers = {workers!r} must be an integer >= 1")
    todo = [(d, f, c) for d in designs for f, c in grid(points)]
    pts = [Point(i, d, (("friction", f), ("leakage", c))) for i, (d, f, c) in enumerate(todo)]
    rows = run_points(pts, CampaignSpec("sweep", t_end), workers=workers, scheduler=scheduler,
                      chunk=1, progress=False)  # fmt: skip
    bad = [r for r in rows if r["error"]]
    if bad:
        raise SimulationError(f"sweep: run {bad[0]['run']} failed: {bad[0]['error']}")
    return [SweepPoint(r["design"], r["friction"], r["leakage"], **{m: r[m] for m in METRICS})
            for r in rows]  # fmt: skip


def write_csv(results: Sequence[SweepPoint], path: Path) -> Path:
    """The table, one row per grid point, SI units (``settling = inf`` if never settled)."""
    names = [f.name for f in fields(SweepPoint)]
    return write_rows(path, names, ([cell(getattr(r, n)) for n in names] for r in results))


def read_csv(path: Path) -> list[SweepPoint]:
    """Read a table written by :func:`write_csv`."""
    out = []
    for _, row in read_rows(path):
        kw: dict[str, object] = {}
        for f in fields(SweepPoint):
            v = row[f.name]
            kw[f.name] = v if f.name == "design" else (v == "True" if f.name == "completed"
                                                       else float(v))  # fmt: skip
        out.append(SweepPoint(**kw))  # type: ignore[arg-type]
    return out


@dataclass(frozen=True)
class Worst:
    """The worst case of one design over the grid, each with where it happened."""

    design: str
    final_error: SweepPoint
    settling: SweepPoint
    overshoot: SweepPoint
    peak_pressure: SweepPoint
    min_pressure: SweepPoint


def worst(results: Sequence[SweepPoint], design: str) -> Worst:
    """The grid points of ``design`` with the largest error, settling, pressure, lowest pressure."""
    pts = [r for r in results if r.design == design]
    if not pts:
        raise ParameterError(f"sweep: no results for design {design!r}")
    return Worst(
        design,
        max(pts, key=lambda r: r.final_error),
        max(pts, key=lambda r: r.settling),
        max(pts, key=lambda r: r.overshoot),
        max(pts, key=lambda r: r.peak_pressure),
        min(pts, key=lambda r: r.min_pressure),
    )
