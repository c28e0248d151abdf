"""The text that describes one run: what was run and what of it is off nominal, how it
ended, its tracking and rig metrics, its verdict against the targets.

:func:`describe` is the few lines ``nhm-sym simulate`` (:mod:`nhm_sym.reporting.simulate`)
prints per run; its parts, and :func:`misses` (what ``--check-targets`` fails on), are
shared with ``simulate --sil`` (:mod:`nhm_sym.reporting.sil`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ..experiments.metrics import SETTLING_BAND, peak_tracking_error, rig_metrics, step_metrics
from ..experiments.rig_step_targets import FINAL_WINDOW, Target, final_error_mean, run_targets
from ..experiments.runs import STEP, T_END
from ..manifest import designs
from ..params import Parameters
from ..signals import ReferenceSignal, StepSignal
from ..sim import PAPER_STEP, SCENARIOS, SimulationResult

__all__ = [
    "SCENARIO_FLAGS",
    "describe",
    "deviations",
    "judged_targets",
    "misses",
    "rig_line",
    "run_params",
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
    """The targets a step run is judged by
    (:func:`~nhm_sym.experiments.rig_step_targets.run_targets`); none for another reference or
    the open loop."""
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
