"""Where the designs stand on a rig: each design under ``ideal``, each rig effect alone, ``rig``.

Every design runs on its first plant (LuGre), the 10 mm step of :mod:`.runs` on the
targets' plant (friction +20 %, leakage +10 %), the command limited to the valve's stroke,
3 s, from its default start. No design is retuned: the table shows what is. Effects that
need a sampled controller other than the sampling itself (delay, noise) are run at
:data:`EFFECT_RATE`, the fastest rate of the table, so the sampling adds least to them.

:func:`rig_table` computes the rows, :func:`write_table` writes ``rig_table.csv`` and
``rig_table.md`` (the README's table); ``nhm-sym rig-table`` calls both.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from .. import sim
from ..params import Parameters
from ..sim.scenario import SCENARIOS, Scenario
from .csv_table import write_rows
from .metrics import RigMetrics, rig_metrics
from .runs import STEP, T_END, TARGET_CASE, output_of

__all__ = [
    "COLUMNS",
    "DEMO_RUNS",
    "EFFECT_RATE",
    "RIG_DESIGNS",
    "RigRow",
    "demo_summary",
    "rig_rows",
    "rig_table",
    "rig_table_report",
    "row_cells",
    "row_scenario",
    "run_row",
    "table_markdown",
    "write_table",
]

EFFECT_RATE = 5000.0
"""Hz: the controller rate of the delay and noise rows (the table's fastest sampling)."""

RIG_DESIGNS: tuple[str, ...] = (
    "paper", "paper_reduced", "ours", "ours_reduced", "ours_rig", "ours_rig_reduced",
)  # fmt: skip
"""The designs of the table: the paper's, our ideal-loop ones and our rig ones, full and
reduced."""


def rig_rows() -> dict[str, Scenario]:
    """Row label -> its scenario (before the table's common duration and stroke)."""
    rig = SCENARIOS["rig"]
    noisy = replace(rig, delay_samples=0, valve=False, valve_bandwidth=None, valve_damping=None,
                    control_rate=EFFECT_RATE)  # fmt: skip
    rows: dict[str, Scenario] = {"ideal": SCENARIOS["ideal"]}
    for rate in (5000.0, 2000.0, 1000.0):
        rows[f"sampled {rate / 1e3:g} kHz"] = Scenario(control_rate=rate)
    rows[f"1-sample delay @ {EFFECT_RATE / 1e3:g} kHz"] = Scenario(
        control_rate=EFFECT_RATE, delay_samples=1
    )
    rows[f"sensor noise @ {EFFECT_RATE / 1e3:g} kHz"] = noisy
    for fv in (300.0, 150.0, 80.0):
        rows[f"valve {fv:g} Hz"] = Scenario(
            valve=True, valve_bandwidth=fv, valve_damping=rig.valve_damping
        )
    rows["rig"] = rig
    return rows


def row_scenario(label: str, t_end: float = T_END) -> Scenario:
    """The scenario of row ``label`` with the table's duration and the command's stroke."""
    rows = rig_rows()
    if label not in rows:
        raise KeyError(f"no rig-table row {label!r}; rows: {list(rows)}")
    return replace(rows[label], t_end=t_end, spool_limit=Parameters().xv_max, progress=False)


@dataclass(frozen=True)
class RigRow:
    """One cell row of the table: a design under a row's scenario, and its metrics."""

    design: str
    row: str
    stop_reason: str | None
    metrics: RigMetrics


def run_row(design: str, label: str, t_end: float = T_END) -> RigRow:
    """One design under one row, measured by :func:`~.metrics.rig_metrics`."""
    plant = sim.designs()[design].plants[0]
    case = TARGET_CASE
    result = sim.simulate(plant, design, STEP, row_scenario(label, t_end),
                          friction=case["friction"], leakage=case["leakage"])  # fmt: skip
    return RigRow(design, label, result.stop_reason, rig_metrics(result, output_of(design), STEP))


def rig_table(
    designs: Sequence[str] = RIG_DESIGNS, rows: Sequence[str] | None = None
) -> list[RigRow]:
    """Every design under every row (default: all of :func:`rig_rows`)."""
    labels = list(rig_rows()) if rows is None else list(rows)
    return [run_row(d, r) for d in designs for r in labels]


COLUMNS = ("design", "scenario", "completed", "final error mm", "settling s", "overshoot %",
           "peak error mm", "spool jitter um/sample", "spool std um", "jitter Hz",
           "pressure ripple bar", "limit cycle", "cycle Hz", "saturated s", "stop")  # fmt: skip


def row_cells(r: RigRow) -> list[str]:
    m, s = r.metrics, r.metrics.step

    def f(v: float | None, scale: float, fmt: str) -> str:
        return "-" if v is None or not math.isfinite(v) else format(v * scale, fmt)

    stop = "" if r.stop_reason is None else r.stop_reason.split(" (")[0].split(":")[0]
    return [r.design, r.row, "yes" if s.completed else "no", f(s.final_error, 1e3, ".3g"),
            f(s.settling, 1.0, ".3g"), f(s.overshoot, 100.0, ".3g"), f(s.peak_error, 1e3, ".3g"),
            f(m.jitter_step, 1e6, ".3g"), f(m.jitter_std, 1e6, ".3g"),
            f(m.jitter_frequency, 1.0, ".0f"), f(m.ripple, 1e-5, ".3g"),
            "yes" if m.limit_cycle else "no", f(m.cycle_frequency, 1.0, ".0f"),
            f(m.saturation, 1.0, ".3g"), stop]  # fmt: skip


def table_markdown(rows: Sequence[RigRow]) -> str:
    """The table as GitHub markdown (the README's)."""
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(row_cells(r)) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def write_table(rows: Sequence[RigRow], out: str | Path) -> tuple[Path, Path]:
    """``rig_table.csv`` (the displayed cells) and ``rig_table.md`` under ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path, md_path = out / "rig_table.csv", out / "rig_table.md"
    write_rows(csv_path, COLUMNS, (row_cells(r) for r in rows))
    md_path.write_text(table_markdown(rows))
    return csv_path, md_path


def rig_table_report(out: str | Path = "figures", designs: Sequence[str] = RIG_DESIGNS) -> str:
    """The CLI's ``rig-table``: every row, written as CSV and markdown; the markdown and paths."""
    csv_path, md_path = write_table(rig_table(designs), out)
    return f"{md_path.read_text()}\nwritten: {csv_path}\nwritten: {md_path}"


DEMO_RUNS: tuple[tuple[str, str, str], ...] = (
    ("paper_reduced", "ideal", "the paper's reduced design, ideal loop"),
    ("ours", "ideal", "our design, ideal loop"),
    ("ours", "rig", "our design on the rig"),
    ("ours_rig", "ideal", "our rig design, ideal loop"),
    ("ours_rig", "rig", "our rig design on the rig"),
)
"""The demo's runs: (design, table row, what it shows)."""


def demo_summary() -> str:
    """The demo's one summary table: the paper's case, our designs under ``ideal`` and ``rig``.

    Each run as in the table (:func:`run_row`), with a verdict a newcomer can read.
    """
    rows = [run_row(d, r) for d, r, _ in DEMO_RUNS]
    lines = ["demo: what works and what does not (10 mm step, friction +20 %, leakage +10 %):",
             table_markdown(rows)]  # fmt: skip
    for (_, _, what), r in zip(DEMO_RUNS, rows, strict=True):
        s, m = r.metrics.step, r.metrics
        if not s.completed:
            verdict = f"FAILS: {r.stop_reason}"
        elif m.limit_cycle:
            verdict = (f"runs but oscillates ({m.cycle_frequency:.0f} Hz limit cycle), final "
                       f"error {s.final_error * 1e3:.3g} mm")  # fmt: skip
        elif math.isfinite(s.settling):
            verdict = (
                f"works: settles in {s.settling:.2f} s, final error {s.final_error * 1e6:.3g} um"
            )
        else:
            verdict = f"does not settle within 2 %: final error {s.final_error * 1e3:.3g} mm"
        lines.append(f"  {what}: {verdict}")
    return "\n".join(lines)
