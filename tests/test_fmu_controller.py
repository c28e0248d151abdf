"""Controller FMUs (issue 14): validated with FMPy, checked sample by sample against
nhm_sym.Controller and the CasADi law, and closed with a plant FMU against the closed loop of
nhm_sym.Controller and the CasADi plant (CVODES)."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import fmpy
import numpy as np
import pytest
from fmpy import fmi2
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from nhm_sym import equilibrium, experiments, generated, sim
from nhm_sym.cli import main
from nhm_sym.controller import DEFAULT_RATE, Controller, MeasurementError
from nhm_sym.controller_ref import HeldPlant
from nhm_sym.emit.fmu_build import build_fmus
from nhm_sym.emit.fmu_controller import (
    CONTROLLER_RATE,
    DEFAULT_DT,
    DEFAULT_SAMPLES,
    controller_names,
    default_dt,
)
from nhm_sym.params import Parameters
from nhm_sym.rig_gains import RigLimits
from nhm_sym.testing.fmi import LoggedInstance

GENERATED = Path(__file__).resolve().parents[1] / "generated"
DESIGNS = list(controller_names(generated.manifest()))

LOOP_DESIGN = "ours_reduced"
"""Our reduced design: the loop the closed-loop check runs."""

DT = 5e-4
"""s, 2 kHz: the sample rate at which our ideal-loop designs meet their targets."""

RIG_DT = 1e-3
"""s, 1 kHz: the rig's sample rate, the one our rig designs' gains are set for."""

GUARDED = ("ours_rig_reduced",)
"""Designs with the reduced rig design's pressure guard (docs/valve_range.md)."""
GUARD_OFF = {"p_guard": 1e-9}
"""Pa: the guard's pressure threshold out of any chamber's reach, for a guarded design on a
plant without a valve. There the guard's opening reaches the chambers unfiltered, and the
two loops, the same C controller on two plant integrators, part by 1.7e-2 of the velocity's
range (measured) instead of the integrators' 1e-6: the comparison would test the loop's
sensitivity, not the FMU. The loop with the valve keeps the guard."""


def _gains(design: str, valve: bool) -> dict[str, float]:
    """The gains both loops of a comparison set: the guard out of reach for a guarded design
    on a plant without a valve (:data:`GUARD_OFF`), else the defaults."""
    return GUARD_OFF if not valve and design in GUARDED else {}


LOOP_T = 0.5
"""s, length of the closed loop: the step's rise (a = 20 rad/s) and the adaptation's start."""

SAMPLES = 400
"""Samples of the sample-by-sample check (0.2 s at DT)."""

ERROR_RTOL = 1e-9
"""The FMU's errors e (the generated C law) against the law's CasADi function at the same
inputs: rounding, amplified by the cancellations in the virtual controls."""

LOOP_RTOL = 1e-5
"""Closed loop of the two FMUs against nhm_sym.Controller + HeldPlant, relative to each
signal's largest magnitude over the run: the same C controller, so what differs is the plant
FMU's fixed-step SDIRK2 (its default substep, second order) against CVODES at rtol 1e-8,
fed back through the commands; the feedback damps it (tests/test_fmu.py bounds the open-loop
error at 1e-4). docs/fmu.md gives the measured errors."""


@pytest.fixture(scope="module")
def fmus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("fmu")
    plants = sorted({_plant_of(d, v) for d, _, v in LOOPS})
    return {p.stem: p for p in build_fmus(GENERATED, out, plants=plants, designs=DESIGNS)}


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("controllers")


class Slave(LoggedInstance):
    """A low-level FMPy Co-Simulation instance whose log messages are kept."""

    def __init__(self, fmu: Path, tmp: Path) -> None:
        super().__init__(fmu, tmp, "cs")

    def set(self, names: list[str], values: Any) -> None:
        self.fmu.setReal([self.vr[n] for n in names], [float(v) for v in values])

    def get(self, names: list[str]) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def text(self) -> str:
        return " | ".join(m for _, m in self.log)


@pytest.fixture()
def slave(tmp_path: Path) -> Iterator[Any]:
    made: list[Slave] = []

    def make(fmu: Path) -> Slave:
        s = Slave(fmu, tmp_path / f"s{len(made)}")
        made.append(s)
        return s

    yield make
    for s in made:
        s.fmu.freeInstance()


