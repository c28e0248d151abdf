"""The valve range's runs (issue 26): in parallel, and on disk as CSV.

:func:`run_corners` and :func:`run_margins` run ``nhm-sym range``'s corners (every noise
seed) and linearised points, one process a worker or in this process; the CSVs hold one
row a run (:data:`RUN_COLUMNS`) and one a linearised point (:data:`MARGIN_COLUMNS`), floats
as ``repr`` so that they read back exactly. Their reduction to worst cases and the tables
the docs paste are :mod:`nhm_sym.experiments.valve_range_table`'s.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import fields
from pathlib import Path
from typing import Any, TypeVar

from ..errors import ParameterError
from ..rig import Rig
from .csv_table import read_rows, write_rows
from .valve_box import BoxMargins, BoxPoint, box_margins
from .valve_range import CASES, Corner, CornerMetrics, PlantCase, checks, measure_one

__all__ = [
    "MARGIN_COLUMNS",
    "POOL_CHUNK",
    "RUN_COLUMNS",
    "read_margins_csv",
    "read_runs_csv",
    "run_corners",
    "run_margins",
    "write_margins_csv",
    "write_runs_csv",
]

R = TypeVar("R")

POOL_CHUNK = 16
"""Tasks a worker takes at a time, at most: the tasks come in the range's order, a run at
5 kHz costs twenty at 250 Hz, so long chunks of one rate would leave a worker alone at the
end; a task's own cost (a tenth of a second and up) is long against handing it out."""


_PLANT_FIELDS = tuple(f.name for f in fields(PlantCase))
_METRIC_FIELDS = (
    "peak_error",
    "settling",
    "final_error",
    "rms_error",
    "jitter_step",
    "jitter_std",
    "min_pressure",
    "peak_pressure",
)
RUN_COLUMNS: tuple[str, ...] = (
    "design",
    "valve",
    "damping",
    "rate",
    "delay",
    "reference",
    "hold",
    "case",
    *_PLANT_FIELDS,
    "supply",
    "seed",
    *_METRIC_FIELDS,
    "limit_cycle",
    "completed",
    "met",
    "missed",
)
"""The runs' CSV: the point (valve Hz, damping, rate Hz, delay samples, reference, the s
held before a step, the plant case's label and its relative deviations, the supply in Pa
the pressures are judged against), the noise seed, the figures in SI units (m, s, Pa), the
verdict and the targets missed (``;``-separated)."""
MARGIN_COLUMNS: tuple[str, ...] = (
    "design",
    "valve",
    "damping",
    "rate",
    "delay",
    *_PLANT_FIELDS,
    "radius",
    "radius_tol",
    "gain_margin",
    "phase_margin",
    "loop_gain",
    "estimates",
    "met",
)
"""The margins' CSV: the point, spectral radius and its rounding tolerance (a pole on the
unit circle computes within it of 1), least gain margin (1), least phase margin
(deg), the rule's loop gain (1/s), the estimates at rest (``;``-separated, SI), the verdict."""


