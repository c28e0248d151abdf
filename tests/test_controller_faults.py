"""Faults: a bad measurement returns its status, leaves the controller's struct untouched to
the bit and writes the safe command; the closed loop recovers from 10 ms of NaN pressures
and from a stuck position sensor mid-motion within the design's targets."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from nhm_sym import equilibrium, experiments, sim
from nhm_sym.controller import Controller, MeasurementError, controllers, default_start
from nhm_sym.controller_ref import HeldPlant
from nhm_sym.params import Parameters

DT = 5e-4
"""s, 2 kHz: both our designs meet the targets here with margin. At 1 kHz, with the default
gains, our reduced design ends 0.17 mm off (> 10 um) even without a fault, and our full
design's friction estimate is driven onto its projection bound."""
T_END = 3.0
FAULT_START = 0.1
"""s: mid-motion, the filtered 10 mm step is at a third of its travel and moving fastest."""
NAN_SPAN = 0.01
"""s: the 10 ms of NaN pressures."""
STUCK_SPAN = 0.05
"""s: the position sensor repeats its last value this long."""
SETPOINT = experiments.STEP.initial + experiments.STEP.amplitude
STATUS = {"nonfinite": 1, "domain": 2}


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("controllers")


def _bad_samples(design: str, y: np.ndarray) -> list[tuple[str, np.ndarray, float, int]]:
    """(what, y, setpoint, status): every element NaN and +-Inf, pressures and pistons out."""
    info = sim.function_info(sim.designs()[design].controller)
    names, units = info.inputs[0].elements, info.inputs[0].units
    p = Parameters()
    cases = []
    for i, n in enumerate(names):
        for v in (np.nan, np.inf, -np.inf):
            bad = y.copy()
            bad[i] = v
            cases.append((f"{n} = {v}", bad, SETPOINT, STATUS["nonfinite"]))
        if units[i] == "Pa":
            for v in (-1.0, p.ps + 1.0):
                bad = y.copy()
                bad[i] = v
                cases.append((f"{n} = {v}", bad, SETPOINT, STATUS["domain"]))
        if n in ("y1", "y2"):
            bad = y.copy()
            bad[i] = p.value(f"y0{n[1]}")
            cases.append((f"{n} at its end stop", bad, SETPOINT, STATUS["domain"]))
    cases.append(("setpoint = nan", y, float("nan"), STATUS["nonfinite"]))
    return cases


@pytest.mark.parametrize("design", list(controllers()))
def test_bad_sample_leaves_the_state_untouched(design: str, build_dir: Path) -> None:
    y = default_start(design)
    ctl = Controller(design, DT, build_dir=build_dir)
    twin = Controller(design, DT, build_dir=build_dir)
    for _ in range(100):  # mid-motion: reference, estimates and command all nonzero
        ctl.step(y, SETPOINT)
        twin.step(y, SETPOINT)
    assert np.any(ctl.state.command != 0) and np.any(ctl.state.reference[1:] != 0)
    before = ctl.raw()
    for what, bad, setpoint, status in _bad_samples(design, y):
        with pytest.raises(MeasurementError) as err:
            ctl.step(bad, setpoint)
        assert err.value.status == status, what
        assert np.all(err.value.command == 0), what
        assert ctl.raw() == before, f"{what} changed the struct"
    # and the next valid sample goes on as if the bad ones had never come
    np.testing.assert_array_equal(ctl.step(y, SETPOINT), twin.step(y, SETPOINT))
    assert ctl.raw() == twin.raw()


Fault = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


def _nan_pressures(names: tuple[str, ...], units: tuple[str, ...]) -> Fault:
    pressures = [i for i, u in enumerate(units) if u == "Pa"]

    def fault(t: float, y: np.ndarray, last: np.ndarray) -> np.ndarray:
        if FAULT_START <= t < FAULT_START + NAN_SPAN:
            y = y.copy()
            y[pressures] = np.nan
        return y

    return fault


def _stuck_position(names: tuple[str, ...], units: tuple[str, ...]) -> Fault:
    def fault(t: float, y: np.ndarray, last: np.ndarray) -> np.ndarray:
        if FAULT_START <= t < FAULT_START + STUCK_SPAN:
            y = y.copy()
            y[0] = last[0]  # the tracked position repeats what it read last
        return y

    return fault


def _loop(design: str, make_fault: Callable[..., Fault] | None, build_dir: Path) -> dict:
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    plant_name = sim.plants()[sim.designs()[design].plants[0]]
    x0 = experiments.initial_state(design, **experiments.TARGET_CASE)
    if x0 is None:
        x0 = equilibrium.hold_equilibrium(plant_name, actual, experiments.STEP.initial).x
    plant = HeldPlant(plant_name, actual, DT, x0, Parameters().xv_max)
    port = sim.function_info(sim.designs()[design].controller).inputs[0]
    fault = make_fault(port.elements, port.units) if make_fault else None
    last = plant.measure(port.elements)
    ctl = Controller(design, DT, y0=last, build_dir=build_dir)
    out, refused = [], 0
    for k in range(int(round(T_END / DT))):
        y = plant.measure(port.elements)
        seen = fault(k * DT, y, last) if fault else y
        try:
            u = ctl.step(seen, SETPOINT)
        except MeasurementError as err:
            u, refused = err.command, refused + 1
        last = seen
        out.append(y[0])
        plant.advance(u)
    x = np.array(out)
    return {
        "final_error": abs(x[-1] - SETPOINT),
        "overshoot": max(0.0, float(np.max(x - SETPOINT))) / experiments.STEP.amplitude,
        "refused": refused,
        "x": x,
    }


@pytest.fixture(scope="module")
def clean(build_dir: Path) -> dict[str, dict]:
    return {d: _loop(d, None, build_dir) for d in experiments.OURS}


@pytest.mark.parametrize("design", list(experiments.OURS))
def test_fault_free_loop_meets_the_targets(design, clean) -> None:
    assert clean[design]["final_error"] <= experiments.TARGET_FINAL_ERROR
    assert clean[design]["overshoot"] <= experiments.TARGET_OVERSHOOT


@pytest.mark.parametrize("design", list(experiments.OURS))
@pytest.mark.parametrize("make_fault", [_nan_pressures, _stuck_position], ids=["nan", "stuck"])
def test_loop_recovers_within_the_targets(design, make_fault, clean, build_dir) -> None:
    got = _loop(design, make_fault, build_dir)
    if make_fault is _nan_pressures:
        assert got["refused"] == round(NAN_SPAN / DT)  # every NaN sample refused, no other
    else:
        assert got["refused"] == 0  # a stuck sensor reads plausibly: nothing to refuse
    assert got["final_error"] <= experiments.TARGET_FINAL_ERROR, got["final_error"]
    assert got["overshoot"] <= experiments.TARGET_OVERSHOOT, got["overshoot"]
    # the fault did act: the run leaves the fault-free one during the fault
    window = slice(int(FAULT_START / DT), int(0.5 / DT))
    assert np.max(np.abs(got["x"][window] - clean[design]["x"][window])) > 1e-7
