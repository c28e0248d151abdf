"""The text ``nhm-sym simulate --sil`` prints: a software-in-the-loop run and its metrics."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from ..controller import DEFAULT_RATE
from ..errors import ParameterError
from ..experiments.metrics import rig_metrics
from ..manifest import designs
from ..sil import SilRun, run_sil
from ..sim import Scenario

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
    own = designs()[design].plants[0]
    if plant is not None and plant != own:
        raise ParameterError(f"--sil runs {design} on its own plant {own!r}, not {plant!r}")
    friction = 0.2 if friction is None else friction
    leakage = 0.1 if leakage is None else leakage
    run = run_sil(design, scenario, setpoint=setpoint, friction=friction, leakage=leakage,
                  gains=gains, rate=rate, precision=precision)  # fmt: skip
    r = run.result
    m = rig_metrics(r, designs()[design].output)
    s = m.step
    diffs = ", ".join(f"{k} {v:.2g}" for k, v in run.differences.items())
    lines = [
        f"software in the loop: {design}'s C controller ({precision}) on {r.meta['plant']}, "
        f"{scenario.control_rate:g} Hz, delay {scenario.delay_samples}, valve "
        f"{'yes' if scenario.valve else 'no'}, seed {scenario.seed}, to {setpoint * 1e3:g} mm "
        f"(friction {friction:+g}, leakage {leakage:+g})",
        "completed" if r.completed else f"stopped: {r.stop_reason}",
        f"C vs the CasADi reference update, largest relative difference over {run.compared} "
        f"samples: {diffs}; samples refused: {run.refused}",
        f"final error {s.final_error * 1e3:.4g} mm, settling {s.settling:.3g} s, overshoot "
        f"{s.overshoot * 100:.3g} %, max command {s.max_spool * 1e3:.3g} mm, pressures "
        f"{s.min_pressure / 1e5:.3g} .. {s.peak_pressure / 1e5:.3g} bar",
        f"last second: spool jitter {m.jitter_std * 1e6:.3g} um std, pressure ripple "
        f"{m.ripple / 1e5:.3g} bar std, limit cycle "
        + (f"yes ({m.cycle_frequency:.3g} Hz)" if m.limit_cycle else "no")
        + f"; at the stroke {m.saturation:.3g} s",
    ]
    if csv is not None:
        for path in r.to_csv(csv):
            lines.append(f"wrote {path}")
    return "\n".join(lines), run
