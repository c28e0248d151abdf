"""The CLI's ``range``: the rig designs over the valve, rate and delay range (issue 26).

``range`` is a command of its own rather than ``targets --range``: ``targets`` measures
designs at one scenario (the rig preset, or what its options make of it), ``range`` runs a
grid of scenarios, plant cases, references and noise seeds and reduces it to worst cases,
with files of its own like ``sweep``. :func:`add_range_command` registers it on the command
line's subparsers; :func:`cmd_range` runs it:

- the corners: every combination of the chosen designs, valves, dampings, rates, delays,
  references and plant cases, each with every chosen noise seed (``--seed``), on the rig
  preset's sensors (:mod:`nhm_sym.experiments.valve_range`);
- ``--rig FILE``: on a rig file's rig: its physical parameters are the law's and the
  plant's before each case moves them, its sensors the runs' and its preload the design's;
  its valve, damping, rate and delay are the axes' defaults (one point: the rig's own),
  ``--interior`` is 0 unless given, and ``range.json`` records the file;
- ``--hold S``: every step taken after S s at its set point (the run S s longer), its
  figures read from where it starts: the loop and its estimates settled on the plant
  first, as on a machine that holds before it moves (without it every run starts at rest
  with the estimates at zero); sines are not held;
- ``--interior N``: N nonlinear runs at seeded points inside the box
  (:func:`~nhm_sym.experiments.valve_box.interior_corners`), with the same seeds;
- ``--margins``: the linear check at the box's vertices (each chosen sampling axis' least
  and greatest value, times the plant box's 16 vertices and the nominal plant) and at
  ``--margin-points`` seeded interior points (:mod:`nhm_sym.experiments.valve_box`).

Into ``--out``: ``range.csv`` (one row a run), ``range.md`` (the summary and one line per
point), with ``--margins`` ``range_margins.csv``, and ``range.json`` (the command line and
what it chose). Printed: per design and target the worst point, its worst and median over
the seeds and the signal; the least margins and where. With ``--check-targets`` the exit
status is :data:`~nhm_sym.reporting.commands.TARGETS_MISSED` when a run misses a target or
a point misses a margin, each miss printed to stderr.
"""

from __future__ import annotations

import argparse
import dataclasses
import operator
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from . import scenario_args
from .commands import PROG, TARGETS_MISSED, UsageError, manifest_section, rig_from_args
from .range_report import range_report

if TYPE_CHECKING:  # the help imports no simulator; the rig is read only to run
    from ..rig import Rig

__all__ = [
    "AXES",
    "CASE_NAMES",
    "DEFAULT_DAMPINGS",
    "DEFAULT_DELAYS",
    "DEFAULT_INTERIOR",
    "DEFAULT_MARGIN_POINTS",
    "DEFAULT_RATES",
    "DEFAULT_SEEDS",
    "DEFAULT_VALVES",
    "HOLD_LIMIT",
    "REFERENCE_NAMES",
    "Axis",
    "add_range_command",
    "chosen_axes",
    "cmd_range",
    "command_line",
    "interior_count",
    "range_report",
]

DEFAULT_VALVES: tuple[float, ...] = (10.0, 30.0, 150.0)
"""Hz: the range's ends and a proportional valve between
(:data:`~nhm_sym.experiments.valve_range_corners.CORNER_VALVES`)."""
DEFAULT_DAMPINGS: tuple[float, ...] = (0.5, 0.9)
"""The valve damping range's ends (issue 26)."""
DEFAULT_RATES: tuple[float, ...] = (250.0, 1000.0, 5000.0)
"""Hz: a PLC's task, the rig preset's, the grid's fastest."""
DEFAULT_DELAYS: tuple[int, ...] = (1, 5)
"""Samples: the rig preset's and the range's most."""
DEFAULT_SEEDS: tuple[int, ...] = (0, 1, 2)
"""Noise seeds per point: three give a median and a worst of every noise-driven figure."""
DEFAULT_INTERIOR = 8
"""Nonlinear runs inside the box per design (each with every seed)."""
DEFAULT_MARGIN_POINTS = 32
"""Linearised points inside the box per design, besides its vertices."""


def _design_names() -> list[str]:
    """The designs with a gain rule (the rig designs): the only ones a range applies to."""
    return [n for n, d in manifest_section("designs").items() if d.get("gain_rule")]


