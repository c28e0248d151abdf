"""Plant FMUs (issue 14): built from generated/, validated and simulated with FMPy.

The references are independent of the FMU's C glue and integrator: the committed CasADi plant
integrated by CVODES (CasADi's), on one trajectory per interface.
"""

from __future__ import annotations

import shutil
import zipfile
from collections.abc import Iterator
from ctypes import POINTER
from pathlib import Path
from typing import Any

import casadi as ca
import fmpy
import numpy as np
import pytest
from fmpy import fmi2
from fmpy.build import build_platform_binary
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from nhm_sym import generated
from nhm_sym.cli import main
from nhm_sym.emit.fmu import STEP_NAME, plant_names, unit_exponents
from nhm_sym.emit.fmu_build import FMI2_HEADERS, build_plant_fmus, fmi2_header_dir
from nhm_sym.testing.fmi import LoggedInstance

_REAL_P = POINTER(fmi2.fmi2Real)
GENERATED = Path(__file__).resolve().parents[1] / "generated"
PLANTS = plant_names(generated.manifest())

SPOOL_OFFSET = 2e-5
"""m, the spools' constant offset from the hold input on the test trajectory."""

T_END = 0.2
"""Length of the comparison trajectory in s: several periods of the hydraulic modes and of the
input's 10 Hz ripple, short enough for the suite."""

COMM_STEP = 1e-3
"""Communication step (CS) and output interval (ME) in s. FMPy sets the inputs at these points
only, so the input is a zero-order hold on this grid, and so is the reference's."""

ME_RTOL = 1e-12
"""FMPy's CVode relative tolerance (absolute: this times each state's nominal)."""

FLOOR = 1e-6
"""An error is relative to max(|reference|, this in SI units): states that stay at 0 (the
mass, by symmetry) are judged in micrometres, micrometres per second, micropascals."""

ME_TOL = 1e-6
"""ME against CasADi: both sides are CVODES (FMPy's at ME_RTOL, the reference at 1e-11);
what is left is their tolerance-driven error."""

CS_TOL = 1e-4
"""CS against CasADi: the FMU's fixed-step SDIRK2 at its default substep (SOLVER_STEP) against
CVODES at rtol 1e-11 on the same zero-order-hold input. The error is second order in the
substep, mostly from the initial hydraulic transient (modes near 2100 rad/s)."""

DERIV_RTOL = 1e-9
"""fmi2GetDerivatives is the generated C, CasADi evaluates the same expressions in another order:
their difference is rounding, amplified by the cancellation in the force balances."""

ORDER_MIN = 3.5
"""Halving the SDIRK2 substep must cut the CS error by at least this (4 for order 2; an
order-1 scheme gives 2)."""


@pytest.fixture(scope="module")
def fmus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("fmu")
    paths = build_plant_fmus(GENERATED, out)
    return {p.stem: p for p in paths}


def _trajectory(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, Any]:
    """Start (hold state with the pistons moving), parameters, input at times, CasADi plant.

    The pistons start at +-4 mm/s and the spools stay 1-3e-5 m off the hold input, so every
    velocity keeps its sign: the Coulomb plants' sign(v) never switches on this trajectory.
    """
    entry = generated.entry(name)
    hold = generated.manifest()["initial_states"][name]
    x0 = np.array(hold["hold_state"])
    elements = entry["inputs"][0]["elements"]
    x0[elements.index("v1")] = 4e-3
    if "v2" in elements:
        x0[elements.index("v2")] = -4e-3
    u0 = np.array(hold["hold_input"])
    # A valve plant's spools start at the offset command (at rest), so the pistons see the
    # same flows from t = 0 as on the plant without a valve and keep their velocities' signs.
    for i in range(u0.size):
        if f"xv{i + 1}" in elements:
            x0[elements.index(f"xv{i + 1}")] = u0[i] + SPOOL_OFFSET
    p = np.array(entry["params"]["defaults"])
    return x0, p, u0, generated.load(name)


def _u(u0: np.ndarray, t: np.ndarray, ripple: bool) -> np.ndarray:
    wave = np.sin(2 * np.pi * 10 * t) if ripple else np.zeros_like(t)
    return u0[:, None] + SPOOL_OFFSET + 1e-5 * wave[None, :]


def _table(names: list[str], t: np.ndarray, u: np.ndarray) -> np.ndarray:
    table = np.zeros(len(t), dtype=[("time", float), *[(n, float) for n in names]])
    table["time"] = t
    for i, n in enumerate(names):
        table[n] = u[i]
    return table


def _rel_error(got: np.ndarray, ref: np.ndarray) -> np.ndarray:
    scale = np.maximum(np.abs(ref).max(axis=1), FLOOR)
    return np.abs(got - ref).max(axis=1) / scale


