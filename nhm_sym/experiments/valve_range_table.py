"""The valve range in bulk (issue 26): its runs in parallel, on disk, and their worst cases.

``nhm-sym range`` runs the designs at the range's corners
(:mod:`nhm_sym.experiments.valve_range`) with several noise seeds each, and at seeded
points inside the box (:mod:`.valve_box`), and with ``--margins`` reads the linear margins
at the box's vertices and inside it. This module runs
them (:func:`run_corners`, :func:`run_margins`: one process a worker, or in this process),
writes and reads their tables (one CSV row per run, one per linearised point, floats as
``repr``: read back exactly) and reduces them:

- per point, over its seeds: every target met with every seed, and each figure's median and
  worst over the seeds (:func:`by_point`);
- per design and target, the worst point and its figures (:func:`worst_cases`): the worst
  over the seeds there, their median, the signal it is read off (:data:`TARGETS`);
- the least gain and phase margin and the largest spectral radius, and where
  (:func:`least_margins`).

The markdown of each (:func:`summary_markdown`, :func:`points_markdown`,
:func:`readme_markdown`) is what the docs paste: their tables follow from the CSV alone.
"""

from __future__ import annotations

import csv
import math
import multiprocessing
import os
import statistics
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, TypeVar

from ..errors import ParameterError
from .valve_box import BoxMargins, BoxPoint, box_margins
from .valve_range import CASES, Corner, CornerMetrics, PlantCase, checks, measure_one

__all__ = [
    "MARGIN_COLUMNS",
    "POOL_CHUNK",
    "RUN_COLUMNS",
    "TARGETS",
    "PointRuns",
    "Target",
    "Worst",
    "by_point",
    "describe",
    "describe_box",
    "least_margins",
    "points_markdown",
    "read_margins_csv",
    "read_runs_csv",
    "readme_markdown",
    "run_corners",
    "run_margins",
    "summary_markdown",
    "worst_cases",
    "write_margins_csv",
    "write_runs_csv",
]

T = TypeVar("T")
R = TypeVar("R")

POOL_CHUNK = 16
"""Tasks a worker takes at a time, at most: the tasks come in the range's order, a run at
5 kHz costs twenty at 250 Hz, so long chunks of one rate would leave a worker alone at the
end; a task's own cost (a tenth of a second and up) is long against handing it out."""


@dataclass(frozen=True)
class Target:
    """One figure the issue bounds: the :class:`~.valve_range.CornerMetrics` field, the
    check of :func:`~.valve_range.checks` it feeds, its unit and scale from SI, whether
    larger is worse, the references it applies to (``step``, ``sine``, ``both``) and the
    signal it is read off."""

    name: str
    field: str
    check: str
    unit: str
    scale: float
    larger_is_worse: bool
    applies: str
    signal: str


TARGETS: tuple[Target, ...] = (
    Target(
        "peak error",
        "peak_error",
        "peak error",
        "mm",
        1e3,
        True,
        "step",
        "abs(y - r), the tracked output less the filtered reference",
    ),
    Target(
        "settling",
        "settling",
        "settling",
        "s",
        1.0,
        True,
        "step",
        "the tracked output into its 2 % band",
    ),
    Target(
        "final error",
        "final_error",
        "final error",
        "um",
        1e6,
        True,
        "step",
        "mean abs(y - r) over the last 0.5 s",
    ),
    Target(
        "RMS error",
        "rms_error",
        "rms error",
        "um",
        1e6,
        True,
        "sine",
        "RMS of y - r over the last 2 s",
    ),
    Target(
        "spool jitter, RMS step",
        "jitter_step",
        "jitter",
        "um",
        1e6,
        True,
        "both",
        "the valve's spool position, RMS sample step over the last 1 s",
    ),
    Target(
        "spool jitter, std",
        "jitter_std",
        "jitter",
        "um",
        1e6,
        True,
        "both",
        "the valve's spool position, standard deviation over the last 1 s",
    ),
    Target(
        "lowest pressure",
        "min_pressure",
        "pressures",
        "bar",
        1e-5,
        False,
        "both",
        "every chamber's pressure",
    ),
    Target(
        "highest pressure",
        "peak_pressure",
        "pressures",
        "bar",
        1e-5,
        True,
        "both",
        "every chamber's pressure",
    ),
)
"""The figures reported per design: worst point, worst and median over its seeds. (The limit
cycle is a yes or no per run: counted, not ranked.)"""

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
    "case",
    *_PLANT_FIELDS,
    "seed",
    *_METRIC_FIELDS,
    "limit_cycle",
    "completed",
    "met",
    "missed",
)
"""The runs' CSV: the point (valve Hz, damping, rate Hz, delay samples, reference, the plant
case's label and its relative deviations), the noise seed, the figures in SI units (m, s,
Pa), the verdict and the targets missed (``;``-separated)."""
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
) -> list[CornerMetrics]:
    """Every design at every corner with every seed (designs outermost, seeds innermost)."""
    if not seeds:
        raise ParameterError("range: no seeds")
    todo = [(d, c, int(s)) for d in designs for c in corners for s in seeds]
    return _pool_map(measure_one, todo, workers)


