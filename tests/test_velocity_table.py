"""The velocity comparison of docs/rig.md: its error measure and what it claims.

``velocity_error_rms`` against a hand computation on a made-up run; the estimators-alone
comparison keeps the ordering docs/rig.md states (exact pressures: the observer beats
both differences; the rig's 0.2 bar: the pressure noise, entering the observer's model
as a force, makes it worse than both); a short in-loop row runs and measures.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from nhm_sym.experiments.velocity_table import (
    EstimatorRow,
    estimator_errors,
    estimator_table_markdown,
    run_velocity_row,
    velocity_error_rms,
    velocity_table_markdown,
)
from nhm_sym.sim.result import ControllerSamples, SimulationResult, SolverStats

ADVANTAGE = 2.0
"""The factor by which one estimator must beat another for docs/rig.md's ordering to hold:
well inside the measured margins, so a seed or a solver change does not flip it."""


def _made_up_run() -> SimulationResult:
    t = np.arange(5) * 1e-3
    states = np.column_stack([np.zeros(5), np.array([0.0, 1.0, 2.0, 3.0, 4.0])])
    names = {"states": ("y1", "v1"), "estimates": (), "inputs": (), "errors": (),
             "virtual": (), "reference": ()}  # fmt: skip
    units = {"states": ("m", "m/s"), "estimates": (), "inputs": (), "errors": (),
             "virtual": (), "reference": ()}  # fmt: skip
    empty = np.zeros((5, 0))
    measured = np.column_stack([np.zeros(5), np.array([9.0, 1.5, 2.0, 2.0, 4.0])])
    return SimulationResult(
        t=t,
        states=states,
        estimates=empty,
        inputs=empty,
        errors=empty,
        virtual=empty,
        reference=empty,
        names=names,
        units=units,
        stop_reason=None,
        stop_time=None,
        stats=SolverStats(0, 0, 0, 0.0),
        samples=ControllerSamples(("y1", "v1"), measured, measured),
    )


def test_velocity_error_rms_by_hand() -> None:
    # the first sample (no difference yet) is left out: errors 0.5, 0, -1, 0
    assert velocity_error_rms(_made_up_run()) == pytest.approx(math.sqrt(1.25 / 4), rel=1e-15)


@pytest.fixture(scope="module")
def errors() -> dict[float, dict[str, float]]:
    return {pn: estimator_errors("ours_reduced", pn) for pn in (0.2e5, 0.0)}


def test_observer_wins_with_exact_pressures(errors: dict[float, dict[str, float]]) -> None:
    e = errors[0.0]
    assert ADVANTAGE * e["observer"] < e["filtered"] < e["difference"] / ADVANTAGE


def test_rig_pressure_noise_spoils_the_observer(errors: dict[float, dict[str, float]]) -> None:
    e = errors[0.2e5]
    assert e["observer"] > ADVANTAGE * e["difference"] > ADVANTAGE * e["filtered"]
    rows = [
        EstimatorRow("ours_reduced", pn, m, v) for pn, d in errors.items() for m, v in d.items()
    ]
    text = estimator_table_markdown(rows)
    assert "| ours_reduced | 0.2 |" in text and "| ours_reduced | 0 |" in text


def test_in_loop_row_measures() -> None:
    row = run_velocity_row("ours_reduced", "rig, no valve", "observer", t_end=0.2)
    assert math.isfinite(row.velocity_error) and row.velocity_error > 0
    assert "| ours_reduced | rig, no valve | observer |" in velocity_table_markdown([row])
