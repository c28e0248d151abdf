"""The CLI's ``simulate``: the reference it builds, the runs it makes, the text it prints."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import DesignError, ParameterError
from ..experiments.metrics import SETTLING_BAND, peak_tracking_error, rig_metrics, step_metrics
from ..experiments.paper_cases import run_paper_cases
from ..experiments.rig_targets import FINAL_WINDOW, Target, final_error_mean, run_targets
from ..experiments.runs import STEP, T_END
from ..manifest import designs, function_info
from ..params import Parameters
from ..rig import Rig
from ..signals import RampHoldSignal, ReferenceSignal, SineSignal, StepSignal
from ..sim import (
    END_STOP_CLEARANCE,
    PAPER_STEP,
    SCENARIOS,
    Scenario,
    SimulationResult,
    simulate,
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


SCENARIO_FLAGS: dict[str, str] = {
    "t_end": "t_end", "method": "method", "spool_limit": "spool limit",
    "control_rate": "sample rate", "delay_samples": "delay samples",
    "position_noise": "position noise", "position_resolution": "position resolution",
    "pressure_noise": "pressure noise", "pressure_resolution": "pressure resolution",
    "velocity_sensors": "velocity sensors", "seed": "noise seed", "valve": "valve",
    "valve_bandwidth": "valve bandwidth", "valve_damping": "valve damping",
    "interval_integrator": "interval integrator", "fixed_step": "fixed step",
}  # fmt: skip
"""The scenario settings a run's header compares with its preset, and how it names them."""


def _pct(v: float) -> str:
    return f"{v * 100:+.3g} %"


def _number(value: Any) -> str:
    """A parameter as the header shows it: a number, or an interval ``[lower, upper]``."""
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(f"{float(v):g}" for v in value) + "]"
    return f"{float(value):g}"


def deviations(result: SimulationResult, preset: str | None = None) -> list[str]:
    """Everything about a run that is off nominal, in words: the plant's friction and
    leakage, adaptation off, the law's parameters off Table II, the design constants off
    their emitted defaults (the caller's or the scenario's gain rule), and each scenario
    setting that differs from the preset ``preset`` (default: ``rig`` for a sampled run,
    else ``ideal``)."""
    m = result.meta
    out: list[str] = []
    if m.get("friction"):
        out.append(f"friction {_pct(float(m['friction']))}")
    if m.get("leakage"):
        out.append(f"leakage {_pct(float(m['leakage']))}")
    if m.get("design") is not None and m.get("adaptive") is False:
        out.append("adaptation off")
    valve = bool(m.get("valve"))
    params = {k: v for k, v in dict(m.get("params") or {}).items()
              if not (valve and k in ("f_v", "zeta_v"))}  # fmt: skip
    if params:
        out.append("law's parameters " + ", ".join(f"{k}={_number(v)}" for k, v in params.items()))
    if m.get("gains"):
        shown = ", ".join(f"{k}={v:.4g}" for k, v in dict(m["gains"]).items())
        out.append(f"gains off the emitted defaults (--gain, the gain rule) {shown}")
    name = preset or ("rig" if m.get("control_rate") is not None else "ideal")
    base = SCENARIOS.get(name)
    # a sampled run's meta names its interval integrator as its method; the rig settings
    # are in a run's meta only when it is sampled or has a valve (prepare's _rig_meta)
    keys = [k for k in SCENARIO_FLAGS if k != "t_end" and k in m]
    keys = [k for k in keys if not (k == "method" and m.get("control_rate") is not None)]
    keys = [k for k in keys if k in ("method", "spool_limit") or "control_rate" in m]
    if base is not None:
        changed = [
            f"{SCENARIO_FLAGS[k]} {m[k]!r} (preset {getattr(base, k)!r})"
            for k in keys
            if m[k] != getattr(base, k)
        ]
        if changed:
            out.append(f"scenario {name} with " + ", ".join(changed))
    return out


def _um(v: float) -> str:
    """A length in um, or mm from 1 mm up; a dash for a run that stopped."""
    if not math.isfinite(v):
        return "- (run stopped)"
    return f"{v * 1e3:.3g} mm" if abs(v) >= 1e-3 else f"{v * 1e6:.3g} um"


def tracking_line(result: SimulationResult, reference: ReferenceSignal | None) -> str | None:
    """The tracking metrics by the docs' definitions: the final error (mean ``|y - r|``
    over the last :data:`FINAL_WINDOW`), the peak error; for a step, the 2 % settling time
    and the overshoot. None for the open loop."""
    design = result.meta.get("design")
    if design is None:
        return None
    out = designs()[str(design)].output
    parts = [
        f"final error {_um(final_error_mean(result, out, FINAL_WINDOW))} "
        f"(mean |{out} - r| over the last {FINAL_WINDOW:g} s)",
        f"peak error {_um(peak_tracking_error(result, out))}",
    ]
    if isinstance(reference, StepSignal) and reference.amplitude != 0:
        sm = step_metrics(result, out, reference)
        settle = f"{sm.settling:.3g} s" if math.isfinite(sm.settling) else "never"
        parts += [f"{SETTLING_BAND:.0%} settling {settle}", f"overshoot {sm.overshoot * 100:.3g} %"]
    return f"  tracking: {', '.join(parts)}"