def _law(design: str) -> dict[str, Any]:
    return dict(generated.entry(sim.designs()[design].controller))


def _names(design: str) -> tuple[list[str], list[str], list[str]]:
    law = _law(design)
    return (list(law["inputs"][0]["elements"]), list(law["outputs"][0]["elements"]),
            list(law["outputs"][2]["elements"]))  # fmt: skip


def test_default_rate_is_the_controllers() -> None:
    assert CONTROLLER_RATE == DEFAULT_RATE


def test_a_ruled_design_defaults_to_the_rate_its_gains_are_set_for(build_dir: Path) -> None:
    """The rig designs' emitted gains are the rule's at the rig preset's 1 kHz: a Controller
    at that rate on that rig has the same parameters, so that is the FMU's default dt."""
    for design in DESIGNS:
        dt = default_dt(generated.manifest(), design)
        if not sim.designs()[design].family.endswith("rig"):
            assert dt == DEFAULT_DT
            continue
        assert dt == RIG_DT
        ctl = Controller(design, dt, y0=np.array(_starts(design)), build_dir=build_dir,
                         rig=RigLimits(sample_rate=1.0 / dt))  # fmt: skip
        assert np.array_equal(ctl.p, np.array(_law(design)["params"]["defaults"]))


@pytest.mark.parametrize("design", DESIGNS)
def test_fmpy_validation_is_clean(fmus: dict[str, Path], design: str) -> None:
    assert validate_fmu(str(fmus[controller_names(generated.manifest())[design]])) == []


@pytest.mark.parametrize("design", DESIGNS)
def test_variables_follow_the_manifest(fmus: dict[str, Path], design: str) -> None:
    md = fmpy.read_model_description(str(fmus[controller_names(generated.manifest())[design]]))
    assert md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.canHandleVariableCommunicationStepSize is False
    dt = default_dt(generated.manifest(), design)
    assert md.defaultExperiment.stepSize == str(dt)
    assert float(md.defaultExperiment.stopTime) == pytest.approx(DEFAULT_SAMPLES * dt)
    by_name = {v.name: v for v in md.modelVariables}
    law = _law(design)
    for port, causality in ((law["inputs"][0], "input"), (law["outputs"][0], "output"),
                            (law["outputs"][2], "output")):  # fmt: skip
        for el, unit in zip(port["elements"], port["units"], strict=True):
            assert (by_name[el].causality, by_name[el].unit) == (causality, unit)
    params = law["params"]
    for el, unit, default in zip(params["elements"], params["units"], params["defaults"],
                                 strict=True):  # fmt: skip
        v = by_name[el]
        assert (v.causality, v.variability, float(v.start)) == ("parameter", "fixed", default)
        assert v.unit == unit or (v.unit is None and f"[{unit}]" in v.description)
    assert (by_name["dt"].unit, by_name["rate"].unit) == ("s", "rad/s")
    assert by_name["setpoint"].causality == "input"


def _measurements(design: str, rng: np.random.Generator, n: int) -> np.ndarray:
    """Seeded measurements inside the domain: the hold state, positions within +-5 mm,
    velocities within +-20 mm/s, pressures within +-1 bar of the hold."""
    names, _, _ = _names(design)
    y0 = np.array([float(fmpy_start) for fmpy_start in _starts(design)])
    scale = np.array([5e-3 if n.startswith(("x", "y")) else 2e-2 if n.startswith("v") else 1e5
                      for n in names])  # fmt: skip
    return y0 + scale * rng.uniform(-1.0, 1.0, (n, len(names)))


def _starts(design: str) -> list[float]:
    plant = sim.plants()[sim.designs()[design].plants[0]]
    states = generated.entry(plant)["inputs"][0]["elements"]
    hold = generated.manifest()["initial_states"][plant]["hold_state"]
    return [hold[states.index(n)] for n in _names(design)[0]]


