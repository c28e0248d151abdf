"""The compiled sampled (rig) loop against the Python sampled loop, run for run.

Both loops do the same operations in the same order (the compiled one through CasADi's
JIT), so they agree to the last bits; the tolerance below allows only that. A stop
event is cut exactly as the Python loop cuts it, and a run the compiled loop cannot
carry (a CVODES failure, a spool at its stop) is the Python loop's own run.
"""

from __future__ import annotations

from dataclasses import replace

import casadi as ca
import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.errors import DesignError, ParameterError
from nhm_sym.experiments.runs import STEP, TARGET_CASE
from nhm_sym.params import Parameters
from nhm_sym.signals import StepSignal
from nhm_sym.sim import compiled_sampled as cs
from nhm_sym.sim.sampled_function import _rint

AGREEMENT_REL = 1e-12
"""Largest accepted difference of a signal between the two loops, relative to that signal's
largest magnitude over the run (plus 1e-300). The fed-back signals (states, estimates,
commands, readings) are identical on this machine; an output no sample feeds back (the
virtual law) is compiled C against CasADi's interpreter, which may round one operation
differently (1 ulp of a pressure set point, ~1e-16 relative). A different operation, a
reading quantized differently, a sample out of place is off by far more."""

SIGNALS = ("t", "states", "estimates", "inputs", "errors", "virtual", "reference")

RIG = replace(sim.SCENARIOS["rig"], spool_limit=Parameters().xv_max, progress=False)
"""The rig preset as the rig table and the campaign run it (the command's stroke)."""

NO_VALVE_2K = sim.Scenario(
    control_rate=2000.0, delay=0, position_noise=1e-6, position_step=1e-6,
    pressure_noise=2e4, velocity_sensors=False, spool_limit=Parameters().xv_max,
    progress=False,
)  # fmt: skip
"""2 kHz, no delay, the rig's sensors, no valve model."""


def _agree(a: sim.SampledRun, b: sim.SampledRun) -> None:
    ra, rb = a.result, b.result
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


def _both(design: str, scenario: sim.Scenario) -> tuple[sim.SampledRun, sim.SampledRun]:
    plant = sim.designs()[design].plants[0]
    a = sim.simulate_sampled(plant, design, STEP, scenario, **TARGET_CASE)
    b = cs.simulate_sampled(plant, design, STEP, scenario, **TARGET_CASE)
    return a, b


@pytest.mark.parametrize("design", ["ours", "ours_reduced"])
@pytest.mark.parametrize("scenario", [RIG, NO_VALVE_2K], ids=["rig", "2kHz-no-valve"])
def test_compiled_rig_loop_is_the_python_loop(design: str, scenario: sim.Scenario) -> None:
    a, b = _both(design, replace(scenario, t_end=1.0))
    assert b.result.meta["backend"] == "compiled"  # the compiled loop ran, no fallback
    assert a.result.completed
    _agree(a, b)


def test_three_second_rig_run_of_the_complete_system() -> None:
    a, b = _both("ours", RIG)
    assert b.result.meta["backend"] == "compiled"
    _agree(a, b)


@pytest.mark.parametrize("design", ["paper", "paper_reduced"])
def test_a_run_that_stops_stops_where_the_python_loop_does(design: str) -> None:
    a, b = _both(design, RIG)
    assert a.result.stop_reason and "end stop" in a.result.stop_reason
    _agree(a, b)


def test_an_event_is_cut_on_the_compiled_trajectory(capsys: pytest.CaptureFixture[str]) -> None:
    # the paper's full design at 2 kHz: p2 reaches zero in the run's last interval, so the
    # compiled run integrates nothing beyond it (past it CVODES fails: the Python loop's run)
    a, b = _both("paper", replace(NO_VALVE_2K, t_end=0.0195))
    assert b.result.meta["backend"] == "compiled"
    assert a.result.stop_reason and "pressure p2 below zero" in a.result.stop_reason
    _agree(a, b)
    capsys.readouterr()
    a, b = _both("paper", replace(NO_VALVE_2K, t_end=0.1))
    assert b.result.meta["compiled_fallback"] == "cvodes failed"
    assert "Input 0" not in capsys.readouterr().err  # CasADi's dump of the failed call dropped
    _agree(a, b)


def test_a_spool_at_its_stop_is_the_python_loops_run() -> None:
    # a fast 30 mm step (a = 200 rad/s) with the command unlimited: our full design drives a
    # spool into its stop, where the Python loop's impact rule restarts the interval
    sc = replace(RIG, t_end=0.3, spool_limit=None)
    ref = StepSignal(amplitude=0.03, rate=200.0)
    plant = sim.designs()["ours"].plants[0]
    a = sim.simulate_sampled(plant, "ours", ref, sc, **TARGET_CASE)
    b = cs.simulate_sampled(plant, "ours", ref, sc, **TARGET_CASE)
    assert "a spool at its stop at sample" in str(b.result.meta["compiled_fallback"])
    xv = b.result.states[:, [b.result.names["states"].index(n) for n in ("xv1", "xv2")]]
    assert np.max(np.abs(xv)) == Parameters().xv_max  # set onto the stop by the impact rule
    _agree(a, b)


def test_delay_and_quantization_of_pressures() -> None:
    sc = replace(NO_VALVE_2K, t_end=0.3, delay=2, pressure_step=0.01e5)
    a, b = _both("ours_reduced", sc)
    assert b.result.meta["backend"] == "compiled"
    assert np.allclose(a.measured[:, -1] / 0.01e5, np.rint(a.measured[:, -1] / 0.01e5))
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
    with pytest.raises(ParameterError, match="control_rate"):
        cs.simulate_sampled("full_lugre", "ours", STEP, sim.SCENARIOS["ideal"])
    with pytest.raises(DesignError, match="nope"):
        cs.simulate_sampled("full_lugre", "nope", STEP, RIG)
    with pytest.raises(ParameterError, match="friction and leakage"):
        cs.simulate_sampled("full_lugre", "ours", STEP, RIG, friction=0.1, actual=Parameters())