REFERENCE_NAMES: tuple[str, ...] = ("step 10 mm", "sine 5 mm 2 Hz", "step 1 mm", "step 30 mm")
"""The choices of ``--reference``: :data:`nhm_sym.experiments.valve_range_corners.REFERENCES`'
names, written out so that ``--help`` imports no simulator (a test keeps them equal)."""
CASE_NAMES: tuple[str, ...] = ("target", "low friction", "nominal", "high friction")
"""The choices of ``--case``: :data:`nhm_sym.experiments.valve_range_corners.CASES`' names
(ditto)."""
HOLD_LIMIT = 60.0
"""s, the longest ``--hold``: :data:`nhm_sym.experiments.valve_range_corners.MAX_HOLD`
(ditto)."""


@dataclasses.dataclass(frozen=True)
class Axis:
    """One axis of the range on the command line: a repeatable flag whose values, given or
    the default, each make a run at every combination with the other axes'."""

    dest: str
    """The parsed arguments' attribute (the flag is ``--dest``)."""
    default: tuple[Any, ...]
    """The values taken when the flag is not given (its help says them)."""
    help: str
    """What a value is, with its unit; the help adds the default."""
    type: Callable[[str], Any] | None = None
    """The value's parser (None: a choice of ``default``, every one of them the default)."""
    metavar: str | None = None
    rig: str | None = None
    """What a rig file's :class:`~nhm_sym.rig.Rig` gives as this axis' default with
    ``--rig`` (an attribute path, ``params.f_v``), or None: the axis keeps its default."""

    @property
    def flag(self) -> str:
        return f"--{self.dest}"

    def default_text(self) -> str:
        shown = ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in self.default)
        shown = f"all: {shown}" if self.type is None else shown
        return shown + ("; with --rig, the file's" if self.rig else "")

    def rig_default(self, rig: Rig | None) -> tuple[Any, ...]:
        """The default with ``rig`` given (None: without a rig file)."""
        if rig is None or self.rig is None:
            return self.default
        return (type(self.default[0])(operator.attrgetter(self.rig)(rig)),)


AXES: tuple[Axis, ...] = (
    Axis(
        "valve", DEFAULT_VALVES, "valve bandwidth, Hz", scenario_args.positive, "HZ", "params.f_v"
    ),
    Axis(
        "damping", DEFAULT_DAMPINGS, "valve damping", scenario_args.positive, None, "params.zeta_v"
    ),
    Axis("rate", DEFAULT_RATES, "sample rate, Hz", scenario_args.positive, "HZ", "rate_Hz"),
    Axis(
        "delay", DEFAULT_DELAYS, "delay, samples", scenario_args.count, "SAMPLES", "delay_samples"
    ),
    Axis("reference", REFERENCE_NAMES, "a reference"),
    Axis("case", CASE_NAMES, "a plant case, Coulomb friction and leakage off nominal"),
    Axis("seed", DEFAULT_SEEDS, "a noise seed, every run once with each", scenario_args.count),
)
"""The range's axes in the order ``range.json``'s command line spells them."""


def chosen_axes(args: argparse.Namespace, rig: Rig | None = None) -> dict[str, tuple[Any, ...]]:
    """Each axis' values (:data:`AXES`), by ``dest``: the ones given, once each in the order
    given, else its default (with ``rig``, a rig file's :class:`~nhm_sym.rig.Rig`, the
    rig's own valve, damping, rate and delay); ``design`` first, the designs with a gain
    rule by default."""
    out = {"design": _chosen(args.design, _design_names())}
    out.update((a.dest, _chosen(getattr(args, a.dest), a.rig_default(rig))) for a in AXES)
    return out


def interior_count(args: argparse.Namespace) -> int:
    """``--interior``'s N: as given, else :data:`DEFAULT_INTERIOR`, or 0 with ``--rig`` (the
    box's points draw the issue's valves and rates, not the rig's)."""
    if args.interior is not None:
        return int(args.interior)
    return 0 if args.rig is not None else DEFAULT_INTERIOR


