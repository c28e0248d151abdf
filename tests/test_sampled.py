"""The sampled loop against independent references.

- a zero-order hold at a high rate converges to the continuous loop (LSODA), at the
  first order in the sample time a hold gives;
- a very fast valve converges to the plant without one (both continuous, in closed loop);
- a delay of k samples feeds the controller exactly the reading k samples old;
- the controller is checked sample by sample against a re-evaluation of the emitted law
  on what it was fed, with the estimates' Euler update written out here;
- the valve's hard stop holds in closed loop (the spool never leaves its stroke, and
  rests on its stop with zero rate), and a run that stops keeps its data.
"""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np
import pytest

from nhm_sym import sim
from nhm_sym.controller_ref import estimate_bounds
from nhm_sym.generated import load
from nhm_sym.params import Parameters
from nhm_sym.signals import StepSignal

XMAX = Parameters().xv_max
STEP = StepSignal(amplitude=0.01, rate=20.0)
PYTHON = partial(sim.simulate, backend="python")
"""The Python loop: this file checks it; tests/test_compiled_sampled.py holds the compiled
one to it."""
BASE = sim.Scenario(t_end=0.2, spool_limit=XMAX, progress=False)
PLANT, DESIGN = "reduced_lugre", "ours_reduced"

ZOH_FAST_TOL = 1e-6
"""m: piston 1 at 10 kHz against the continuous loop over the first 0.2 s of the 10 mm
step; a hold lags by half a sample, 50 us of a motion of at most 0.2 m/s is 10 um at the
peak, the loop's correction brings it under 1 um (0.01 % of the step)."""
ZOH_ORDER_RATIO = 4.0
"""Ten times the rate must cut the error at least by this (first order gives 10)."""
VALVE_FAST_TOL = 5e-7
"""m: with a 20 kHz valve (lag 2 zeta / wv = 11 us) against no valve, over 0.2 s."""
CTRL_REL_TOL = 1e-12
"""The recorded command against the emitted law re-evaluated on the fed sample: the same
CasADi function on the same numbers (the closed-loop one is expanded to SX), rounding only."""


@pytest.fixture(scope="module")
def continuous() -> sim.SimulationResult:
    return PYTHON(PLANT, DESIGN, STEP, BASE)


def _error(result: sim.SimulationResult, ref: sim.SimulationResult) -> float:
    """Largest |y1| difference on the reference's grid (the sampled run's samples there)."""
    assert result.completed and ref.completed
    idx = np.searchsorted(result.t, ref.t - 1e-12)
    assert np.allclose(result.t[idx], ref.t, atol=1e-12, rtol=0)
    return float(np.max(np.abs(result["y1"][idx] - ref["y1"])))


def test_zero_order_hold_converges_to_the_continuous_loop(
    continuous: sim.SimulationResult,
) -> None:
    slow = _error(PYTHON(PLANT, DESIGN, STEP, replace(BASE, control_rate=1e3)), continuous)
    fast = _error(PYTHON(PLANT, DESIGN, STEP, replace(BASE, control_rate=1e4)), continuous)
    assert fast < ZOH_FAST_TOL
    assert fast * ZOH_ORDER_RATIO < slow


def test_fast_valve_converges_to_the_plant_without_it(continuous: sim.SimulationResult) -> None:
    fast = PYTHON(PLANT, DESIGN, STEP, replace(BASE, valve=True, valve_bandwidth=2e4))
    slow = PYTHON(PLANT, DESIGN, STEP, replace(BASE, valve=True, valve_bandwidth=2e3))
    assert fast.meta["plant"] == "nhm_reduced_plant_lugre_valve"
    e_fast, e_slow = _error(fast, continuous), _error(slow, continuous)
    assert e_fast < VALVE_FAST_TOL
    assert e_fast * ZOH_ORDER_RATIO < e_slow