@pytest.mark.parametrize("design", DESIGNS)
def test_sample_by_sample_against_the_controller_and_the_law(
    fmus: dict[str, Path], slave: Any, build_dir: Path, design: str
) -> None:
    """Same C on both sides: the commands are bit-identical; the errors match CasADi's law."""
    prefix = controller_names(generated.manifest())[design]
    names, unames, enames = _names(design)
    fmu = slave(fmus[prefix])
    fmu.set(["dt"], [DT])
    y0 = np.array(_starts(design))
    # the FMU's parameters are the emitted defaults, which for a ruled design are the rule
    # at the preset's rig (RigLimits()), not at this dt: the Controller is given that rig
    ctl = Controller(design, DT, y0=y0, build_dir=build_dir, rig=RigLimits())
    assert np.array_equal(ctl.p, np.array(_law(design)["params"]["defaults"]))
    fmu.fmu.exitInitializationMode()
    assert np.all(fmu.get(unames) == 0.0)
    law = generated.load(sim.designs()[design].controller)
    setpoint = experiments.STEP.initial + experiments.STEP.amplitude
    for k, y in enumerate(_measurements(design, np.random.default_rng(14), SAMPLES)):
        ref, dhat = np.array(ctl.state.reference), np.array(ctl.estimates)
        fmu.set([*names, "setpoint"], [*y, setpoint])
        fmu.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        u = ctl.step(y, setpoint)
        assert np.array_equal(fmu.get(unames), u), f"{design}: sample {k}"
        e_ref = np.array(law(y, ref, dhat, ctl.p)[2]).ravel()
        np.testing.assert_allclose(fmu.get(enames), e_ref, rtol=ERROR_RTOL,
                                   atol=ERROR_RTOL * np.abs(e_ref).max())  # fmt: skip


LOOPS = [("ours_reduced", DT, False), ("ours_rig_reduced", RIG_DT, False),
         ("ours_rig_reduced", RIG_DT, True)]  # fmt: skip
"""The closed loops of two FMUs: our reduced design at 2 kHz, our rig design at the rig's
1 kHz (the rate its gains are set for), and that again on the servo-valve plant (the
rig's 80 Hz valve and its spool stop inside the plant FMU)."""


def _plant_of(design: str, valve: bool) -> str:
    plant = sim.designs()[design].plants[0]
    return sim.plants()[plant + "_valve" if valve else plant]


def _fmu_loop(fmus: dict[str, Path], slave: Any, actual: Parameters, x0: np.ndarray,
              steps: int, setpoint: float, design: str = LOOP_DESIGN, dt: float = DT,
              valve: bool = False) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """The two FMUs, coupled by a Gauss-Seidel master: controller first (u from y(t)), then
    the plant over [t, t + dt] with u held, as HeldPlant does."""
    plant_name = _plant_of(design, valve)
    info = sim.function_info(plant_name)
    states, unames = list(info.inputs[0].elements), list(info.input("u").elements)
    names, commands, _ = _names(design)  # the law's spools; a valve plant's commands
    plant = slave(fmus[plant_name])
    plant.set(list(info.params.elements), sim.param_vector(info, actual))
    plant.set(states, x0)
    plant.fmu.exitInitializationMode()
    ctl = slave(fmus[controller_names(generated.manifest())[design]])
    ctl.set(["dt", "rate", *names], [dt, experiments.STEP.rate, *plant.get(names)])
    gains = _gains(design, valve)
    if gains:
        ctl.set(list(gains), list(gains.values()))
    ctl.fmu.exitInitializationMode()
    ys, us = [], []
    for k in range(steps):
        ys.append(plant.get(names))
        ctl.set([*names, "setpoint"], [*ys[-1], setpoint])
        ctl.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
        us.append(ctl.get(commands))
        plant.set(unames, us[-1])
        plant.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
    return np.array(ys), np.array(us)