def _pool_map(
    fn: Callable[..., R], args: Sequence[tuple[Any, ...]], workers: int | None
) -> list[R]:
    """``[fn(*a) for a in args]``, in order; over ``workers`` processes (None: the cores),
    in this process for one worker or one task."""
    n = (os.cpu_count() or 1) if workers is None else workers
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ParameterError(f"range: workers = {workers!r} must be an integer >= 1")
    if n == 1 or len(args) <= 1:
        return [fn(*a) for a in args]
    # spawned, not forked: a forked child would inherit this process' CasADi and threads
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(n, len(args)), mp_context=context) as pool:
        chunk = max(1, min(POOL_CHUNK, len(args) // (4 * n)))
        return list(pool.map(fn, *zip(*args, strict=True), chunksize=chunk))


def run_corners(
    designs: Sequence[str],
    corners: Sequence[Corner],
    seeds: Sequence[int],
    workers: int | None = None,
    rig: Rig | None = None,
) -> list[CornerMetrics]:
    """Every design at every corner with every seed (designs outermost, seeds innermost),
    on ``rig`` if given (:func:`~.valve_range.run_corner`)."""
    if not seeds:
        raise ParameterError("range: no seeds")
    todo = [(d, c, int(s), None, rig) for d in designs for c in corners for s in seeds]
    return _pool_map(measure_one, todo, workers)


def run_margins(
    designs: Sequence[str],
    points: Sequence[BoxPoint],
    workers: int | None = None,
    rig: Rig | None = None,
) -> list[BoxMargins]:
    """:func:`~.valve_box.box_margins` of every design at every point (designs outermost),
    on ``rig``'s parameters and preload if given."""
    todo = [(d, p, None, rig) for d in designs for p in points]
    return _pool_map(box_margins, todo, workers)


def _number(v: float) -> str:
    return repr(float(v))


def write_runs_csv(rows: Iterable[CornerMetrics], path: Path) -> Path:
    """One row a run (:data:`RUN_COLUMNS`)."""

    def cells(m: CornerMetrics) -> list[object]:
        c, pc = m.corner, m.corner.plant_case
        ok = checks(m)
        return [
            m.design,
            _number(c.valve),
            _number(c.damping),
            _number(c.rate),
            c.delay,
            c.reference,
            _number(c.hold),
            c.case,
            *(_number(getattr(pc, f)) for f in _PLANT_FIELDS),
            _number(m.supply),
            m.seed,
            *(_number(getattr(m, f)) for f in _METRIC_FIELDS),
            m.limit_cycle,
            m.completed,
            all(ok.values()),
            ";".join(k for k, v in ok.items() if not v),
        ]

    return write_rows(path, RUN_COLUMNS, (cells(m) for m in rows))


def _bool(text: str, where: str) -> bool:
    if text not in ("True", "False"):
        raise ParameterError(f"{where}: {text!r} is not True or False")
    return text == "True"


def read_runs_csv(path: Path) -> list[CornerMetrics]:
    """The runs of :func:`write_runs_csv`, as written (a named case's plant from its name)."""
    out = []
    for i, r in read_rows(path, RUN_COLUMNS):
        where = f"{path} line {i}"
        plant = PlantCase(*(float(r[f]) for f in _PLANT_FIELDS))
        named = r["case"] in CASES
        corner = Corner(
            float(r["valve"]),
            float(r["rate"]),
            int(r["delay"]),
            r["reference"],
            r["case"],
            float(r["damping"]),
            None if named else plant,
            float(r["hold"]),
        )
        if named and corner.plant_case != plant:
            raise ParameterError(
                f"{where}: case {r['case']!r} is {corner.plant_case}, the row says {plant}"
            )
        figures = {f: float(r[f]) for f in _METRIC_FIELDS}
        out.append(
            CornerMetrics(
                design=r["design"],
                corner=corner,
                **figures,
                limit_cycle=_bool(r["limit_cycle"], where),
                completed=_bool(r["completed"], where),
                seed=int(r["seed"]),
                supply=float(r["supply"]),
            )
        )
    return out


def write_margins_csv(rows: Iterable[BoxMargins], path: Path) -> Path:
    """One row a linearised point (:data:`MARGIN_COLUMNS`)."""

    def cells(m: BoxMargins) -> list[object]:
        p = m.point
        return [
            m.design,
            _number(p.valve),
            _number(p.damping),
            _number(p.rate),
            p.delay,
            *(_number(getattr(p.plant, f)) for f in _PLANT_FIELDS),
            _number(m.radius),
            _number(m.radius_tol),
            _number(m.gain_margin),
            _number(m.phase_margin),
            _number(m.loop_gain),
            ";".join(_number(e) for e in m.estimates),
            m.met,
        ]

    return write_rows(path, MARGIN_COLUMNS, (cells(m) for m in rows))


def read_margins_csv(path: Path) -> list[BoxMargins]:
    """The points of :func:`write_margins_csv`, as written."""
    out = []
    for _, r in read_rows(path, MARGIN_COLUMNS):
        point = BoxPoint(
            float(r["valve"]),
            float(r["damping"]),
            float(r["rate"]),
            int(r["delay"]),
            PlantCase(*(float(r[f]) for f in _PLANT_FIELDS)),
        )
        est = tuple(float(e) for e in r["estimates"].split(";") if e)
        out.append(
            BoxMargins(
                r["design"],
                point,
                float(r["radius"]),
                float(r["gain_margin"]),
                float(r["phase_margin"]),
                float(r["loop_gain"]),
                est,
                float(r["radius_tol"]),
            )
        )
    return out
