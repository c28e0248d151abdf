"""The text ``nhm-sym simulate --sil`` prints: a software-in-the-loop run and its metrics."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from ..controller import DEFAULT_RATE
from ..errors import ParameterError
from ..experiments.metrics import rig_metrics
from ..manifest import designs
from ..signals import StepSignal
from ..sil import SilRun, run_sil
from ..sim import Scenario
from .run_description import judged_targets, rig_line, targets_line, tracking_line

__all__ = ["sil_report"]


def sil_report(
    design: str,
    plant: str | None,
    scenario: Scenario,
    *,
    setpoint: float = 0.01,
    friction: float | None = None,
    leakage: float | None = None,
    gains: Mapping[str, float] | None = None,
    rate: float = DEFAULT_RATE,
    precision: str = "double",
    csv: Path | None = None,
) -> tuple[str, SilRun]:
    """The text ``nhm-sym simulate --sil`` prints for one :func:`run_sil`, and the run.

    ``plant``: a short plant name, which must be the design's own (its first; None takes
    it); ``friction``/``leakage`` None: the targets' case. ``csv``: the run's signals
    written there (:meth:`SimulationResult.to_csv`).
    """
    if design not in designs():
        raise ParameterError(f"design = {design!r}: known {list(designs())}")
    given = [k for k, v in (("friction", friction), ("leakage", leakage)) if v is not None]
    own = designs()[design].plants[0]
    if plant is not None and plant != own:
        raise ParameterError(f"--sil runs {design} on its own plant {own!r}, not {plant!r}")
    friction = 0.2 if friction is None else friction
    leakage = 0.1 if leakage is None else leakage
    run = run_sil(design, scenario, setpoint=setpoint, friction=friction, leakage=leakage,
                  gains=gains, rate=rate, precision=precision)  # fmt: skip
    r = run.result
    step = StepSignal(amplitude=setpoint, rate=rate)
    m = rig_metrics(r, designs()[design].output, step)
    s = m.step
    diffs = ", ".join(f"{k} {v:.2g}" for k, v in run.differences.items())
    unasked = " and ".join(k for k in ("friction", "leakage") if k not in given)
    why = f"; {unasked} not given: the targets' case" if unasked else ""
    lines = [
        f"software in the loop: {design}'s C controller ({precision}) on {r.meta['plant']}, "
        f"{scenario.control_rate:g} Hz, delay {scenario.delay_samples}, valve "
        f"{'yes' if scenario.valve else 'no'}, seed {scenario.seed}, to {setpoint * 1e3:g} mm",
        f"  off nominal: friction {friction * 100:+.3g} %, leakage {leakage * 100:+.3g} %{why}",
        "completed" if r.completed else f"stopped: {r.stop_reason}",
        f"C vs the CasADi reference update, largest relative difference over {run.compared} "
        f"samples: {diffs}; samples refused: {run.refused}",
        f"max command {s.max_spool * 1e3:.3g} mm, at the stroke {m.saturation:.3g} s",
    ]
    verdict = targets_line(judged_targets(r, step), scenario.t_end)
    lines += [x for x in (tracking_line(r, step), rig_line(r, step), verdict) if x is not None]
    if csv is not None:
        for path in r.to_csv(csv):
            lines.append(f"wrote {path}")
    return "\n".join(lines), run