def run_margins(
    designs: Sequence[str], points: Sequence[BoxPoint], workers: int | None = None
) -> list[BoxMargins]:
    """:func:`~.valve_box.box_margins` of every design at every point (designs outermost)."""
    return _pool_map(box_margins, [(d, p) for d in designs for p in points], workers)


def _number(v: float) -> str:
    return repr(float(v))


def write_runs_csv(rows: Iterable[CornerMetrics], path: Path) -> Path:
    """One row a run (:data:`RUN_COLUMNS`)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(RUN_COLUMNS)
        for m in rows:
            c, pc = m.corner, m.corner.plant_case
            ok = checks(m)
            w.writerow(
                [
                    m.design,
                    _number(c.valve),
                    _number(c.damping),
                    _number(c.rate),
                    c.delay,
                    c.reference,
                    c.case,
                    *(_number(getattr(pc, f)) for f in _PLANT_FIELDS),
                    m.seed,
                    *(_number(getattr(m, f)) for f in _METRIC_FIELDS),
                    m.limit_cycle,
                    m.completed,
                    all(ok.values()),
                    ";".join(k for k, v in ok.items() if not v),
                ]
            )
    return path


def _bool(text: str, where: str) -> bool:
    if text not in ("True", "False"):
        raise ParameterError(f"{where}: {text!r} is not True or False")
    return text == "True"


def read_runs_csv(path: Path) -> list[CornerMetrics]:
    """The runs of :func:`write_runs_csv`, as written (a named case's plant from its name)."""
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        if tuple(reader.fieldnames or ()) != RUN_COLUMNS:
            raise ParameterError(f"{path}: columns {reader.fieldnames}, expected {RUN_COLUMNS}")
        out = []
        for i, r in enumerate(reader, start=2):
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
                )
            )
    return out


def write_margins_csv(rows: Iterable[BoxMargins], path: Path) -> Path:
    """One row a linearised point (:data:`MARGIN_COLUMNS`)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(MARGIN_COLUMNS)
        for m in rows:
            p = m.point
            w.writerow(
                [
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
            )
    return path


def read_margins_csv(path: Path) -> list[BoxMargins]:
    """The points of :func:`write_margins_csv`, as written."""
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        if tuple(reader.fieldnames or ()) != MARGIN_COLUMNS:
            raise ParameterError(f"{path}: columns {reader.fieldnames}, expected {MARGIN_COLUMNS}")
        out = []
        for r in reader:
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


@dataclass(frozen=True)
class PointRuns:
    """One design at one corner, every seed's run; ``met``: every target with every seed."""

    design: str
    corner: Corner
    runs: tuple[CornerMetrics, ...]

    @property
    def met(self) -> bool:
        return all(all(checks(m).values()) for m in self.runs)

    @property
    def missed(self) -> tuple[str, ...]:
        """The targets some seed missed, in :func:`~.valve_range.checks`' order."""
        seen: dict[str, None] = {}
        for m in self.runs:
            seen.update({k: None for k, v in checks(m).items() if not v})
        return tuple(seen)

    def values(self, target: Target) -> list[float]:
        """The target's figure of every seed (SI units); empty where it does not apply."""
        if target.applies != "both" and (target.applies == "step") != self.corner.is_step:
            return []
        return [float(getattr(m, target.field)) for m in self.runs]

    def worst(self, target: Target) -> float:
        v = self.values(target)
        if any(math.isnan(x) for x in v):  # a figure a finished run always has: refuse
            raise ParameterError(
                f"range: {self.design} at {describe(self.corner)}: {target.name} is NaN"
            )
        return max(v) if target.larger_is_worse else min(v)

    def median(self, target: Target) -> float:
        return float(statistics.median(self.values(target)))