def rig_line(result: SimulationResult, reference: ReferenceSignal | None) -> str | None:
    """A sampled run's rig metrics over its last second: command and spool jitter, the
    limit-cycle verdict and frequency, the pressure ripple (the pressures' ranges over the
    run are :func:`describe`'s line of every run). None for a continuous run."""
    design = result.meta.get("design")
    if result.meta.get("control_rate") is None or design is None:
        return None
    if not result.completed:
        return "  rig, last 1 s: - (the run stopped: no last second of a running loop)"
    out = designs()[str(design)].output
    rm = rig_metrics(result, out, reference if isinstance(reference, StepSignal) else STEP)
    cycle = (f"yes, {rm.cycle_frequency:.3g} Hz" if rm.cycle_frequency is not None else "yes"
             ) if rm.limit_cycle else "no"  # fmt: skip
    return (
        f"  rig, last 1 s: command jitter {_um(rm.command_jitter_step)} RMS step, "
        f"{_um(rm.command_jitter_std)} std; spool jitter {_um(rm.jitter_step)} RMS step, "
        f"{_um(rm.jitter_std)} std; limit cycle {cycle}; pressure ripple "
        f"{rm.ripple / 1e5:.3g} bar std"
    )


def judged_targets(
    result: SimulationResult, reference: ReferenceSignal | None
) -> tuple[Target, ...]:
    """The targets a step run is judged by (:func:`~nhm_sym.experiments.rig_targets.run_targets`);
    none for another reference or the open loop."""
    design = result.meta.get("design")
    if design is None or not isinstance(reference, StepSignal) or reference.amplitude == 0:
        return ()
    return run_targets(result, designs()[str(design)].output, reference, run_params(result))


def run_params(result: SimulationResult) -> Parameters:
    """The law's parameters a run records (its rig file's, or those off Table II), so that
    its targets are judged at its own supply and strokes."""
    m = result.meta
    changed = {**dict(m.get("params") or {}), **dict((m.get("rig") or {}).get("params") or {})}
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in changed.items()}
    return Parameters().replace(**values)


def misses(result: SimulationResult, targets: Sequence[Target]) -> list[str]:
    """What a ``--check-targets`` run fails on: each target missed, and a run that ended
    before ``t_end`` (an end stop, a pressure bound)."""
    out = [] if result.completed else [f"stopped early: {result.stop_reason}"]
    return out + [f"{t.name} {t.shown} (needs {t.required})" for t in targets if not t.met]


def targets_line(targets: Sequence[Target], t_end: float = T_END) -> str | None:
    """The verdict against the targets, one line; None if no target judges the run.
    ``t_end``: the run's, s; shorter than the targets' runs (:data:`T_END`), it says so."""
    if not targets:
        return None
    where = targets[0].scenario
    if t_end < T_END:
        where += f", on a {t_end:g} s run: the targets are set for {T_END:g} s"
    missed = [f"{t.name} {t.shown} (needs {t.required})" for t in targets if not t.met]
    if not missed:
        return f"  targets ({where}): meets all {len(targets)}"
    return f"  targets ({where}): misses {len(missed)} of {len(targets)}: " + "; ".join(missed)


def describe(
    result: SimulationResult,
    reference: ReferenceSignal | None = PAPER_STEP,
    preset: str | None = None,
) -> str:
    """A few lines on what a run did: what was run and what of it is off nominal
    (:func:`deviations`), how it ended, the tracking metrics, the rig metrics of a sampled
    run, the verdict against the targets, the pressures and the cost. ``reference``: the
    run's (the tracking metrics of a step include settling and overshoot)."""
    m = result.meta
    off = deviations(result, preset)
    lines = [
        f"{m.get('label') or m.get('design')}: plant {m.get('plant')}, design {m.get('design')}, "
        f"{m.get('method')}, backend {m.get('backend')}",
        f"  off nominal: {'; '.join(off) if off else 'nothing (the nominal plant and preset)'}",
        f"  ended: {result.stop_reason or 'reached t_end = ' + str(m.get('t_end')) + ' s'}",
    ]
    verdict = targets_line(judged_targets(result, reference), float(m.get("t_end", T_END)))
    for line in (tracking_line(result, reference), rig_line(result, reference), verdict):
        if line is not None:
            lines.append(line)
    s = result.summary()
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


def stroke_refusal(reference: ReferenceSignal, t_end: float, params: Parameters) -> str | None:
    """Why ``reference`` cannot run on a rig of ``params`` (its strokes ``y01``, ``y02``):
    it reaches past the stroke less the end-stop clearance over ``[0, t_end]``; None if it
    stays inside."""
    stroke = min(params.y01, params.y02)
    limit = stroke - END_STOP_CLEARANCE
    peak = reference_peak(reference, t_end)
    if peak <= limit:
        return None
    return (
        f"the reference reaches {peak:g} m, outside the stroke +-{stroke:g} m (the run "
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
    missed a target or stopped early (:func:`misses`), ``"<label>: <what>"``; the CLI's
    ``--check-targets`` exits non-zero if there is any.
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
