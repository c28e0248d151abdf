"""Software in the loop: the compiled C controller closing the rig's loop, against the
independent CasADi/numpy update sample by sample over 3 s, its metrics, and the sensor
path against a loop written out here."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import experiments, sim
from nhm_sym.controller import Controller
from nhm_sym.controller_ref import HeldPlant
from nhm_sym.errors import ParameterError
from nhm_sym.experiments.metrics import rig_metrics
from nhm_sym.params import Parameters
from nhm_sym.sil import SIL_SCENARIO, SilRun, run_sil

DOUBLE_RTOL = 1e-12
"""C step against the reference step from the same state, relative to each element's
largest magnitude over the run (issue 13's bound; measured: below 1e-14)."""
FLOAT_RTOL = 1e-4
"""The float build against the double reference, as in test_controller: the law in float
is held to 1e-4 by test_c (its cancellations), the update adds a few float roundings
(measured: a few 1e-6)."""
SETPOINT = experiments.STEP.initial + experiments.STEP.amplitude
DESIGNS = list(experiments.OURS)


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The controllers' build cache for this module (the user's cache stays untouched)."""
    return tmp_path_factory.mktemp("sil")


@pytest.fixture(scope="module", params=[(d, p) for d in DESIGNS for p in ("double", "float")])
def rig_run(request: pytest.FixtureRequest, build_dir: Path) -> tuple[str, str, SilRun]:
    design, precision = request.param
    assert SIL_SCENARIO.t_end == 3.0 and SIL_SCENARIO.sampled
    return design, precision, run_sil(design, precision=precision, build_dir=build_dir)


def test_c_matches_the_reference_at_every_sample(rig_run) -> None:
    design, precision, run = rig_run
    bound = DOUBLE_RTOL if precision == "double" else FLOAT_RTOL
    samples = int(round(SIL_SCENARIO.t_end * SIL_SCENARIO.control_rate)) + 1
    assert run.result.completed, run.result.stop_reason
    assert run.refused == 0 and run.compared == samples == len(run.result.t)
    assert set(run.differences) == {"u", "dhat", "ref"}
    for key, err in run.differences.items():
        assert err <= bound, f"{design} ({precision}) {key}: {err:.3g} > {bound:g}"


def test_rig_metrics_of_a_sil_run(rig_run, build_dir: Path) -> None:
    design, _, run = rig_run
    r = run.result
    m = rig_metrics(r, experiments.output_of(design))
    assert m.step.completed and math.isfinite(m.step.final_error)
    assert math.isfinite(m.jitter_std) and math.isfinite(m.ripple)
    # the applied commands never leave the stroke (our laws clip them), the estimates
    # their projection bounds, the pressures [0, ps]
    xv_max = Parameters().xv_max
    assert np.all(np.abs(r.inputs) <= xv_max) and m.step.max_spool <= xv_max
    ctl = Controller(design, 1 / SIL_SCENARIO.control_rate, build_dir=build_dir)
    assert np.all(np.abs(r.estimates) <= np.array(ctl.state.upper))
    assert 0 < m.step.min_pressure and m.step.peak_pressure < Parameters().ps
    # the reference the C generated is the filtered step from where it started
    assert r["r_d0"][0] == pytest.approx(r[experiments.output_of(design)][0], abs=1e-5)
    assert r["r_d0"][-1] == pytest.approx(SETPOINT, rel=1e-3)
    # the recorded plant state moved towards the set point
    y = r[experiments.output_of(design)]
    assert abs(y[-1] - SETPOINT) < 0.2 * experiments.STEP.amplitude


@pytest.mark.parametrize("delay", [0, 2])
def test_sensor_path_matches_a_loop_written_out(delay: int, build_dir: Path) -> None:
    """Noise-free sensors, no velocity sensor, ``delay`` samples: the SIL's commands are
    those of the C fed, by hand, the ``delay``-old backward differences of the plant."""
    design, dt, t_end = "ours_reduced", 1e-3, 0.3
    scenario = sim.Scenario(t_end=t_end, control_rate=1 / dt, delay_samples=delay,
                            velocity_sensors=False, progress=False)  # fmt: skip
    run = run_sil(design, scenario, build_dir=build_dir)
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    plant_fn = sim.plants()[sim.designs()[design].plants[0]]
    plant = HeldPlant(plant_fn, actual, dt, run.result.states[0], Parameters().xv_max)
    names = sim.function_info(sim.designs()[design].controller).inputs[0].elements
    fed_history: list[np.ndarray] = []
    prev = plant.measure(names)
    ctl: Controller | None = None
    for k in range(int(round(t_end / dt)) + 1):
        now = plant.measure(names)
        y = now.copy()
        y[names.index("v1")] = (now[names.index("y1")] - prev[names.index("y1")]) / dt
        prev = now
        fed_history.append(y)
        fed = fed_history[max(k - delay, 0)]
        if ctl is None:
            ctl = Controller(design, dt, y0=fed, build_dir=build_dir)
        u = ctl.step(fed, SETPOINT)
        np.testing.assert_array_equal(run.result.inputs[k], u, err_msg=f"sample {k}")
        np.testing.assert_array_equal(run.result.states[k], plant.x, err_msg=f"sample {k}")
        plant.advance(u)


def test_needs_a_sampled_scenario() -> None:
    with pytest.raises(ParameterError, match="needs a sampled scenario"):
        run_sil("ours_reduced", sim.Scenario(t_end=0.1))


def test_cli_simulate_sil(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    from nhm_sym.cli import main

    csv = tmp_path / "sil.csv"
    argv = ["simulate", "--design", "ours_reduced", "--sil", "--t-end", "0.05", "--csv", str(csv)]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "ours_reduced's C controller (double) on nhm_reduced_plant_lugre_valve" in out
    assert "over 51 samples" in out and "samples refused: 0" in out
    assert sim.read_csv(csv).inputs.shape == (51, 1)
    assert main(["simulate", "--design", "paper", "--sil", "--plant", "reduced"]) == 1
    assert "--sil runs paper on its own plant 'full_lugre'" in capsys.readouterr().err