def add_range_command(sub: Any) -> None:
    """Register ``range`` on ``sub`` (an argparse subparsers object)."""
    p = sub.add_parser(
        "range",
        help="the rig designs over the valve, rate and delay range: "
        "worst case per target, CSV and markdown",
    )
    p.add_argument("--out", metavar="DIR", default="build/range", help="output directory")
    p.add_argument(
        "--design",
        action="append",
        default=None,
        choices=_design_names() or None,
        help="a design (repeatable; default: every design with a gain rule, the rig designs)",
    )
    axes = p.add_argument_group("the range (each repeatable; a run at every combination)")
    for axis in AXES:
        typed = {"type": axis.type} if axis.type is not None else {"choices": axis.default}
        axes.add_argument(
            axis.flag,
            action="append",
            default=None,
            metavar=axis.metavar,
            help=f"{axis.help} (default: {axis.default_text()})",
            **typed,
        )
    p.add_argument(
        "--hold",
        metavar="S",
        type=scenario_args.positive,
        default=None,
        help=f"every step taken after S s (at most {HOLD_LIMIT:g}) at its set point, the run "
        "S s longer, its figures read from where it starts (default: none; every run starts "
        "at rest with the estimates at zero); sines are not held",
    )
    box = p.add_argument_group("inside the box")
    box.add_argument(
        "--interior",
        metavar="N",
        type=scenario_args.count,
        default=None,
        help="nonlinear runs per design at seeded points inside the box (valve "
        "10-150 Hz, damping 0.5-0.9, 250-5000 Hz, 1-5 samples, friction "
        "+-20 %%, leakage +-50 %%, bulk modulus +-20 %%, masses +-10 %%; with --rig "
        "the plant off the file's), a reference of --reference drawn for each, every "
        f"--seed (default: {DEFAULT_INTERIOR}; with --rig, 0)",
    )
    box.add_argument(
        "--box-seed",
        type=scenario_args.count,
        default=0,
        help="the seed that draws the interior points",
    )
    box.add_argument(
        "--margins",
        action="store_true",
        help="also the linear check (gain margin >= 2, phase margin >= 30 deg) "
        "at the box's vertices (each chosen axis' least and greatest value "
        "x the plant box's 16 vertices and the nominal plant) and at "
        "--margin-points interior points; into range_margins.csv",
    )
    box.add_argument(
        "--margin-points",
        metavar="N",
        type=scenario_args.count,
        default=None,
        help="--margins: linearised points per design inside the box (default: "
        f"{DEFAULT_MARGIN_POINTS})",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="processes (default: the cores; 1: in this process)",
    )
    p.add_argument(
        "--check-targets",
        action="store_true",
        help=f"exit with status {TARGETS_MISSED} (TARGETS_MISSED) if a run misses a "
        "target or a point a margin, each miss printed to stderr; without it "
        "the tables are written and the status is 0 whatever they say",
    )
    scenario_args.add_rig_arguments(
        p, params=False, loop="its sensors and preload are the runs', every --case moves its "
        "plant off the file's, and its valve, damping, rate and delay are the axes' defaults "
        "(the rig's own point)",
    )  # fmt: skip
    p.set_defaults(handler=cmd_range)


def _chosen(given: Sequence[Any] | None, default: Sequence[Any]) -> tuple[Any, ...]:
    """The values given, once each in the order given, else the default."""
    return tuple(dict.fromkeys(given)) if given else tuple(default)


def _refuse(
    args: argparse.Namespace,
    rates: Sequence[float],
    references: Sequence[str],
    workers: int | None,
    rig: Rig | None = None,
) -> None:
    """What a run would refuse midway, refused now naming the flag and the value (or the
    rig file's key, for a value the file gave)."""
    from ..experiments.valve_range import REFERENCES, T_END
    from ..experiments.valve_range_corners import law_parameters
    from ..signals import SineSignal
    from .simulate import stroke_refusal

    if workers is not None and workers < 1:
        raise UsageError(f"--workers {workers}: must be a whole number >= 1")
    for rate in rates:
        where = (f"the rig file {args.rig}'s [sampling] rate_Hz = {rate:g}"
                 if args.rate is None and rig is not None else f"--rate {rate:g}")  # fmt: skip
        if rate * T_END < 4:
            raise UsageError(f"{where}: fewer than 4 samples in a {T_END:g} s run")
        for name in references:
            ref = REFERENCES[name]
            if isinstance(ref, SineSignal):
                period = rate / ref.frequency
                if abs(period - round(period)) > 1e-9 * period:
                    raise UsageError(
                        f"{where}: the {name} needs a whole number of "
                        f"samples a period ({period:g} at {rate:g} Hz)"
                    )
    params = law_parameters(rig, None)
    rig_file = None if rig is None else args.rig
    for name in references:
        refusal = stroke_refusal(REFERENCES[name], T_END + (args.hold or 0.0), params, rig_file)
        if refusal is not None:
            raise UsageError(f"--reference {_quoted(name)}: {refusal}")
    if args.hold is not None and args.hold > HOLD_LIMIT:
        raise UsageError(f"--hold {args.hold:g}: at most {HOLD_LIMIT:g} s")
    if args.hold is not None and all(isinstance(REFERENCES[n], SineSignal) for n in references):
        raise UsageError(f"--hold {args.hold:g}: no step among the references "
                         f"({', '.join(references)}); sines are not held")  # fmt: skip
    if args.margin_points is not None and not args.margins:
        raise UsageError(f"--margin-points {args.margin_points}: goes with --margins")


