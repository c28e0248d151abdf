"""The compiled sampled (rig) loop against the Python sampled loop, run for run.

Both loops do the same operations in the same order (the compiled one through CasADi's
JIT), so they agree to the last bits; the tolerance below allows only that. A stop
event is cut exactly as the Python loop cuts it, and a run the compiled loop cannot
carry (a CVODES failure, a spool at its stop) is the Python loop's own run.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import partial

import casadi as ca
import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.errors import DesignError, ParameterError
from nhm_sym.experiments.runs import STEP, TARGET_CASE
from nhm_sym.params import Parameters
from nhm_sym.signals import StepSignal
from nhm_sym.sim.compiled.sampled_function import _rint

AGREEMENT_REL = 1e-12
"""Largest accepted difference of a signal between the two loops, relative to that signal's
largest magnitude over the run (plus 1e-300). The fed-back signals (states, estimates,
commands, readings) are identical on this machine; an output no sample feeds back (the
virtual law) is compiled C against CasADi's interpreter, which may round one operation
differently (1 ulp of a pressure set point, ~1e-16 relative). A different operation, a
reading quantized differently, a sample out of place is off by far more."""

PYTHON = partial(sim.simulate, backend="python")
"""The Python sampled loop (backend ``sampled-python``)."""
COMPILED = partial(sim.simulate, backend="compiled")
"""The compiled sampled loop (backend ``sampled-compiled``)."""

SIGNALS = ("t", "states", "estimates", "inputs", "errors", "virtual", "reference")

RIG = replace(sim.SCENARIOS["rig"], spool_limit=Parameters().xv_max, progress=False)
"""The rig preset as the rig table and the campaign run it (the command's stroke)."""

NO_VALVE_2K = sim.Scenario(
    control_rate=2000.0, delay_samples=0, position_noise=1e-6, position_resolution=1e-6,
    pressure_noise=2e4, velocity_sensors=False, spool_limit=Parameters().xv_max,
    progress=False,
)  # fmt: skip
"""2 kHz, no delay, the rig's sensors, no valve model."""


def _agree(ra: sim.SimulationResult, rb: sim.SimulationResult) -> None:
    a, b = ra.samples, rb.samples
    assert a is not None and b is not None
    assert ra.stop_reason == rb.stop_reason
    assert ra.stop_time == rb.stop_time
    assert ra.completed == rb.completed and ra.failed == rb.failed
    pairs = [(getattr(ra, s), getattr(rb, s), s) for s in SIGNALS]
    pairs += [(a.measured, b.measured, "measured"), (a.fed, b.fed, "fed")]
    for x, y, name in pairs:
        assert x.shape == y.shape, name
        if x.size:
            scale = np.max(np.abs(x), axis=0) + 1e-300
            assert np.all(np.abs(x - y) <= AGREEMENT_REL * scale), name


def _both(design: str, scenario: sim.Scenario) -> tuple[sim.SimulationResult, sim.SimulationResult]:
    plant = sim.designs()[design].plants[0]
    a = PYTHON(plant, design, STEP, scenario, **TARGET_CASE)
    b = COMPILED(plant, design, STEP, scenario, **TARGET_CASE)
    return a, b


@pytest.mark.parametrize("design", ["ours", "ours_reduced"])
@pytest.mark.parametrize("scenario", [RIG, NO_VALVE_2K], ids=["rig", "2kHz-no-valve"])
def test_compiled_rig_loop_is_the_python_loop(design: str, scenario: sim.Scenario) -> None:
    a, b = _both(design, replace(scenario, t_end=1.0))
    assert b.meta["backend"] == "compiled"  # the compiled loop ran, no fallback
    assert a.completed
    _agree(a, b)


def test_three_second_rig_run_of_the_complete_system() -> None:
    a, b = _both("ours", RIG)
    assert b.meta["backend"] == "compiled"
    _agree(a, b)


@pytest.mark.parametrize("design", ["paper", "paper_reduced"])
def test_a_run_that_stops_stops_where_the_python_loop_does(design: str) -> None:
    a, b = _both(design, RIG)
    assert a.stop_reason and "end stop" in a.stop_reason
    _agree(a, b)


def test_an_event_is_cut_on_the_compiled_trajectory(capsys: pytest.CaptureFixture[str]) -> None:
    # the paper's full design at 2 kHz: p2 reaches zero early on; past it CVODES fails, and
    # the compiled loop hands the run to the Python loop
    a, b = _both("paper", replace(NO_VALVE_2K, t_end=0.1))
    assert a.stop_reason and "pressure p2 below zero" in a.stop_reason
    assert b.meta["compiled_fallback"] == "cvodes failed"
    assert "Input 0" not in capsys.readouterr().err  # CasADi's dump of the failed call dropped
    _agree(a, b)
    # the paper's reduced design runs piston 1 into its stop; ended in the sample interval
    # where it gets there, before the model fails beyond it, the compiled run integrates
    # nothing past the event and cuts it itself (where the interval is follows the
    # start's last bits: it is found from the Python loop's run)
    a, _ = _both("paper_reduced", replace(NO_VALVE_2K, t_end=1.0))
    assert a.stop_reason and "end stop" in a.stop_reason
    assert a.stop_time is not None
    period = 1.0 / NO_VALVE_2K.control_rate
    t_end = math.ceil(a.stop_time / period) * period
    a, b = _both("paper_reduced", replace(NO_VALVE_2K, t_end=t_end))
    assert b.meta["backend"] == "compiled"
    assert a.stop_reason and "end stop" in a.stop_reason
    _agree(a, b)


def test_a_spool_at_its_stop_is_the_python_loops_run() -> None:
    # a fast 30 mm step (a = 200 rad/s) with the command unlimited: our full design drives a
    # spool into its stop, where the Python loop's impact rule restarts the interval
    sc = replace(RIG, t_end=0.3, spool_limit=None)
    ref = StepSignal(amplitude=0.03, rate=200.0)
    plant = sim.designs()["ours"].plants[0]
    a = PYTHON(plant, "ours", ref, sc, **TARGET_CASE)
    b = COMPILED(plant, "ours", ref, sc, **TARGET_CASE)
    assert "a spool at its stop at sample" in str(b.meta["compiled_fallback"])
    xv = b.states[:, [b.names["states"].index(n) for n in ("xv1", "xv2")]]
    assert np.max(np.abs(xv)) == Parameters().xv_max  # set onto the stop by the impact rule
    _agree(a, b)


def test_delay_and_quantization_of_pressures() -> None:
    sc = replace(NO_VALVE_2K, t_end=0.3, delay_samples=2, pressure_resolution=0.01e5)
    a, b = _both("ours_reduced", sc)
    assert b.meta["backend"] == "compiled"
    assert np.allclose(
        a.samples.measured[:, -1] / 0.01e5, np.rint(a.samples.measured[:, -1] / 0.01e5)
    )
    _agree(a, b)


def test_rint_is_numpys() -> None:
    z = ca.SX.sym("z")
    f = ca.Function("f", [z], [_rint(z)])
    v = np.concatenate([np.arange(-10, 10) + 0.5, np.random.default_rng(0).normal(0, 1e3, 2000),
                        [0.49999999999999994, -0.49999999999999994, 2.5000000000000004, -0.0,
                         1e300, -1e300, 2.0**53 + 2]])  # fmt: skip
    out = np.array(f.map(len(v))(v.reshape(1, -1))).ravel()
    np.testing.assert_array_equal(out, np.rint(v))


def test_needs_a_sampled_scenario() -> None:
    with pytest.raises(ParameterError, match="runs a sampled loop"):
        sim.simulate("full_lugre", "ours", STEP, sim.SCENARIOS["ideal"], backend="sampled-compiled")
    with pytest.raises(DesignError, match="nope"):
        COMPILED("full_lugre", "nope", STEP, RIG)
    with pytest.raises(ParameterError, match="friction and leakage"):
        COMPILED("full_lugre", "ours", STEP, RIG, friction=0.1, actual=Parameters())


# --- the ROS2 interval (interval="ros2"): the campaigns' fast loop ---------------------------

ROS2_TWIN_REL = 1e-9
"""The compiled ROS2 loop against the Python ROS2 loop (the same update in numpy), per
signal relative to its largest magnitude: both solve with another factorization (sparse
QR, LU), ~1e-14 per interval, and the closed loop carries that over 300 samples; a
different update (a coefficient, the Jacobian's point, the projection) is off by far more.
Without quantization: a reading on a rounding boundary would turn 1e-14 into 1 um."""

ROS2_SIGNAL_REL = {"position": 1e-4, "other": 2e-2}
"""ROS2 (8 steps per sample) against CVODES (rtol 1e-6) over a 3 s rig run with exact
sensors, per signal relative to its range over the run: ROS2 is of order 2 at 125 us; the
positions it tracks agree to a few 1e-6 of the step, and the fastest signals, the spool
rates (a kink at every sample), to a few 1e-3 (measured 3e-6 and 4e-3 on ``ours_rig``)."""

ROS2_METRIC_TOL = {"final_error": 0.2e-6, "peak_error": 0.01, "jitter_std": 0.03,
                   "min_pressure": 0.02}  # fmt: skip
"""ROS2 against CVODES on the rig preset (noise, quantization): the final error to 0.2 um
absolute (a fifth of the position sensor's resolution: a reading that rounds the other
way moves it by that), the rest relative. Measured on the rig designs' target case:
0.025 um, 0.1 %, 0.5 %, 0.7 %."""


@pytest.mark.parametrize("design", ["ours_rig", "ours_rig_reduced"])
def test_ros2_compiled_is_the_python_ros2_loop(design: str) -> None:
    sc = replace(RIG, t_end=0.3, interval_integrator="ros2", position_resolution=0.0)
    a, b = _both(design, sc)
    assert b.meta["backend"] == "compiled" and a.meta["method"] == "sampled ros2"
    for name in SIGNALS[1:]:
        x, y = getattr(a, name), getattr(b, name)
        if x.size:
            assert np.all(np.abs(x - y) <= ROS2_TWIN_REL * (np.max(np.abs(x), axis=0) + 1e-300))


def test_ros2_agrees_with_cvodes_on_every_signal() -> None:
    sc = replace(RIG, position_noise=0.0, position_resolution=0.0, pressure_noise=0.0)
    plant = sim.designs()["ours_rig"].plants[0]
    a = COMPILED(plant, "ours_rig", STEP, sc, **TARGET_CASE)
    b = COMPILED(plant, "ours_rig", STEP, replace(sc, interval_integrator="ros2"), **TARGET_CASE)
    assert a.completed and b.completed and b.meta["backend"] == "compiled"
    roles = dict(zip(a.names["states"], sim.function_info(a.meta["plant"]).inputs[0].roles,
                     strict=True))  # fmt: skip
    for name in (*a.names["states"], *a.names["inputs"], *a.names["errors"]):
        kind = "position" if roles.get(name) in ("position", "piston") else "other"
        dev = np.max(np.abs(a[name] - b[name])) / np.ptp(a[name])
        assert dev <= ROS2_SIGNAL_REL[kind], (name, dev)


@pytest.mark.parametrize("design", ["ours_rig", "ours_rig_reduced"])
def test_ros2_metrics_agree_with_cvodes_on_the_rig(design: str) -> None:
    from nhm_sym.experiments.metrics import rig_metrics
    from nhm_sym.experiments.runs import output_of

    plant = sim.designs()[design].plants[0]
    runs = [COMPILED(plant, design, STEP, replace(RIG, interval_integrator=i),
                                **TARGET_CASE) for i in ("cvodes", "ros2")]  # fmt: skip
    a, b = (rig_metrics(r, output_of(design), STEP) for r in runs)
    assert abs(a.step.final_error - b.step.final_error) <= ROS2_METRIC_TOL["final_error"]
    assert a.step.settling == b.step.settling
    for key, x, y in (("peak_error", a.step.peak_error, b.step.peak_error),
                      ("jitter_std", a.jitter_std, b.jitter_std),
                      ("min_pressure", a.step.min_pressure, b.step.min_pressure)):  # fmt: skip
        assert abs(x - y) <= ROS2_METRIC_TOL[key] * abs(x), key


def test_auto_runs_the_compiled_loop() -> None:
    sc = replace(RIG, t_end=0.2)
    plant = sim.designs()["ours_rig"].plants[0]
    a = sim.simulate(plant, "ours_rig", STEP, sc, gains={"LM": 40.0})
    b = COMPILED(plant, "ours_rig", STEP, sc, gains={"LM": 40.0})
    c = PYTHON(plant, "ours_rig", STEP, sc, gains={"LM": 40.0})
    assert a.meta["backend"] == "compiled" and c.meta["backend"] == "casadi"
    np.testing.assert_array_equal(a.states, b.states)
    assert (
        np.max(np.abs(a.states - c.states) / (np.max(np.abs(c.states), axis=0) + 1e-300))
        <= AGREEMENT_REL
    )
    with pytest.raises(ParameterError, match="dhat0"):
        sim.simulate(plant, "ours_rig", STEP, sc, backend="compiled", dhat0=(0.0,) * 4)
    # the compiled sampled loop differences the positions; another estimator is refused
    with pytest.raises(ParameterError, match="velocity"):
        sim.simulate(plant, "ours_rig", STEP, replace(sc, velocity="filtered"), backend="compiled")
    auto = sim.simulate(plant, "ours_rig", STEP, replace(sc, velocity="filtered"))
    assert auto.meta["backend"] == "casadi"
