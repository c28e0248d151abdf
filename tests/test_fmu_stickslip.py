"""Stick-slip in the Coulomb plants' FMUs (issue 28), against the simulator's sliding mode.

The reference is independent of the FMU's C glue: ``nhm_sym.sim`` runs the same plant open
loop with its own stepper and its own stick-slip treatment (``nhm_sym.sim.stickslip``, in
Python), one run per communication step with the spool held, as the FMU sees it.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import fmpy
import numpy as np
import pytest
from fmpy import fmi2
from fmpy.fmi1 import FMICallException

from nhm_sym import generated, sim
from nhm_sym.emit.fmu import plant_model
from nhm_sym.emit.fmu_build import build_plant_fmus
from nhm_sym.testing.fmi import LoggedInstance

GENERATED = Path(__file__).resolve().parents[1] / "generated"
MANIFEST = generated.manifest()
COULOMB = [p["function"] for p in MANIFEST["plants"].values() if p["friction"] == "coulomb"]
LUGRE = [p["function"] for p in MANIFEST["plants"].values() if p["friction"] == "lugre"]
SIM_NAME = {v: k for k, v in sim.plants().items()}

COMM_STEP = 1e-3
"""s, the communication step (CS) and output interval (ME)."""

T_END = 0.2
"""s: two periods of the 10 Hz spool wave, each with a reversal a piston sticks at."""

SPOOL_WAVE = 3e-5
"""m, amplitude of the spool wave around the hold input: enough to move the pistons at a few
mm/s, small enough that at each reversal the pressure force stays below the Coulomb friction
for some milliseconds, so they stick."""

RTOL = 1e-10
"""Relative tolerance of the simulator and of FMPy's CVode (ME)."""

FLOOR = 1e-6
"""An error is relative to max(|reference|, this in SI units), as in tests/test_fmu.py."""

CS_TOL = 2e-4
"""CS against the simulator: the FMU's SDIRK2 at its default substep, second order, as
tests/test_fmu.py bounds it against CVODES (1e-4), doubled for the simulator's own error at
RTOL; the switching times are bisected to 1e-13 s on both sides and add nothing visible."""

ME_TOL = 1e-4
"""ME against the simulator: two variable-step integrators at RTOL, each locating the switches
its own way (CVode's root finding on the event indicators, the simulator's bisection)."""

AT_REST = 1e-12
"""m/s: the simulator starts a piston breaking away at this speed (its PROBE_SPEED); a
velocity this small between two of the reference's runs is at rest, and the next run decides
whether it sticks."""


@pytest.fixture(scope="module")
def fmus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("fmu")
    return {p.stem: p for p in build_plant_fmus(GENERATED, out, names=COULOMB + LUGRE[:1])}


def _plant(name: str) -> tuple[list[str], list[str], list[str], np.ndarray, np.ndarray]:
    entry = generated.entry(name)
    hold = MANIFEST["initial_states"][name]
    state = entry["inputs"][0]
    return (list(state["elements"]), list(state["roles"]), list(entry["inputs"][1]["elements"]),
            np.array(hold["hold_state"]), np.array(hold["hold_input"]))  # fmt: skip


def _reference_zoh(name: str, x0: np.ndarray, spools: np.ndarray) -> np.ndarray:
    """The simulator's open-loop plant over each communication step with the spool held."""
    states, roles, _, _, _ = _plant(name)
    velocities = [i for i, r in enumerate(roles) if r == "velocity"]
    xs = [x0]
    sc = sim.Scenario(COMM_STEP, sample_time=COMM_STEP, progress=False, rtol=RTOL)
    for k in range(spools.shape[1] - 1):
        x = xs[-1].copy()
        x[velocities] = np.where(np.abs(x[velocities]) <= AT_REST, 0.0, x[velocities])
        run = sim.simulate(SIM_NAME[name], None, scenario=sc, x0=list(x), spool=list(spools[:, k]))
        assert run.stop_reason is None and not run.failed
        xs.append(np.array([run[n][-1] for n in states]))
    return np.array(xs).T


