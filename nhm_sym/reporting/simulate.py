"""The CLI's ``simulate``: the reference it builds and the runs it makes (the text it prints
about a run is :mod:`.run_description`'s)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import DesignError, ParameterError
from ..experiments.paper_cases import run_paper_cases
from ..manifest import designs, function_info
from ..params import Parameters
from ..rig import Rig
from ..signals import RampHoldSignal, ReferenceSignal, SineSignal, StepSignal
from ..sim import END_STOP_CLEARANCE, PAPER_STEP, SCENARIOS, Scenario, simulate
from .run_description import (
    SCENARIO_FLAGS,
    describe,
    deviations,
    judged_targets,
    misses,
    rig_line,
    targets_line,
    tracking_line,
)

__all__ = [
    "REFERENCE_OPTIONS",
    "SCENARIO_FLAGS",
    "Report",
    "build_reference",
    "describe",
    "deviations",
    "judged_targets",
    "reference_peak",
    "misses",
    "reference_order",
    "reference_overflow",
    "rig_line",
    "simulate_report",
    "stroke_refusal",
    "targets_line",
    "tracking_line",
]


REFERENCE_SAMPLES = 2001
"""Points at which :func:`reference_peak` evaluates a reference over the run: a step's
filter and a sine of up to some hundred hertz over seconds are resolved (a peak
between two points is missed by at most the signal's change over one interval)."""


def reference_peak(reference: ReferenceSignal, t_end: float) -> float:
    """m, the largest ``|r(t)|`` of ``reference`` over ``[0, t_end]``; ``inf`` if it
    overflows (a reference no stroke holds)."""
    t = np.linspace(0.0, float(t_end), REFERENCE_SAMPLES)
    try:
        with np.errstate(over="raise", invalid="raise"):
            values = np.asarray(reference.derivatives(t, 0), dtype=float)[0]
    except (OverflowError, FloatingPointError):
        return math.inf
    peak = float(np.max(np.abs(values)))
    return peak if math.isfinite(peak) else math.inf


def reference_order(design: str | None) -> int:
    """The highest derivative of the reference that ``design``'s law reads (its ``r`` port
    holds the reference and its derivatives); 0 in open loop (None)."""
    if design is None:
        return 0
    known = designs()
    if design not in known:
        raise DesignError(f"unknown design {design!r}; known: {sorted(known)}")
    info = known[design]
    ports = [function_info(f).input("r").size for f in (info.controller, info.virtual) if f]
    return max(ports) - 1


def reference_overflow(reference: ReferenceSignal, t_end: float, order: int) -> int | None:
    """The lowest derivative order up to ``order`` whose values over ``[0, t_end]`` (at
    :data:`REFERENCE_SAMPLES` points) are not finite doubles, or None if none overflows: a
    filter rate or a frequency so large that ``rate^k`` leaves the doubles is no reference a
    law can follow."""
    t = np.linspace(0.0, float(t_end), REFERENCE_SAMPLES)
    for k in range(order + 1):
        try:
            with np.errstate(over="raise", invalid="raise"):
                values = np.asarray(reference.derivatives(t, k), dtype=float)[k]
        except (OverflowError, FloatingPointError):
            return k
        if not np.all(np.isfinite(values)):
            return k
    return None


def stroke_refusal(reference: ReferenceSignal, t_end: float, params: Parameters,
                   rig_file: str | None = None) -> str | None:  # fmt: skip
    """Why ``reference`` cannot run on a rig of ``params`` (its strokes ``y01``, ``y02``):
    it reaches past the stroke less the end-stop clearance over ``[0, t_end]``; None if it
    stays inside. ``rig_file``: the rig file the strokes came from, named with its keys."""
    stroke = min(params.y01, params.y02)
    limit = stroke - END_STOP_CLEARANCE
    peak = reference_peak(reference, t_end)
    if peak <= limit:
        return None
    whose = ("the stroke" if rig_file is None
             else f"the rig file {rig_file}'s stroke ([strokes] y01_m, y02_m)")  # fmt: skip
    return (
        f"the reference reaches {peak:g} m, outside {whose} +-{stroke:g} m (the run "
        f"stops {END_STOP_CLEARANCE * 1e3:g} mm before an end stop, at +-{limit:g} m)"
    )


REFERENCE_OPTIONS: dict[str, tuple[str, ...]] = {
    "step": ("amplitude", "rate", "delay", "initial"),
    "ramp": ("amplitude", "duration", "rate", "delay", "initial"),
    "sine": ("amplitude", "frequency", "phase", "offset"),
}
"""The references the CLI offers and the options each takes (the signal's fields)."""

_SIGNALS: dict[str, type[Any]] = {"step": StepSignal, "ramp": RampHoldSignal, "sine": SineSignal}


def build_reference(kind: str, **options: float | None) -> ReferenceSignal:
    """A reference by name, options not given keeping the signal's defaults.

    An option the reference does not take is refused, naming the ones it does (a
    ParameterError); a name no reference takes is a TypeError, as for any function.
    """
    if kind not in REFERENCE_OPTIONS:
        raise ParameterError(f"unknown reference {kind!r}; known: {list(REFERENCE_OPTIONS)}")
    unknown = sorted(set(options) - {k for keys in REFERENCE_OPTIONS.values() for k in keys})
    if unknown:
        raise TypeError(f"build_reference() got unexpected keyword arguments {unknown}")
    given = {k: v for k, v in options.items() if v is not None}
    foreign = sorted(set(given) - set(REFERENCE_OPTIONS[kind]))
    if foreign:
        raise ParameterError(
            f"reference {kind!r} takes no {', '.join(foreign)}; it takes "
            f"{', '.join(REFERENCE_OPTIONS[kind])}"
        )
    signal: ReferenceSignal = _SIGNALS[kind](**given)
    return signal


@dataclass(frozen=True)
class Report:
    """What the CLI's ``simulate`` did: its text, the files it wrote, the runs that failed.

    ``failures``: the stop reason of each run that failed (solver failure, stall,
    non-finite value); the CLI exits non-zero if there is any. ``missed``: per run that
    missed a target or stopped early (:func:`~.run_description.misses`),
    ``"<label>: <what>"``; the CLI's ``--check-targets`` exits non-zero if there is any.
    """

    text: str
    written: tuple[Path, ...]
    failures: tuple[str, ...]
    missed: tuple[str, ...] = ()


def simulate_report(
    plant: str = "reduced_lugre",
    design: str | None = "paper_reduced",
    reference: ReferenceSignal = PAPER_STEP,
    scenario: Scenario = SCENARIOS["ideal"],
    *,
    leakage: float | None = None,
    friction: float | None = None,
    adaptive: bool = True,
    gains: Mapping[str, float] | None = None,
    csv: Path | None = None,
    backend: str = "auto",
    preset: str | None = None,
    rig: Rig | None = None,
    params: Parameters | None = None,
) -> Report:
    """The CLI's ``simulate``: the paper's three cases, or one run.

    The three cases run when neither ``leakage`` nor ``friction`` is given on the paper's
    own plant and design; then ``adaptive=False`` is refused (the third case is already
    the non-adaptive one). Runs go through :func:`nhm_sym.sim.simulate` with ``backend``
    (default ``"auto"``: a sampled scenario's loop runs compiled). ``csv``: one CSV and its
    JSON record per run, each path in :attr:`Report.written` (three cases: ``<stem>_1.csv``...).
    ``preset``: the preset ``scenario`` was made from, whose settings the header compares.
    ``rig`` (a rig file's :class:`~nhm_sym.rig.Rig`) or ``params``: one run on that rig,
    or with those physical parameters for the plant and the law together. A reference that
    leaves the run's stroke (the rig's, ``params``' or Table II's) is refused
    (:func:`stroke_refusal`), a ParameterError, before anything runs.
    """
    run_params = rig.params if isinstance(rig, Rig) else params or Parameters()
    refusal = stroke_refusal(reference, scenario.t_end, run_params)
    if refusal is not None:
        whose = f" (the rig file {rig.source}'s strokes)" if isinstance(rig, Rig) else ""
        raise ParameterError(f"reference {reference!r}: {refusal}{whose}")
    paper = leakage is None and friction is None and rig is None and params is None
    paper = paper and plant == "reduced_lugre" and design == "paper_reduced"
    if paper and not adaptive:
        raise ParameterError(
            "adaptive=False needs leakage or friction: the paper's three cases fix adaptation "
            "per case (the third is non-adaptive)"
        )
    if paper:
        results = run_paper_cases(scenario, reference=reference, gains=gains, backend=backend)
    else:
        results = (
            simulate(plant, design, reference, scenario, leakage=leakage or 0.0,
                     friction=friction or 0.0, adaptive=adaptive, gains=gains, backend=backend,
                     rig=rig, params=params),
        )  # fmt: skip
    written: list[Path] = []
    if csv is not None:
        for i, r in enumerate(results):
            path = csv if len(results) == 1 else csv.with_name(f"{csv.stem}_{i + 1}{csv.suffix}")
            written.extend(r.to_csv(path))
    failures = tuple(r.stop_reason or "" for r in results if r.failed)
    missed = tuple(
        f"{r.meta.get('label') or r.meta.get('design')}: {why}"
        for r in results
        for why in misses(r, judged_targets(r, reference))
    )
    text = "\n".join(describe(r, reference, preset) for r in results)
    return Report(text, tuple(written), failures, missed)