def _margin_points(
    valves: Sequence[float],
    dampings: Sequence[float],
    rates: Sequence[float],
    delays: Sequence[int],
    n: int,
    seed: int,
) -> list[Any]:
    from ..experiments.valve_box import BoxPoint, interior_points, plant_vertices
    from ..experiments.valve_range import PlantCase

    def ends(axis: Sequence[float]) -> list[float]:
        return sorted({min(axis), max(axis)})

    plants = [PlantCase(), *plant_vertices()]
    out = [
        BoxPoint(v, z, r, d, pc)
        for v in ends(valves)
        for z in ends(dampings)
        for r in ends(rates)
        for d in sorted({min(delays), max(delays)})
        for pc in plants
    ]
    return out + interior_points(n, seed)


def _quoted(text: str) -> str:
    """A value as a shell word (the references' names have spaces)."""
    return f"'{text}'" if " " in text else text


def command_line(args: argparse.Namespace, rig: Rig | None = None) -> list[str]:
    """The arguments of ``range`` that reproduce ``args``' run, every choice spelled out
    (the defaults too: a later default does not change what the line ran); ``--workers``
    and ``--check-targets`` left out (they change how it runs, not what it finds).
    ``rig``: ``--rig``'s file, read (its axes' defaults are spelled out too)."""
    words = ["range", "--out", str(args.out)]
    if args.rig is not None:
        words += ["--rig", _quoted(str(args.rig))]
    for dest, values in chosen_axes(args, rig).items():
        for v in values:
            words += [f"--{dest}", f"{v:g}" if isinstance(v, float) else _quoted(str(v))]
    if args.hold is not None:
        words += ["--hold", f"{args.hold:g}"]
    words += ["--interior", str(interior_count(args)), "--box-seed", str(args.box_seed)]
    if args.margins:
        n = DEFAULT_MARGIN_POINTS if args.margin_points is None else args.margin_points
        words += ["--margins", "--margin-points", str(n)]
    return words


def cmd_range(args: argparse.Namespace) -> int:
    """Run ``range``; ``TARGETS_MISSED`` with ``--check-targets`` if anything was missed."""
    from ..experiments.valve_box import interior_corners
    from ..experiments.valve_range import corners

    rig, _ = rig_from_args(args)
    axes = chosen_axes(args, rig)
    designs, valves, dampings = axes["design"], axes["valve"], axes["damping"]
    rates, delays, references = axes["rate"], axes["delay"], axes["reference"]
    cases, seeds = axes["case"], axes["seed"]
    _refuse(args, rates, references, args.workers, rig)
    points = [c for z in dampings for c in corners(valves, rates, delays, references, cases, z)]
    points += interior_corners(interior_count(args), args.box_seed, references)
    if args.hold is not None:
        points = [dataclasses.replace(c, hold=args.hold) if c.is_step else c for c in points]
    n_margin = DEFAULT_MARGIN_POINTS if args.margin_points is None else args.margin_points
    margin_points = (
        _margin_points(valves, dampings, rates, delays, n_margin, args.box_seed)
        if args.margins
        else []
    )
    command = command_line(args, rig)
    text, missed, _ = range_report(
        Path(args.out), designs, points, seeds, margin_points, args.workers, command, rig
    )
    print(text)
    if not args.check_targets:
        return 0
    for why in missed:
        print(f"{PROG}: target missed: {why}", file=sys.stderr)
    return TARGETS_MISSED if missed else 0