def _names(name: str) -> tuple[list[str], list[str]]:
    entry = generated.entry(name)
    return list(entry["inputs"][0]["elements"]), list(entry["inputs"][1]["elements"])


@pytest.mark.parametrize("name", PLANTS)
def test_fmpy_validation_is_clean(fmus: dict[str, Path], name: str) -> None:
    assert validate_fmu(str(fmus[name])) == []


@pytest.mark.parametrize("name", PLANTS)
def test_fmu_holds_sources_binary_and_the_pinned_headers(fmus: dict[str, Path], name: str) -> None:
    with zipfile.ZipFile(fmus[name]) as zf:
        names = set(zf.namelist())
        assert {f"sources/{name}.c", f"sources/{name}.h", "sources/nhm_common.h"} <= names
        assert f"sources/{name}_fmi2.c" in names
        assert any(n.startswith("binaries/") and Path(n).stem == name for n in names)
        for h in FMI2_HEADERS:
            assert zf.read(f"sources/{h}") == (fmi2_header_dir() / h).read_bytes()
        c_file = zf.read(f"sources/{name}.c")
    assert c_file == (GENERATED / "c" / f"{name}.c").read_bytes()


@pytest.mark.parametrize("name", PLANTS)
def test_variables_follow_the_manifest(fmus: dict[str, Path], name: str) -> None:
    md = fmpy.read_model_description(str(fmus[name]))
    by_name = {v.name: v for v in md.modelVariables}
    entry = generated.entry(name)
    hold = generated.manifest()["initial_states"][name]
    state, inputs = entry["inputs"]
    for el, unit, start in zip(state["elements"], state["units"], hold["hold_state"], strict=True):
        v = by_name[el]
        assert (v.causality, v.variability, v.unit, float(v.start)) == (
            "output", "continuous", unit, start)  # fmt: skip
        assert by_name[f"der({el})"].derivative is v
    for el, start in zip(inputs["elements"], hold["hold_input"], strict=True):
        assert (by_name[el].causality, float(by_name[el].start)) == ("input", start)
    params = entry["params"]
    for el, unit, start in zip(params["elements"], params["units"], params["defaults"],
                               strict=True):  # fmt: skip
        v = by_name[el]
        assert (v.causality, v.variability, v.unit, float(v.start)) == (
            "parameter", "fixed", unit, start)  # fmt: skip
    assert md.numberOfContinuousStates == state["size"]
    assert by_name[STEP_NAME].causality == "parameter"


def test_unit_exponents_against_hand_derived_si() -> None:
    assert unit_exponents("m^3/(s Pa)") == (("kg", -1), ("m", 4), ("s", 1))
    assert unit_exponents("N s/m") == (("kg", 1), ("s", -1))
    assert unit_exponents("Pa/s") == (("kg", 1), ("m", -1), ("s", -3))
    assert unit_exponents("m/s/s") == (("m", 1), ("s", -2))
    assert unit_exponents("1") == ()
    with pytest.raises(Exception, match="furlong"):
        unit_exponents("furlong")