@pytest.mark.parametrize("k", [0, 1, 3])
def test_delay_shifts_the_controller_input_by_k_samples(k: int) -> None:
    rig = replace(sim.SCENARIOS["rig"], t_end=0.05, delay_samples=k, progress=False)
    run = PYTHON(PLANT, DESIGN, STEP, rig)
    m, fed = run.samples.measured, run.samples.fed
    assert len(m) == 51 and run.completed
    assert np.array_equal(fed[k:], m[: len(m) - k])
    assert np.array_equal(fed[:k], np.repeat(m[:1], k, axis=0))
    assert not np.array_equal(m[1:], m[:-1])  # the readings do change (noise, motion)


def test_controller_sample_by_sample() -> None:
    """Each sample's command, errors and next estimates from the emitted law, independently."""
    rig = replace(sim.SCENARIOS["rig"], t_end=0.05, progress=False)
    run = PYTHON(PLANT, DESIGN, STEP, rig)
    res = run
    info = sim.designs()[DESIGN]
    fc = load(info.controller)
    pc = sim.param_vector(sim.function_info(info.controller), Parameters())
    lo, hi = estimate_bounds(DESIGN, pc)
    Ts = 1.0 / 1000.0
    clipped = 0
    for j in range(len(res.t) - 1):
        u, dd, e = (np.asarray(v).ravel() for v in fc(run.samples.fed[j], res.reference[j],
                                                        res.estimates[j], pc))  # fmt: skip
        np.testing.assert_allclose(res.inputs[j], np.clip(u, -XMAX, XMAX) if rig.spool_limit
                                   else u, rtol=CTRL_REL_TOL, atol=1e-18)  # fmt: skip
        np.testing.assert_allclose(res.errors[j], e, rtol=CTRL_REL_TOL, atol=1e-15)
        # forward Euler, then the projection's bounds (the emitted controller's order)
        want = np.clip(res.estimates[j] + Ts * dd, lo, hi)
        clipped += int(np.any(want != res.estimates[j] + Ts * dd))
        np.testing.assert_allclose(res.estimates[j + 1], want, rtol=CTRL_REL_TOL, atol=1e-12)
    assert clipped, "this run's Euler steps leave the bounds: the clip is exercised"
    # the reference is the step's closed form at the sample times
    r = STEP.derivatives(res.t, res.reference.shape[1] - 1).T
    np.testing.assert_allclose(res.reference, r, rtol=1e-12, atol=1e-15)
    # velocities are the backward difference of the fed position (no delay here is 1 sample)
    y, v = run.samples.measured[:, 0], run.samples.measured[:, 1]
    np.testing.assert_allclose(v[1:], np.diff(y) / Ts, rtol=1e-12, atol=1e-12)
    assert v[0] == 0.0


def test_valve_hard_stop_holds_in_closed_loop() -> None:
    """A step the rig's spool cannot follow: it sits on its stop, never past it."""
    big = StepSignal(amplitude=0.04, rate=200.0)
    rig = replace(sim.SCENARIOS["rig"], t_end=0.3, progress=False)
    res = PYTHON(PLANT, DESIGN, big, rig)
    xv, dxv, uc = res["xv1"], res["dxv1"], res["uc1"]
    on = np.abs(xv) == XMAX
    assert np.max(np.abs(xv)) == XMAX  # exactly: the stroke is closed
    assert on.sum() > 10  # the case does hit the stop
    pressing = on & (np.sign(uc) == np.sign(xv))
    assert pressing.sum() > 10 and np.all(dxv[pressing] * np.sign(xv[pressing]) <= 0)


def test_stopped_sampled_run_keeps_its_data() -> None:
    """The paper's full design at 2 kHz drains a chamber: the event is found, the data kept."""
    res = PYTHON("full_lugre", "paper", STEP, replace(BASE, t_end=0.1, control_rate=2e3))
    assert not res.completed and res.stop_reason is not None
    assert res.stop_reason.startswith("pressure") and res.stop_time is not None
    assert res.t[-1] == res.stop_time and len(res.t) > 10
    assert np.all(np.isfinite(res.states)) and np.all(np.isfinite(res.inputs))