def by_point(rows: Iterable[CornerMetrics]) -> list[PointRuns]:
    """The runs grouped by design and corner, in the order they first appear."""
    groups: dict[tuple[str, Corner], list[CornerMetrics]] = {}
    for m in rows:
        groups.setdefault((m.design, m.corner), []).append(m)
    return [PointRuns(d, c, tuple(ms)) for (d, c), ms in groups.items()]


def describe(c: Corner) -> str:
    """Where a corner sits, in words: ``10 Hz (0.9), 250 Hz, 5 samples, step 10 mm, target``;
    a plant of its own with its deviations."""
    plant = c.case
    if c.plant is not None:
        p = c.plant
        plant += (
            f" (friction {p.friction:+.0%}, leakage {p.leakage:+.0%}, beta "
            f"{p.beta:+.0%}, mass {p.mass:+.0%})"
        )
    return (
        f"{c.valve:.3g} Hz ({c.damping:.2g}), {c.rate:g} Hz, {c.delay} sample"
        f"{'s' if c.delay != 1 else ''}, {c.reference}, {plant}"
    )


@dataclass(frozen=True)
class Worst:
    """A design's worst point for one target: its worst over the seeds, their median."""

    design: str
    target: Target
    point: PointRuns
    worst: float
    median: float


def worst_cases(points: Sequence[PointRuns], design: str) -> list[Worst]:
    """Per target of :data:`TARGETS` that some point of ``design`` has, the point where the
    worst over its seeds is worst (the first such point on a tie)."""
    out = []
    mine = [p for p in points if p.design == design]
    for t in TARGETS:
        have = [p for p in mine if p.values(t)]
        if not have:
            continue
        sign = 1.0 if t.larger_is_worse else -1.0
        at = max(have, key=lambda p: sign * p.worst(t))
        out.append(Worst(design, t, at, at.worst(t), at.median(t)))
    return out


def _fmt(v: float, t: Target) -> str:
    return f"{v * t.scale:.3g} {t.unit}" if math.isfinite(v) else "never (inf)"


def least_margins(rows: Sequence[BoxMargins], design: str) -> dict[str, BoxMargins]:
    """Where ``design`` has its least gain margin, least phase margin, largest spectral
    radius (the loops' structurally marginal modes keep it within rounding of 1)."""
    mine = [m for m in rows if m.design == design]
    if not mine:
        return {}
    return {
        "gain margin": min(mine, key=lambda m: m.gain_margin),
        "phase margin": min(mine, key=lambda m: m.phase_margin),
        "spectral radius": max(mine, key=lambda m: m.radius),
    }


def describe_box(p: BoxPoint) -> str:
    """A box point in words (as :func:`describe`, the plant's deviations always)."""
    q = p.plant
    return (
        f"{p.valve:.3g} Hz ({p.damping:.2g}), {p.rate:g} Hz, {p.delay} sample"
        f"{'s' if p.delay != 1 else ''}, friction {q.friction:+.0%}, leakage "
        f"{q.leakage:+.0%}, beta {q.beta:+.0%}, mass {q.mass:+.0%}"
    )


def _seeds(p: PointRuns) -> str:
    s = sorted({m.seed for m in p.runs})
    return f"{len(s)} seed{'s' if len(s) != 1 else ''}"


