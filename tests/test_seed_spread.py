"""The docs' figures that depend on the sensors' noise are quoted over seeds, and hold.

Two places quote them as median and worst over noise seeds 0-7, naming the signal: the
README's walkthrough (its rig command, ``ours_rig`` on the nominal plant, the final error)
and the seed table of ``docs/rig-designs.md`` (both rig designs in the targets' case: final
error, peak error, the valve spool's jitter and the command's). Each is parsed from its
page and recomputed here, run by run, on the compiled sampled loop (a fraction of a
second per run).
"""

from __future__ import annotations

import re
import shlex
from dataclasses import replace
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from test_readme_numbers import NUMBER, assert_quoted

from nhm_sym import sim
from nhm_sym.cli import main
from nhm_sym.experiments import oscillation
from nhm_sym.experiments.metrics import rig_metrics
from nhm_sym.experiments.rig_targets import FINAL_WINDOW, final_error_mean, rig_run
from nhm_sym.experiments.runs import output_of

ROOT = Path(__file__).resolve().parents[1]
SEEDS = range(8)
"""The seeds the pages name ("seeds 0 to 7", "seeds 0-7")."""


def spread(values: list[float]) -> tuple[float, float]:
    """``(median, worst)``: the worst of an error is its largest."""
    return float(np.median(values)), float(np.max(values))


def command_jitter(r: sim.SimulationResult) -> float:
    """m per sample: the command's RMS change over the last second, the worst input."""
    return max(oscillation.spool_jitter(r.t, r.inputs[:, i]).rms_step
               for i in range(r.inputs.shape[1]))  # fmt: skip


# ---------------------------------------------------------------- the README's rig command


def readme_rig_command() -> list[str]:
    text = (ROOT / "README.md").read_text("utf-8")
    prefix = "$ nhm-sym simulate --scenario rig"
    line = next(ln for ln in text.splitlines() if ln.startswith(prefix))
    return shlex.split(line[2:])[1:]


def test_readme_rig_final_error_over_seeds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (ROOT / "README.md").read_text("utf-8")
    m = re.search(rf"over seeds 0 to 7 of this command,\s+median {NUMBER} um,\s+worst {NUMBER} um",
                  text)  # fmt: skip
    assert m, "the README's seed spread of its rig command is not found"
    argv = readme_rig_command()
    design = argv[argv.index("--design") + 1]
    errors = []
    for seed in SEEDS:
        csv = tmp_path / f"seed{seed}.csv"
        assert main([*argv, "--seed", str(seed), "--csv", str(csv)]) == 0
        r = sim.read_csv(csv)
        errors.append(final_error_mean(r, output_of(design), FINAL_WINDOW))
    capsys.readouterr()
    median, worst = spread(errors)
    assert_quoted("README rig median final error", m.group(1), median, 1e-6)
    assert_quoted("README rig worst final error", m.group(2), worst, 1e-6)


# ---------------------------------------------------------------- the rig designs' table

SEED_TABLE = "| over noise seeds 0-7, median / worst | `ours_rig_reduced` | `ours_rig` |"
ROWS = {
    "final error": (1e-6, "um"),
    "peak tracking error": (1e-3, "mm"),
    "valve spool position": (1e-6, "um"),
    "spool command": (1e-6, "um"),
}
"""Row label's start: (scale of the unit, unit)."""


@cache
def seed_metrics(design: str) -> dict[str, tuple[float, float]]:
    rows: dict[str, list[float]] = {k: [] for k in ROWS}
    for seed in SEEDS:
        r = rig_run(design, replace(sim.SCENARIOS["rig"], seed=seed), 3.0)
        y = output_of(design)
        m = rig_metrics(r, y)
        rows["final error"].append(final_error_mean(r, y, FINAL_WINDOW))
        rows["peak tracking error"].append(m.step.peak_error)
        rows["valve spool position"].append(m.jitter_step)
        rows["spool command"].append(command_jitter(r))
    return {k: spread(v) for k, v in rows.items()}


def seed_table() -> dict[str, list[str]]:
    text = (ROOT / "docs" / "rig-designs.md").read_text("utf-8")
    assert SEED_TABLE in text, "docs/rig-designs.md: the seed table is missing"
    out = {}
    for line in text[text.index(SEED_TABLE) :].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
        key = next(k for k in ROWS if cells[0].startswith(k))
        out[key] = cells[1:]
    assert set(out) == set(ROWS), f"seed table rows {sorted(out)}"
    return out


@pytest.mark.parametrize(("k", "design"), [(0, "ours_rig_reduced"), (1, "ours_rig")])
def test_rig_designs_seed_table(k: int, design: str) -> None:
    measured = seed_metrics(design)
    for row, cells in seed_table().items():
        scale, unit = ROWS[row]
        median, worst = cells[k].removesuffix(f" {unit}").split(" / ")
        assert_quoted(f"{design} {row} median", median, measured[row][0], scale)
        assert_quoted(f"{design} {row} worst", worst, measured[row][1], scale)