def _rel_error(got: np.ndarray, ref: np.ndarray) -> np.ndarray:
    return np.abs(got - ref).max(axis=1) / np.maximum(np.abs(ref).max(axis=1), FLOOR)


def test_the_fmus_handle_stick_slip_exactly_where_the_manifest_has_coulomb_friction() -> None:
    for name in COULOMB + LUGRE:
        model = plant_model(MANIFEST, name)
        _, roles, _, _, _ = _plant(name)
        velocities = tuple(i for i, r in enumerate(roles) if r == "velocity")
        assert model.coulomb == (velocities if name in COULOMB else ())


@pytest.mark.parametrize("name", COULOMB)
def test_event_indicators_are_declared_per_velocity(fmus: dict[str, Path], name: str) -> None:
    md = fmpy.read_model_description(str(fmus[name]))
    _, roles, _, _, _ = _plant(name)
    assert md.numberOfEventIndicators == roles.count("velocity")


@pytest.mark.parametrize("name", COULOMB)
def test_co_simulation_sticks_and_slips_as_the_simulator(fmus: dict[str, Path], name: str) -> None:
    states, _, unames, x0, u0 = _plant(name)
    grid = np.arange(round(T_END / COMM_STEP) + 1) * COMM_STEP
    spools = u0[:, None] + SPOOL_WAVE * np.sin(2 * np.pi * 10 * grid)[None, :]
    ref = _reference_zoh(name, x0, spools)
    table = np.zeros(grid.size, dtype=[("time", float), *[(n, float) for n in unames]])
    table["time"] = grid
    for i, n in enumerate(unames):
        table[n] = spools[i]
    res = fmpy.simulate_fmu(str(fmus[name]), fmi_type="CoSimulation", stop_time=T_END,
                            output_interval=COMM_STEP, input=table, output=states)  # fmt: skip
    got = np.array([res[n] for n in states])
    assert got.shape == ref.shape
    assert _rel_error(got, ref).max() < CS_TOL
    v1 = states.index("v1")
    stuck = np.flatnonzero(ref[v1] == 0.0)
    assert stuck.size > 4 * 2, "the trajectory sticks at each reversal"
    # stuck is exactly at rest, on the same samples
    assert np.array_equal(np.flatnonzero(got[v1] == 0.0), stuck)


@pytest.mark.parametrize(("name", "v1", "offset"), [
    ("nhm_reduced_plant", 4e-3, 0.0),  # coasts to a stop and sticks
    ("nhm_reduced_plant", -6e-3, 3e-5),  # pushed back: stops and reverses
    ("nhm_plant", -6e-3, 3e-5),
    ("nhm_reduced_plant_valve", -6e-3, 3e-5),
])  # fmt: skip
def test_model_exchange_sticks_and_slips_as_the_simulator(
    fmus: dict[str, Path], name: str, v1: float, offset: float
) -> None:
    states, _, unames, x0, u0 = _plant(name)
    x0[states.index("v1")] = v1
    if "v2" in states:
        x0[states.index("v2")] = -v1
    spool = u0 + offset
    sc = sim.Scenario(T_END, sample_time=COMM_STEP, progress=False, rtol=RTOL)
    run = sim.simulate(SIM_NAME[name], None, scenario=sc, x0=list(x0), spool=list(spool))
    assert run.stop_reason is None and run.stats.switches >= 1
    ref = np.array([run[n] for n in states])
    start = {**dict(zip(states, x0, strict=True)), **dict(zip(unames, spool, strict=True))}
    res = fmpy.simulate_fmu(str(fmus[name]), fmi_type="ModelExchange", stop_time=T_END,
                            output_interval=COMM_STEP, relative_tolerance=RTOL,
                            start_values=start, output=states, record_events=False)  # fmt: skip
    got = np.array([res[n] for n in states])
    assert got.shape == ref.shape
    assert _rel_error(got, ref).max() < ME_TOL
    # at rest on the same samples (CVode keeps a zero derivative's state within rounding)
    i = states.index("v1")
    at_rest = np.flatnonzero(np.abs(ref[i]) <= AT_REST)
    assert np.array_equal(np.flatnonzero(np.abs(got[i]) <= AT_REST), at_rest)
    if v1 > 0:  # the coasting piston sticks for good
        assert at_rest.size > 0 and np.all(at_rest == np.arange(at_rest[0], ref.shape[1]))


