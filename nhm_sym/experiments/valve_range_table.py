"""The valve range in bulk (issue 26): its runs' worst cases and the tables the docs paste.

``nhm-sym range`` runs the designs at the range's corners
(:mod:`nhm_sym.experiments.valve_range`) with several noise seeds each, and at seeded
points inside the box (:mod:`.valve_box`), and with ``--margins`` reads the linear margins
at the box's vertices and inside it (:mod:`.valve_range_runs` runs them and keeps their
CSVs). This module reduces them:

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

import math
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TypeVar

from ..errors import ParameterError
from .valve_box import BoxMargins, BoxPoint
from .valve_range import Corner, CornerMetrics, checks

__all__ = [
    "TARGETS",
    "PointRuns",
    "Target",
    "Worst",
    "by_point",
    "describe",
    "describe_box",
    "least_margins",
    "points_markdown",
    "readme_markdown",
    "summary_markdown",
    "worst_cases",
]

T = TypeVar("T")
R = TypeVar("R")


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
        f"{'s' if c.delay != 1 else ''}, {c.reference_label}, {plant}"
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
        plant = describe(c).split(f"{c.reference_label}, ", 1)[1]
        verdict = "all met" if p.met else "MISSES " + ", ".join(p.missed)
        lines.append(
            f"| {p.design} | {c.valve:.3g} ({c.damping:.2g}) | {c.rate:g} | {c.delay} | "
            f"{c.reference_label} | {plant} | {len(p.runs)} | {_cell(p)} | {verdict} |"
        )
    return "\n".join(lines) + "\n"
