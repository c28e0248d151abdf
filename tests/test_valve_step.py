"""The valve-step comparison's own loop (nhm_sym.experiments.valve_step): the shipped one-step
design run there is an independent implementation of what the simulator's sampled loop runs
(sympy law through lambdify vs the emitted CasADi law, another CVODES set-up), so the two
must agree sample by sample; and the two-step design's controller valve model is exact."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.experiments import valve_step as vs
from nhm_sym.experiments.runs import TARGET_CASE
from nhm_sym.params import Parameters

T_END = 0.3
"""s: 300 samples at 1 kHz, through the start of the move (the valve's modes both used)."""

POSITION_ATOL = 2e-9
"""m: two CVODES set-ups at relative tolerances of 1e-8 on a 10 mm scale (1e-10 m each),
compounded over 300 held samples through the closed loop."""


def test_harness_matches_the_simulator_sample_by_sample() -> None:
    run = vs.run_variant("one", 80.0, t_end=T_END, noise=False)
    sc = replace(sim.SCENARIOS["rig"], t_end=T_END, position_noise=0.0, position_resolution=0.0,
                 pressure_noise=0.0, progress=False)  # fmt: skip
    case = {"friction": TARGET_CASE["friction"], "leakage": TARGET_CASE["leakage"]}
    res = sim.simulate("reduced_lugre", "ours_rig_reduced", vs.STEP, sc, **case)
    n = run.t.size
    assert res.t.size == n + 1  # the simulator keeps t = 0 too
    np.testing.assert_allclose(res.t[1:], run.t, rtol=0, atol=1e-12)
    y_sim = res["y1"][1:]
    y_run = run.states[:, run.names.index("y1")]
    assert np.max(np.abs(y_sim - y_run)) < POSITION_ATOL
    assert np.ptp(run.commands) > 1e-4, "the run moved the spool"


def test_valve_step_variant_runs_and_reports() -> None:
    run = vs.run_variant("two", 80.0, 600.0, t_end=T_END, noise=False)
    m = vs.metrics(run, "two", 80.0, 600.0)
    assert np.all(np.isfinite(run.states)) and m.peak < 1e-3
    assert np.all(np.abs(run.commands) <= Parameters().xv_max)


def test_bad_variant_is_named() -> None:
    with pytest.raises(ValueError, match="variant must be 'one' or 'two', got 'three'"):
        vs.run_variant("three")