@pytest.mark.parametrize(("design", "dt", "valve"), LOOPS)
def test_closed_loop_of_two_fmus_reproduces_controller_and_casadi_plant(
    fmus: dict[str, Path], slave: Any, build_dir: Path, design: str, dt: float, valve: bool
) -> None:
    actual = Parameters().perturbed(**experiments.TARGET_CASE)
    plant_name = _plant_of(design, valve)
    x0 = np.array(equilibrium.hold_equilibrium(plant_name, actual, experiments.STEP.initial).x)
    setpoint = experiments.STEP.initial + experiments.STEP.amplitude
    steps = int(round(LOOP_T / dt))
    ys, us = _fmu_loop(fmus, slave, actual, x0, steps, setpoint, design, dt, valve)
    names, _, _ = _names(design)
    plant = HeldPlant(plant_name, actual, dt, x0, Parameters().xv_max)
    guard = _gains(design, valve) or None
    ctl = Controller(design, dt, y0=plant.measure(names), rate=experiments.STEP.rate,
                     gains=guard, build_dir=build_dir)  # fmt: skip
    ys_ref, us_ref = [], []
    for _ in range(steps):
        ys_ref.append(plant.measure(names))
        us_ref.append(ctl.step(ys_ref[-1], setpoint))
        plant.advance(us_ref[-1])
    for got, want, what in ((ys, np.array(ys_ref), names), (us, np.array(us_ref), ["u"])):
        err = np.abs(got - want).max(axis=0) / np.abs(want).max(axis=0)
        print(f"closed loop {design} {'valve ' if valve else ''}{what}: relative error {err}")
        assert err.max() <= LOOP_RTOL, f"{what}: {err}"
    assert abs(ys[-1, 0] - setpoint) < 0.1 * experiments.STEP.amplitude  # the step was taken


def test_bad_measurement_is_discarded_state_untouched(
    fmus: dict[str, Path], slave: Any, build_dir: Path
) -> None:
    """Out of the domain at one sample: fmi2Discard, logged, the safe command; the samples
    after it match a Controller that refused the same sample, bit for bit."""
    prefix = controller_names(generated.manifest())[LOOP_DESIGN]
    names, unames, _ = _names(LOOP_DESIGN)
    fmu = slave(fmus[prefix])
    fmu.set(["dt"], [DT])
    fmu.fmu.exitInitializationMode()
    ctl = Controller(LOOP_DESIGN, DT, y0=np.array(_starts(LOOP_DESIGN)), build_dir=build_dir)
    ys = _measurements(LOOP_DESIGN, np.random.default_rng(7), 40)
    ys[20, names.index("y1")] = 0.2  # outside the stroke, |y1| < y01 = 0.1
    for k, y in enumerate(ys):
        fmu.set([*names, "setpoint"], [*y, 0.01])
        if k == 20:
            with pytest.raises(FMICallException) as err:
                fmu.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
            assert err.value.status == fmi2.fmi2Discard
            assert "measurement y1 = 0.2 is outside the domain" in fmu.text()
            assert fmu.fmu.getRealStatus(fmi2.fmi2LastSuccessfulTime) == pytest.approx(k * DT)
            assert fmu.fmu.getBooleanStatus(fmi2.fmi2Terminated) is False  # it may go on
            with pytest.raises(MeasurementError):
                ctl.step(y, 0.01)
            assert np.all(fmu.get(unames) == 0.0)
            continue
        fmu.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        assert np.array_equal(fmu.get(unames), ctl.step(y, 0.01)), f"sample {k}"


MAX_DISCARDS = 8
"""NHM_FMU_MAX_DISCARDS of the glue: discarded steps in a row, the next failure fmi2Error."""


def test_a_sample_refused_for_ever_is_an_error_after_a_bounded_number_of_discards(
    fmus: dict[str, Path], slave: Any
) -> None:
    """A master that retries a refused sample (FMPy's simulate_fmu does) cannot loop."""
    fmu = slave(fmus[controller_names(generated.manifest())[LOOP_DESIGN]])
    fmu.fmu.exitInitializationMode()
    fmu.set(["y1"], [0.2])  # outside the stroke, |y1| < y01 = 0.1
    for _ in range(MAX_DISCARDS):
        with pytest.raises(FMICallException) as err:
            fmu.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=DEFAULT_DT)
        assert err.value.status == fmi2.fmi2Discard
    with pytest.raises(FMICallException) as err:
        fmu.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=DEFAULT_DT)
    assert err.value.status == fmi2.fmi2Error
    assert f"failed again after {MAX_DISCARDS} discarded steps in a row" in fmu.log[-1][1]


