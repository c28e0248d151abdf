"""The CLI's ``simulate``: the reference it builds, the runs it makes, the text it prints."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..experiments.paper_cases import run_paper_cases
from ..signals import RampHoldSignal, ReferenceSignal, SineSignal, StepSignal
from ..sim import PAPER_STEP, SCENARIOS, Scenario, SimulationResult, simulate

__all__ = ["REFERENCE_OPTIONS", "Report", "build_reference", "describe", "simulate_report"]


def describe(result: SimulationResult) -> str:
    """A few lines on what a run did: how it ended, errors, pressures, cost."""
    s = result.summary()
    m = result.meta
    lines = [
        f"{m.get('label') or m.get('design')}: plant {m.get('plant')}, design {m.get('design')}, "
        f"leakage {m.get('leakage', 0):+.0%}, adaptive {m.get('adaptive')}, {m.get('method')}",
        f"  ended: {result.stop_reason or 'reached t_end = ' + str(m.get('t_end')) + ' s'}",
    ]
    errs = ", ".join(
        f"{n} {s[f'{n}_final']:.4g} {u}"
        for n, u in zip(result.names["errors"], result.units["errors"], strict=True)
    )
    if errs:
        lines.append(f"  final errors: {errs}")
    press = ", ".join(
        f"{n} {s[f'{n}_min'] / 1e5:.2f}..{s[f'{n}_max'] / 1e5:.2f} bar"  # type: ignore[operator]
        for n, u in zip(result.names["states"], result.units["states"], strict=True)
        if u == "Pa"
    )
    lines.append(f"  pressures: {press}")
    st = result.stats
    lines.append(
        f"  cost: {st.wall_time:.3f} s wall, {st.rhs_evaluations} RHS, "
        f"{st.jacobian_evaluations} Jacobians, {st.lu_decompositions} LU"
    )
    return "\n".join(lines)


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
    non-finite value); the CLI exits non-zero if there is any.
    """

    text: str
    written: tuple[Path, ...]
    failures: tuple[str, ...]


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
) -> Report:
    """The CLI's ``simulate``: the paper's three cases, or one run.

    The three cases run when neither ``leakage`` nor ``friction`` is given on the paper's
    own plant and design; then ``adaptive=False`` is refused (the third case is already
    the non-adaptive one). Runs go through :func:`nhm_sym.sim.simulate` with ``backend``
    (default ``"auto"``: a sampled scenario's loop runs compiled). ``csv``: one CSV and its
    JSON record per run, each path in :attr:`Report.written` (three cases: ``<stem>_1.csv``...).
    """
    paper = leakage is None and friction is None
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
                     friction=friction or 0.0, adaptive=adaptive, gains=gains, backend=backend),
        )  # fmt: skip
    written: list[Path] = []
    if csv is not None:
        for i, r in enumerate(results):
            path = csv if len(results) == 1 else csv.with_name(f"{csv.stem}_{i + 1}{csv.suffix}")
            written.extend(r.to_csv(path))
    failures = tuple(r.stop_reason or "" for r in results if r.failed)
    return Report("\n".join(describe(r) for r in results), tuple(written), failures)