def summary_markdown(
    rows: Sequence[CornerMetrics], margins: Sequence[BoxMargins] = (), designs: Sequence[str] = ()
) -> str:
    """Per design: the points meeting every target with every seed, then per target the
    worst point (worst over its seeds, their median, where); with ``margins``, the least
    margins and where. ``designs``: their order (default: as the rows first name them)."""
    points = by_point(rows)
    names = list(designs) or list(dict.fromkeys(p.design for p in points))
    lines = [
        "| design | points meeting every target (every seed) | limit cycles |",
        "|---|---|---|",
    ]
    for d in names:
        mine = [p for p in points if p.design == d]
        cycles = sum(1 for p in mine if any(m.limit_cycle for m in p.runs))
        lines.append(f"| {d} | {sum(p.met for p in mine)} of {len(mine)} | {cycles} points |")
    lines += [
        "",
        "| design | target | worst (median over the seeds there) | where | signal |",
        "|---|---|---|---|---|",
    ]
    for d in names:
        for w in worst_cases(points, d):
            lines.append(
                f"| {d} | {w.target.name} | {_fmt(w.worst, w.target)} "
                f"({_fmt(w.median, w.target)}, {_seeds(w.point)}) | "
                f"{describe(w.point.corner)} | {w.target.signal} |"
            )
    if margins:
        lines += [
            "",
            "| design | linearised points | stable with both margins | least gain margin | "
            "least phase margin |",
            "|---|---|---|---|---|",
        ]
        for d in names:
            linearised = [m for m in margins if m.design == d]
            if not linearised:
                continue
            least = least_margins(margins, d)
            g, ph = least["gain margin"], least["phase margin"]
            lines.append(
                f"| {d} | {len(linearised)} | {sum(m.met for m in linearised)} | "
                f"{g.gain_margin:.3g} at {describe_box(g.point)} | "
                f"{ph.phase_margin:.3g} deg at {describe_box(ph.point)} |"
            )
    return "\n".join(lines) + "\n"


def readme_markdown(
    rows: Sequence[CornerMetrics], margins: Sequence[BoxMargins] = (), designs: Sequence[str] = ()
) -> str:
    """The README's short table: per design, the points meeting every target, the worst
    peak error, settling, RMS error and lowest pressure (worst over the seeds), the least
    margins."""
    points = by_point(rows)
    names = list(designs) or list(dict.fromkeys(p.design for p in points))
    shown = ("peak error", "settling", "RMS error", "lowest pressure")
    head = ["design", "points meeting every target", *(f"worst {s}" for s in shown)]
    if margins:
        head += ["least gain margin", "least phase margin"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in names:
        mine = [p for p in points if p.design == d]
        worst = {w.target.name: w for w in worst_cases(points, d)}
        cells = [d, f"{sum(p.met for p in mine)} of {len(mine)}"]
        cells += [_fmt(worst[s].worst, worst[s].target) if s in worst else "-" for s in shown]
        if margins:
            least = least_margins(margins, d)
            cells += [
                f"{least['gain margin'].gain_margin:.3g}" if least else "-",
                f"{least['phase margin'].phase_margin:.3g} deg" if least else "-",
            ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _cell(p: PointRuns) -> str:
    parts = []
    for t in TARGETS:
        if p.values(t):
            w, med = p.worst(t), p.median(t)
            parts.append(
                f"{t.name} {_fmt(w, t)}"
                + ("" if len(p.runs) == 1 or w == med else f" ({_fmt(med, t)})")
            )
    if any(m.limit_cycle for m in p.runs):
        parts.append("limit cycle")
    return "; ".join(parts)


def points_markdown(rows: Sequence[CornerMetrics]) -> str:
    """One line per design and point: each figure's worst over the seeds (their median in
    brackets where it differs), the verdict over every seed."""
    lines = [
        "| design | valve Hz (zeta) | rate Hz | delay | reference | plant | seeds | "
        "figures: worst (median) | verdict |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for p in by_point(rows):
        c = p.corner
        plant = describe(c).split(f"{c.reference}, ", 1)[1]
        verdict = "all met" if p.met else "MISSES " + ", ".join(p.missed)
        lines.append(
            f"| {p.design} | {c.valve:.3g} ({c.damping:.2g}) | {c.rate:g} | {c.delay} | "
            f"{c.reference} | {plant} | {len(p.runs)} | {_cell(p)} | {verdict} |"
        )
    return "\n".join(lines) + "\n"
