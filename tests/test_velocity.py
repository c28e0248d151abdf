"""How the sampled loop gets unmeasured velocities: the scenario field, the CLI, the
estimators against independent references, and the observer fed in the loop.

- the backward and filtered differences against numpy's ``diff`` and scipy's ``lfilter``;
- in the loop, every sample's fed velocity against a replay of the estimator on the
  sensors' readings the loop recorded (the observer's from the emitted function);
- ``velocity`` and ``velocity_bandwidth`` validated, reachable from ``nhm-sym simulate``.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.signal

from nhm_sym import sim
from nhm_sym.errors import DomainError, ParameterError
from nhm_sym.params import Parameters
from nhm_sym.reporting import scenario_args
from nhm_sym.signals import StepSignal
from nhm_sym.sim.sampled.velocity import (
    BackwardDifference,
    FilteredDifference,
    ModelObserver,
    default_bandwidth,
    estimator,
)
from nhm_sym.sim.scenario import VELOCITY_METHODS

STEP = StepSignal(amplitude=0.01, rate=20.0)
RIG = replace(sim.SCENARIOS["rig"], t_end=0.1, spool_limit=Parameters().xv_max, progress=False)
NO_VALVE = replace(RIG, valve=False, valve_bandwidth=None, valve_damping=None)
FILTER_REL_TOL = 1e-12
"""The recursive filter against scipy's: the same recursion in another order, rounding over
a few hundred samples of a contracting filter."""
LOOP_VELOCITY_TOL = 3e-3
"""m/s: the observer's velocity in the loop with exact sensors against the plant's, after
its start (50 samples, over ten time constants at its default bandwidth): the converged
tolerance of tests/test_observer.py on the LuGre plant, whose friction the observer's
model leaves to the disturbance."""
REPLAY_TOL = 0.0
"""The loop's fed velocity against the same estimator replayed on the recorded readings:
the same operations on the same numbers, so equal."""


def test_methods_match_the_cli() -> None:
    assert scenario_args.VELOCITY_NAMES == VELOCITY_METHODS
    assert RIG.velocity == "difference"  # the presets keep today's default


@pytest.mark.parametrize(
    "fields,match",
    [({"velocity": "kalman"}, "velocity = 'kalman'"),
     ({"velocity": "observer", "velocity_sensors": True}, "velocity_sensors=False"),
     ({"velocity_bandwidth": 30.0}, "velocity_bandwidth needs"),
     ({"velocity": "filtered", "velocity_bandwidth": -1.0}, "velocity_bandwidth"),
     ({"velocity": "filtered", "velocity_bandwidth": 500.0}, "below half the control rate")],
)  # fmt: skip
def test_scenario_refuses(fields: dict[str, object], match: str) -> None:
    with pytest.raises(ParameterError, match=match):
        replace(RIG, **fields)


def test_cli_options() -> None:
    parser = argparse.ArgumentParser()
    scenario_args.add_scenario_arguments(parser)
    args = parser.parse_args(["--scenario", "rig", "--velocity", "observer",
                              "--velocity-bandwidth", "40"])  # fmt: skip
    opts = scenario_args.scenario_options(args)
    # a velocity estimator implies the velocities are not measured
    assert opts == {"preset": "rig", "velocity": "observer", "velocity_bandwidth": 40.0,
                    "velocity_sensors": False}  # fmt: skip
    sc = replace(sim.SCENARIOS[opts.pop("preset")], **opts)
    assert (sc.velocity, sc.velocity_bandwidth) == ("observer", 40.0)


def _readings(n: int, seed: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    y = np.cumsum(rng.normal(0, 1e-5, n))
    return [{"y1": float(v)} for v in y]


def test_backward_difference() -> None:
    Ts = 1e-3
    readings = _readings(200, 1)
    est = BackwardDifference(["y1"], Ts)
    got = np.array([est.step(r)["y1"] for r in readings])
    y = np.array([r["y1"] for r in readings])
    want = np.concatenate([[0.0], np.diff(y) / Ts])
    assert np.array_equal(got, want)


def test_filtered_difference_against_lfilter() -> None:
    Ts, corner = 1e-3, 50.0
    readings = _readings(400, 2)
    est = FilteredDifference(["y1"], Ts, corner)
    got = np.array([est.step(r)["y1"] for r in readings])
    y = np.array([r["y1"] for r in readings])
    d = np.concatenate([[0.0], np.diff(y) / Ts])
    a = math.exp(-2 * math.pi * corner * Ts)
    want = scipy.signal.lfilter([1 - a], [1, -a], d)
    assert np.abs(got - want).max() <= FILTER_REL_TOL * np.abs(want).max()


def test_estimator_defaults() -> None:
    est = estimator("filtered", sim.function_info("nhm_reduced_plant"), ["y1"], 1e-3, None,
                    Parameters())  # fmt: skip
    assert isinstance(est, FilteredDifference)
    assert est.a == math.exp(-2 * math.pi * default_bandwidth(1000.0) * 1e-3)


def test_observer_refuses_dt_beyond_its_bound() -> None:
    """The emitted observer's domain (RK4 bound) is checked at the run's first sample."""
    info = sim.function_info("nhm_reduced_plant")
    obs = ModelObserver(info, ["y1"], 1e-3, 400.0, Parameters())  # 2 pi 400 Hz * 1 ms > 2
    with pytest.raises(DomainError, match="dt"):
        obs.step({"y1": 0.0, "p3": 4e6, "p1": 2e6})


@pytest.mark.parametrize("velocity", VELOCITY_METHODS)
@pytest.mark.parametrize("design", ["ours_reduced", "ours"])
def test_fed_velocity_is_the_estimators(design: str, velocity: str) -> None:
    """Every sample's velocity input is the estimator's output on that sample's readings,
    and the delay feeds it one sample later."""
    plant = sim.designs()[design].plants[0]
    run = sim.simulate(plant, design, STEP, replace(NO_VALVE, velocity=velocity), backend="python")
    # ours diverges at 1 kHz (issue 12); every sample up to its stop is compared
    assert len(run.samples.measured) >= 50, run.stop_reason
    inputs = list(run.samples.inputs)
    pinfo = sim.function_info(sim.plants()[plant])
    vel = {"v": "x", "v1": "y1", "v2": "y2"}
    cols = [n for n in inputs if n in vel]
    est = estimator(velocity, pinfo, [vel[c] for c in cols], 1.0 / NO_VALVE.control_rate, None,
                    Parameters())  # fmt: skip
    # a stopped run repeats its last sample's readings at the stop: not a sample
    measured = run.samples.measured if run.completed else run.samples.measured[:-1]
    for k, row in enumerate(measured):
        reading = {n: float(v) for n, v in zip(inputs, row, strict=True) if n not in vel}
        got = est.step(reading)
        for c in cols:
            assert abs(row[inputs.index(c)] - got[vel[c]]) <= REPLAY_TOL, (k, c)
    assert np.array_equal(run.samples.fed[1 : len(measured)], measured[:-1])  # one sample of delay


def test_observer_in_the_loop_tracks_the_true_velocity() -> None:
    """With exact sensors the observer's fed velocity follows the plant's (the loop feeds the
    estimate, not something else): within the converged tolerance of tests/test_observer.
    At 5 kHz, where the design holds without the valve (at 1 kHz it rings)."""
    sc = replace(NO_VALVE, velocity="observer", position_noise=0.0, position_resolution=0.0,
                 pressure_noise=0.0, delay_samples=0, control_rate=5000.0)  # fmt: skip
    run = sim.simulate("reduced_lugre", "ours_reduced", STEP, sc, backend="python")
    assert run.completed, run.stop_reason
    j = list(run.samples.inputs).index("v1")
    n = len(run.t)
    err = np.abs(run.samples.measured[:n, j] - run["v1"][:n])
    assert err[50:].max() <= LOOP_VELOCITY_TOL, err.max()