def test_nan_measurement_is_refused_and_the_old_value_kept(
    fmus: dict[str, Path], slave: Any
) -> None:
    fmu = slave(fmus[controller_names(generated.manifest())[LOOP_DESIGN]])
    fmu.fmu.exitInitializationMode()
    before = fmu.get(["p3"])
    for name in ("p3", "setpoint"):
        with pytest.raises(FMICallException) as err:
            fmu.set([name], [float("nan")])
        assert err.value.status == fmi2.fmi2Error
        assert f"{name} = nan refused" in fmu.text()
    assert np.array_equal(fmu.get(["p3"]), before)


DAMPER_WHY = "the law drives the mass through the dampers: F_D = (d1 f1/m1 - d2 f2/m2)/m"
"""The manifest's reason for our full design's rule d1 > 0 (the message carries it)."""


@pytest.mark.parametrize(("design", "name", "value", "message"), [
    (LOOP_DESIGN, "m1", -1.0, "m1 = -1 breaks its rule m1 > 0"),
    (LOOP_DESIGN, "phi1", 1.5, "phi1 = 1.5 breaks its rule phi1 in (0, 1]"),
    (LOOP_DESIGN, "dt", 0.0, "dt = 0 must be > 0"),
    (LOOP_DESIGN, "rate", -3.0, "rate = -3 must be > 0"),
    ("ours", "d1", 0.0, f"d1 = 0 breaks its rule d1 > 0 ({DAMPER_WHY})"),
])  # fmt: skip
def test_non_physical_parameter_is_an_error_naming_its_rule(
    fmus: dict[str, Path], slave: Any, design: str, name: str, value: float, message: str
) -> None:
    fmu = slave(fmus[controller_names(generated.manifest())[design]])
    fmu.set([name], [value])
    with pytest.raises(FMICallException) as err:
        fmu.fmu.exitInitializationMode()
    assert err.value.status == fmi2.fmi2Error
    assert message in fmu.text()


def test_start_outside_the_domain_is_an_error(fmus: dict[str, Path], slave: Any) -> None:
    fmu = slave(fmus[controller_names(generated.manifest())[LOOP_DESIGN]])
    fmu.set(["p1"], [9e6])  # above ps = 8e6
    with pytest.raises(FMICallException) as err:
        fmu.fmu.exitInitializationMode()
    assert err.value.status == fmi2.fmi2Error
    assert "measurement p1 = 9e+06 is outside the domain: pressure p1 in [0, ps]" in fmu.text()


def test_communication_step_other_than_dt_is_an_error(fmus: dict[str, Path], slave: Any) -> None:
    fmu = slave(fmus[controller_names(generated.manifest())[LOOP_DESIGN]])
    fmu.fmu.exitInitializationMode()
    with pytest.raises(FMICallException) as err:
        fmu.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=2 * DEFAULT_DT)
    assert err.value.status == fmi2.fmi2Error
    assert "communication step 0.001 must be the sample period dt = 0.0005" in fmu.text()


def test_fmpy_simulates_the_controller_fmu(fmus: dict[str, Path]) -> None:
    """FMPy's own master runs it at its default experiment (one sample per step)."""
    prefix = controller_names(generated.manifest())[LOOP_DESIGN]
    res = fmpy.simulate_fmu(str(fmus[prefix]), stop_time=0.01, start_values={"setpoint": 0.01})
    assert np.all(np.isfinite(res["u1"])) and np.abs(res["u1"]).max() > 0.0


@pytest.mark.parametrize("compiler", [c for c in ("gcc", "clang") if shutil.which(c)])
def test_cli_builds_a_valid_controller_fmu_with_each_compiler(
    tmp_path: Path, compiler: str, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--cc", compiler,
            "--design", LOOP_DESIGN]  # fmt: skip
    assert main(argv) == 0
    path = tmp_path / f"{controller_names(generated.manifest())[LOOP_DESIGN]}.fmu"
    assert capsys.readouterr().out.split() == [str(path)]
    assert validate_fmu(str(path)) == []


def test_cli_names_an_unknown_design(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--design", "nope"]
    assert main(argv) == 1
    assert "no controller of design ['nope'] in the manifest" in capsys.readouterr().err