def _zoh_reference(name: str, ripple: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    x0, p, u0, f = _trajectory(name)
    grid = np.linspace(0.0, T_END, round(T_END / COMM_STEP) + 1)
    u_zoh = _u(u0, grid, ripple)
    x = ca.MX.sym("x", x0.size)
    uu = ca.MX.sym("u", u0.size)
    step = ca.integrator("ref", "cvodes", {"x": x, "p": uu, "ode": f(x, uu, p)}, 0.0, COMM_STEP,
                         {"abstol": 1e-13, "reltol": 1e-11})  # fmt: skip
    xs = [x0]
    for k in range(grid.size - 1):
        xs.append(np.array(step(x0=xs[-1], p=u_zoh[:, k])["xf"]).ravel())
    return grid, u_zoh, np.array(xs).T


def _fmu_error(fmu: Path, name: str, kind: str, solver_step: float | None = None) -> float:
    """Largest relative state error of the FMU against CasADi on the trajectory.

    Co-Simulation gets the 10 Hz ripple on its inputs; Model Exchange a constant input, because
    FMPy's ME driver lets CVode run past an output point before it changes the inputs, which is
    an error of the driver's (of the size of the input step), not of the FMU.
    """
    ripple = kind == "CoSimulation"
    grid, u_zoh, ref = _zoh_reference(name, ripple)
    states, unames = _names(name)
    start: dict[str, float] = {n: v for n, v in zip(states, ref[:, 0], strict=True)}
    start.update({n: v for n, v in zip(unames, u_zoh[:, 0], strict=True)})
    if solver_step is not None:
        start[STEP_NAME] = solver_step
    table = _table(unames, grid, u_zoh) if ripple else None
    res = fmpy.simulate_fmu(str(fmu), fmi_type=kind, stop_time=T_END, output_interval=COMM_STEP,
                            relative_tolerance=ME_RTOL, start_values=start, input=table,
                            output=states)  # fmt: skip
    got = np.array([res[n] for n in states])
    assert got.shape == ref.shape
    return float(_rel_error(got, ref).max())


@pytest.mark.parametrize("name", PLANTS)
def test_model_exchange_matches_casadi(fmus: dict[str, Path], name: str) -> None:
    assert _fmu_error(fmus[name], name, "ModelExchange") < ME_TOL


@pytest.mark.parametrize("name", PLANTS)
def test_co_simulation_matches_casadi(fmus: dict[str, Path], name: str) -> None:
    assert _fmu_error(fmus[name], name, "CoSimulation") < CS_TOL


def test_co_simulation_is_second_order(fmus: dict[str, Path]) -> None:
    name = "nhm_plant_lugre"
    coarse, fine = (_fmu_error(fmus[name], name, "CoSimulation", h) for h in (1e-4, 5e-5))
    assert coarse / fine > ORDER_MIN


# ---- bad input through the FMI API -----------------------------------------------------


class _Instance(LoggedInstance):
    """A low-level FMPy instance whose log messages are kept: ``(status, message)``."""

    def __init__(self, fmu: Path, tmp: Path, kind: str) -> None:
        super().__init__(fmu, tmp / kind, kind)

    def set(self, name: str, value: float) -> None:
        self.fmu.setReal([self.vr[name]], [value])

    def get(self, name: str) -> float:
        return float(self.fmu.getReal([self.vr[name]])[0])

    def last(self) -> str:
        return self.log[-1][1]


@pytest.fixture()
def instance(fmus: dict[str, Path], tmp_path: Path) -> Iterator[Any]:
    made: list[_Instance] = []

    def make(kind: str, name: str = "nhm_plant") -> _Instance:
        inst = _Instance(fmus[name], tmp_path / f"{name}_{len(made)}", kind)
        made.append(inst)
        return inst

    yield make
    for inst in made:
        inst.fmu.freeInstance()


@pytest.mark.parametrize("kind", ["me", "cs"])
@pytest.mark.parametrize("element", ["u1", "y1", "m"])
def test_nan_is_refused_and_the_old_value_kept(instance: Any, kind: str, element: str) -> None:
    inst = instance(kind)
    before = inst.get(element)
    with pytest.raises(FMICallException) as err:
        inst.set(element, float("nan"))
    assert err.value.status == fmi2.fmi2Error
    assert inst.get(element) == before
    assert f"{element} = nan refused" in inst.last()


@pytest.mark.parametrize("kind", ["me", "cs"])
@pytest.mark.parametrize(("element", "value", "rule"), [
    ("m", -1.0, "m = -1 breaks its rule m > 0"),
    ("d1", -2.0, "d1 = -2 breaks its rule d1 >= 0"),
    ("phi1", 1.5, "phi1 = 1.5 breaks its rule phi1 in (0, 1]"),
])  # fmt: skip
def test_non_physical_parameter_is_an_error_naming_its_rule(
    instance: Any, kind: str, element: str, value: float, rule: str
) -> None:
    inst = instance(kind)
    inst.set(element, value)
    with pytest.raises(FMICallException) as err:
        inst.fmu.exitInitializationMode()
    assert err.value.status == fmi2.fmi2Error
    assert rule in inst.last()


@pytest.mark.parametrize("kind", ["me", "cs"])
def test_start_outside_the_domain_is_an_error_naming_it(instance: Any, kind: str) -> None:
    inst = instance(kind)
    inst.set("y1", 0.2)  # y01 = 0.1
    with pytest.raises(FMICallException) as err:
        inst.fmu.exitInitializationMode()
    assert err.value.status == fmi2.fmi2Error
    assert "y1 = 0.2 is outside the domain" in " ".join(m for _, m in inst.log)


def test_model_exchange_state_outside_the_domain_is_discarded(instance: Any) -> None:
    inst = instance("me")
    inst.fmu.exitInitializationMode()
    inst.fmu.enterContinuousTimeMode()
    n = len(generated.entry("nhm_plant")["inputs"][0]["elements"])
    x = np.array(generated.manifest()["initial_states"]["nhm_plant"]["hold_state"])
    x[9] = 9e6  # p2 above ps = 8e6
    inst.fmu.setContinuousStates(x.ctypes.data_as(_REAL_P), n)
    dx = np.zeros(n)
    with pytest.raises(FMICallException) as err:
        inst.fmu.getDerivatives(dx.ctypes.data_as(_REAL_P), n)
    assert err.value.status == fmi2.fmi2Discard
    assert "p2 = 9e+06 is outside the domain: pressure p2 in [0, ps]" in inst.last()


def test_co_simulation_step_into_an_end_stop_is_discarded_and_keeps_the_state(
    instance: Any,
) -> None:
    inst = instance("cs")
    inst.fmu.exitInitializationMode()
    inst.set("u1", 5e-3)  # spools wide open: the pistons run into their stops within 1 s
    inst.set("u2", 5e-3)
    before = [inst.get(n) for n in ("y1", "p1")]
    with pytest.raises(FMICallException) as err:
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    assert err.value.status == fmi2.fmi2Discard
    assert [inst.get(n) for n in ("y1", "p1")] == before
    assert "state kept at t = 0" in " ".join(m for _, m in inst.log)
    assert inst.fmu.getRealStatus(fmi2.fmi2LastSuccessfulTime) == 0.0


def test_non_positive_solver_step_is_an_error(instance: Any) -> None:
    inst = instance("cs")
    inst.set(STEP_NAME, 0.0)
    with pytest.raises(FMICallException) as err:
        inst.fmu.exitInitializationMode()
    assert err.value.status == fmi2.fmi2Error
    assert f"{STEP_NAME} = 0 must be > 0" in inst.last()


def test_derivatives_match_casadi_at_random_states(instance: Any) -> None:
    """fmi2GetDerivatives against the CasADi plant at seeded states inside the domain."""
    name = "nhm_plant_lugre"
    inst = instance("me", name)
    inst.fmu.exitInitializationMode()
    inst.fmu.enterContinuousTimeMode()
    entry = generated.entry(name)
    n = entry["inputs"][0]["size"]
    p = np.array(entry["params"]["defaults"])
    u = np.array(generated.manifest()["initial_states"][name]["hold_input"])
    rng = np.random.default_rng(14)
    f = generated.load(name)
    for _ in range(20):
        x = np.concatenate([rng.uniform(-0.05, 0.05, 6), rng.uniform(0.5e6, 7.5e6, 4),
                            rng.uniform(-1e-4, 1e-4, 2)])  # fmt: skip
        inst.fmu.setContinuousStates(x.ctypes.data_as(_REAL_P), n)
        dx = np.zeros(n)
        inst.fmu.getDerivatives(dx.ctypes.data_as(_REAL_P), n)
        ref = np.array(f(x, u, p)).ravel()
        np.testing.assert_allclose(dx, ref, rtol=DERIV_RTOL, atol=0.0)


@pytest.mark.parametrize("compiler", [c for c in ("gcc", "clang") if shutil.which(c)])
def test_cli_builds_a_valid_fmu_with_each_compiler(
    tmp_path: Path, compiler: str, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--cc", compiler,
            "--plant", "nhm_reduced_plant"]  # fmt: skip
    assert main(argv) == 0
    path = tmp_path / "nhm_reduced_plant.fmu"
    assert capsys.readouterr().out.split() == [str(path)]
    assert validate_fmu(str(path)) == []


def test_cli_names_a_compiler_that_is_not_there(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--cc",
            "no-such-cc", "--plant", "nhm_reduced_plant"]  # fmt: skip
    assert main(argv) == 1
    assert "the C compiler 'no-such-cc' is not on PATH (--cc)" in capsys.readouterr().err


def test_cli_takes_a_plant_by_the_name_simulate_takes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--plant",
            "reduced_lugre"]  # fmt: skip
    assert main(argv) == 0
    assert capsys.readouterr().out.split() == [str(tmp_path / "nhm_reduced_plant_lugre.fmu")]


