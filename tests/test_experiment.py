"""excite: the step sequence signal, the experiment's bounds, and its expected standard
errors against what identify then achieves on a log of it."""

from __future__ import annotations

import csv
from dataclasses import replace
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from nhm_sym.cli import main
from nhm_sym.identify.experiment import (
    COMMAND_USE,
    PRESSURE_MARGIN,
    STROKE_USE,
    design_experiment,
    expected,
)
from nhm_sym.identify.model import rig_model
from nhm_sym.identify.run import identify
from nhm_sym.identify.synthetic import rig_log
from nhm_sym.rig import dump_rig, load_rig
from nhm_sym.signals import StepSequence, StepSignal

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

UNKNOWN = ("beta_Pa", "C1_N", "D1_N_s_per_m", "c1_m3_per_s_Pa", "p1_offset_Pa")

LENGTH_S = 2.0
"""s: a short experiment, so the test is fast."""

EXPECTED_FACTOR = 2.0
"""Achieved standard errors within this factor of the expected ones: the two are the same
statistic at two points (the rig file's nominal model with the simulated log, and the
estimate with the measured one), and the achieved one scales with the residuals' variance
factor; a factor 2 is far outside what those differences make and well inside what a wrong
information matrix (a missing sensitivity, a wrong noise weight) would."""


def _rig():
    paper = load_rig(EXAMPLES / "paper_rig.toml")
    return replace(paper, plant="reduced_lugre", unknown=UNKNOWN)


def test_step_sequence_is_the_sum_of_its_steps() -> None:
    seq = StepSequence((0.1, 0.5), (0.01, -0.004), rate=30.0, initial=0.002)
    t = np.linspace(0.0, 1.5, 31)
    a = StepSignal(0.008, 30.0, 0.1, 0.002).derivatives(t, 4)
    b = StepSignal(-0.014, 30.0, 0.5, 0.0).derivatives(t, 4)
    assert np.allclose(seq.derivatives(t, 4), a + b, rtol=0, atol=1e-15)
    ts = ca.SX.sym("t")
    f = ca.Function("f", [ts], [seq.casadi(ts, 4)])
    assert np.allclose(np.asarray(f(0.7)).ravel(), seq.derivatives(0.7, 4), rtol=1e-14)
    assert seq.start == 0.002
    with pytest.raises(ValueError, match="must increase"):
        StepSequence((0.5, 0.1), (0.0, 0.0))


@pytest.fixture(scope="module")
def designed() -> object:
    return design_experiment(_rig(), LENGTH_S, candidates=1, seed=1)


def test_the_experiment_keeps_inside_its_bounds(designed) -> None:
    for d in (designed.designed, designed.steps):
        assert d.peaks["stroke_use"] <= STROKE_USE
        assert d.peaks["pressure_margin"] >= PRESSURE_MARGIN
        assert d.peaks["command_use"] <= COMMAND_USE


def test_the_experiment_identifies_at_least_what_steps_do(designed) -> None:
    assert sum(designed.designed.identified) >= sum(designed.steps.identified)
    assert designed.designed.score(designed.prior) >= designed.steps.score(designed.prior)


def test_expected_standard_errors_are_what_identify_achieves(designed) -> None:
    rig = _rig()
    ref = designed.designed.reference
    log = rig_log(rig, ref, LENGTH_S, seed=5, interval="cvodes")
    ident = identify(rig_model(rig), log)
    plan = expected(rig, ref, LENGTH_S, seed=5)
    assert plan is not None
    ratio = ident.estimate.std_error / plan.std_error
    assert np.all((ratio > 1 / EXPECTED_FACTOR) & (ratio < EXPECTED_FACTOR)), ratio


def test_excite_writes_a_reference_the_rig_can_play(tmp_path: Path) -> None:
    rig_file, out = tmp_path / "rig.toml", tmp_path / "experiment.csv"
    rig_file.write_text(dump_rig(_rig()))
    status = main(["excite", "--rig", str(rig_file), "--out", str(out), "--length", "1.5",
                   "--candidates", "1"])  # fmt: skip
    assert status == 0
    with out.open() as fh:
        rows = list(csv.reader(fh))
    assert rows[0][:2] == ["time_s", "r_m"] and len(rows[0]) == 6
    t = np.array([float(r[0]) for r in rows[1:]])
    assert t[0] == 0.0 and t[-1] == pytest.approx(1.5) and np.allclose(np.diff(t), 1e-3)