# ---- no step can hang a master ------------------------------------------------------------


MAX_DISCARDS = 8
"""NHM_FMU_MAX_DISCARDS of the glue: discarded steps in a row, the next failure fmi2Error."""


@pytest.fixture()
def instance(tmp_path: Path) -> Iterator[Any]:
    made: list[LoggedInstance] = []

    def make(fmu: Path) -> LoggedInstance:
        inst = LoggedInstance(fmu, tmp_path / f"i{len(made)}", "cs")
        made.append(inst)
        return inst

    yield make
    for inst in made:
        inst.fmu.freeInstance()


@pytest.mark.parametrize("name", ["nhm_reduced_plant", LUGRE[0]])
def test_a_step_that_cannot_succeed_is_discarded_a_bounded_number_of_times_then_an_error(
    fmus: dict[str, Path], instance: Any, name: str
) -> None:
    inst = instance(fmus[name])
    inst.fmu.exitInitializationMode()
    # the spools wide open: the pistons run into their end stops within the step
    inst.fmu.setReal([inst.vr[n] for n in _plant(name)[2]], [5e-3] * len(_plant(name)[2]))
    for _ in range(MAX_DISCARDS):
        with pytest.raises(FMICallException) as err:
            inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
        assert err.value.status == fmi2.fmi2Discard
    # the next failure too is the last: an error, so a master that retries for ever stops
    with pytest.raises(FMICallException) as err:
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    assert err.value.status == fmi2.fmi2Error
    message = inst.log[-1][1]
    assert f"failed again after {MAX_DISCARDS} discarded steps in a row: giving up" in message


def test_a_successful_step_resets_the_count_of_discards(
    fmus: dict[str, Path], instance: Any
) -> None:
    name = "nhm_reduced_plant"
    inst = instance(fmus[name])
    inst.fmu.exitInitializationMode()
    hold = MANIFEST["initial_states"][name]["hold_input"][0]
    t = 0.0
    for _ in range(3):  # 3 * MAX_DISCARDS discards, never MAX_DISCARDS + 1 in a row
        inst.fmu.setReal([inst.vr["u1"]], [5e-3])
        for _ in range(MAX_DISCARDS):
            with pytest.raises(FMICallException) as err:
                inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1.0)
            assert err.value.status == fmi2.fmi2Discard
        inst.fmu.setReal([inst.vr["u1"]], [hold])
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=COMM_STEP)
        t += COMM_STEP
    assert inst.fmu.getRealStatus(fmi2.fmi2LastSuccessfulTime) == pytest.approx(t)


def test_reset_decides_the_modes_again(fmus: dict[str, Path], instance: Any) -> None:
    """After fmi2Reset and a new initialization, the same steps as a fresh instance's."""
    name = "nhm_reduced_plant"
    states, _, _, _, _ = _plant(name)

    def run(inst: LoggedInstance) -> list[float]:
        inst.fmu.setReal([inst.vr["v1"]], [4e-3])  # coasts to a stop and sticks
        inst.fmu.exitInitializationMode()
        for k in range(20):
            inst.fmu.doStep(
                currentCommunicationPoint=k * COMM_STEP, communicationStepSize=COMM_STEP
            )
        return list(inst.fmu.getReal([inst.vr[n] for n in states]))

    used = instance(fmus[name])
    first = run(used)
    assert first[states.index("v1")] == 0.0  # stuck
    used.fmu.reset()
    used.fmu.setupExperiment(startTime=0.0)
    used.fmu.enterInitializationMode()
    assert run(used) == first == run(instance(fmus[name]))