def test_cli_names_an_unknown_plant(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["fmu", "--generated", str(GENERATED), "--out", str(tmp_path), "--plant", "nhm_ctrl"]
    assert main(argv) == 1
    assert "no plant ['nhm_ctrl'] in the manifest" in capsys.readouterr().err


REBUILD_RTOL = 1e-9
"""The shipped binary against FMPy's rebuild of sources/ (its own CMake, other flags): same C,
so only the optimizer's rounding differs."""


def test_sources_alone_rebuild_a_working_fmu(fmus: dict[str, Path], tmp_path: Path) -> None:
    """An importer compiling sources/ itself (FMPy's build_platform_binary) gets the same FMU."""
    name = "nhm_reduced_plant_lugre"
    states, _ = _names(name)
    x0, _, _, _ = _trajectory(name)
    start = {n: v for n, v in zip(states, x0, strict=True)}
    directory = Path(fmpy.extract(str(fmus[name]), str(tmp_path / "rebuilt")))
    shutil.rmtree(directory / "binaries")
    build_platform_binary(directory.resolve(), all_warnings=True)
    runs = [fmpy.simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=0.05,
                              start_values=start, output=states)
            for path in (fmus[name], directory)]  # fmt: skip
    for n in states:
        np.testing.assert_allclose(runs[1][n], runs[0][n], rtol=REBUILD_RTOL, atol=1e-15)
